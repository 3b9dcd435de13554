#include "plc/triangulate_2d_constraints.h"

#include <algorithm>
#include <string>

#include "predicates/predicates.h"
#include "tetmesh/error.h"

namespace tetmesh::plc::cdt2d {
namespace {

using predicates::incircle;
using predicates::orient2d;

std::uint64_t edge_key(int from, int to) {
  return static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 32 |
         static_cast<std::uint32_t>(to);
}

// x lies on the ray from a through b, given that a, x, b are collinear and a != x, a != b
// (exact: compares coordinates along an axis on which a and b differ).
bool same_direction(const double* a, const double* x, const double* b) {
  const int axis = a[0] != b[0] ? 0 : 1;
  return (x[axis] > a[axis]) == (b[axis] > a[axis]);
}

[[noreturn]] void throw_internal(const std::string& what) {
  throw Error(ErrorKind::Internal, "triangulate_2d: " + what);
}

}  // namespace

void ConstraintInserter::insert(int edge) {
  int a = edges_[2 * edge];
  const int b = edges_[2 * edge + 1];
  while (a != b) {
    Handle crossed = -1;
    const int along = step_from(a, b, edge, crossed);
    if (along >= 0) {
      a = along;
      continue;
    }
    const int end = walk(a, b, edge, crossed);
    retriangulate(a, end, edge);
    a = end;
  }
}

int ConstraintInserter::step_from(int a, int b, int edge, Handle& crossed) {
  const double* pa = mesh_.point(a);
  const double* pb = mesh_.point(b);
  const int first = mesh_.incident(a);
  int t = first;
  do {
    const Handle from_a = mesh_.edge_from(t, a);
    const int x = mesh_.destination(from_a);
    if (x != kGhost) {
      const double turn_x = orient2d(pa, mesh_.point(x), pb);
      if (x == b || (turn_x == 0 && same_direction(pa, mesh_.point(x), pb))) {
        if (mesh_.constraint(from_a) == kNoConstraint) mesh_.set_constraint(from_a, edge);
        return x;
      }
      const int y = mesh_.vertex(t, edge_of(from_a));
      // b strictly inside the wedge x-a-y: a-b leaves t through x -> y, the edge opposite a.
      if (!mesh_.is_ghost(t) && turn_x > 0 && orient2d(pa, mesh_.point(y), pb) < 0) {
        crossed = 3 * t + next3(edge_of(from_a));
        return -1;
      }
    }
    t = triangle_of(mesh_.neighbor(from_a));
  } while (t != first);
  throw_internal("no triangle around vertex " + std::to_string(a) + " faces vertex " +
                 std::to_string(b));
}

int ConstraintInserter::walk(int a, int b, int edge, Handle crossed) {
  const double* pa = mesh_.point(a);
  const double* pb = mesh_.point(b);
  crossed_.assign(1, triangle_of(crossed));
  // The crossed edge h always runs from its end right of a-b to its end left of it, and n, the
  // triangle across, holds it as left -> right; x is the right end.
  int x = mesh_.origin(crossed);
  right_.assign(1, x);
  left_.assign(1, mesh_.destination(crossed));
  Handle h = crossed;
  for (;;) {
    if (mesh_.constraint(h) != kNoConstraint) throw_crossing(edge, h);
    const Handle across = mesh_.neighbor(h);
    const int n = triangle_of(across);
    if (mesh_.is_ghost(n)) throw_internal("constraint walk left the convex hull");
    crossed_.push_back(n);
    const int w = mesh_.vertex(n, edge_of(across));
    if (w == b) return b;
    const double side = orient2d(pa, pb, mesh_.point(w));
    if (side == 0) return w;  // w lies inside a-b: this piece ends there
    if (side > 0) {
      left_.push_back(w);
      h = mesh_.edge_from(n, x);  // x -> w
    } else {
      right_.push_back(w);
      h = mesh_.edge_from(n, w);  // w -> the left end
      x = w;
    }
  }
}

void ConstraintInserter::retriangulate(int a, int e, int edge) {
  ++stamp_counter_;
  stamp_.resize(static_cast<std::size_t>(mesh_.num_slots()), 0);
  for (const int t : crossed_) stamp_[t] = stamp_counter_;
  boundary_.clear();
  for (const int t : crossed_) {
    for (int i = 0; i < 3; ++i) {
      const Handle h = 3 * t + i, across = mesh_.neighbor(h);
      if (stamp_[triangle_of(across)] == stamp_counter_) continue;
      boundary_[edge_key(mesh_.origin(h), mesh_.destination(h))] = {across, mesh_.constraint(h)};
    }
  }
  for (const int t : crossed_) mesh_.kill(t);

  new_triangles_.clear();
  triangulate_chain(a, e, left_);
  const int first_left = new_triangles_.front();  // (a, e, c): holds a -> e
  std::reverse(right_.begin(), right_.end());     // left of e -> a, from e to a
  triangulate_chain(e, a, right_);

  pending_.clear();
  for (const int t : new_triangles_) {
    for (int i = 0; i < 3; ++i) {
      const Handle h = 3 * t + i;
      const int u = mesh_.origin(h), v = mesh_.destination(h);
      const auto rim = boundary_.find(edge_key(u, v));
      if (rim != boundary_.end()) {
        mesh_.glue(h, rim->second.handle);
        mesh_.set_constraint_one_side(h, rim->second.constraint);
        continue;
      }
      const auto twin = pending_.find(edge_key(v, u));
      if (twin != pending_.end()) {
        mesh_.glue(h, twin->second);
        pending_.erase(twin);
      } else {
        pending_.emplace(edge_key(u, v), h);
      }
    }
  }
  if (!pending_.empty()) throw_internal("segment cavity left an edge unglued");
  mesh_.set_constraint(mesh_.edge_from(first_left, a), edge);
}

void ConstraintInserter::triangulate_chain(int u, int v, const std::vector<int>& chain) {
  ranges_.assign(1, {u, v, 0, chain.size()});
  while (!ranges_.empty()) {
    const Range r = ranges_.back();
    ranges_.pop_back();
    if (r.begin == r.end) continue;
    const double* pu = mesh_.point(r.u);
    const double* pv = mesh_.point(r.v);
    // The circles through u, v and a chain vertex (all on one side) are nested on that side,
    // so one pass finds a vertex whose circle holds no other; ties (cocircular) keep the first.
    std::size_t best = r.begin;
    for (std::size_t i = r.begin + 1; i < r.end; ++i)
      if (incircle(pu, pv, mesh_.point(chain[best]), mesh_.point(chain[i])) > 0) best = i;
    const int c = chain[best];
    if (orient2d(pu, pv, mesh_.point(c)) <= 0)
      throw_internal("pseudo-polygon vertex " + std::to_string(c) + " is not left of its base");
    new_triangles_.push_back(mesh_.new_triangle(r.u, r.v, c));
    ranges_.push_back({r.u, c, r.begin, best});
    ranges_.push_back({c, r.v, best + 1, r.end});
  }
}

void ConstraintInserter::throw_crossing(int edge, Handle crossed) const {
  const int other = mesh_.constraint(crossed);
  throw Error(ErrorKind::Infeasible, "constraint edges " + std::to_string(edges_[2 * edge]) + "-" +
                                         std::to_string(edges_[2 * edge + 1]) + " and " +
                                         std::to_string(edges_[2 * other]) + "-" +
                                         std::to_string(edges_[2 * other + 1]) + " cross");
}

}  // namespace tetmesh::plc::cdt2d
