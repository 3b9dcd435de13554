#include "io/vtk_mesh.h"

#include <array>
#include <thread>

#include "io/tet10_order.h"
#include "io/write_text_file.h"
#include "report/tet_quality.h"
#include "tetmesh/error.h"

namespace tetmesh::io {

VtkMesh vtk_mesh(const MeshData& m, const WriteOptions& w) {
  if (m.corners_per_tet != 4 && m.corners_per_tet != 10)
    throw Error(ErrorKind::Internal,
                "VTK output: tets with " + std::to_string(m.corners_per_tet) + " corners");
  VtkMesh v;
  const std::size_t n = m.num_tets();
  const std::size_t k = static_cast<std::size_t>(m.corners_per_tet);
  v.nodes_per_cell = m.corners_per_tet;
  v.cell_type = k == 10 ? kVtkQuadraticTetra : kVtkTetra;
  std::array<int, 10> order{0, 1, 2, 3};
  if (k == 10) order = tet10_order(kVtkQuadraticTetEdges);
  v.connectivity.resize(n * k);
  for (std::size_t t = 0; t < n; ++t)
    for (std::size_t i = 0; i < k; ++i)
      v.connectivity[t * k + i] = m.tets[t * k + static_cast<std::size_t>(order[i])];

  v.point_markers = w.markers && !m.point_markers.empty();

  const std::size_t na = static_cast<std::size_t>(m.num_tet_attributes);
  for (std::size_t a = 0; a < na; ++a) {
    VtkCellArray column{a == 0 ? "region_attribute" : "region_attribute_" + std::to_string(a + 1),
                        std::vector<double>(n)};
    for (std::size_t t = 0; t < n; ++t) column.values[t] = m.tet_attributes[t * na + a];
    v.cell_arrays.push_back(std::move(column));
  }
  VtkCellArray ratio{"radius_edge_ratio", std::vector<double>(n)};
  VtkCellArray dihedral{"min_dihedral_angle", std::vector<double>(n)};
  auto measure = [&](std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t) {
      const report::TetQuality q = report::tet_quality(m, t);
      ratio.values[t] = q.radius_edge_ratio;
      dihedral.values[t] = q.min_dihedral;
    }
  };
  // About 0.2 us a tet: worth a second thread on big meshes (same values either way).
  if (detail::format_on_two_threads(n)) {
    std::thread other(measure, n / 2, n);
    measure(0, n / 2);
    other.join();
  } else {
    measure(0, n);
  }
  v.cell_arrays.push_back(std::move(ratio));
  v.cell_arrays.push_back(std::move(dihedral));
  return v;
}

}  // namespace tetmesh::io
