// The tetcheck program on Debian tetgen's files: exit codes 0 / 1 / 2 and its output.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "exact/verify/verify_fixtures.h"

namespace {

using namespace verify_test;

using Outcome = CommandOutcome;

Outcome tetcheck(const std::string& args) {
  return run_command(std::string(TETMESH_BINARY_DIR) + "/bin/tetcheck " + args);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(tetcheck, passes_tetgen_output_and_fails_a_broken_copy) {
  REQUIRE_TETGEN();
  std::string base = run_tetgen(100, 5);
  Outcome ok = tetcheck("'" + base + "' --delaunay --input '" + base.substr(0, base.size() - 2) +
                    ".node'");
  EXPECT_EQ(ok.status, 0) << ok.out;
  for (const char* name : {"PASS  orientation", "PASS  neighbors", "PASS  trifaces",
                           "PASS  delaunay", "PASS  cgal_identity"})
    EXPECT_NE(ok.out.find(name), std::string::npos) << name << "\n" << ok.out;

  // Swap two corners of tetrahedron 1 (the first data line of the .ele).
  std::string ele = slurp(base + ".ele");
  std::istringstream lines(ele);
  std::string header, first, rest;
  std::getline(lines, header);
  std::getline(lines, first);
  std::istringstream fields(first);
  std::string id, a, b, c, d;
  fields >> id >> a >> b >> c >> d;
  std::ofstream(base + ".ele") << header << "\n" << id << " " << b << " " << a << " " << c << " "
                               << d << "\n" << ele.substr(header.size() + first.size() + 2);
  Outcome bad = tetcheck("'" + base + "'");
  EXPECT_EQ(bad.status, 1) << bad.out;
  EXPECT_NE(bad.out.find("FAIL  orientation"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("tet 1 [" + b + " " + a + " " + c + " " + d + "]"), std::string::npos)
      << bad.out;

  Outcome json = tetcheck("'" + base + "' --json");
  EXPECT_EQ(json.status, 1);
  EXPECT_NE(json.out.find("\"passed\": false"), std::string::npos) << json.out;
  EXPECT_NE(json.out.find("\"name\": \"orientation\", \"status\": \"FAIL\""), std::string::npos);
  std::filesystem::remove_all(std::filesystem::path(base).parent_path());
}

TEST(tetcheck, plc_checks_on_tetgen_files_and_medit_mesh) {
  REQUIRE_TETGEN();
  std::string dir = temp_dir();
  std::filesystem::copy_file(std::string(TETMESH_SOURCE_DIR) + "/tests/data/bar2.poly",
                             dir + "/bar2.poly");
  std::string cmd = "cd '" + dir + "' && tetgen -pAfenngQ bar2.poly >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string base = "'" + dir + "/bar2.1";
  const std::string plc = " --plc '" + dir + "/bar2.poly' --cdt --regions";
  Outcome ok = tetcheck(base + "'" + plc);
  EXPECT_EQ(ok.status, 0) << ok.out;
  for (const char* name : {"PASS  volume", "PASS  conformity", "PASS  segments",
                           "PASS  face_markers", "PASS  constrained_delaunay", "PASS  regions",
                           "PASS  holes"})
    EXPECT_NE(ok.out.find(name), std::string::npos) << name << "\n" << ok.out;
  Outcome medit = tetcheck(base + ".mesh'" + plc);
  EXPECT_EQ(medit.status, 0) << medit.out;
  EXPECT_NE(medit.out.find("PASS  face_markers"), std::string::npos) << medit.out;

  // Change the marker of face 9 (on the leftmost facet, marker -1) in the .face file.
  std::string face = slurp(dir + "/bar2.1.face");
  std::istringstream lines(face);
  std::ostringstream edited;
  std::string line;
  bool changed = false;
  while (std::getline(lines, line)) {
    std::istringstream f(line);
    std::string id, a, b, c, marker, rest;
    if (!changed && f >> id >> a >> b >> c >> marker && id != "#" && marker == "-1") {
      std::getline(f, rest);
      line = id + " " + a + " " + b + " " + c + " -2" + rest;
      changed = true;
      EXPECT_TRUE(true) << "changed face " << id;
    }
    edited << line << "\n";
  }
  ASSERT_TRUE(changed);
  std::ofstream(dir + "/bar2.1.face") << edited.str();
  Outcome bad = tetcheck(base + "'" + plc);
  EXPECT_EQ(bad.status, 1) << bad.out;
  EXPECT_NE(bad.out.find("FAIL  face_markers"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("marker -2, expected -1"), std::string::npos) << bad.out;

  EXPECT_EQ(tetcheck(base + "' --cdt").status, 2);  // --cdt needs --plc
  EXPECT_EQ(tetcheck(base + "' --plc '" + dir + "/missing.poly'").status, 2);
  std::filesystem::remove_all(dir);
}

TEST(tetcheck, tolerance_accepts_tetgens_merge_of_nearly_coplanar_facets) {
  REQUIRE_TETGEN();
  // tetgen -p (without -M) merges two nearly coplanar triangles of the bunny (their fourth
  // corner is 1.5e-5 off the other's plane) and flips the edge between them.
  std::string dir = temp_dir();
  std::filesystem::copy_file(std::string(TETMESH_SOURCE_DIR) +
                                 "/corpora/public/TetGenTests/testingdrafts/stanfordbunny.smesh",
                             dir + "/bunny.smesh");
  ASSERT_EQ(std::system(("cd '" + dir + "' && tetgen -pQ bunny.smesh >/dev/null 2>&1").c_str()), 0);
  const std::string args = "'" + dir + "/bunny.1' --plc '" + dir + "/bunny.smesh'";
  Outcome exact = tetcheck(args);
  EXPECT_EQ(exact.status, 1) << exact.out;
  EXPECT_NE(exact.out.find("FAIL  conformity"), std::string::npos) << exact.out;
  Outcome tolerant = tetcheck(args + " --tolerance 1e-5");
  EXPECT_EQ(tolerant.status, 0) << tolerant.out;
  for (const char* part : {"PASS  conformity", "PASS  segments", "PASS  volume",
                           "merged_facet_groups=1", "segments_inside_merged_facets=2",
                           "merged facets: {", "boundary moved at most 1.46e-05"})
    EXPECT_NE(tolerant.out.find(part), std::string::npos) << part << "\n" << tolerant.out;
  // Too small a tolerance does not cover the merge.
  EXPECT_EQ(tetcheck(args + " --tolerance 1e-7").status, 1);
  EXPECT_EQ(tetcheck("'" + dir + "/bunny.1' --tolerance 1e-5").status, 2);  // needs --plc
  std::filesystem::remove_all(dir);
}

TEST(tetcheck, checks_runs_only_the_named_checks) {
  REQUIRE_TETGEN();
  std::string dir = temp_dir();
  std::filesystem::copy_file(std::string(TETMESH_SOURCE_DIR) + "/tests/data/bar2.poly",
                             dir + "/bar2.poly");
  ASSERT_EQ(std::system(("cd '" + dir + "' && tetgen -pAQ bar2.poly >/dev/null 2>&1").c_str()), 0);
  const std::string args = "'" + dir + "/bar2.1' --plc '" + dir + "/bar2.poly'";
  Outcome some = tetcheck(args + " --checks regions,holes");
  EXPECT_EQ(some.status, 0) << some.out;
  EXPECT_NE(some.out.find("PASS  regions regions=2"), std::string::npos) << some.out;
  EXPECT_NE(some.out.find("PASS  holes"), std::string::npos) << some.out;
  for (const char* absent : {"orientation", "volume", "conformity", "segments"})
    EXPECT_EQ(some.out.find(absent), std::string::npos) << absent << "\n" << some.out;
  // Regions still fail on a wrong attribute without conformity running: first tet, region -20.
  std::string ele = slurp(dir + "/bar2.1.ele");
  std::size_t line = ele.find('\n') + 1, end = ele.find('\n', line);
  std::string first = ele.substr(line, end - line);
  std::size_t last = first.find_last_not_of(' ');
  std::size_t start = first.find_last_of(' ', last) + 1;
  std::string flipped = first.substr(0, start) + (first.substr(start) == "-10" ? "-20" : "-10");
  std::ofstream(dir + "/bar2.1.ele") << ele.substr(0, line) << flipped << ele.substr(end);
  Outcome bad = tetcheck(args + " --checks regions");
  EXPECT_EQ(bad.status, 1) << bad.out;
  EXPECT_NE(bad.out.find("FAIL  regions"), std::string::npos) << bad.out;
  EXPECT_EQ(bad.out.find("conformity"), std::string::npos) << bad.out;
  EXPECT_EQ(tetcheck(args + " --checks regions,nonsense").status, 2);
  EXPECT_EQ(tetcheck(args + " --checks radius_edge").status, 2);  // needs --quality
  std::filesystem::remove_all(dir);
}

TEST(tetcheck, unreadable_input_and_bad_usage_exit_2) {
  std::string dir = temp_dir();
  EXPECT_EQ(tetcheck("'" + dir + "/missing'").status, 2);
  std::ofstream(dir + "/m.node") << "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n";
  std::ofstream(dir + "/m.ele") << "1 4 0\n1 1 2 3 9\n";  // corner 9 does not exist
  Outcome r = tetcheck("'" + dir + "/m'");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("m.ele"), std::string::npos) << r.out;
  EXPECT_EQ(tetcheck("").status, 2);
  EXPECT_EQ(tetcheck("'" + dir + "/m' --quality -1").status, 2);
  std::ofstream(dir + "/m.ele") << "1 4 0\n1 1 2 3 4\n";
  Outcome good = tetcheck("'" + dir + "/m.node' --quality 1 --max-volume 1");
  EXPECT_EQ(good.status, 0) << good.out;
  EXPECT_NE(good.out.find("PASS  radius_edge"), std::string::npos) << good.out;
  std::filesystem::remove_all(dir);
}

}  // namespace
