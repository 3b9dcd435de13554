#include "cli/file_naming.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tetmesh/error.h"

namespace fs = std::filesystem;
using tetmesh::Error;
using tetmesh::ErrorKind;
using tetmesh::parse_switches;
using tetmesh::cli::InputKind;
using tetmesh::cli::next_iteration_name;
using tetmesh::cli::resolve_files;

namespace {

// A scratch folder with empty files of the given names.
class FileNaming : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tetmesh_naming_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string touch(const std::string& name) {
    std::ofstream(dir_ / name) << "";
    return (dir_ / name).string();
  }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

}  // namespace

TEST(NextIteration, AppendsOrIncrements) {
  EXPECT_EQ(next_iteration_name("xxx"), "xxx.1");
  EXPECT_EQ(next_iteration_name("xxx.1"), "xxx.2");
  EXPECT_EQ(next_iteration_name("a/b.9"), "a/b.10");
  EXPECT_EQ(next_iteration_name("dir.3/xxx"), "dir.3/xxx.1");
  EXPECT_EQ(next_iteration_name("x.y"), "x.y.1");
}

TEST_F(FileNaming, NodeInputWritesIterationOne) {
  touch("r100.node");
  auto f = resolve_files(at("r100.node"), parse_switches(""));
  EXPECT_EQ(f.kind, InputKind::Node);
  EXPECT_EQ(f.output_base, at("r100.1"));
  auto g = resolve_files(at("r100"), parse_switches(""));
  EXPECT_EQ(g.main_path, at("r100.node"));
}

TEST_F(FileNaming, PlcPrefersPolyThenSmesh) {
  touch("bar.smesh");
  auto f = resolve_files(at("bar"), parse_switches("p"));
  EXPECT_EQ(f.kind, InputKind::Smesh);
  touch("bar.poly");
  auto g = resolve_files(at("bar"), parse_switches("p"));
  EXPECT_EQ(g.kind, InputKind::Poly);
  EXPECT_EQ(g.main_path, at("bar.poly"));
  EXPECT_EQ(g.output_base, at("bar.1"));
}

TEST_F(FileNaming, SurfaceFormatsByExtension) {
  for (auto [name, kind] : {std::pair{"a.off", InputKind::Off}, {"a.ply", InputKind::Ply},
                            {"a.stl", InputKind::Stl}, {"a.mesh", InputKind::Medit},
                            {"a.msh", InputKind::Gmsh}}) {
    touch(name);
    EXPECT_EQ(resolve_files(at(name), parse_switches("p")).kind, kind) << name;
  }
}

TEST_F(FileNaming, ExtensionsIgnoreCase) {
  touch("part.STL");
  auto f = resolve_files(at("part.STL"), parse_switches("p"));
  EXPECT_EQ(f.kind, InputKind::Stl);
  EXPECT_EQ(f.output_base, at("part.1"));
}

TEST_F(FileNaming, RefineReadsMeshAndOptionalFiles) {
  touch("x.1.node");
  touch("x.1.ele");
  touch("x.1.face");
  touch("x.1.vol");
  auto f = resolve_files(at("x.1"), parse_switches("ra"));
  EXPECT_EQ(f.kind, InputKind::Mesh);
  EXPECT_EQ(f.ele_path, at("x.1.ele"));
  ASSERT_TRUE(f.face_path.has_value());
  EXPECT_FALSE(f.edge_path.has_value());
  ASSERT_TRUE(f.vol_path.has_value());
  EXPECT_EQ(f.output_base, at("x.2"));
}

TEST_F(FileNaming, InsertPointsAndVarFiles) {
  touch("e.poly");
  touch("e.var");
  touch("e-a.node");
  auto f = resolve_files(at("e.poly"), parse_switches("pi"));
  ASSERT_TRUE(f.var_path.has_value());
  ASSERT_TRUE(f.add_node_path.has_value());
  EXPECT_EQ(*f.add_node_path, at("e-a.node"));
}

TEST_F(FileNaming, NoIterationNumber) {
  touch("p.node");
  auto f = resolve_files(at("p.node"), parse_switches("I"));
  EXPECT_EQ(f.output_base, at("p"));
}

TEST_F(FileNaming, ClearErrors) {
  touch("m.1.node");
  try {
    resolve_files(at("m.1"), parse_switches("r"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io);
    EXPECT_NE(std::string(e.what()).find("m.1.ele"), std::string::npos) << e.what();
  }
  EXPECT_THROW(resolve_files(at("m.1"), parse_switches("rI")), Error);
  EXPECT_THROW(resolve_files(at("missing"), parse_switches("p")), Error);
  EXPECT_THROW(resolve_files(at("m.1.node"), parse_switches("p")), Error);
  EXPECT_THROW(resolve_files(at("m.1.node"), parse_switches("i")), Error);  // no m.1-a.node
}
