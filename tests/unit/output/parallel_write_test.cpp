// Big .ele and .node files are formatted on two threads: the bytes must be those of the
// one-thread path. Files under the threshold take that path, and a line's text does not depend
// on how many lines follow, so a small file's lines must be the first lines of the big one.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "tetmesh/io.h"
#include "tetmesh/mesh_data.h"
#include "unit/delaunay/point_sets.h"

namespace tetmesh {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    lines.push_back(text.substr(begin, end - begin));
    begin = end == std::string::npos ? text.size() : end + 1;
  }
  return lines;
}

MeshData random_mesh(std::size_t points, std::size_t tets, std::uint64_t seed) {
  testing::Random r(seed);
  MeshData m;
  m.points = testing::uniform_points(points, seed);
  for (double& x : m.points) x = (x - 0.5) * 1e3;  // signs, exponents, long mantissas
  m.point_markers.resize(points);
  for (int& k : m.point_markers) k = static_cast<int>(r.next() % 3);
  m.corners_per_tet = 4;
  for (std::size_t i = 0; i < 4 * tets; ++i) m.tets.push_back(static_cast<int>(r.next() % points));
  return m;
}

void expect_prefix_lines(const std::string& small, const std::string& big, std::size_t count) {
  const std::vector<std::string> a = lines_of(small), b = lines_of(big);
  ASSERT_GT(a.size(), count);
  ASSERT_GT(b.size(), count);
  for (std::size_t i = 1; i <= count; ++i) ASSERT_EQ(a[i], b[i]) << "line " << i + 1;
}

TEST(ParallelWrite, BigEleAndNodeMatchTheOneThreadLinesAndReadBack) {
  const MeshData big = random_mesh(250000, 400000, 3);
  MeshData small = big;
  small.points.resize(3 * 60000);
  small.point_markers.resize(60000);
  small.tets.resize(4 * 60000);
  // A folder of its own: several test runs may share /tmp at once.
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() /
      ("tetmesh_parallel_write_" + std::to_string(std::random_device{}()));
  std::filesystem::create_directories(folder);
  const std::string dir = folder.string() + "/";
  const io::WriteOptions w;
  io::write_node(dir + "big.node", big, w);
  io::write_ele(dir + "big.ele", big, w);
  io::write_node(dir + "small.node", small, w);
  io::write_ele(dir + "small.ele", small, w);
  expect_prefix_lines(io::read_file(dir + "small.node"), io::read_file(dir + "big.node"), 60000);
  expect_prefix_lines(io::read_file(dir + "small.ele"), io::read_file(dir + "big.ele"), 60000);

  MeshData back;
  io::read_node(dir + "big.node", back);
  EXPECT_EQ(back.points, big.points);
  EXPECT_EQ(back.point_markers, big.point_markers);
  io::read_ele(dir + "big.ele", back);
  EXPECT_EQ(back.tets, big.tets);
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace tetmesh
