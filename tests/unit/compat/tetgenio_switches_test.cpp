// The tetgenio layer with the switches TetGen users combine with -p (tools/switch_sweep runs
// them through the CLI and Python): a PLC loaded by tetgenio::load_plc and meshed by
// tetrahedralize(char*, tetgenio*, tetgenio*) gives the library's own mesh, field by field,
// in the numbering TetGen gives (firstnumber of the input, 0 with -z).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tetgen.h"
#include "tetmesh/io.h"
#include "tetmesh/tetrahedralize.h"

namespace {

struct Input {
  const char* path;  // under corpora/, without extension
  int object;
};

const Input kInputs[] = {{"manual/bar2", tetgenio::POLY},  // two regions, point markers
                         {"public/TetGen.jl/test/surfaceModels/cube", tetgenio::STL},
                         {"public/TetGenTests/cgal/part", tetgenio::OFF}};
const char* const kSwitches[] = {"pQ",  "pAQ",  "pAAQ", "pMQ",  "pfenQ",        "po2Q",
                                 "pzQ", "pYQ",  "pYYQ", "pJQ",  "pzAAfenno2YQ", "pBQ"};

template <typename T>
std::vector<T> list(const T* p, long n) {
  return p ? std::vector<T>(p, p + n) : std::vector<T>();
}

// `got` (tetgenio, numbered from `first`) as 0-based indices.
std::vector<int> zero_based(const int* p, long n, int first) {
  std::vector<int> v = list(p, n);
  for (int& x : v) x -= first;
  return v;
}

}  // namespace

TEST(TetgenioSwitches, SameMeshAsTheLibraryForEverySwitchSet) {
  for (const Input& input : kInputs) {
    const std::string base = std::string(TETMESH_SOURCE_DIR) + "/corpora/" + input.path;
    tetgenio in;
    ASSERT_TRUE(in.load_plc(base.c_str(), input.object)) << base;
    const std::string file = base + (input.object == tetgenio::POLY  ? ".poly"
                                     : input.object == tetgenio::STL ? ".stl"
                                                                     : ".off");
    const tetmesh::MeshData plc = tetmesh::io::read_by_extension(file);
    for (const char* switches : kSwitches) {
      SCOPED_TRACE(std::string(input.path) + " -" + switches);
      const tetmesh::MeshData want = tetmesh::tetrahedralize(switches, plc);
      tetgenio out;
      tetrahedralize(const_cast<char*>(switches), &in, &out);
      const int first = out.firstnumber;
      EXPECT_EQ(first, std::string(switches).find('z') != std::string::npos ? 0 : in.firstnumber);
      EXPECT_EQ(list(out.pointlist, 3L * out.numberofpoints), want.points);
      EXPECT_EQ(out.numberofcorners, want.corners_per_tet);
      EXPECT_EQ(zero_based(out.tetrahedronlist, 1L * out.numberofcorners * out.numberoftetrahedra,
                           first),
                want.tets);
      EXPECT_EQ(out.numberoftetrahedronattributes, want.num_tet_attributes);
      EXPECT_EQ(list(out.tetrahedronattributelist,
                     1L * out.numberoftetrahedronattributes * out.numberoftetrahedra),
                want.tet_attributes);
      EXPECT_EQ(zero_based(out.trifacelist, 3L * out.numberoftrifaces, first), want.trifaces);
      EXPECT_EQ(list(out.trifacemarkerlist, out.numberoftrifaces), want.triface_markers);
      EXPECT_EQ(zero_based(out.edgelist, 2L * out.numberofedges, first), want.edges);
      EXPECT_EQ(list(out.pointmarkerlist, out.numberofpoints), want.point_markers);
      std::vector<int> neighbours = list(out.neighborlist, 4L * out.numberoftetrahedra);
      for (int& n : neighbours)
        if (n >= 0) n -= first;
      EXPECT_EQ(neighbours, want.neighbors);
      EXPECT_GT(out.numberoftetrahedra, 0);
    }
  }
}
