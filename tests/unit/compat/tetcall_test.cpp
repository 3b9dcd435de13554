#include <gtest/gtest.h>

#include <filesystem>

#include "compat/convert.h"
#include "tetgen.h"
#include "tetmesh/error.h"
#include "tetmesh/io.h"

int tetcall_main(int argc, char* argv[]);

namespace fs = std::filesystem;

namespace {

void run_tetcall() {
  char name[] = "tetcall";
  char* argv[] = {name, nullptr};
  tetcall_main(1, argv);
}

// Runs the test body inside a fresh scratch directory (tetcall writes into the cwd).
class InScratchDir : public ::testing::Test {
 protected:
  void SetUp() override {
    old_ = fs::current_path();
    dir_ = fs::temp_directory_path() /
           ("tetmesh_compat_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::current_path(dir_);
  }
  void TearDown() override {
    fs::current_path(old_);
    fs::remove_all(dir_);
  }
  fs::path old_, dir_;
};

}  // namespace

TEST_F(InScratchDir, TetcallSavesItsInputPlc) {
  try {
    run_tetcall();
  } catch (const tetmesh::Error&) {
    // -p is checked separately below; the input files are written before meshing.
  }
  tetgenio nodes;
  ASSERT_TRUE(nodes.load_node("barin"));
  EXPECT_EQ(nodes.numberofpoints, 8);
  EXPECT_EQ(nodes.firstnumber, 1);
  EXPECT_EQ(nodes.pointlist[3 * 6 + 2], 12.0);
  tetgenio plc;
  ASSERT_TRUE(plc.load_poly("barin"));
  ASSERT_EQ(plc.numberoffacets, 6);
  ASSERT_NE(plc.facetmarkerlist, nullptr);
  EXPECT_EQ(plc.facetmarkerlist[0], -1);
  EXPECT_EQ(plc.facetmarkerlist[1], -2);
  EXPECT_EQ(plc.facetlist[2].polygonlist[0].numberofvertices, 4);
  EXPECT_EQ(plc.facetlist[2].polygonlist[0].vertexlist[1], 5);  // 1-based, as written
}

// tetcall asks for "pq1.414a0.1": -p has landed but -q (refinement) has not, so the call must
// refuse clearly rather than return a mesh that ignores the quality bound.
TEST_F(InScratchDir, TetcallMeshingRefusesUntilRefinementLands) {
  try {
    run_tetcall();
    FAIL() << "tetrahedralize(\"pq1.414a0.1\") returned without -q support";
  } catch (const tetmesh::Error& e) {
    EXPECT_EQ(e.kind(), tetmesh::ErrorKind::NotImplemented);
    EXPECT_NE(std::string(e.what()).find("-q"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists("barout.ele"));
}

// The PLC tetcall builds, meshed with -p through the tetgenio layer: the bar's volume 2x2x12
// and its two marked end facets come back.
TEST_F(InScratchDir, TetgenioPlcMeshesWithP) {
  try {
    run_tetcall();
  } catch (const tetmesh::Error&) {
  }
  tetgenio in, out;
  ASSERT_TRUE(in.load_poly("barin"));
  tetrahedralize(const_cast<char*>("pQ"), &in, &out);
  ASSERT_GT(out.numberoftetrahedra, 0);
  double volume = 0;
  const int base = out.firstnumber;
  for (int t = 0; t < out.numberoftetrahedra; ++t) {
    const REAL* p[4];
    for (int k = 0; k < 4; ++k) p[k] = &out.pointlist[3 * (out.tetrahedronlist[4 * t + k] - base)];
    REAL u[3], v[3], w[3];
    for (int k = 0; k < 3; ++k) {
      u[k] = p[1][k] - p[0][k];
      v[k] = p[2][k] - p[0][k];
      w[k] = p[3][k] - p[0][k];
    }
    volume += (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
               u[2] * (v[0] * w[1] - v[1] * w[0])) / 6;
  }
  EXPECT_NEAR(volume, 48.0, 1e-12);
  ASSERT_NE(out.trifacemarkerlist, nullptr);
  int minus_one = 0, minus_two = 0;
  for (int f = 0; f < out.numberoftrifaces; ++f) {
    minus_one += out.trifacemarkerlist[f] == -1;
    minus_two += out.trifacemarkerlist[f] == -2;
  }
  EXPECT_EQ(minus_one, 2);  // the square end at z = 0, two triangles
  EXPECT_EQ(minus_two, 2);
}

TEST(TetgenioConvert, RoundTripKeepsEveryField) {
  tetgenio a;
  a.firstnumber = 1;
  a.numberofpoints = 4;
  a.pointlist = new REAL[12]{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  a.numberofpointattributes = 1;
  a.pointattributelist = new REAL[4]{0.5, 1.5, 2.5, 3.5};
  a.pointmarkerlist = new int[4]{1, 2, 3, 4};
  a.numberoftetrahedra = 1;
  a.tetrahedronlist = new int[4]{1, 2, 3, 4};
  a.numberoftrifaces = 1;
  a.trifacelist = new int[3]{2, 3, 4};
  a.trifacemarkerlist = new int[1]{7};
  a.numberofregions = 1;
  a.regionlist = new REAL[5]{0.1, 0.1, 0.1, 3, 0.01};
  tetmesh::MeshData m = tetmesh::compat::to_mesh_data(a);
  EXPECT_EQ(m.tets, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(m.trifaces, (std::vector<int>{1, 2, 3}));
  tetgenio b;
  tetmesh::compat::from_mesh_data(m, b);
  EXPECT_EQ(b.firstnumber, 1);
  ASSERT_EQ(b.numberofpoints, 4);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(b.pointlist[i], a.pointlist[i]);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(b.tetrahedronlist[i], a.tetrahedronlist[i]);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(b.pointmarkerlist[i], a.pointmarkerlist[i]);
  EXPECT_EQ(b.trifacemarkerlist[0], 7);
  EXPECT_EQ(b.regionlist[4], 0.01);
}

TEST(TetgenioConvert, RejectsOutOfRangeIndices) {
  tetgenio a;
  a.firstnumber = 1;
  a.numberofpoints = 3;
  a.pointlist = new REAL[9]{};
  a.numberoftetrahedra = 1;
  a.tetrahedronlist = new int[4]{1, 2, 3, 4};
  try {
    tetmesh::compat::to_mesh_data(a);
    FAIL();
  } catch (const tetmesh::Error& e) {
    EXPECT_NE(std::string(e.what()).find("tetrahedronlist[3] = 4"), std::string::npos) << e.what();
  }
}

TEST(TetgenioConvert, LoadFailureReturnsFalse) {
  tetgenio a;
  EXPECT_FALSE(a.load_node("/nonexistent/dir/file"));
  EXPECT_EQ(a.numberofpoints, 0);
}
