// plc_domain() on CGAL: radial order around edges with Epick's exact predicates, ray parity
// with Exact_predicates_exact_constructions_kernel (the test points are triangle centroids).
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "plc_domain.h"

namespace tetverify::exact {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using P3 = Epick::Point_3;
using E3 = Epeck::Point_3;

struct UnionFind {
  std::vector<int> up;
  explicit UnionFind(std::size_t n) : up(n) { std::iota(up.begin(), up.end(), 0); }
  int find(int x) {
    while (up[x] != x) x = up[x] = up[up[x]];
    return x;
  }
  void join(int a, int b) { up[find(a)] = find(b); }
};

struct Soup {
  const std::vector<double>& xyz;
  std::vector<std::array<int, 3>> tri;
  P3 p(int i) const { return P3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]); }
  E3 e(int i) const { return E3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]); }
  E3 centroid(int t) const {
    E3 a = e(tri[t][0]), b = e(tri[t][1]), c = e(tri[t][2]);
    return E3((a.x() + b.x() + c.x()) / 3, (a.y() + b.y() + c.y()) / 3,
              (a.z() + b.z() + c.z()) / 3);
  }
};

// Which part of the turn around edge p->q, measured from reference apex r0, apex r is at:
// 0 on r0's half-plane, 1 in (0, pi), 2 on the opposite half-plane, 3 in (pi, 2 pi).
int half(const P3& p, const P3& q, const P3& r0, const P3& r) {
  CGAL::Orientation o = CGAL::orientation(p, q, r0, r);
  if (o == CGAL::POSITIVE) return 1;
  if (o == CGAL::NEGATIVE) return 3;
  return CGAL::coplanar_orientation(p, q, r0, r) == CGAL::POSITIVE ? 0 : 2;
}

// Whether (p, q, r) is the triangle's listing up to rotation (an even permutation).
bool even(const std::array<int, 3>& t, int p, int q) {
  for (int k = 0; k < 3; ++k)
    if (t[k] == p && t[(k + 1) % 3] == q) return true;
  return false;
}

// Exact ray parity: +1 x strictly inside the closed surface made of these triangles, 0 on
// one of them, -1 outside. Rays that graze an edge or vertex are retried in other directions.
// `reach` (exact: for coordinates near the end of the double range it is past it) takes the
// ray's far end out of the surface's bounding box.
int side_of_shell(const Soup& s, const std::vector<int>& tris, const E3& x, const Epeck::FT& reach) {
  std::uint32_t seed = 12345;
  auto next = [&]() {
    seed = seed * 1664525u + 1013904223u;
    return static_cast<double>(seed >> 8) / (1u << 24) - 0.5;
  };
  for (int attempt = 0; attempt < 64; ++attempt) {
    double dx = next(), dy = next(), dz = next();
    double n = std::max({std::fabs(dx), std::fabs(dy), std::fabs(dz)});
    if (n == 0) continue;
    E3 y(x.x() + Epeck::FT(dx / n) * reach, x.y() + Epeck::FT(dy / n) * reach,
         x.z() + Epeck::FT(dz / n) * reach);
    bool degenerate = false;
    int crossings = 0;
    for (int t : tris) {
      E3 a = s.e(s.tri[t][0]), b = s.e(s.tri[t][1]), c = s.e(s.tri[t][2]);
      CGAL::Orientation ox = CGAL::orientation(a, b, c, x), oy = CGAL::orientation(a, b, c, y);
      if (ox == CGAL::COPLANAR) {
        if (Epeck::Triangle_3(a, b, c).has_on(x)) return 0;
        continue;  // the segment meets the plane only at x, outside the triangle
      }
      if (oy == CGAL::COPLANAR) {
        degenerate = true;
        break;
      }
      if (ox == oy) continue;
      CGAL::Orientation s1 = CGAL::orientation(x, y, a, b), s2 = CGAL::orientation(x, y, b, c),
                        s3 = CGAL::orientation(x, y, c, a);
      bool pos = s1 != CGAL::NEGATIVE && s2 != CGAL::NEGATIVE && s3 != CGAL::NEGATIVE;
      bool neg = s1 != CGAL::POSITIVE && s2 != CGAL::POSITIVE && s3 != CGAL::POSITIVE;
      if (!pos && !neg) continue;  // misses the triangle
      if (s1 == CGAL::ZERO || s2 == CGAL::ZERO || s3 == CGAL::ZERO) {
        degenerate = true;  // through an edge or vertex
        break;
      }
      ++crossings;
    }
    if (!degenerate) return crossings % 2 ? 1 : -1;
  }
  return 0;  // no clean ray found: treat as on the boundary (the caller ignores the point)
}

}  // namespace

