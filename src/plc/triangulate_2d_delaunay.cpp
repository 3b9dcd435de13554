#include "plc/triangulate_2d_delaunay.h"

#include <algorithm>
#include <string>

#include "predicates/predicates.h"
#include "tetmesh/error.h"

namespace tetmesh::plc::cdt2d {
namespace {

using predicates::incircle;
using predicates::orient2d;

std::uint32_t next_random(std::uint32_t& state) {  // xorshift32 (Marsaglia 2003)
  state ^= state << 13;
  state ^= state >> 17;
  state ^= state << 5;
  return state;
}

bool same_point(const double* a, const double* b) { return a[0] == b[0] && a[1] == b[1]; }

[[noreturn]] void throw_coincide(int a, int b) {
  throw Error(ErrorKind::Input, "vertices " + std::to_string(std::min(a, b)) + " and " +
                                    std::to_string(std::max(a, b)) + " coincide");
}

class Inserter {
 public:
  explicit Inserter(TriMesh2d& mesh)
      : mesh_(mesh), spoke_(static_cast<std::size_t>(mesh.num_vertices()) + 1, -1) {}

  // The first triangle a, b, c (ccw) and its three ghosts.
  void start(int a, int b, int c);
  void insert(int p);

 private:
  struct BoundaryEdge {
    int from, to;
    Handle outside;
  };

  bool in_conflict(int t, const double* p) const;
  Handle& spoke(int v) { return spoke_[static_cast<std::size_t>(v + 1)]; }  // ghost at 0

  TriMesh2d& mesh_;
  int start_ = kNoTriangle;  // a real triangle made by the last insertion: the next walk start
  std::uint32_t rng_ = 0x9E3779B9u;
  std::uint32_t stamp_counter_ = 0;
  std::vector<std::uint32_t> stamp_;
  std::vector<int> cavity_;
  std::vector<BoundaryEdge> boundary_;
  std::vector<int> fan_;
  std::vector<Handle> spoke_;  // per vertex (ghost first): the new edge v -> p of the fan
};

void Inserter::start(int a, int b, int c) {
  const int t = mesh_.new_triangle(a, b, c);
  const int gab = mesh_.new_triangle(b, a, kGhost);
  const int gbc = mesh_.new_triangle(c, b, kGhost);
  const int gca = mesh_.new_triangle(a, c, kGhost);
  mesh_.glue(mesh_.edge_from(t, a), 3 * gab + 2);
  mesh_.glue(mesh_.edge_from(t, b), 3 * gbc + 2);
  mesh_.glue(mesh_.edge_from(t, c), 3 * gca + 2);
  mesh_.glue(mesh_.edge_from(gab, kGhost), mesh_.edge_from(gbc, b));
  mesh_.glue(mesh_.edge_from(gbc, kGhost), mesh_.edge_from(gca, c));
  mesh_.glue(mesh_.edge_from(gca, kGhost), mesh_.edge_from(gab, a));
  start_ = t;
}

bool Inserter::in_conflict(int t, const double* p) const {
  const double* u = mesh_.point(mesh_.vertex(t, 0));
  const double* v = mesh_.point(mesh_.vertex(t, 1));
  if (!mesh_.is_ghost(t)) return incircle(u, v, mesh_.point(mesh_.vertex(t, 2)), p) > 0;
  const double side = orient2d(u, v, p);  // > 0: beyond the hull edge u -> v
  return side > 0 || (side == 0 && strictly_between(u, v, p));
}

void Inserter::insert(int p) {
  const double* pp = mesh_.point(p);
  const int found = locate_2d(mesh_, pp, start_, rng_);
  for (int k = 0; k < 3; ++k) {
    const int v = mesh_.vertex(found, k);
    if (v != kGhost && same_point(mesh_.point(v), pp)) throw_coincide(v, p);
  }

  // Grow the cavity breadth-first; `inside` and `outside` stamps remember each verdict.
  stamp_counter_ += 2;
  const std::uint32_t inside = stamp_counter_, outside = stamp_counter_ + 1;
  stamp_.resize(static_cast<std::size_t>(mesh_.num_slots()), 0);
  cavity_.assign(1, found);
  boundary_.clear();
  stamp_[found] = inside;
  for (std::size_t i = 0; i < cavity_.size(); ++i) {
    const int t = cavity_[i];
    for (int e = 0; e < 3; ++e) {
      const Handle h = 3 * t + e, across = mesh_.neighbor(h);
      const int n = triangle_of(across);
      if (stamp_[n] == inside) continue;
      if (stamp_[n] != outside) {
        if (in_conflict(n, pp)) {
          stamp_[n] = inside;
          cavity_.push_back(n);
          continue;
        }
        stamp_[n] = outside;
      }
      boundary_.push_back({mesh_.origin(h), mesh_.destination(h), across});
    }
  }

  for (const int t : cavity_) mesh_.kill(t);
  fan_.clear();
  for (const BoundaryEdge& b : boundary_) {
    const int t = mesh_.new_triangle(b.from, b.to, p);
    fan_.push_back(t);
    mesh_.glue(mesh_.edge_from(t, b.from), b.outside);
    spoke(b.to) = mesh_.edge_from(t, b.to);
    if (!mesh_.is_ghost(t)) start_ = t;
  }
  // Fan triangles (u, v, p) and (v, w, p) share the spoke v - p.
  for (std::size_t i = 0; i < boundary_.size(); ++i)
    mesh_.glue(mesh_.edge_from(fan_[i], p), spoke(boundary_[i].from));
}

}  // namespace

bool strictly_between(const double* u, const double* v, const double* p) {
  const int axis = u[0] != v[0] ? 0 : 1;
  const double lo = std::min(u[axis], v[axis]), hi = std::max(u[axis], v[axis]);
  return lo < p[axis] && p[axis] < hi;
}

int locate_2d(const TriMesh2d& mesh, const double* p, int start, std::uint32_t& rng) {
  int t = start, previous = kNoTriangle;
  while (!mesh.is_ghost(t)) {
    const int first = static_cast<int>(next_random(rng) % 3);
    int next = kNoTriangle;
    for (int k = 0; k < 3 && next == kNoTriangle; ++k) {
      const Handle h = 3 * t + (first + k) % 3;
      const int n = triangle_of(mesh.neighbor(h));
      if (n == previous) continue;  // p is on our side of the edge we came through
      if (orient2d(mesh.point(mesh.origin(h)), mesh.point(mesh.destination(h)), p) < 0) next = n;
    }
    if (next == kNoTriangle) return t;
    previous = t;
    t = next;
  }
  return t;
}

bool build_delaunay_2d(TriMesh2d& mesh, const std::vector<std::uint32_t>& order) {
  if (order.size() < 3) return false;
  const int a = static_cast<int>(order[0]), b = static_cast<int>(order[1]);
  if (same_point(mesh.point(a), mesh.point(b))) throw_coincide(a, b);
  std::size_t third = 2;
  double turn = 0;
  for (; third < order.size(); ++third) {
    turn = orient2d(mesh.point(a), mesh.point(b), mesh.point(static_cast<int>(order[third])));
    if (turn != 0) break;
  }
  if (third == order.size()) return false;
  const int c = static_cast<int>(order[third]);

  Inserter inserter(mesh);
  if (turn > 0) {
    inserter.start(a, b, c);
  } else {
    inserter.start(b, a, c);
  }
  for (std::size_t i = 2; i < order.size(); ++i)
    if (i != third) inserter.insert(static_cast<int>(order[i]));
  return true;
}

}  // namespace tetmesh::plc::cdt2d
