// Reentrancy: four threads reading, meshing and writing different inputs at the same time get,
// array for array and byte for byte, what one thread gets running them one after the other.
// The inputs cover every path that holds or starts threads: a 100,000-point .node (read on two
// threads, inserted in two parts, .node/.ele/.face written on two threads), small point sets
// (one of them degenerate), PLCs from .poly, .smesh, .off and .stl with -p, the -V report, a
// progress callback and a cancelled run, and errors. Built with -fsanitize=thread by the `tsan` preset (tools/tsan), where a data race
// anywhere in these runs fails the test even when the output happens to be right.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "tetmesh/error.h"
#include "tetmesh/io.h"
#include "tetmesh/tetrahedralize.h"
#include "unit/delaunay/point_sets.h"

namespace fs = std::filesystem;

namespace {

struct Job {
  std::string name;
  std::string input;     // a path, or "" for `points`
  std::string switches;  // as on the command line
  std::vector<double> points;
  // With a progress callback; it cancels the run once "delaunay" passes this fraction (> 1: never).
  double cancel_at = -1;
};

// Everything a run produced: the output arrays, the files written, the log, or the error.
struct Outcome {
  tetmesh::MeshData mesh;
  std::vector<std::string> files;  // file contents, in a fixed order
  std::vector<std::string> log;
  std::string error;
  bool progress_ended = false;  // the callback saw "output" reach 1
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void read_input(const std::string& path, tetmesh::MeshData& in) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".node") tetmesh::io::read_node(path, in);
  else if (ext == ".poly") tetmesh::io::read_poly(path, in);
  else if (ext == ".smesh") tetmesh::io::read_smesh(path, in);
  else if (ext == ".off") tetmesh::io::read_off(path, in);
  else if (ext == ".stl") tetmesh::io::read_stl(path, in);
  else throw std::runtime_error("no reader for " + path);
}

Outcome run(const Job& job, const fs::path& dir) {
  Outcome o;
  try {
    tetmesh::MeshData in;
    if (job.input.empty()) in.points = job.points;
    else read_input(job.input, in);
    // Timings are the only text that may differ between runs; -V runs here are point sets.
    const auto log = [&](std::string_view line) { o.log.emplace_back(line); };
    const auto progress = [&](std::string_view phase, double fraction) {
      if (phase == "output" && fraction == 1) o.progress_ended = true;
      return !(phase == "delaunay" && fraction > job.cancel_at);
    };
    o.mesh = job.cancel_at < 0 ? tetmesh::tetrahedralize(job.switches, in, log)
                               : tetmesh::tetrahedralize(job.switches, in, log, progress);
    tetmesh::io::WriteOptions w;
    w.command_line = job.switches + " " + job.name;
    const std::string base = (dir / job.name).string() + ".1";
    tetmesh::io::write_node(base + ".node", o.mesh, w);
    tetmesh::io::write_ele(base + ".ele", o.mesh, w);
    tetmesh::io::write_face(base + ".face", o.mesh, w);
    if (!o.mesh.edges.empty()) tetmesh::io::write_edge(base + ".edge", o.mesh, w);
    if (!o.mesh.neighbors.empty()) tetmesh::io::write_neigh(base + ".neigh", o.mesh, w);
    for (const char* ext : {".node", ".ele", ".face", ".edge", ".neigh"})
      o.files.push_back(fs::exists(base + ext) ? slurp(base + ext) : std::string("(none)"));
  } catch (const tetmesh::Error& e) {
    o.error = e.what();
  } catch (const std::exception& e) {
    o.error = std::string("not a tetmesh::Error: ") + e.what();
  }
  return o;
}

void expect_same(const Outcome& a, const Outcome& b, const std::string& what) {
  EXPECT_EQ(a.error, b.error) << what;
  EXPECT_TRUE(a.mesh.points == b.mesh.points) << what;
  EXPECT_TRUE(a.mesh.point_markers == b.mesh.point_markers) << what;
  EXPECT_TRUE(a.mesh.point_attributes == b.mesh.point_attributes) << what;
  EXPECT_TRUE(a.mesh.tets == b.mesh.tets) << what;
  EXPECT_TRUE(a.mesh.tet_attributes == b.mesh.tet_attributes) << what;
  EXPECT_TRUE(a.mesh.neighbors == b.mesh.neighbors) << what;
  EXPECT_TRUE(a.mesh.trifaces == b.mesh.trifaces) << what;
  EXPECT_TRUE(a.mesh.triface_markers == b.mesh.triface_markers) << what;
  EXPECT_TRUE(a.mesh.edges == b.mesh.edges) << what;
  EXPECT_TRUE(a.mesh.edge_markers == b.mesh.edge_markers) << what;
  ASSERT_EQ(a.files.size(), b.files.size()) << what;
  for (std::size_t i = 0; i < a.files.size(); ++i)
    EXPECT_TRUE(a.files[i] == b.files[i]) << what << ": output file " << i << " differs";
  EXPECT_EQ(a.log, b.log) << what;
  EXPECT_EQ(a.progress_ended, b.progress_ended) << what;
}

