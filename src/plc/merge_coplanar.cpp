#include "plc/merge_coplanar.h"

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <utility>

#include "plc/facet_triangles.h"
#include "plc/plc_segments.h"
#include "plc/projection.h"
#include "plc/triangulate_2d.h"
#include "predicates/predicates.h"

namespace tetmesh::plc {
namespace {

bool mergeable(const PlcFacet& f) {
  return f.polygons.size() == 1 && f.polygons[0].size() >= 3 && f.holes.empty();
}

// +1 when the facet's interior is left of the directed edge a->b in the projection along
// `axis`, -1 when right, 0 when the polygon does not have the edge.
int interior_side(const Plc& plc, const PlcFacet& f, int a, int b, int axis) {
  const std::vector<int>& poly = f.polygons[0];
  const std::size_t n = poly.size();
  int direction = 0;
  for (std::size_t i = 0; i < n && direction == 0; ++i) {
    if (poly[i] == a && poly[(i + 1) % n] == b) direction = 1;
    if (poly[i] == b && poly[(i + 1) % n] == a) direction = -1;
  }
  if (direction == 0) return 0;
  // The polygon's orientation in the projection, exactly: the turn at its lowest corner
  // (smallest projected coordinates), which is always convex.
  std::size_t lowest = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const Point2 p = drop_axis(plc.point(poly[i]), axis);
    const Point2 q = drop_axis(plc.point(poly[lowest]), axis);
    if (p[0] < q[0] || (p[0] == q[0] && p[1] < q[1])) lowest = i;
  }
  const double turn = orient2d_dropped(plc.point(poly[(lowest + n - 1) % n]),
                                       plc.point(poly[lowest]), plc.point(poly[(lowest + 1) % n]),
                                       axis);
  if (turn == 0) return 0;  // a collinear lowest corner: do not guess
  return (turn > 0 ? 1 : -1) * direction;
}

bool on_plane(const Plc& plc, const PlcFacet& of, const PlcFacet& other) {
  const double* a = plc.point(of.plane[0]);
  const double* b = plc.point(of.plane[1]);
  const double* c = plc.point(of.plane[2]);
  for (int v : other.polygons[0])
    if (predicates::orient3d(a, b, c, plc.point(v)) != 0) return false;
  return true;
}

// Exact winding-number test of point c against a polygon, in the projection along `axis`.
bool inside_polygon(const Plc& plc, const std::vector<int>& poly, const Point2& c, int axis) {
  int winding = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Point2 p = drop_axis(plc.point(poly[i]), axis);
    const Point2 q = drop_axis(plc.point(poly[(i + 1) % poly.size()]), axis);
    if (p[1] <= c[1]) {
      if (q[1] > c[1] && predicates::orient2d(p.data(), q.data(), c.data()) > 0) ++winding;
    } else if (q[1] <= c[1] && predicates::orient2d(p.data(), q.data(), c.data()) < 0) {
      --winding;
    }
  }
  return winding != 0;
}

