// gmsh element types: how many nodes each has (to step over the ones we skip in a binary
// file, where nothing else marks an element's end), its shape, and what the reader does with
// it. Numbers, node counts and shapes from the gmsh reference manual, "MSH file format"
// (gmsh lists the corners of every Lagrange element first, then its edge, face and volume
// nodes, so any order of triangle, quadrangle or tetrahedron can be read by its corners).
#pragma once

#include <string>

namespace tetmesh::io {

enum class MshShape {
  Unknown,
  Point,
  Line,
  Triangle,
  Quadrangle,
  Tetrahedron,
  Hexahedron,
  Prism,
  Pyramid
};

// What the reader does with an element:
//   Skip   points and lines (gmsh writes them for the model's vertices and curves),
//   Refuse hexahedra, prisms, pyramids: a tetrahedral mesh reader cannot use them, and
//          dropping them silently would leave a mesh or a PLC with a hole,
//   Triangle, Quadrangle: a facet of its 3 or 4 corners (any order: 3, 6, 9, 10 ... nodes),
//   Tet4   a tet of its 4 corners (4 nodes, or a higher order read by its corners),
//   Tet10  a 10-node tet kept whole (unless the reader takes only corners, see MshMesh).
enum class MshKeep { Skip, Refuse, Triangle, Quadrangle, Tet4, Tet10 };

constexpr int kMshTriangle = 2;
constexpr int kMshQuadrangle = 3;
constexpr int kMshTet4 = 4;
constexpr int kMshTet10 = 11;
// The most nodes of an element the reader keeps (the 56-node tetrahedron, type 31).
constexpr int kMshMaxKeptNodes = 56;

struct MshType {
  int nodes = 0;  // 0: a type we do not know
  MshShape shape = MshShape::Unknown;
};

constexpr MshType msh_type(int type) {
  using S = MshShape;
  // clang-format off
  constexpr MshType kTypes[] = {
      {0, S::Unknown},
      {2, S::Line},         {3, S::Triangle},    {4, S::Quadrangle},  {4, S::Tetrahedron},  //  1-4
      {8, S::Hexahedron},   {6, S::Prism},       {5, S::Pyramid},     {3, S::Line},         //  5-8
      {6, S::Triangle},     {9, S::Quadrangle},  {10, S::Tetrahedron},{27, S::Hexahedron},  //  9-12
      {18, S::Prism},       {14, S::Pyramid},    {1, S::Point},       {8, S::Quadrangle},   // 13-16
      {20, S::Hexahedron},  {15, S::Prism},      {13, S::Pyramid},    {9, S::Triangle},     // 17-20
      {10, S::Triangle},    {12, S::Triangle},   {15, S::Triangle},   {15, S::Triangle},    // 21-24
      {21, S::Triangle},    {4, S::Line},        {5, S::Line},        {6, S::Line},         // 25-28
      {20, S::Tetrahedron}, {35, S::Tetrahedron},{56, S::Tetrahedron}};                     // 29-31
  // clang-format on
  if (type >= 1 && type < static_cast<int>(sizeof kTypes / sizeof kTypes[0])) return kTypes[type];
  if (type == 92) return {64, S::Hexahedron};
  if (type == 93) return {125, S::Hexahedron};
  return {};
}

// Nodes of an element of `type`, or 0 for a type we do not know.
constexpr int msh_nodes_per_element(int type) { return msh_type(type).nodes; }

// Corners of a shape the reader keeps (0 for the others).
constexpr int msh_corners(MshShape shape) {
  switch (shape) {
    case MshShape::Triangle:
      return 3;
    case MshShape::Quadrangle:
    case MshShape::Tetrahedron:
      return 4;
    default:
      return 0;
  }
}

constexpr MshKeep msh_keep(int type) {
  const MshType t = msh_type(type);
  switch (t.shape) {
    case MshShape::Point:
    case MshShape::Line:
      return MshKeep::Skip;
    case MshShape::Triangle:
      return MshKeep::Triangle;
    case MshShape::Quadrangle:
      return MshKeep::Quadrangle;
    case MshShape::Tetrahedron:
      return t.nodes == 10 ? MshKeep::Tet10 : MshKeep::Tet4;
    case MshShape::Unknown:
    case MshShape::Hexahedron:
    case MshShape::Prism:
    case MshShape::Pyramid:
      break;
  }
  return MshKeep::Refuse;
}

// "element type 5 (8-node hexahedron)", or "element type 140 (unknown to tetmesh)".
inline std::string msh_type_name(int type) {
  const MshType t = msh_type(type);
  const char* shape = "";
  switch (t.shape) {
    case MshShape::Unknown:
      return "element type " + std::to_string(type) + " (unknown to tetmesh)";
    case MshShape::Point:
      shape = "point";
      break;
    case MshShape::Line:
      shape = "line";
      break;
    case MshShape::Triangle:
      shape = "triangle";
      break;
    case MshShape::Quadrangle:
      shape = "quadrangle";
      break;
    case MshShape::Tetrahedron:
      shape = "tetrahedron";
      break;
    case MshShape::Hexahedron:
      shape = "hexahedron";
      break;
    case MshShape::Prism:
      shape = "prism";
      break;
    case MshShape::Pyramid:
      shape = "pyramid";
      break;
  }
  return "element type " + std::to_string(type) + " (" + std::to_string(t.nodes) + "-node " +
         shape + ")";
}

// The reason a Refuse type is refused, after its name.
constexpr const char* kMshRefused =
    "is not read: tetmesh reads triangles, quadrangles and tetrahedra (of any order) and skips "
    "points and lines";

}  // namespace tetmesh::io
