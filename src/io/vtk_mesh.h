// What the two VTK writers (-k legacy .vtk, -kk XML .vtu) carry, gathered once: cells in VTK's
// node order and the cell data arrays, in the order they are written.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tetmesh/io.h"
#include "tetmesh/mesh_data.h"

namespace tetmesh::io {

constexpr int kVtkTetra = 10;           // VTK_TETRA
constexpr int kVtkQuadraticTetra = 24;  // VTK_QUADRATIC_TETRA

struct VtkArray {
  std::string name;
  std::vector<double> values;  // one per point or cell
};

struct VtkMesh {
  int cell_type = kVtkTetra;
  int nodes_per_cell = 4;
  std::vector<std::int32_t> connectivity;  // nodes_per_cell per cell, 0-based, VTK order
  bool point_markers = false;              // write MeshData::point_markers as point_marker
  // point_attribute, point_attribute_2, ... (the .node attribute columns).
  std::vector<VtkArray> point_arrays;
  // region_attribute (then region_attribute_2, ... for further tet attribute columns),
  // radius_edge_ratio, min_dihedral_angle (degrees).
  std::vector<VtkArray> cell_arrays;
};

// Input: a tet mesh with 4 or 10 corners per tet. VTK indices are 0-based whatever -z says.
// The quality arrays are computed on two threads for big meshes.
VtkMesh vtk_mesh(const MeshData& m, const WriteOptions& w);

}  // namespace tetmesh::io