// A merged facet is given by its kept edges, and the 2D triangulation fills everything those
// edges enclose, so a part they enclose that no member covered (an opening, like the mouth of a
// slit in a face) needs a facet hole point. Triangulates once, finds the triangles outside
// every member polygon, and puts one hole point in each connected group of them.
void add_opening_holes(const Plc& plc, const std::vector<const PlcFacet*>& members,
                       PlcFacet& merged) {
  const int axis = merged.drop_axis;
  const FacetGraph g = facet_graph(plc, merged);  // merged has only its kept edges and points
  const std::vector<int>& verts = g.verts;
  const Graph2d& graph = g.graph;
  std::vector<std::pair<int, int>> constraint;
  for (std::size_t e = 0; e + 1 < graph.edges.size(); e += 2)
    constraint.emplace_back(std::min(graph.edges[e], graph.edges[e + 1]),
                            std::max(graph.edges[e], graph.edges[e + 1]));
  std::sort(constraint.begin(), constraint.end());
  const std::vector<int> tris = triangulate_2d(graph);
  const std::size_t nt = tris.size() / 3;
  // Each member's box in the projection: a point outside it is outside the member (winding
  // number 0), so most members are passed over without their winding test.
  std::vector<std::array<double, 4>> member_box;  // lo x, lo y, hi x, hi y
  member_box.reserve(members.size());
  for (const PlcFacet* m : members) {
    std::array<double, 4> box{};
    bool first = true;
    for (int v : m->polygons[0]) {
      const Point2 q = drop_axis(plc.point(v), axis);
      if (first) box = {q[0], q[1], q[0], q[1]};
      first = false;
      box = {std::min(box[0], q[0]), std::min(box[1], q[1]), std::max(box[2], q[0]),
             std::max(box[3], q[1])};
    }
    member_box.push_back(box);
  }
  std::vector<char> outside(nt, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    // A sample point strictly inside the triangle (checked exactly: a rounded centroid of a
    // sliver can fall outside it); a triangle with none is taken as covered, which can only
    // keep a member whole, never open a false hole.
    const double* p[3];
    for (int k = 0; k < 3; ++k) p[k] = &graph.xy[2 * static_cast<std::size_t>(tris[3 * t + k])];
    const double weights[4][3] = {{1.0 / 3, 1.0 / 3, 1.0 / 3}, {0.5, 0.25, 0.25},
                                  {0.25, 0.5, 0.25}, {0.25, 0.25, 0.5}};
    bool sampled = false;
    Point2 c{0, 0};
    for (const auto& w : weights) {
      c = {w[0] * p[0][0] + w[1] * p[1][0] + w[2] * p[2][0],
           w[0] * p[0][1] + w[1] * p[1][1] + w[2] * p[2][1]};
      if (predicates::orient2d(p[0], p[1], c.data()) > 0 &&
          predicates::orient2d(p[1], p[2], c.data()) > 0 &&
          predicates::orient2d(p[2], p[0], c.data()) > 0) {
        sampled = true;
        break;
      }
    }
    bool covered = !sampled;
    for (std::size_t i = 0; i < members.size() && !covered; ++i) {
      const std::array<double, 4>& box = member_box[i];
      if (c[0] < box[0] || c[1] < box[1] || c[0] > box[2] || c[1] > box[3]) continue;
      covered = inside_polygon(plc, members[i]->polygons[0], c, axis);
    }
    outside[t] = covered ? 0 : 1;
  }
  // Group outside triangles across non-constraint edges; one hole point per group.
  std::map<std::pair<int, int>, std::vector<std::size_t>> by_edge;
  for (std::size_t t = 0; t < nt; ++t)
    if (outside[t])
      for (int k = 0; k < 3; ++k) {
        const int a = tris[3 * t + k], b = tris[3 * t + (k + 1) % 3];
        by_edge[{std::min(a, b), std::max(a, b)}].push_back(t);
      }
  std::vector<char> seen(nt, 0);
  for (std::size_t t0 = 0; t0 < nt; ++t0) {
    if (!outside[t0] || seen[t0]) continue;
    std::vector<std::size_t> stack{t0};
    seen[t0] = 1;
    bool placed = false;
    while (!stack.empty()) {
      const std::size_t t = stack.back();
      stack.pop_back();
      if (!placed) {
        // The centroid, if it lies strictly inside its triangle (exact check), is the hole.
        const double* p[3];
        for (int k = 0; k < 3; ++k) p[k] = &graph.xy[2 * static_cast<std::size_t>(tris[3 * t + k])];
        const double c[2] = {(p[0][0] + p[1][0] + p[2][0]) / 3, (p[0][1] + p[1][1] + p[2][1]) / 3};
        if (predicates::orient2d(p[0], p[1], c) > 0 && predicates::orient2d(p[1], p[2], c) > 0 &&
            predicates::orient2d(p[2], p[0], c) > 0) {
          double hole[3];
          hole[axis] = plc.point(verts[0])[axis];  // any value: only the projection is used
          hole[(axis + 1) % 3] = c[0];
          hole[(axis + 2) % 3] = c[1];
          merged.holes.insert(merged.holes.end(), hole, hole + 3);
          placed = true;
        }
      }
      for (int k = 0; k < 3; ++k) {
        const int a = tris[3 * t + k], b = tris[3 * t + (k + 1) % 3];
        const std::pair<int, int> e{std::min(a, b), std::max(a, b)};
        if (std::binary_search(constraint.begin(), constraint.end(), e)) continue;
        for (std::size_t u : by_edge[e])
          if (!seen[u]) {
            seen[u] = 1;
            stack.push_back(u);
          }
      }
    }
  }
}