fs::path scratch_dir() {
  const fs::path dir = fs::path(TETMESH_BINARY_DIR) / "tests" /
                       ("reentrancy_" +
                        std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string source(const std::string& relative) {
  return std::string(TETMESH_SOURCE_DIR) + "/" + relative;
}

// Different kinds of work, so that concurrent runs are in different phases and code paths.
std::vector<Job> jobs(const fs::path& dir) {
  std::vector<Job> j;
  // Read, inserted and written on two threads (io: >= 100,000 lines; Delaunay: >= 50,000).
  tetmesh::MeshData big;
  big.points = tetmesh::testing::uniform_points(100000, 77);
  const std::string big_node = (dir / "big.node").string();
  tetmesh::io::write_node(big_node, big, tetmesh::io::WriteOptions{});
  // The progress callback runs on the calling thread while the core's second thread inserts;
  // a cancel stops both parts (an atomic flag between them).
  j.push_back({"big", big_node, "Q", {}, 2.0});
  j.push_back({"big_cancelled", big_node, "Q", {}, 0.5});
  j.push_back({"clustered", source("corpora/points/clustered_2000.node"), "Qfen", {}});
  j.push_back({"lattice", source("corpora/points/lattice_1000.node"), "Vfe", {}});  // log too
  j.push_back({"sphere", source("corpora/points/sphere_2000.node"), "Qo2", {}});
  j.push_back({"bar2", source("corpora/manual/bar2.poly"), "pAQ", {}});
  j.push_back({"jl_sphere", source("corpora/public/TetGen.jl/test/sphere.smesh"), "pQfn", {}});
  j.push_back({"anchor", source("corpora/public/TetGenTests/cgal/anchor.off"), "pQ", {}});
  j.push_back({"geosphere", source("corpora/public/TetGen.jl/test/surfaceModels/geoSphere_2.stl"),
               "pQ", {}});
  j.push_back({"three_points", "", "Q", {0, 0, 0, 1, 0, 0, 0, 1, 0}});     // Error{Input}
  j.push_back({"missing", (dir / "no-such-file.node").string(), "Q", {}});  // Error{Io}
  return j;
}

}  // namespace

TEST(Reentrancy, FourThreadsMeshDifferentInputsAsOneThreadDoes) {
  const fs::path dir = scratch_dir();
  const std::vector<Job> work = jobs(dir);
  std::vector<Outcome> alone;
  fs::create_directories(dir / "alone");
  for (const Job& job : work) alone.push_back(run(job, dir / "alone"));
  // The runs themselves must be real: meshes where expected, errors where expected.
  const auto outcome = [&](const std::string& name) -> const Outcome& {
    for (std::size_t i = 0; i < work.size(); ++i)
      if (work[i].name == name) return alone[i];
    throw std::runtime_error("no job " + name);
  };
  for (std::size_t i = 0; i < work.size(); ++i) {
    if (work[i].name == "big_cancelled" || work[i].name == "three_points" ||
        work[i].name == "missing")
      continue;
    EXPECT_EQ(alone[i].error, "") << work[i].name;
    EXPECT_GT(alone[i].mesh.num_tets(), 0u) << work[i].name;
  }
  EXPECT_TRUE(outcome("big").progress_ended);
  EXPECT_NE(outcome("big_cancelled").error.find("cancel"), std::string::npos)
      << outcome("big_cancelled").error;
  EXPECT_NE(outcome("three_points").error.find("points"), std::string::npos)
      << outcome("three_points").error;
  EXPECT_NE(outcome("missing").error.find("No such file or directory"), std::string::npos)
      << outcome("missing").error;
  EXPECT_GT(outcome("lattice").log.size(), 20u);  // the -V statistics and quality report

  constexpr std::size_t kThreads = 4;
  std::vector<std::vector<Outcome>> got(kThreads, std::vector<Outcome>(work.size()));
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < kThreads; ++k) {
    fs::create_directories(dir / ("thread" + std::to_string(k)));
    threads.emplace_back([&, k] {
      // Thread k starts at job 3k, so the big inputs overlap with the PLCs and the errors.
      for (std::size_t i = 0; i < work.size(); ++i) {
        const std::size_t job = (3 * k + i) % work.size();
        got[k][job] = run(work[job], dir / ("thread" + std::to_string(k)));
      }
    });
  }
  for (std::thread& t : threads) t.join();
  for (std::size_t k = 0; k < kThreads; ++k)
    for (std::size_t i = 0; i < work.size(); ++i)
      expect_same(alone[i], got[k][i], work[i].name + " on thread " + std::to_string(k));
  fs::remove_all(dir);
}

// One input shared (const) by four threads meshing it at once, point set and PLC.
TEST(Reentrancy, FourThreadsShareOneConstInput) {
  const std::vector<std::pair<std::string, std::string>> inputs = {
      {source("corpora/points/uniform_10k.node"), "Qn"}, {source("corpora/manual/bar2.poly"), "pAQn"}};
  for (const auto& input : inputs) {
    const std::string& path = input.first;
    const std::string& switches = input.second;
    tetmesh::MeshData in;
    read_input(path, in);
    const tetmesh::MeshData alone = tetmesh::tetrahedralize(switches, in);
    std::vector<tetmesh::MeshData> got(4);
    std::vector<std::thread> threads;
    for (std::size_t k = 0; k < got.size(); ++k)
      threads.emplace_back([&, k] { got[k] = tetmesh::tetrahedralize(switches, in); });
    for (std::thread& t : threads) t.join();
    for (const tetmesh::MeshData& m : got) {
      EXPECT_TRUE(m.points == alone.points) << path;
      EXPECT_TRUE(m.tets == alone.tets) << path;
      EXPECT_TRUE(m.neighbors == alone.neighbors) << path;
      EXPECT_TRUE(m.tet_attributes == alone.tet_attributes) << path;
      EXPECT_TRUE(m.trifaces == alone.trifaces) << path;
      EXPECT_TRUE(m.triface_markers == alone.triface_markers) << path;
    }
    EXPECT_GT(alone.num_tets(), 0u) << path;
  }
}
