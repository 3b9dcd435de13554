// Every entry of corpora/manifest.tsv: the file exists, reads with the outcome the manifest
// states, and each of its runs (switch set) gives the stated outcome through the library call,
// with the library's exact self-check (-C) on. The cross-check against tetgen and CGAL is
// tetdiff's job; this is the quick, in-process tier.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/file_naming.h"
#include "cli/read_input.h"
#include "tetmesh/error.h"
#include "tetmesh/tetrahedralize.h"

namespace {

struct Entry {
  std::string path, read, runs;
  int line = 0;
};

std::vector<Entry> load_manifest() {
  std::ifstream in(std::string(TETMESH_SOURCE_DIR) + "/corpora/manifest.tsv");
  std::vector<Entry> entries;
  std::string line;
  int number = 0;
  bool header = true;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cols;
    std::stringstream ss(line);
    std::string col;
    while (std::getline(ss, col, '\t')) cols.push_back(col);
    if (header) {
      header = false;
      continue;
    }
    cols.resize(6);
    entries.push_back({cols[0], cols[3], cols[4], number});
  }
  return entries;
}

std::string outcome_of(const std::function<void()>& f) {
  try {
    f();
    return "ok";
  } catch (const tetmesh::Error& e) {
    return std::string("error:") + tetmesh::to_string(e.kind());
  }
}

}  // namespace

TEST(CorporaManifest, EveryEntryReadsAndRunsAsStated) {
  const auto entries = load_manifest();
  ASSERT_GT(entries.size(), 20u);
  for (const auto& e : entries) {
    SCOPED_TRACE("manifest.tsv:" + std::to_string(e.line) + " " + e.path);
    const std::string path = std::string(TETMESH_SOURCE_DIR) + "/corpora/" + e.path;
    if (e.read == "companion") {  // read as part of another entry (a .var, a mesh's .ele)
      EXPECT_TRUE(std::ifstream(path).good()) << "missing file";
      continue;
    }
    // .node files are point sets, names without extension meshes (-r), the rest PLCs (-p).
    const auto dot = e.path.find_last_of('.');
    const auto slash = e.path.find_last_of('/');
    const bool has_ext = dot != std::string::npos && dot > slash && e.path.substr(dot).size() <= 6 &&
                         e.path.substr(dot + 1).find_first_of("0123456789") == std::string::npos;
    const char* mode = !has_ext ? "r" : e.path.substr(dot) == ".node" ? "" : "p";
    tetmesh::MeshData in;
    std::string read = outcome_of([&] {
      auto options = tetmesh::parse_switches(mode);
      in = tetmesh::cli::read_input(tetmesh::cli::resolve_files(path, options), options);
    });
    EXPECT_EQ(read, e.read);
    if (read != "ok") continue;
    std::stringstream runs(e.runs);
    std::string run;
    while (runs >> run) {
      // Switches hold no colon; EXPECT may (error:<kind>, differ:<reason>).
      const auto colon = run.find(':');
      ASSERT_NE(colon, std::string::npos) << run;
      std::string switches = run.substr(0, colon);
      std::string expect = run.substr(colon + 1);
      // differ: tetgen disagrees (tetdiff's tier); tetmesh itself must mesh the input.
      if (expect.rfind("differ:", 0) == 0) expect = "ok";
      if (switches == "-") switches.clear();
      tetmesh::MeshData out;
      std::string got = outcome_of([&] { out = tetmesh::tetrahedralize(switches + "QC", in); });
      EXPECT_EQ(got, expect) << "run " << run;
      if (got == "ok") {
        EXPECT_GT(out.num_tets(), 0u) << "run " << run;
      }
    }
  }
}
