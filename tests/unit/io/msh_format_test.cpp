// gmsh .msh reader: one small mesh written in every version and encoding (2.2 and 4.1, ascii
// and binary in both byte orders, 4- and 8-byte size_t) must read to the same MeshData; gmsh's
// own files (corpora/gmsh) read as the .geo files say; every error names file and line (or
// byte) and no declared count is trusted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "output/edges.h"
#include "tetmesh/io.h"
#include "unit/io/surface_test_util.h"

namespace {

using surface_test::Bytes;
using surface_test::error_of;
using tetmesh::MeshData;
namespace io = tetmesh::io;

// Writes values as ascii tokens or binary ones, as a gmsh file of either kind holds them.
class MshWriter {
 public:
  MshWriter(bool binary, bool big_endian, int size_bytes)
      : binary_(binary), size_bytes_(size_bytes), bytes_(big_endian) {}
  MshWriter& text(const std::string& s) {
    bytes_.raw(s);
    return *this;
  }
  MshWriter& i(int v) { return binary_ ? (bytes_.i32(v), *this) : token(std::to_string(v)); }
  MshWriter& sz(std::uint64_t v) {
    return binary_ ? (bytes_.bits(v, size_bytes_), *this) : token(std::to_string(v));
  }
  MshWriter& d(double v) { return binary_ ? (bytes_.f64(v), *this) : token(io_double(v)); }
  MshWriter& nl() { return binary_ ? *this : text("\n"); }
  std::string str() const { return bytes_.str(); }

 private:
  static std::string io_double(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
  }
  MshWriter& token(const std::string& s) { return text(s + " "); }
  bool binary_;
  int size_bytes_;
  Bytes bytes_;
};

// The test mesh: five nodes with sparse tags, a point and a line element (skipped), three
// triangles (two in physical surface 7, one on surface entity 2 of no group) and two tets in
// physical volume 3.
struct Node {
  std::uint64_t tag;
  double x, y, z;
};
const std::vector<Node> kNodes = {
    {10, 0, 0, 0}, {20, 1, 0, 0}, {30, 0, 1, 0}, {40, 0, 0, 1}, {1000000, 1, 1, 1}};
const std::vector<std::vector<std::uint64_t>> kSurface1 = {{10, 30, 20}, {10, 20, 40}};
const std::vector<std::vector<std::uint64_t>> kSurface2 = {{20, 30, 40}};
const std::vector<std::vector<std::uint64_t>> kTets = {{10, 20, 30, 40}, {20, 30, 40, 1000000}};

void expect_test_mesh(const MeshData& m) {
  EXPECT_EQ(m.first_number, 1);
  EXPECT_EQ(m.points, (std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1}));
  ASSERT_EQ(m.facets.size(), 3u);
  EXPECT_EQ(m.facets[0].polygons, (std::vector<std::vector<int>>{{0, 2, 1}}));
  EXPECT_EQ(m.facets[1].polygons, (std::vector<std::vector<int>>{{0, 1, 3}}));
  EXPECT_EQ(m.facets[2].polygons, (std::vector<std::vector<int>>{{1, 2, 3}}));
  EXPECT_EQ(m.facet_markers, (std::vector<int>{7, 7, 2}));
  EXPECT_EQ(m.corners_per_tet, 4);
  EXPECT_EQ(m.tets, (std::vector<int>{0, 1, 2, 3, 1, 2, 3, 4}));
  EXPECT_EQ(m.num_tet_attributes, 1);
  EXPECT_EQ(m.tet_attributes, (std::vector<double>{3, 3}));
  EXPECT_TRUE(m.edges.empty());
}

std::string msh22(bool binary, bool big_endian = false) {
  MshWriter w(binary, big_endian, 8);
  w.text(binary ? "$MeshFormat\n2.2 1 8\n" : "$MeshFormat\n2.2 0 8\n");
  if (binary) w.i(1).text("\n");
  w.text("$EndMeshFormat\n$PhysicalNames\n1\n2 7 \"wall $1\"\n$EndPhysicalNames\n");
  w.text("$Nodes\n" + std::to_string(kNodes.size()) + "\n");
  for (const Node& n : kNodes) w.i(static_cast<int>(n.tag)).d(n.x).d(n.y).d(n.z).nl();
  w.text(binary ? "\n$EndNodes\n" : "$EndNodes\n");
  w.text("$Elements\n7\n");
  int number = 1;
  // One run (binary) or line per element (ascii): type, tags, nodes.
  auto run = [&](int type, const std::vector<std::vector<std::uint64_t>>& elements,
                 std::vector<int> tags) {
    if (binary) w.i(type).i(static_cast<int>(elements.size())).i(static_cast<int>(tags.size()));
    for (const auto& e : elements) {
      w.i(number++);
      if (!binary) w.i(type).i(static_cast<int>(tags.size()));
      for (int t : tags) w.i(t);
      for (std::uint64_t v : e) w.i(static_cast<int>(v));
      w.nl();
    }
  };
  run(15, {{10}}, {0, 1});
  run(1, {{10, 20}}, {0, 1});
  run(2, kSurface1, {7, 1});
  run(2, kSurface2, {0, 2});  // no physical group: the elementary tag is the marker
  run(4, kTets, {3, 1});
  w.text(binary ? "\n$EndElements\n" : "$EndElements\n");
  return w.str();
}

