#include "plc_measures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <vector>

namespace tetdiff {
namespace {

using Point = std::array<double, 3>;
using Face = std::array<int, 3>;

Point point(const tetmesh::MeshData& m, int v) {
  return {m.points[3 * v], m.points[3 * v + 1], m.points[3 * v + 2]};
}

// Coordinates, not ids: tetgen numbers its output points its own way.
long long count_steiner_points(const tetmesh::MeshData& mesh, const tetmesh::MeshData& input) {
  std::vector<Point> given;
  for (std::size_t p = 0; p < input.num_points(); ++p)
    given.push_back(point(input, static_cast<int>(p)));
  std::sort(given.begin(), given.end());
  std::vector<char> used(mesh.num_points(), 0);
  for (std::size_t i = 0; i < mesh.tets.size(); ++i)
    if (i % mesh.corners_per_tet < 4) used[mesh.tets[i]] = 1;
  std::vector<Point> extra;
  for (std::size_t p = 0; p < used.size(); ++p) {
    const Point q = point(mesh, static_cast<int>(p));
    if (used[p] && !std::binary_search(given.begin(), given.end(), q)) extra.push_back(q);
  }
  std::sort(extra.begin(), extra.end());
  return std::unique(extra.begin(), extra.end()) - extra.begin();
}

Face sorted_face(int a, int b, int c) {
  Face f = {a, b, c};
  std::sort(f.begin(), f.end());
  return f;
}

int find(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Regions as the user sees them: a listed (.face) face separates the tets on its two sides.
long long count_regions(const tetmesh::MeshData& m) {
  std::vector<Face> listed;
  for (std::size_t f = 0; f < m.num_trifaces(); ++f)
    listed.push_back(sorted_face(m.trifaces[3 * f], m.trifaces[3 * f + 1], m.trifaces[3 * f + 2]));
  std::sort(listed.begin(), listed.end());
  std::vector<std::pair<Face, int>> faces;
  for (std::size_t t = 0; t < m.num_tets(); ++t) {
    const int* c = &m.tets[t * m.corners_per_tet];
    for (int k = 0; k < 4; ++k)
      faces.push_back(
          {sorted_face(c[(k + 1) % 4], c[(k + 2) % 4], c[(k + 3) % 4]), static_cast<int>(t)});
  }
  std::sort(faces.begin(), faces.end());
  std::vector<int> parent(m.num_tets());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i + 1 < faces.size(); ++i) {
    if (faces[i].first != faces[i + 1].first) continue;
    if (std::binary_search(listed.begin(), listed.end(), faces[i].first)) continue;
    parent[find(parent, faces[i].second)] = find(parent, faces[i + 1].second);
  }
  long long roots = 0;
  for (std::size_t t = 0; t < parent.size(); ++t)
    roots += find(parent, static_cast<int>(t)) == static_cast<int>(t);
  return roots;
}

long double triangle_area(const tetmesh::MeshData& m, const int* f) {
  const Point a = point(m, f[0]), b = point(m, f[1]), c = point(m, f[2]);
  long double u[3], v[3];
  for (int k = 0; k < 3; ++k) u[k] = (long double)b[k] - a[k], v[k] = (long double)c[k] - a[k];
  const long double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2],
                    z = u[0] * v[1] - u[1] * v[0];
  return std::sqrt(x * x + y * y + z * z) / 2;
}

}  // namespace

PlcMeasures measure_plc_mesh(const tetmesh::MeshData& mesh, const tetmesh::MeshData& input,
                             bool subfaces) {
  PlcMeasures r;
  std::vector<double> named;
  for (std::size_t k = 0; k < input.num_regions(); ++k) named.push_back(input.regions[5 * k + 3]);
  r.volumes = exact_volumes(mesh, named);
  r.steiner_points = count_steiner_points(mesh, input);
  // The verifier checks tet indices; .face ids are only checked here (a bad one would be read).
  const bool faces_valid =
      std::all_of(mesh.trifaces.begin(), mesh.trifaces.end(),
                  [&](int v) { return v >= 0 && static_cast<std::size_t>(v) < mesh.num_points(); });
  if (!subfaces || !faces_valid) return r;
  if (mesh.num_trifaces() > 0) r.regions = count_regions(mesh);
  r.marker_faces = static_cast<long long>(mesh.num_trifaces());
  r.have_markers = mesh.num_trifaces() > 0 && mesh.triface_markers.size() == mesh.num_trifaces();
  if (r.have_markers)
    for (std::size_t f = 0; f < mesh.num_trifaces(); ++f)
      r.marker_area[mesh.triface_markers[f]] += triangle_area(mesh, &mesh.trifaces[3 * f]);
  return r;
}

}  // namespace tetdiff
