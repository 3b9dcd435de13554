// Every reader records where each facet was read (MeshData::facet_sources), so that the PLC
// checks can name "file:line" (or "file: byte N" in binary files) in their messages.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tetmesh/io.h"
#include "unit/io/surface_test_util.h"

namespace {

using tetmesh::MeshData;
namespace io = tetmesh::io;

// The facets' places, after checking that there is one per facet and that they name `file`.
std::vector<long long> places(const MeshData& m, const std::string& file, bool bytes = false) {
  EXPECT_EQ(m.facet_sources.file, file);
  EXPECT_EQ(m.facet_sources.bytes, bytes);
  EXPECT_EQ(m.facet_sources.places.size(), m.facets.size());
  return m.facet_sources.places;
}

using Lines = std::vector<long long>;

TEST(facet_sources, poly_names_each_facet_header_line) {
  const std::string text =
      "# a tetrahedron\n4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n4 0\n"
      "1\n3 1 2 3\n# between facets\n1 0\n3 1 2 4\n1\n3 1 3 4\n\n1\n3 2 3 4\n0\n";
  MeshData m;
  io::parse_poly(text, "t.poly", m);
  EXPECT_EQ(places(m, "t.poly"), (Lines{8, 11, 13, 16}));
  EXPECT_EQ(m.facet_sources.place(3), "t.poly:16");
  EXPECT_EQ(m.facet_sources.place(4), "");  // no such facet
}

TEST(facet_sources, smesh_names_each_facet_line) {
  const std::string text = "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n4 0\n"
                           "3 1 2 3\n3 1 2 4\n3 1 3 4\n\n3 2 3 4\n0\n";
  MeshData m;
  io::parse_smesh(text, "t.smesh", m);
  EXPECT_EQ(places(m, "t.smesh"), (Lines{7, 8, 9, 11}));
}

TEST(facet_sources, off_names_each_face_line) {
  const std::string text = "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                           "3 0 1 2\n3 0 1 3\n# c\n3 0 2 3\n3 1 2 3\n";
  MeshData m;
  io::parse_off(text, "t.off", m);
  EXPECT_EQ(places(m, "t.off"), (Lines{7, 8, 10, 11}));
}

TEST(facet_sources, ply_ascii_lines_and_binary_bytes) {
  const std::string header =
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 2\nproperty list uchar int vertex_indices\nend_header\n";
  MeshData m;
  io::parse_ply("ply\nformat ascii 1.0\n" + header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 2 1 0\n",
                "t.ply", m);
  EXPECT_EQ(places(m, "t.ply"), (Lines{13, 14}));

  surface_test::Bytes b;
  b.raw("ply\nformat binary_little_endian 1.0\n" + header);
  const long long body = static_cast<long long>(b.str().size());
  for (int i = 0; i < 9; ++i) b.f32(i == 3 || i == 7 ? 1.0f : 0.0f);
  for (int f = 0; f < 2; ++f) b.u8(3).u32(0).u32(1 + f % 2).u32(2 - f % 2);
  MeshData bin;
  io::parse_ply(b.str(), "b.ply", bin);
  // 3 vertices of 12 bytes, then faces of 1 + 3 * 4 bytes.
  EXPECT_EQ(places(bin, "b.ply", true), (Lines{body + 36, body + 36 + 13}));
  EXPECT_EQ(bin.facet_sources.place(1), "b.ply: byte " + std::to_string(body + 49));
}

TEST(facet_sources, stl_ascii_facet_lines_and_binary_triangle_offsets) {
  std::string text = "solid s\n";
  const char* tris[2] = {"0 0 0\nvertex 1 0 0\nvertex 0 1 0", "0 0 0\nvertex 0 1 0\nvertex 0 0 1"};
  for (const char* t : tris)
    text += std::string("facet normal 0 0 0\nouter loop\nvertex ") + t + "\nendloop\nendfacet\n";
  text += "endsolid s\n";
  MeshData m;
  io::parse_stl(text, "t.stl", m);
  EXPECT_EQ(places(m, "t.stl"), (Lines{2, 9}));

  surface_test::Bytes b;
  b.raw(std::string(80, ' '));
  b.u32(2);
  const float xyz[2][9] = {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 0, 0, 1, 0, 0, 0, 1}};
  for (const auto& t : xyz) {
    b.f32(0).f32(0).f32(0);
    for (float c : t) b.f32(c);
    b.u16(0);
  }
  MeshData bin;
  io::parse_stl(b.str(), "b.stl", bin);
  EXPECT_EQ(places(bin, "b.stl", true), (Lines{84, 134}));  // 50 bytes per triangle
}

TEST(facet_sources, medit_names_each_item_line) {
  const std::string text =
      "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
      "Triangles\n2\n1 2 3 0\n1 2 4 0\nQuadrilaterals\n1\n\n1 2 3 4 5\nEnd\n";
  MeshData m;
  io::parse_medit(text, "t.mesh", m);
  EXPECT_EQ(places(m, "t.mesh"), (Lines{11, 12, 16}));
}

TEST(facet_sources, msh_ascii_names_each_element_line) {
  const std::string text =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n"
      "$EndNodes\n$Elements\n3\n1 2 2 0 1 1 2 3\n2 15 2 0 1 1\n3 2 2 0 1 1 2 4\n$EndElements\n";
  MeshData m;
  io::parse_msh(text, "t.msh", m);
  EXPECT_EQ(places(m, "t.msh"), (Lines{13, 15}));
}

TEST(facet_sources, in_memory_facets_have_no_place) {
  MeshData m;
  m.facets.resize(2);
  EXPECT_EQ(m.facet_sources.place(0), "");
}

}  // namespace