std::string msh41(bool binary, bool big_endian = false, int size_bytes = 8) {
  MshWriter w(binary, big_endian, size_bytes);
  w.text("$MeshFormat\n4.1 " + std::string(binary ? "1 " : "0 ") + std::to_string(size_bytes) +
         "\n");
  if (binary) w.i(1).text("\n");
  w.text("$EndMeshFormat\n");
  if (!binary) w.text("$Comments\nmade by hand, $Nodes in a comment\n$EndComments\n");
  w.text("$Entities\n");
  w.sz(1).sz(0).sz(2).sz(1).nl();
  w.i(1).d(0).d(0).d(0).sz(0).nl();  // point 1, no physical group
  w.i(1).d(0).d(0).d(0).d(1).d(1).d(1).sz(1).i(7).sz(0).nl();
  w.i(2).d(0).d(0).d(0).d(1).d(1).d(1).sz(0).sz(0).nl();
  w.i(1).d(0).d(0).d(0).d(1).d(1).d(1).sz(2).i(3).i(8).sz(2).i(1).i(-2).nl();
  w.text(binary ? "\n$EndEntities\n$Nodes\n" : "$EndEntities\n$Nodes\n");
  w.sz(2).sz(kNodes.size()).sz(10).sz(1000000).nl();
  w.i(0).i(1).i(0).sz(1).nl().sz(kNodes[0].tag).nl();
  w.d(kNodes[0].x).d(kNodes[0].y).d(kNodes[0].z).nl();
  w.i(2).i(1).i(1).sz(kNodes.size() - 1).nl();  // parametric: u v after x y z
  for (std::size_t k = 1; k < kNodes.size(); ++k) w.sz(kNodes[k].tag).nl();
  for (std::size_t k = 1; k < kNodes.size(); ++k)
    w.d(kNodes[k].x).d(kNodes[k].y).d(kNodes[k].z).d(0.25).d(0.5).nl();
  w.text(binary ? "\n$EndNodes\n$Elements\n" : "$EndNodes\n$Elements\n");
  w.sz(5).sz(7).sz(1).sz(7).nl();
  std::uint64_t number = 1;
  auto block = [&](int dim, int entity, int type,
                   const std::vector<std::vector<std::uint64_t>>& elements) {
    w.i(dim).i(entity).i(type).sz(elements.size()).nl();
    for (const auto& e : elements) {
      w.sz(number++);
      for (std::uint64_t v : e) w.sz(v);
      w.nl();
    }
  };
  block(0, 1, 15, {{10}});
  block(1, 1, 1, {{10, 20}});
  block(2, 1, 2, kSurface1);
  block(2, 2, 2, kSurface2);
  block(3, 1, 4, kTets);
  w.text(binary ? "\n$EndElements\n" : "$EndElements\n");
  w.text("$NodeData\n1\n\"binary junk \x01\x02\"\n$EndNodeData\n");
  return w.str();
}

MeshData parsed(const std::string& text, const std::string& name = "t.msh") {
  MeshData m;
  io::parse_msh(text, name, m);
  return m;
}

TEST(msh_format, version_2_2_ascii) { expect_test_mesh(parsed(msh22(false))); }
TEST(msh_format, version_2_2_binary_little_endian) { expect_test_mesh(parsed(msh22(true))); }
TEST(msh_format, version_2_2_binary_big_endian) { expect_test_mesh(parsed(msh22(true, true))); }
TEST(msh_format, version_4_1_ascii) { expect_test_mesh(parsed(msh41(false))); }
TEST(msh_format, version_4_1_binary_little_endian) { expect_test_mesh(parsed(msh41(true))); }
TEST(msh_format, version_4_1_binary_big_endian) { expect_test_mesh(parsed(msh41(true, true))); }
TEST(msh_format, version_4_1_binary_4_byte_size_t) {
  expect_test_mesh(parsed(msh41(true, false, 4)));
  expect_test_mesh(parsed(msh41(true, true, 4)));
}

TEST(msh_format, reading_replaces_what_the_format_carries) {
  MeshData m;
  m.point_markers = {1, 2};
  m.edges = {0, 1};
  io::parse_msh(msh41(false), "t.msh", m);
  expect_test_mesh(m);
  EXPECT_TRUE(m.point_markers.empty());
}

TEST(msh_format, crlf_line_ends) {
  std::string text = msh22(false), crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  expect_test_mesh(parsed(crlf));
}

