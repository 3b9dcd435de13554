// gmsh element types: how many nodes each has (to step over the ones we skip in a binary
// file, where nothing else marks an element's end) and which ones become MeshData items.
// Numbers and node counts from the gmsh reference manual, "MSH file format".
#pragma once

namespace tetmesh::io {

enum class MshKeep { Skip, Triangle, Quadrangle, Tet4, Tet10 };

constexpr int kMshTriangle = 2;
constexpr int kMshQuadrangle = 3;
constexpr int kMshTet4 = 4;
constexpr int kMshTet10 = 11;

// Nodes of an element of `type`, or 0 for a type we do not know.
constexpr int msh_nodes_per_element(int type) {
  // clang-format off
  constexpr int kNodes[] = {
      0,
      2,  3,  4,  4,  8,  6,  5,  3,  6,  9,   // 1 line, 2 triangle, ... 10 quadrangle9
      10, 27, 18, 14, 1,  8,  20, 15, 13, 9,   // 11 tet10 ... 15 point ... 20 triangle9
      10, 12, 15, 15, 21, 4,  5,  6,  20, 35,  // 21 triangle10 ... 30 tet35
      56};                                     // 31 tet56
  // clang-format on
  if (type >= 1 && type < static_cast<int>(sizeof kNodes / sizeof kNodes[0])) return kNodes[type];
  if (type == 92) return 64;   // 64-node hexahedron
  if (type == 93) return 125;  // 125-node hexahedron
  return 0;
}

constexpr MshKeep msh_keep(int type) {
  switch (type) {
    case kMshTriangle:
      return MshKeep::Triangle;
    case kMshQuadrangle:
      return MshKeep::Quadrangle;
    case kMshTet4:
      return MshKeep::Tet4;
    case kMshTet10:
      return MshKeep::Tet10;
    default:
      return MshKeep::Skip;
  }
}

}  // namespace tetmesh::io
