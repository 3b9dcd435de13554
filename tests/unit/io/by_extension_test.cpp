#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "tetmesh/io.h"
#include "unit/io/surface_test_util.h"

namespace {

using surface_test::error_of;
using surface_test::temp_path;
using tetmesh::ErrorKind;
using tetmesh::MeshData;
namespace io = tetmesh::io;
using F = io::FileFormat;

const std::string kData = std::string(TETMESH_SOURCE_DIR) + "/tests/data/";

TEST(by_extension, format_of_is_case_insensitive) {
  EXPECT_EQ(io::format_of("a/b.1.node"), F::Node);
  EXPECT_EQ(io::format_of("PART.STL"), F::Stl);
  EXPECT_EQ(io::format_of("x.Mesh"), F::Medit);
  EXPECT_EQ(io::format_of("x.msh"), F::Msh);
  EXPECT_EQ(io::format_of("x.VTU"), F::Vtu);
  EXPECT_EQ(io::format_of("x.vtk"), F::Vtk);
  EXPECT_EQ(io::format_of("x.node.bak"), F::Unknown);
  EXPECT_EQ(io::format_of("node"), F::Unknown);
}

TEST(by_extension, reads_each_input_format) {
  EXPECT_EQ(io::read_by_extension(kData + "cube.poly").facets.size(), 6u);
  EXPECT_EQ(io::read_by_extension(kData + "cube.smesh").num_points(), 8u);
  EXPECT_EQ(io::read_by_extension(kData + "cubes.off").num_points(), 14u);
  EXPECT_EQ(io::read_by_extension(kData + "tet_binary.stl").facets.size(), 4u);
  EXPECT_EQ(io::read_by_extension(kData + "tet_le.ply").facets.size(), 4u);
  EXPECT_EQ(io::read_by_extension(kData + "tet.mesh").num_tets(), 1u);
  const std::string gmsh = std::string(TETMESH_SOURCE_DIR) + "/corpora/gmsh/";
  EXPECT_EQ(io::read_by_extension(gmsh + "box_v41.msh").num_tets(), 100u);
}

// Any part of a TetGen mesh reads the whole mesh of that name.
TEST(by_extension, tetgen_parts_read_the_whole_mesh) {
  MeshData m;
  m.points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  m.tets = {0, 1, 2, 3};
  m.trifaces = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  m.triface_markers = {1, 1, 1, 1};
  m.neighbors = {-1, -1, -1, -1};
  io::WriteOptions w;
  const std::string base = temp_path("by_ext");
  for (const char* ext : {".node", ".ele", ".face", ".neigh"})
    io::write_by_extension(base + ext, m, w);
  for (const char* ext : {".node", ".ele", ".neigh"}) {
    MeshData back = io::read_by_extension(base + ext);
    EXPECT_EQ(back.first_number, 1) << ext;
    EXPECT_EQ(back.points, m.points) << ext;
    EXPECT_EQ(back.tets, m.tets) << ext;
    EXPECT_EQ(back.trifaces, m.trifaces) << ext;
    EXPECT_EQ(back.neighbors, m.neighbors) << ext;
  }
}

TEST(by_extension, refuses_what_it_cannot_do) {
  MeshData m;
  io::WriteOptions w;
  EXPECT_NE(error_of([&] { io::write_by_extension(temp_path("x.stl"), m, w); }, ErrorKind::Usage)
                .find("can be read but not written"),
            std::string::npos);
  EXPECT_NE(error_of([&] { io::read_by_extension(temp_path("x.xyz")); }, ErrorKind::Usage)
                .find("unknown file extension (known: .node"),
            std::string::npos);
  error_of([&] { io::read_by_extension(temp_path("missing.ele")); }, ErrorKind::Io);
  error_of([&] { io::read_by_extension(kData + "example.var"); }, ErrorKind::Usage);
  error_of([&] { io::read_by_extension(temp_path("x.vtu")); }, ErrorKind::Usage);
}

TEST(by_extension, writes_vtk_files) {
  EXPECT_EQ(io::format_of("x.1.VTK"), F::Vtk);
  EXPECT_EQ(io::format_of("x.vtu"), F::Vtu);
  MeshData m;
  m.points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  m.tets = {0, 1, 2, 3};
  io::WriteOptions w;
  io::write_by_extension(temp_path("w.vtk"), m, w);
  io::write_by_extension(temp_path("w.vtu"), m, w);
  std::ifstream vtk(temp_path("w.vtk")), vtu(temp_path("w.vtu"));
  std::string first, second;
  std::getline(vtk, first);
  std::getline(vtu, second);
  EXPECT_EQ(first, "# vtk DataFile Version 2.0");
  EXPECT_EQ(second, "<?xml version=\"1.0\"?>");
}

}  // namespace
