// Valid meshes for the mutation tests: small ones built by hand, and Debian tetgen's output on
// random points (made at test time in a temporary directory).
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/wait.h>

#include "tetmesh/io.h"
#include "tetmesh/mesh_data.h"
#include "tetverify/verify_mesh.h"

namespace verify_test {

// A shell command's exit status (-1 when it did not exit normally) and its stdout and stderr.
struct CommandOutcome {
  int status;
  std::string out;
};

inline CommandOutcome run_command(const std::string& cmd) {
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe) throw std::runtime_error("popen failed");
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// The points of an OFF file, as a set (to tell a mesh's input points from its Steiner points).
inline std::set<std::array<double, 3>> off_points(const std::string& path) {
  std::ifstream off(path);
  std::string magic;
  std::size_t points = 0, faces = 0, edges = 0;
  off >> magic >> points >> faces >> edges;
  std::set<std::array<double, 3>> out;
  for (std::size_t i = 0; i < points; ++i) {
    std::array<double, 3> p;
    off >> p[0] >> p[1] >> p[2];
    out.insert(p);
  }
  return out;
}

// Copies a .node file from `from` to `to`, letting `move` change each point (by id) in place;
// every other line is copied as it is. Doubles are written with 17 digits.
template <typename Move>
inline void rewrite_node_file(const std::string& from, const std::string& to, Move move) {
  std::ifstream in(from);
  std::ofstream out(to);
  out.precision(17);
  std::string line;
  std::getline(in, line);
  out << line << "\n";
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    long id;
    std::array<double, 3> p;
    std::string rest;
    if (!(fields >> id >> p[0] >> p[1] >> p[2])) {
      out << line << "\n";
      continue;
    }
    std::getline(fields, rest);
    move(id, p);
    out << id << " " << p[0] << " " << p[1] << " " << p[2] << rest << "\n";
  }
}

// The unit tet (0,0,0) (1,0,0) (0,1,0) (0,0,1) split at an interior point into 4 positive
// tets: the only triangulation of these 5 points, hence their unique Delaunay one.
inline tetmesh::MeshData star_mesh() {
  tetmesh::MeshData m;
  m.points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.2, 0.25, 0.3};
  // Each tet is the outer tet with one corner replaced by the interior point 4.
  m.tets = {4, 1, 2, 3, 0, 4, 2, 3, 0, 1, 4, 3, 0, 1, 2, 4};
  m.neighbors = {-1, 1, 2, 3, 0, -1, 2, 3, 0, 1, -1, 3, 0, 1, 2, -1};
  return m;
}

// Two tets on the triangle a b c with apexes d above and e below: Delaunay while the
// bipyramid is tall (|z| = 2); with e moved to z = -0.1 it lies inside the sphere of a b c d.
inline tetmesh::MeshData bipyramid_mesh(double e_z = -2) {
  tetmesh::MeshData m;
  m.points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.3, 0.3, 2, 0.3, 0.3, e_z};
  m.tets = {0, 1, 2, 3, 0, 2, 1, 4};
  m.neighbors = {-1, -1, -1, 1, -1, -1, -1, 0};
  return m;
}

inline bool tetgen_available() { return std::system("command -v tetgen >/dev/null 2>&1") == 0; }

// A fresh directory under the system temp dir.
inline std::string temp_dir() {
  std::string pattern = "/tmp/tetverify_test_XXXXXX";
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  const char* dir = mkdtemp(buf.data());
  if (!dir) throw std::runtime_error("mkdtemp failed");
  return dir;
}

inline void write_random_node(const std::string& path, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::ofstream out(path);
  out.precision(17);
  out << n << " 3 0 0\n";
  for (int i = 1; i <= n; ++i) out << i << " " << u(rng) << " " << u(rng) << " " << u(rng) << "\n";
}

// Runs `tetgen -fnnQ` on n random points; returns the output base (dir/pts.1).
inline std::string run_tetgen(int n, unsigned seed) {
  std::string dir = temp_dir();
  write_random_node(dir + "/pts.node", n, seed);
  std::string cmd = "cd '" + dir + "' && tetgen -fnnQ pts.node >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("tetgen failed in " + dir);
  return dir + "/pts.1";
}

inline tetmesh::MeshData read_mesh(const std::string& base) {
  tetmesh::MeshData m;
  tetmesh::io::read_node(base + ".node", m);
  tetmesh::io::read_ele(base + ".ele", m);
  tetmesh::io::read_face(base + ".face", m);
  tetmesh::io::read_neigh(base + ".neigh", m);
  return m;
}

// Debian tetgen's mesh of 200 random points, made once per test binary.
inline const tetmesh::MeshData& tetgen_mesh() {
  static const tetmesh::MeshData mesh = [] {
    std::string base = run_tetgen(200, 7);
    tetmesh::MeshData m = read_mesh(base);
    std::filesystem::remove_all(std::filesystem::path(base).parent_path());
    return m;
  }();
  return mesh;
}

#define REQUIRE_TETGEN()                                                   \
  do {                                                                     \
    if (!verify_test::tetgen_available()) GTEST_SKIP() << "no tetgen binary"; \
  } while (0)

inline tetverify::VerifyRequest everything() {
  tetverify::VerifyRequest req;
  req.delaunay = true;
  req.max_offenders = 1000;
  return req;
}

inline const tetverify::CheckResult& result(const std::vector<tetverify::CheckResult>& results,
                                            const std::string& name) {
  const tetverify::CheckResult* r = tetverify::find_check(results, name);
  if (!r) throw std::runtime_error("no result named " + name);
  return *r;
}

// True when some offender of `r` is of this kind with this id.
inline bool names(const tetverify::CheckResult& r, const std::string& kind, long long id) {
  for (const tetverify::Offender& o : r.offenders)
    if (o.kind == kind && o.id == id) return true;
  return false;
}

// The names of the checks that failed, for readable assertion messages.
inline std::string failed_names(const std::vector<tetverify::CheckResult>& results) {
  std::string s;
  for (const auto& r : results)
    if (!r.passed) s += r.name + " ";
  return s;
}

}  // namespace verify_test