PlcDomain plc_domain(const std::vector<double>& xyz,
                     const std::vector<std::array<int, 3>>& triangles,
                     const std::vector<double>& holes) {
  PlcDomain out;
  const int np = static_cast<int>(xyz.size() / 3);
  // Points with equal coordinates get one id.
  std::vector<int> order(np), canon(np);
  std::iota(order.begin(), order.end(), 0);
  auto less = [&](int a, int b) {
    return std::lexicographical_compare(&xyz[3 * a], &xyz[3 * a] + 3, &xyz[3 * b], &xyz[3 * b] + 3);
  };
  std::sort(order.begin(), order.end(), less);
  for (int k = 0; k < np; ++k)
    canon[order[k]] = (k > 0 && !less(order[k - 1], order[k])) ? canon[order[k - 1]] : order[k];

  Soup s{xyz, {}};
  std::vector<std::array<int, 3>> keys;
  std::vector<int> source;  // input index of each candidate
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const auto& t = triangles[i];
    std::array<int, 3> c{canon[t[0]], canon[t[1]], canon[t[2]]};
    if (CGAL::collinear(s.p(c[0]), s.p(c[1]), s.p(c[2]))) continue;
    std::array<int, 3> key = c;
    std::sort(key.begin(), key.end());
    keys.push_back(key);
    s.tri.push_back(c);
    source.push_back(static_cast<int>(i));
  }
  std::vector<int> kept_of(triangles.size(), -1);  // input triangle -> kept triangle
  {  // drop repeated triangles (a facet listed twice)
    std::vector<int> idx(s.tri.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return keys[a] < keys[b]; });
    std::vector<std::array<int, 3>> kept;
    for (std::size_t k = 0; k < idx.size(); ++k) {
      if (k == 0 || keys[idx[k]] != keys[idx[k - 1]]) kept.push_back(s.tri[idx[k]]);
      kept_of[source[idx[k]]] = static_cast<int>(kept.size()) - 1;
    }
    s.tri = std::move(kept);
  }
  const int nt = static_cast<int>(s.tri.size());
  if (nt == 0) {
    out.problem = "the facets have no triangles";
    return out;
  }

  // Radial gluing around every edge.
  std::vector<std::array<int, 3>> edges;  // (low, high, triangle)
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      int a = s.tri[t][k], b = s.tri[t][(k + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), t});
    }
  std::sort(edges.begin(), edges.end());
  std::vector<char> used(np, 0);
  for (const auto& t : s.tri)
    for (int v : t) used[v] = 1;
  UnionFind sides(2 * static_cast<std::size_t>(nt));  // 2t: the side n_t points to; 2t+1 the other
  for (std::size_t lo = 0; lo < edges.size();) {
    std::size_t hi = lo;
    while (hi < edges.size() && edges[hi][0] == edges[lo][0] && edges[hi][1] == edges[lo][1]) ++hi;
    const int p = edges[lo][0], q = edges[lo][1];
    auto apex = [&](int t) {
      for (int v : s.tri[t])
        if (v != p && v != q) return v;
      return -1;
    };
    std::vector<int> fan;
    for (std::size_t k = lo; k < hi; ++k) fan.push_back(edges[k][2]);
    const P3 pp = s.p(p), pq = s.p(q), r0 = s.p(apex(fan[0]));
    if (fan.size() == 1) {
      // A free edge: a dangling facet's border, or a T-junction (another facet's vertex inside
      // the edge), where the gluing would be wrong.
      for (int v = 0; v < np; ++v)
        if (used[v] && CGAL::collinear(pp, s.p(v), pq) &&
            CGAL::collinear_are_strictly_ordered_along_line(pp, s.p(v), pq)) {
          out.problem = "facets do not meet edge to edge: point " + std::to_string(v) +
                        " lies inside the edge (" + std::to_string(p) + ", " +
                        std::to_string(q) + ") of another facet";
          return out;
        }
    }
    std::vector<std::pair<int, int>> keyed;  // (half, triangle)
    for (int t : fan) keyed.push_back({half(pp, pq, r0, s.p(apex(t))), t});
    std::sort(keyed.begin(), keyed.end(), [&](const auto& a, const auto& b) {
      if (a.first != b.first) return a.first < b.first;
      if (a.first % 2 == 0) return a.second < b.second;  // overlapping triangles: no order
      return CGAL::orientation(pp, pq, s.p(apex(a.second)), s.p(apex(b.second))) ==
             CGAL::POSITIVE;
    });
    for (std::size_t k = 0; k < fan.size(); ++k) fan[k] = keyed[k].second;
    for (std::size_t k = 0; k < fan.size(); ++k) {
      int t = fan[k], u = fan[(k + 1) % fan.size()];
      // The wedge from t to u (counter-clockwise seen from q) is faced by t's side along
      // (q - p) x (apex - p) and by u's side against it.
      int side_t = 2 * t + (even(s.tri[t], p, q) ? 0 : 1);
      int side_u = 2 * u + (even(s.tri[u], p, q) ? 1 : 0);
      sides.join(side_t, side_u);
    }
    lo = hi;
  }

  // Shells and their signed volumes (cone sums oriented out of their cells).
  std::vector<int> shell_of(2 * nt, -1), root_shell(2 * nt, -1);
  std::vector<std::vector<int>> shell_sides;
  for (int x = 0; x < 2 * nt; ++x) {
    int r = sides.find(x);
    if (root_shell[r] < 0) {
      root_shell[r] = static_cast<int>(shell_sides.size());
      shell_sides.emplace_back();
    }
    shell_of[x] = root_shell[r];
    shell_sides[root_shell[r]].push_back(x);
  }
  const int ns = static_cast<int>(shell_sides.size());
  out.shells = ns;
  std::vector<std::vector<WeightedTriangle>> oriented(ns);
  std::vector<std::vector<int>> shell_tris(ns);
  for (int sh = 0; sh < ns; ++sh)
    for (int x : shell_sides[sh]) {
      int t = x / 2;
      WeightedTriangle w;
      for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i) w.xyz[3 * k + i] = xyz[3 * s.tri[t][k] + i];
      w.weight = (x % 2 == 0) ? -1 : 1;  // the cell lies along n_t: the outward normal is -n_t
      oriented[sh].push_back(w);
      shell_tris[sh].push_back(t);
    }
  std::vector<int> sign(ns);
  double ignored_a, ignored_b;
  for (int sh = 0; sh < ns; ++sh) sign[sh] = compare_cone_volumes(oriented[sh], {}, &ignored_a, &ignored_b);

  // Exact: in doubles the box's extent overflows for coordinates past half the double range.
  Epeck::FT reach = 1;
  for (int i = 0; i < 3; ++i) {
    double lo = xyz[i], hi = xyz[i];
    for (int v = 0; v < np; ++v) lo = std::min(lo, xyz[3 * v + i]), hi = std::max(hi, xyz[3 * v + i]);
    reach += Epeck::FT(hi) - Epeck::FT(lo);
  }
  reach *= 4;
  // The innermost positive shell strictly containing x, or -1 (the unbounded cell).
  auto innermost = [&](const E3& x, int skip) {
    int best = -1;
    for (int sh = 0; sh < ns; ++sh) {
      if (sign[sh] <= 0 || sh == skip || side_of_shell(s, shell_tris[sh], x, reach) <= 0) continue;
      if (best < 0 || compare_cone_volumes(oriented[sh], oriented[best], &ignored_a, &ignored_b) < 0)
        best = sh;
    }
    return best;
  };
  std::vector<int> cell(ns, -1);  // the positive shell whose cell each shell bounds
  for (int sh = 0; sh < ns; ++sh) {
    if (sign[sh] > 0) {
      cell[sh] = sh;
      ++out.bounded_cells;
    } else {
      cell[sh] = innermost(s.centroid(shell_tris[sh][0]), sh);
    }
  }
  std::vector<char> hole_cell(ns, 0);
  for (std::size_t h = 0; h + 2 < holes.size(); h += 3) {
    int c = innermost(E3(holes[h], holes[h + 1], holes[h + 2]), -1);
    if (c >= 0 && !hole_cell[c]) {
      hole_cell[c] = 1;
      ++out.hole_cells;
    }
  }
  std::vector<char> domain_shell(ns, 0);
  for (int sh = 0; sh < ns; ++sh)
    if (cell[sh] >= 0 && !hole_cell[cell[sh]]) {
      domain_shell[sh] = 1;
      out.boundary.insert(out.boundary.end(), oriented[sh].begin(), oriented[sh].end());
    }
  out.borders_domain.assign(triangles.size(), 0);
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    int t = kept_of[i];
    if (t >= 0) out.borders_domain[i] = domain_shell[shell_of[2 * t]] || domain_shell[shell_of[2 * t + 1]];
  }
  return out;
}

}  // namespace tetverify::exact
