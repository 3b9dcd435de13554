// cdt::EarPeeler (fill_polyhedron.h) keeps its tables between peels and skips ears and corners
// whose last reason to fail still holds; it must peel exactly what peel_ear() does when run
// again from scratch on what is left, and its cone must be fill_by_corner_cone()'s. Polyhedra:
// the flat pocket of anchor.off (flat_pocket_test.cpp) and box surfaces with grid sides, plain
// (coplanar faces everywhere: many equal angles, no corner cone) and dented inwards.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "cdt/cdt_mesh.h"
#include "cdt/fill_polyhedron.h"
#include "flat_pocket_data.h"

namespace tetmesh::test {
namespace {

using cdt::FillTet;
using cdt::FillTri;

struct Polyhedron {
  std::vector<double> points;
  std::vector<FillTri> faces;  // facing inwards
};

// The cube [0,1]^3 with an n x n grid of squares on each side, two triangles each; points off
// the cube's edges moved inwards by up to `dent` (a small deterministic pseudo-random amount).
Polyhedron grid_box(int n, double dent, std::uint32_t seed) {
  Polyhedron p;
  std::vector<std::array<double, 3>> xyz;
  auto id_of = [&](const std::array<double, 3>& q) {
    for (std::size_t i = 0; i < xyz.size(); ++i)
      if (xyz[i] == q) return static_cast<int>(i);
    xyz.push_back(q);
    return static_cast<int>(xyz.size() - 1);
  };
  std::vector<std::array<int, 3>> tris;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          int corner[2][2];
          for (int di = 0; di < 2; ++di)
            for (int dj = 0; dj < 2; ++dj) {
              std::array<double, 3> q{};
              q[static_cast<std::size_t>(axis)] = side;
              q[static_cast<std::size_t>((axis + 1) % 3)] = static_cast<double>(i + di) / n;
              q[static_cast<std::size_t>((axis + 2) % 3)] = static_cast<double>(j + dj) / n;
              corner[di][dj] = id_of(q);
            }
          tris.push_back({corner[0][0], corner[1][0], corner[1][1]});
          tris.push_back({corner[0][0], corner[1][1], corner[0][1]});
        }
  for (const auto& q : xyz) p.points.insert(p.points.end(), q.begin(), q.end());
  // Inwards: positive with the cube's centre as apex (before the dents, which are small).
  const double centre[3] = {0.5, 0.5, 0.5};
  for (auto t : tris) {
    const double* a = &p.points[3 * static_cast<std::size_t>(t[0])];
    const double* b = &p.points[3 * static_cast<std::size_t>(t[1])];
    const double* c = &p.points[3 * static_cast<std::size_t>(t[2])];
    if (delaunay::positive_orient(a, b, c, centre) < 0) std::swap(t[0], t[1]);
    p.faces.push_back({t[0], t[1], t[2]});
  }
  std::uint32_t state = seed;
  for (std::size_t v = 0; v < xyz.size(); ++v) {
    int on_sides = 0, axis = 0;
    for (int k = 0; k < 3; ++k)
      if (xyz[v][static_cast<std::size_t>(k)] == 0 || xyz[v][static_cast<std::size_t>(k)] == 1) {
        ++on_sides;
        axis = k;
      }
    state = state * 1664525u + 1013904223u;
    if (on_sides != 1 || dent == 0) continue;
    const double amount = dent * static_cast<double>(state >> 8) / static_cast<double>(1u << 24);
    double& x = p.points[3 * v + static_cast<std::size_t>(axis)];
    x += x == 0 ? amount : -amount;
  }
  return p;
}

Polyhedron flat_pocket() {
  Polyhedron p;
  for (const auto& q : kFlatPocketPoints) p.points.insert(p.points.end(), q, q + 3);
  for (const auto& f : kFlatPocketFaces) p.faces.push_back({f[0], f[1], f[2]});
  return p;
}

// Peels up to max_ears ears both ways, comparing every ear, what is left and the cone after each;
// returns how many were peeled.
int peel_both_ways(const Polyhedron& p, int max_ears) {
  const cdt::CdtMesh mesh(p.points);
  std::vector<FillTri> faces = p.faces;
  cdt::EarPeeler peeler(mesh, faces);
  int peeled = 0;
  for (; peeled < max_ears; ++peeled) {
    std::vector<FillTet> fresh, kept;
    const bool by_fresh = cdt::peel_ear(mesh, faces, fresh);
    const bool by_kept = peeler.peel(kept);
    EXPECT_EQ(by_fresh, by_kept) << "ear " << peeled;
    if (!by_fresh || !by_kept) break;
    EXPECT_EQ(fresh, kept) << "ear " << peeled;
    EXPECT_EQ(faces, peeler.faces()) << "ear " << peeled;
    EXPECT_EQ(faces.empty(), peeler.empty());
    std::vector<FillTet> cone_fresh, cone_kept;
    EXPECT_EQ(cdt::fill_by_corner_cone(mesh, faces, cone_fresh), peeler.cone(cone_kept)) << "ear " << peeled;
    EXPECT_EQ(cone_fresh, cone_kept) << "ear " << peeled;
    if (faces.empty()) break;
  }
  return peeled;
}

TEST(EarPeeler, PeelsWhatPeelEarPeelsFromScratch) {
  int total = 0;
  total += peel_both_ways(flat_pocket(), 64);
  for (int n : {1, 2, 3})
    for (double dent : {0.0, 0.05, 0.2})
      for (std::uint32_t seed : {1u, 2u}) total += peel_both_ways(grid_box(n, dent, seed), 80);
  // Enough ears that the kept tables and the skipped ears are exercised.
  EXPECT_GE(total, 200);
}

}  // namespace
}  // namespace tetmesh::test
