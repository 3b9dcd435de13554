#include "io/vtk_mesh.h"

#include <array>
#include <thread>

#include "io/tet10_order.h"
#include "io/write_text_file.h"
#include "report/tet_quality.h"
#include "tetmesh/error.h"

namespace tetmesh::io {

namespace {

// The columns of a row-major table (`count` rows of `width`) as arrays "name", "name_2", ...
std::vector<VtkArray> columns(const std::vector<double>& table, std::size_t count, int width,
                              const std::string& name) {
  std::vector<VtkArray> out;
  const std::size_t wd = width > 0 ? static_cast<std::size_t>(width) : 0;
  if (table.size() != count * wd) return out;  // no such column (or an inconsistent table)
  for (std::size_t a = 0; a < wd; ++a) {
    VtkArray column{a == 0 ? name : name + "_" + std::to_string(a + 1), std::vector<double>(count)};
    for (std::size_t i = 0; i < count; ++i) column.values[i] = table[i * wd + a];
    out.push_back(std::move(column));
  }
  return out;
}

}  // namespace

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

  v.point_markers = w.markers && m.point_markers.size() == m.num_points();
  v.point_arrays =
      columns(m.point_attributes, m.num_points(), m.num_point_attributes, "point_attribute");
  v.cell_arrays = columns(m.tet_attributes, n, m.num_tet_attributes, "region_attribute");
  VtkArray ratio{"radius_edge_ratio", std::vector<double>(n)};
  VtkArray dihedral{"min_dihedral_angle", std::vector<double>(n)};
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
