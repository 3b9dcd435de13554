#include "tet_measures.h"

#include <limits>

#include "report/tet_quality.h"

namespace tetreport {

bool tet_is_usable(const tetmesh::MeshData& mesh, std::size_t t) {
  if (mesh.corners_per_tet < 4) return false;
  const std::size_t first = t * static_cast<std::size_t>(mesh.corners_per_tet);
  if (first + 4 > mesh.tets.size()) return false;
  for (int k = 0; k < 4; ++k) {
    const int v = mesh.tets[first + k];
    if (v < 0 || static_cast<std::size_t>(v) >= mesh.num_points()) return false;
  }
  return true;
}

TetMeasures measure_tets(const tetmesh::MeshData& mesh) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = mesh.num_tets();
  TetMeasures m;
  m.usable.assign(n, 0);
  m.volume.assign(n, kNaN);
  m.radius_edge.assign(n, kNaN);
  m.min_dihedral.assign(n, kNaN);
  m.max_dihedral.assign(n, kNaN);
  for (std::size_t t = 0; t < n; ++t) {
    if (!tet_is_usable(mesh, t)) continue;
    m.usable[t] = 1;
    // The library's measures (the same as tetmesh -V and the VTK writer's cell data); its
    // volume is unsigned, and the report wants inverted tets apart, so the sign comes from
    // the corners' orientation.
    const tetmesh::report::TetQuality q = tetmesh::report::tet_quality(mesh, t);
    const int* c = &mesh.tets[t * mesh.corners_per_tet];
    const double* p[4];
    for (int k = 0; k < 4; ++k) p[k] = &mesh.points[3 * static_cast<std::size_t>(c[k])];
    double e[3][3];
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) e[k][i] = p[k + 1][i] - p[0][i];
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                       e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                       e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    m.volume[t] = det < 0 ? -q.volume : det > 0 ? q.volume : 0.0;
    m.radius_edge[t] = q.radius_edge_ratio;
    m.min_dihedral[t] = q.min_dihedral;
    m.max_dihedral[t] = q.max_dihedral;
  }
  return m;
}

}  // namespace tetreport