TEST(msh_format, 4_1_without_entities_uses_entity_tags) {
  std::string text = msh41(false);
  std::size_t a = text.find("$Entities"), b = text.find("$EndEntities\n") + 13;
  MeshData m = parsed(text.substr(0, a) + text.substr(b));
  EXPECT_EQ(m.facet_markers, (std::vector<int>{1, 1, 2}));
  EXPECT_EQ(m.tet_attributes, (std::vector<double>{1, 1}));
}

TEST(msh_format, 2_2_without_tags_gives_marker_0) {
  MeshData m = parsed(
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n"
      "$Elements\n2\n1 2 0 1 2 3\n2 1 0 1 2\n$EndElements\n");
  EXPECT_EQ(m.facet_markers, (std::vector<int>{0}));
  EXPECT_EQ(m.num_tet_attributes, 0);
}

TEST(msh_format, quadrangles_become_four_corner_facets) {
  MeshData m = parsed(
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n"
      "$EndNodes\n$Elements\n2\n1 3 2 5 1 1 2 3 4\n2 3 2 5 1 1 2 3 3\n$EndElements\n");
  ASSERT_EQ(m.facets.size(), 2u);
  EXPECT_EQ(m.facets[0].polygons[0], (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(m.facets[1].polygons[0], (std::vector<int>{0, 1, 2}));  // repeated corner dropped
  EXPECT_EQ(m.facet_markers, (std::vector<int>{5, 5}));
}

// --- gmsh's own files ------------------------------------------------------------------------

// gmsh's ascii files print 16 significant digits, its binary ones the doubles themselves.
void expect_near_points(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-15) << "coordinate " << i;
}

std::string corpus(const std::string& file) {
  return std::string(TETMESH_SOURCE_DIR) + "/corpora/gmsh/" + file;
}

TEST(msh_format, gmsh_box_reads_alike_in_every_version_and_encoding) {
  MeshData first;
  io::read_msh(corpus("box_v22.msh"), first);
  EXPECT_EQ(first.num_points(), 45u);
  EXPECT_EQ(first.num_tets(), 100u);
  EXPECT_EQ(first.facets.size(), 84u);
  for (int marker : first.facet_markers) {
    EXPECT_GE(marker, 11);  // box.geo: physical surfaces 11-16
    EXPECT_LE(marker, 16);
  }
  for (double a : first.tet_attributes) EXPECT_EQ(a, 3);
  for (const char* file : {"box_v22_bin.msh", "box_v41.msh", "box_v41_bin.msh"}) {
    SCOPED_TRACE(file);
    MeshData m;
    io::read_msh(corpus(file), m);
    expect_near_points(m.points, first.points);
    EXPECT_EQ(m.tets, first.tets);
    EXPECT_EQ(m.tet_attributes, first.tet_attributes);
    ASSERT_EQ(m.facets.size(), first.facets.size());
    for (std::size_t f = 0; f < m.facets.size(); ++f)
      EXPECT_EQ(m.facets[f].polygons, first.facets[f].polygons);
    EXPECT_EQ(m.facet_markers, first.facet_markers);
  }
}

TEST(msh_format, gmsh_two_volumes_keep_their_physical_groups) {
  MeshData m;
  io::read_msh(corpus("two_boxes_v41_bin.msh"), m);
  int in[3] = {0, 0, 0};
  for (double a : m.tet_attributes) {
    ASSERT_TRUE(a == 1 || a == 2) << a;
    ++in[static_cast<int>(a)];
  }
  EXPECT_GT(in[1], 0);
  EXPECT_GT(in[2], 0);
  for (int marker : m.facet_markers) EXPECT_EQ(marker, 9);
}

TEST(msh_format, gmsh_surface_only_and_quadrangles) {
  MeshData sphere, sphere22, quads;
  io::read_msh(corpus("sphere_surface_v41.msh"), sphere);
  io::read_msh(corpus("sphere_surface_v22_bin.msh"), sphere22);
  EXPECT_TRUE(sphere.tets.empty());
  EXPECT_GT(sphere.facets.size(), 50u);
  EXPECT_EQ(sphere.facets.size(), sphere22.facets.size());
  expect_near_points(sphere.points, sphere22.points);
  for (int marker : sphere.facet_markers) EXPECT_EQ(marker, 5);
  io::read_msh(corpus("quad_box_v41.msh"), quads);
  EXPECT_EQ(quads.facets.size(), 54u);  // 6 faces of 3 x 3
  for (std::size_t f = 0; f < quads.facets.size(); ++f) {
    EXPECT_EQ(quads.facets[f].polygons[0].size(), 4u);
    EXPECT_EQ(quads.facet_markers[f], 1 + static_cast<int>(f / 9));  // surface entity tags
  }
}

// gmsh lists the edge nodes of a 10-node tet in its own order; ours is output/edges.h's.
TEST(msh_format, gmsh_10_node_tets_take_our_corner_order) {
  MeshData m;
  io::read_msh(corpus("order2_v41.msh"), m);
  ASSERT_EQ(m.corners_per_tet, 10);
  ASSERT_GT(m.num_tets(), 0u);
  for (double a : m.tet_attributes) EXPECT_EQ(a, 4);
  for (std::size_t t = 0; t < m.num_tets(); ++t) {
    const int* c = &m.tets[10 * t];
    for (int j = 0; j < 6; ++j) {
      const int a = c[tetmesh::output::kSecondOrderEdges[j][0]];
      const int b = c[tetmesh::output::kSecondOrderEdges[j][1]];
      for (int x = 0; x < 3; ++x)
        EXPECT_DOUBLE_EQ(m.points[3 * c[4 + j] + x],
                         (m.points[3 * a + x] + m.points[3 * b + x]) / 2)
            << "tet " << t << " node " << 4 + j;
    }
  }
}

// --- errors --------------------------------------------------------------------------------

std::string parse_error(const std::string& text) {
  return error_of([&] { parsed(text, "bad.msh"); });
}

const std::string kHead22 = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
const std::string kNodes22 = "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n";

TEST(msh_format, header_errors) {
  EXPECT_EQ(parse_error(""), "bad.msh:1: empty file; a gmsh .msh file begins with $MeshFormat");
  EXPECT_NE(parse_error("solid x\n").find("bad.msh:1: not a gmsh .msh file"), std::string::npos);
  EXPECT_NE(parse_error("$NOD\n1\n1 0 0 0\n$ENDNOD\n").find("MSH 1.0"), std::string::npos);
  EXPECT_EQ(parse_error("$MeshFormat\n3.0 0 8\n$EndMeshFormat\n"),
            "bad.msh:2: unknown MSH version '3.0'; tetmesh reads 2.2 and 4.1");
  EXPECT_NE(parse_error("$MeshFormat\n4 0 8\n$EndMeshFormat\n").find("bad.msh:2: MSH version 4.0"),
            std::string::npos);
  EXPECT_NE(parse_error("$MeshFormat\n4.1 2 8\n$EndMeshFormat\n").find("file type 2"),
            std::string::npos);
  EXPECT_NE(parse_error("$MeshFormat\n2.2 1 4\n").find("only 8-byte reals"), std::string::npos);
  EXPECT_NE(parse_error("$MeshFormat\n4.1 1 2\n").find("size_t must be 4 or 8"), std::string::npos);
  EXPECT_NE(parse_error("$MeshFormat\n4.1 0 8\n$Nodes\n").find("expected $EndMeshFormat"),
            std::string::npos);
  EXPECT_EQ(parse_error(kHead22), "bad.msh:3: no $Nodes section");
}

TEST(msh_format, endianness_marker_must_be_one) {
  std::string good = msh41(true);
  std::size_t marker = good.find("4.1 1 8\n") + 8;
  EXPECT_EQ(
      parse_error(good.substr(0, marker) + Bytes().i32(7).str() + good.substr(marker + 4)),
      "bad.msh:3: the endianness marker reads 7 in either byte order, not the int 1; the file "
      "is not binary MSH");
  EXPECT_NE(parse_error(good.substr(0, marker + 2)).find("file ends inside the endianness marker"),
            std::string::npos);
}

TEST(msh_format, binary_errors_name_the_byte) {
  std::string good = msh41(true);
  std::size_t nodes = good.find("$Nodes\n") + 7;
  std::string bad = good;
  bad[nodes + 8] = 9;  // total node count 5 -> 9
  std::string e = parse_error(bad);
  EXPECT_EQ(e, "bad.msh: byte " + std::to_string(nodes) +
                   ": $Nodes declares 9 nodes but its blocks hold 5");
}

TEST(msh_format, count_errors) {
  // Too few nodes declared: the next node line is where $EndNodes should be.
  EXPECT_EQ(parse_error(kHead22 + "$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n"),
            "bad.msh:9: expected $EndNodes, found '4' (a count in $Nodes does not match its "
            "items)");
  // Too many: $EndNodes is read as a node.
  EXPECT_EQ(parse_error(kHead22 + "$Nodes\n5\n1 0 0 0\n$EndNodes\n"),
            "bad.msh:7: expected node tag (an integer), found '$EndNodes'");
  EXPECT_EQ(parse_error(kHead22 + "$Nodes\n-2\n$EndNodes\n"),
            "bad.msh:5: number of nodes -2 is negative");
  std::string text = msh41(false);
  std::size_t at = text.find("5 7 1 7");
  EXPECT_NE(parse_error(text.replace(at, 7, "5 8 1 7"))
                .find("$Elements declares 8 elements but its blocks hold 7"),
            std::string::npos);
  EXPECT_NE(parse_error(kHead22 + kNodes22 + "$Elements\n1\n1 2 2 0 1 1 2 3 4\n$EndElements\n")
                .find("expected $EndElements, found '4'"),
            std::string::npos);
}

TEST(msh_format, node_tag_errors) {
  EXPECT_EQ(parse_error(kHead22 + kNodes22 + "$Elements\n1\n1 4 2 0 1 1 2 3 99\n$EndElements\n"),
            "bad.msh:13: element 1 refers to node tag 99, which $Nodes does not define");
  EXPECT_EQ(parse_error(kHead22 + "$Nodes\n2\n5 0 0 0\n5 1 0 0\n$EndNodes\n"),
            "bad.msh:7: node tag 5 is defined twice (first at bad.msh:6)");
  // Sparse tags (the sorted lookup) find duplicates too.
  EXPECT_EQ(parse_error(kHead22 + "$Nodes\n2\n900000 0 0 0\n900000 1 0 0\n$EndNodes\n"),
            "bad.msh:7: node tag 900000 is defined twice (first at bad.msh:6)");
  EXPECT_NE(parse_error(kHead22 + kNodes22 + "$Elements\n1\n1 2 2 0 1 1 2 -3\n$EndElements\n")
                .find("bad.msh:13: node tag -3 is negative"),
            std::string::npos);
}

TEST(msh_format, element_errors) {
  EXPECT_EQ(parse_error(kHead22 + kNodes22 + "$Elements\n1\n7 4 2 0 1 1 2 3 2\n$EndElements\n"),
            "bad.msh:13: element 7 (tetrahedron, nodes 1 2 3 2) uses node tag 2 twice");
  EXPECT_EQ(parse_error(kHead22 + kNodes22 + "$Elements\n1\n7 2 2 0 1 1 2 1\n$EndElements\n"),
            "bad.msh:13: element 7 (triangle, nodes 1 2 1) has fewer than 3 distinct corners");
  EXPECT_NE(parse_error(kHead22 + kNodes22 + "$Elements\n1\n1 2 -1 1 2 3\n$EndElements\n")
                .find("negative number of tags -1"),
            std::string::npos);
  EXPECT_EQ(parse_error(kHead22 + kNodes22 + "$Elements\n1\n-1 2 0 1 2 3\n$EndElements\n"),
            "bad.msh:13: element number -1 is negative");
}

TEST(msh_format, mixed_tetrahedra_are_refused) {
  std::string nodes = "$Nodes\n10\n";
  for (int i = 1; i <= 10; ++i) nodes += std::to_string(i) + " " + std::to_string(i) + " 0 0\n";
  nodes += "$EndNodes\n";
  EXPECT_EQ(parse_error(kHead22 + nodes +
                        "$Elements\n2\n1 4 0 1 2 3 4\n2 11 0 1 2 3 4 5 6 7 8 9 10\n$EndElements\n"),
            "bad.msh:20: element 2 (10-node tetrahedron, nodes 1 2 3 4 5 6 7 8 9 10) is mixed with "
            "4-node tetrahedra; a mesh holds one kind of tetrahedron");
}

TEST(msh_format, section_errors) {
  EXPECT_EQ(parse_error(kHead22 + "$Elements\n0\n$EndElements\n" + kNodes22),
            "bad.msh:4: $Elements before $Nodes: elements refer to nodes");
  EXPECT_EQ(parse_error(kHead22 + kNodes22 + kNodes22), "bad.msh:11: a second $Nodes section");
  EXPECT_EQ(parse_error(kHead22 + "$Comments\nno end\n"),
            "bad.msh:4: section '$Comments' has no $EndComments line");
  EXPECT_EQ(parse_error(kHead22 + kNodes22 + "Nodes\n"),
            "bad.msh:11: expected a section name ($Name), found 'Nodes'");
  EXPECT_EQ(parse_error(kHead22 + "$EndNodes\n"),
            "bad.msh:4: '$EndNodes' ends a section that was never begun");
}

TEST(msh_format, unknown_element_types) {
  // Ascii 4.1 on a point or curve: stepped over line by line. Binary 4.1: refused, since
  // nothing marks their size.
  std::string text = msh41(false);
  std::size_t at = text.find("0 1 15 1 ");
  text.replace(at, 8, "0 1 77 1");
  expect_test_mesh(parsed(text));
  std::string bin41 = msh41(true);
  std::string point_block = Bytes().i32(0).i32(1).i32(15).str();
  at = bin41.find(point_block);
  ASSERT_NE(at, std::string::npos);
  bin41.replace(at, point_block.size(), Bytes().i32(0).i32(1).i32(77).str());
  EXPECT_EQ(parse_error(bin41), "bad.msh: byte " + std::to_string(at) +
                                    ": element type 77 is unknown, so its size in a binary "
                                    "file is too");
  // On a surface or volume (4.1), or anywhere in 2.2 (which does not say the dimension), an
  // unknown type might be what the mesh is made of: refused, not dropped.
  text = msh41(false);
  at = text.find("2 2 2 1 ");
  text.replace(at, 8, "2 2 77 1");
  EXPECT_EQ(parse_error(text),
            "bad.msh:38: element type 77 (unknown to tetmesh) is not read: tetmesh reads "
            "triangles, quadrangles and tetrahedra (of any order) and skips points and lines");
  std::string bin = msh22(true);
  std::size_t run = bin.find("$Elements\n7\n") + 12;
  bin.replace(run, 4, Bytes().i32(77).str());
  EXPECT_EQ(parse_error(bin), "bad.msh: byte " + std::to_string(run) +
                                  ": element type 77 (unknown to tetmesh) is not read: tetmesh "
                                  "reads triangles, quadrangles and tetrahedra (of any order) "
                                  "and skips points and lines");
  EXPECT_EQ(parse_error(kHead22 + kNodes22 + "$Elements\n1\n1 99 0 1 2 3\n$EndElements\n"),
            "bad.msh:13: element 1: element type 99 (unknown to tetmesh) is not read: tetmesh "
            "reads triangles, quadrangles and tetrahedra (of any order) and skips points and "
            "lines");
}

// --- higher-order elements ---------------------------------------------------------------------

// Six corners of a unit square (z = 0) split in two, and three midside nodes of the first
// triangle, one of them (tag 7, on the diagonal) shared with the second one.
const std::string kNodes22Order2 =
    "$Nodes\n9\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 0.5 0 0\n6 1 0.5 0\n7 0.5 0.5 0\n"
    "8 0.5 1 0\n9 0 0.5 0\n$EndNodes\n";

TEST(msh_format, six_node_triangles_are_read_by_their_corners) {
  // Node 10 is in no element (it stays, as the nodes of a first-order file do); 5 6 7 8 9 are
  // only midside nodes and are dropped: a PLC of the corners, with no loose points.
  MeshData m = parsed(kHead22 +
                      "$Nodes\n10\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 0.5 0 0\n6 1 0.5 0\n"
                      "7 0.5 0.5 0\n8 0.5 1 0\n9 0 0.5 0\n10 2 2 2\n$EndNodes\n"
                      "$Elements\n3\n1 9 2 4 1 1 2 3 5 6 7\n2 9 2 4 1 1 3 4 7 8 9\n"
                      "3 8 2 4 1 1 2 5\n$EndElements\n");
  EXPECT_EQ(m.points, (std::vector<double>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 2, 2}));
  ASSERT_EQ(m.facets.size(), 2u);
  EXPECT_EQ(m.facets[0].polygons, (std::vector<std::vector<int>>{{0, 1, 2}}));
  EXPECT_EQ(m.facets[1].polygons, (std::vector<std::vector<int>>{{0, 2, 3}}));
  EXPECT_EQ(m.facet_markers, (std::vector<int>{4, 4}));
  // A node that is a corner of one element and a midside node of another is a corner.
  m = parsed(kHead22 + kNodes22Order2 +
             "$Elements\n2\n1 9 0 1 2 3 5 6 7\n2 2 0 1 7 4\n$EndElements\n");
  EXPECT_EQ(m.num_points(), 7u);  // 1 2 3 4 7, and 8 9 that no element uses
  EXPECT_EQ(m.facets[1].polygons, (std::vector<std::vector<int>>{{0, 4, 3}}));
}