int find(std::vector<int>& parent, int x) {
  while (parent[static_cast<std::size_t>(x)] != x) {
    parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    x = parent[static_cast<std::size_t>(x)];
  }
  return x;
}

}  // namespace

std::size_t merge_coplanar_facets(Plc& plc) {
  const std::size_t nf = plc.facets.size();
  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> kept_edge(plc.segments.size(), 1);
  for (std::size_t s = 0; s < plc.segments.size(); ++s) {
    const Segment& seg = plc.segments[s];
    if (seg.facets.size() != 2) continue;
    const PlcFacet& fa = plc.facets[static_cast<std::size_t>(seg.facets[0])];
    const PlcFacet& fb = plc.facets[static_cast<std::size_t>(seg.facets[1])];
    if (!mergeable(fa) || !mergeable(fb) || fa.marker != fb.marker) continue;
    if (!on_plane(plc, fa, fb)) continue;
    const int sa = interior_side(plc, fa, seg.a, seg.b, fa.drop_axis);
    const int sb = interior_side(plc, fb, seg.a, seg.b, fa.drop_axis);
    if (sa == 0 || sb == 0 || sa == sb) continue;
    kept_edge[s] = 0;
    const int ra = find(parent, seg.facets[0]), rb = find(parent, seg.facets[1]);
    if (ra != rb) parent[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
  }

  std::map<int, std::vector<int>> groups;
  for (std::size_t f = 0; f < nf; ++f) groups[find(parent, static_cast<int>(f))].push_back(static_cast<int>(f));
  std::size_t merged_away = 0;
  std::vector<PlcFacet> out;
  out.reserve(groups.size());
  for (auto& g : groups) {
    const std::vector<int>& members = g.second;
    if (members.size() == 1) {
      out.push_back(std::move(plc.facets[static_cast<std::size_t>(members[0])]));
      continue;
    }
    merged_away += members.size() - 1;
    PlcFacet merged;
    const PlcFacet& first = plc.facets[static_cast<std::size_t>(members[0])];
    merged.marker = first.marker;
    merged.input_facet = first.input_facet;
    merged.plane = first.plane;
    merged.drop_axis = first.drop_axis;
    std::vector<int> corners;
    std::vector<std::pair<int, int>> edges;
    for (int m : members) {
      const std::vector<int>& poly = plc.facets[static_cast<std::size_t>(m)].polygons[0];
      for (std::size_t i = 0; i < poly.size(); ++i) {
        int a = poly[i], b = poly[(i + 1) % poly.size()];
        corners.push_back(a);
        if (a > b) std::swap(a, b);
        edges.emplace_back(a, b);
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<int> on_edges;
    for (const auto& e : edges) {
      const auto it = std::lower_bound(
          plc.segments.begin(), plc.segments.end(), e,
          [](const Segment& s, const std::pair<int, int>& k) {
            return std::make_pair(s.a, s.b) < k;
          });
      const std::size_t s = static_cast<std::size_t>(it - plc.segments.begin());
      if (it == plc.segments.end() || it->a != e.first || it->b != e.second || kept_edge[s]) {
        merged.polygons.push_back({e.first, e.second});
        on_edges.push_back(e.first);
        on_edges.push_back(e.second);
      }
    }
    std::sort(corners.begin(), corners.end());
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    std::sort(on_edges.begin(), on_edges.end());
    for (int v : corners)
      if (!std::binary_search(on_edges.begin(), on_edges.end(), v)) merged.polygons.push_back({v});
    std::vector<const PlcFacet*> member_facets;
    for (int m : members) member_facets.push_back(&plc.facets[static_cast<std::size_t>(m)]);
    add_opening_holes(plc, member_facets, merged);
    out.push_back(std::move(merged));
  }
  // Groups come in order of their lowest facet, so with nothing merged the order is unchanged.
  plc.facets = std::move(out);
  if (merged_away > 0) plc.segments = collect_segments(plc.facets);
  return merged_away;
}

}  // namespace tetmesh::plc