TEST(msh_format, second_order_quadrangles_and_higher_order_elements_by_corners) {
  // 9-node (type 10) and 8-node (type 16) quadrangles, a 10-node triangle (type 21, third
  // order) and a 20-node tet (type 29): corners only, the other nodes dropped.
  std::string nodes = "$Nodes\n20\n";
  for (int i = 1; i <= 20; ++i)
    nodes += std::to_string(i) + " " + std::to_string(i % 2) + " " + std::to_string(i / 2 % 2) +
             " " + std::to_string(i) + "\n";
  nodes += "$EndNodes\n";
  MeshData m = parsed(kHead22 + nodes +
                      "$Elements\n4\n1 10 0 1 2 3 4 15 16 17 18 19\n"
                      "2 16 0 4 3 2 1 15 16 17 18\n3 21 0 5 6 7 11 12 13 14 15 16 17\n"
                      "4 29 0 1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 8\n$EndElements\n");
  EXPECT_EQ(m.num_points(), 7u);  // nodes 1-7
  ASSERT_EQ(m.facets.size(), 3u);
  EXPECT_EQ(m.facets[0].polygons[0], (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(m.facets[1].polygons[0], (std::vector<int>{3, 2, 1, 0}));
  EXPECT_EQ(m.facets[2].polygons[0], (std::vector<int>{4, 5, 6}));
  EXPECT_EQ(m.corners_per_tet, 4);
  EXPECT_EQ(m.tets, (std::vector<int>{0, 1, 2, 4}));
}

// What tetmesh's own input takes: 10-node tets by their corners, so that no mid-edge node is
// left as a loose point inside the volume.
TEST(msh_format, gmsh_10_node_tets_by_corners_drop_their_mid_edge_nodes) {
  MeshData whole, corners;
  io::read_msh(corpus("order2_v41.msh"), whole);
  io::read_msh(corpus("order2_v41.msh"), corners, io::MshTet10::ByCorners);
  ASSERT_EQ(whole.corners_per_tet, 10);
  EXPECT_EQ(corners.corners_per_tet, 4);
  ASSERT_EQ(corners.num_tets(), whole.num_tets());
  EXPECT_EQ(corners.tet_attributes, whole.tet_attributes);
  EXPECT_EQ(corners.facets.size(), whole.facets.size());
  EXPECT_GT(corners.facets.size(), 0u);  // its 6-node boundary triangles
  // Every point is a corner of a tet, and the tets are the whole ones' corners.
  std::vector<bool> used(corners.num_points(), false);
  for (std::size_t t = 0; t < corners.num_tets(); ++t)
    for (int c = 0; c < 4; ++c) {
      const int v = corners.tets[4 * t + c], w = whole.tets[10 * t + c];
      used[static_cast<std::size_t>(v)] = true;
      for (int x = 0; x < 3; ++x) EXPECT_EQ(corners.points[3 * v + x], whole.points[3 * w + x]);
    }
  EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
  EXPECT_LT(corners.num_points(), whole.num_points());
  // Whole: every node is kept (the mid-edge ones are the tets').
  for (const tetmesh::Facet& f : whole.facets)
    for (int v : f.polygons[0]) EXPECT_LT(static_cast<std::size_t>(v), whole.num_points());
}

// gmsh -2 -order 2 of the sphere: the linear mesh's corners, with midside nodes on the sphere
// between them. Read by corners it is the first-order surface.
TEST(msh_format, gmsh_second_order_surface_is_its_first_order_one) {
  MeshData linear, curved;
  io::read_msh(corpus("sphere_surface_v41.msh"), linear);
  io::read_msh(corpus("sphere_order2_v22.msh"), curved);
  expect_near_points(curved.points, linear.points);
  ASSERT_EQ(curved.facets.size(), linear.facets.size());
  for (std::size_t f = 0; f < curved.facets.size(); ++f)
    EXPECT_EQ(curved.facets[f].polygons, linear.facets[f].polygons) << "facet " << f;
  EXPECT_EQ(curved.facet_markers, linear.facet_markers);
}

TEST(msh_format, hexahedra_prisms_and_pyramids_are_refused) {
  std::string nodes = "$Nodes\n8\n";
  for (int i = 1; i <= 8; ++i)
    nodes += std::to_string(i) + " " + std::to_string(i % 2) + " " + std::to_string(i / 2 % 2) +
             " " + std::to_string(i / 4) + "\n";
  nodes += "$EndNodes\n";
  EXPECT_EQ(parse_error(kHead22 + nodes +
                        "$Elements\n2\n1 2 0 1 2 3\n2 5 2 1 1 1 2 3 4 5 6 7 8\n$EndElements\n"),
            "bad.msh:18: element 2: element type 5 (8-node hexahedron) is not read: tetmesh "
            "reads triangles, quadrangles and tetrahedra (of any order) and skips points and "
            "lines");
  EXPECT_NE(parse_error(kHead22 + nodes + "$Elements\n1\n1 6 0 1 2 3 4 5 6\n$EndElements\n")
                .find("bad.msh:17: element 1: element type 6 (6-node prism) is not read"),
            std::string::npos);
  EXPECT_NE(parse_error(kHead22 + nodes + "$Elements\n1\n1 7 0 1 2 3 4 5\n$EndElements\n")
                .find("element type 7 (5-node pyramid) is not read"),
            std::string::npos);
  // gmsh's own hexahedral mesh: the error names the block of hexahedra.
  const std::string hex = corpus("bad/hex_box_v41.msh");
  std::string e = error_of([&] {
    MeshData m;
    io::read_msh(hex, m);
  });
  EXPECT_NE(e.find(hex + ":"), std::string::npos) << e;
  EXPECT_NE(e.find(": element type 5 (8-node hexahedron) is not read"), std::string::npos) << e;
}

// Every prefix of every encoding is read or refused with an Error, never a crash or hang.
TEST(msh_format, every_truncation_is_an_error) {
  for (const std::string& text : {msh22(false), msh22(true), msh41(false), msh41(true, true, 4)}) {
    for (std::size_t n = 0; n < text.size(); ++n) {
      MeshData m;
      try {
        std::string prefix = text.substr(0, n);
        io::parse_msh(prefix, "cut.msh", m);
        // Only a cut just after a section's end can leave a whole (smaller) file.
        while (!prefix.empty() && std::isspace(static_cast<unsigned char>(prefix.back())))
          prefix.pop_back();
        EXPECT_EQ(prefix.rfind("$End"), prefix.rfind('\n') + 1) << "cut at " << n;
      } catch (const tetmesh::Error& e) {
        EXPECT_EQ(e.kind(), tetmesh::ErrorKind::Input);
        EXPECT_EQ(std::string(e.what()).rfind("cut.msh", 0), 0u) << e.what();
      }
    }
  }
  std::string cut = msh41(false);
  cut = cut.substr(0, cut.find("$EndElements") - 12);
  EXPECT_NE(parse_error(cut).find("file ends where"), std::string::npos);
}

// Declared counts of 10^12 nodes or elements neither allocate nor loop: the file is too short.
TEST(msh_format, huge_declared_counts_do_not_allocate) {
  auto start = std::chrono::steady_clock::now();
  const std::string head41 = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  EXPECT_NE(
      parse_error(head41 + "$Nodes\n1 1000000000000 1 1000000000000\n0 1 0 1000000000000\n1\n")
          .find("a block of 1000000000000 nodes runs past the end of the file"),
      std::string::npos);
  EXPECT_NE(parse_error(head41 + "$Nodes\n0 0 0 0\n$EndNodes\n$Elements\n1 1 1 1\n"
                                 "2 1 2 1000000000000\n1 1 1 1\n")
                .find("a block of 1000000000000 elements runs past the end of the file"),
            std::string::npos);
  EXPECT_NE(parse_error(head41 + "$Nodes\n0 0 0 0\n$EndNodes\n$Elements\n1 1 1 1\n"
                                 "1 1 77 1000000000000\n")  // unknown on a curve: skipped
                .find("runs past the end of the file"),
            std::string::npos);
  EXPECT_NE(parse_error(head41 + "$Entities\n0 0 1 0\n1 0 0 0 1 1 1 1000000000000 5\n")
                .find("a block of 1000000000000 physical tags runs past"),
            std::string::npos);
  EXPECT_NE(parse_error(kHead22 + "$Nodes\n4000000000000\n1 0 0 0\n$EndNodes\n").find("bad.msh:7"),
            std::string::npos);
  // Binary 4.1: a block count of 2^62 nodes in 16 bytes.
  std::string bin = msh41(true);
  std::size_t nodes = bin.find("$Nodes\n") + 7;
  std::string huge = bin.substr(0, nodes) + Bytes()
                                                .bits(1, 8)
                                                .bits(1ull << 62, 8)
                                                .bits(1, 8)
                                                .bits(1ull << 62, 8)
                                                .i32(0)
                                                .i32(1)
                                                .i32(0)
                                                .bits(1ull << 62, 8)
                                                .str();
  EXPECT_NE(parse_error(huge).find("runs past the end of the file"), std::string::npos);
  std::string run22 = msh22(true);
  std::size_t el = run22.find("$Elements\n7\n");
  EXPECT_NE(parse_error(run22.substr(0, el) + "$Elements\n3000000000\n" +
                        Bytes().i32(4).i32(2000000000).i32(2000000000).str())
                .find("file ends inside"),
            std::string::npos);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
}

TEST(msh_format, read_msh_names_the_path) {
  std::string path = surface_test::temp_path("bad_nodes.msh");
  { std::ofstream(path) << kHead22 << "$Nodes\n1\n1 0 0 x\n$EndNodes\n"; }
  MeshData m;
  EXPECT_EQ(error_of([&] { io::read_msh(path, m); }),
            path + ":6: expected node z coordinate (a number), found 'x'");
  EXPECT_NE(error_of([&] { io::read_msh(path + ".missing", m); }, tetmesh::ErrorKind::Io), "");
}

// tetmesh -GG names the groups of markers and attributes that are not positive integers
// "marker <m>" / "region <a>"; those values come back. A name on a tag that is no physical
// group of the element (2.2's elementary-tag fallback, 4.1's entity tag) changes nothing.
TEST(msh_format, marker_and_region_names_give_their_values) {
  const std::string names =
      "$PhysicalNames\n4\n2 7 \"marker -3\"\n2 2 \"marker 9\"\n3 3 \"region 0.5\"\n"
      "3 1 \"region x\"\n$EndPhysicalNames\n";
  for (const std::string& text : {msh41(false), msh41(true, true), msh22(false), msh22(true)}) {
    std::size_t at = text.find("$EndMeshFormat\n") + 15;
    MeshData m = parsed(text.substr(0, at) + names + text.substr(at));
    EXPECT_EQ(m.facet_markers, (std::vector<int>{-3, -3, 2}));
    EXPECT_EQ(m.tet_attributes, (std::vector<double>{0.5, 0.5}));
  }
  EXPECT_NE(parse_error(kHead22 + "$PhysicalNames\n1\n2 7 unquoted\n$EndPhysicalNames\n")
                .find("bad.msh:6: expected physical name in double quotes"),
            std::string::npos);
}

}  // namespace
