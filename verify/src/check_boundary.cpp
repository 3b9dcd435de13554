// closed_boundary: the boundary faces form a closed, consistently oriented 2-manifold:
// every boundary edge is used once in each direction (two faces, opposite orientations) and
// the boundary faces around each boundary vertex form a single fan (one cycle in its link).
//
// One exception, for PLC inputs whose surface is itself not a manifold there: a mesh edge on
// the polygon edges of 2k facets (two cubes touching along an edge: 4) may be in k boundary
// faces in each direction; the link of a vertex on such an edge is then several cycles joined
// at the edge's other end, and must be connected.
#include <algorithm>
#include <numeric>
#include <string>

#include "boundary_surface.h"
#include "checks.h"

namespace tetverify {
namespace {

// Per mesh edge (smaller vertex first) on polygon edges of 3 or more facets of the PLC (not
// outside the domain): how many facets have it, sorted by edge. From the segments' chains.
std::vector<std::pair<std::array<int, 2>, int>> shared_segment_edges(Context& ctx) {
  std::vector<std::pair<std::array<int, 2>, int>> uses;  // (edge, facet)
  const PlcFacets& plc = ctx.plc();
  for (const PlcFacets::Segment& s : plc.segments) {
    if (plc.outside[s.facet]) continue;
    for (std::size_t k = 0; k + 1 < s.chain.size(); ++k)
      uses.push_back({{std::min(s.chain[k], s.chain[k + 1]), std::max(s.chain[k], s.chain[k + 1])},
                      s.facet});
  }
  std::sort(uses.begin(), uses.end());
  uses.erase(std::unique(uses.begin(), uses.end()), uses.end());
  std::vector<std::pair<std::array<int, 2>, int>> out;
  for (std::size_t first = 0; first < uses.size();) {
    std::size_t last = first;
    while (last < uses.size() && uses[last].first == uses[first].first) ++last;
    if (last - first >= 3) out.push_back({uses[first].first, static_cast<int>(last - first)});
    first = last;
  }
  return out;
}

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

CheckResult check_closed_boundary(Context& ctx) {
  if (!ctx.indices_ok) return not_applicable("closed_boundary", "indices are invalid");
  CheckResult r;
  r.name = "closed_boundary";
  Offenders out(r, ctx.request().max_offenders);
  BoundarySurface s = boundary_surface(ctx.mesh(), ctx.topology());

  long long open_edges = 0, repeated_edges = 0, pinched = 0, shared = 0;
  // Facets per mesh edge where the PLC's surface is not a manifold; built on first need.
  std::vector<std::pair<std::array<int, 2>, int>> sheets;
  bool have_sheets = false;
  auto facets_at = [&](int a, int b) {
    if (!have_sheets && ctx.input_is_plc()) sheets = shared_segment_edges(ctx);
    have_sheets = true;
    std::array<int, 2> key{std::min(a, b), std::max(a, b)};
    auto it = std::lower_bound(sheets.begin(), sheets.end(), std::make_pair(key, 0));
    return it != sheets.end() && it->first == key ? it->second : 0;
  };
  std::vector<char> on_shared(ctx.mesh().num_points(), 0);
  auto count = [&](int from, int to) {
    auto lo = std::lower_bound(s.edges.begin(), s.edges.end(), std::make_pair(from, to),
                               [](const BoundarySurface::Edge& e, const std::pair<int, int>& k) {
                                 return std::make_pair(e.from, e.to) < k;
                               });
    std::size_t n = 0;
    while (lo + n != s.edges.end() && lo[n].from == from && lo[n].to == to) ++n;
    return n;
  };
  for (std::size_t first = 0; first < s.edges.size();) {
    const BoundarySurface::Edge& e = s.edges[first];
    const std::size_t n = count(e.from, e.to);
    if (s.face_with_edge(e.to, e.from) < 0) {
      ++open_edges;
      out.edge(ctx, e.from, e.to, "in one boundary face only: the surface has a hole");
    }
    if (n > 1) {
      if (count(e.to, e.from) == n && facets_at(e.from, e.to) == static_cast<int>(2 * n)) {
        shared += e.from < e.to;  // each edge once
        on_shared[e.from] = on_shared[e.to] = 1;
      } else {
        repeated_edges += static_cast<long long>(n - 1);
        out.edge(ctx, e.from, e.to,
                 "used " + std::to_string(n) + " times in the same direction by boundary faces");
      }
    }
    first += n;
  }

  // Link of each vertex v: the directed edges (next, after-next) of the faces around v.
  struct Corner {
    int v, next, after;
  };
  std::vector<Corner> corners;
  corners.reserve(3 * s.faces.size());
  for (const std::array<int, 3>& f : s.faces)
    for (int k = 0; k < 3; ++k) corners.push_back({f[k], f[(k + 1) % 3], f[(k + 2) % 3]});
  std::sort(corners.begin(), corners.end(), [](const Corner& a, const Corner& b) {
    return a.v != b.v ? a.v < b.v : a.next < b.next;
  });
  long long vertices = 0;
  for (std::size_t first = 0; first < corners.size();) {
    std::size_t last = first;
    while (last < corners.size() && corners[last].v == corners[first].v) ++last;
    ++vertices;
    auto successor = [&](int x) {
      auto it = std::lower_bound(corners.begin() + first, corners.begin() + last, x,
                                 [](const Corner& c, int key) { return c.next < key; });
      return (it != corners.begin() + last && it->next == x) ? it->after : -1;
    };
    bool several_fans = false;
    if (on_shared[corners[first].v]) {
      // The link's edges (next -> after) must connect all its vertices.
      std::vector<int> nodes;
      for (std::size_t k = first; k < last; ++k) {
        nodes.push_back(corners[k].next);
        nodes.push_back(corners[k].after);
      }
      std::sort(nodes.begin(), nodes.end());
      nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
      auto id = [&](int x) {
        return static_cast<int>(std::lower_bound(nodes.begin(), nodes.end(), x) - nodes.begin());
      };
      std::vector<int> parent(nodes.size());
      std::iota(parent.begin(), parent.end(), 0);
      std::size_t parts = nodes.size();
      for (std::size_t k = first; k < last; ++k) {
        int a = find_root(parent, id(corners[k].next)), b = find_root(parent, id(corners[k].after));
        if (a != b) parent[a] = b, --parts;
      }
      several_fans = parts > 1;
    } else {
      std::size_t steps = 0;
      int x = corners[first].next;
      do {
        x = successor(x);
        ++steps;
      } while (x >= 0 && x != corners[first].next && steps <= last - first);
      several_fans = x >= 0 && steps < last - first;
    }
    if (several_fans) {
      ++pinched;
      out.point(ctx, corners[first].v,
                "boundary faces around it form more than one fan (non-manifold vertex)");
    }
    first = last;
  }
  r.counts = {{"boundary_faces", static_cast<long long>(s.faces.size())},
              {"boundary_vertices", vertices},
              {"open_edges", open_edges},
              {"repeated_edges", repeated_edges},
              {"non_manifold_vertices", pinched},
              {"edges_where_the_plc_is_not_manifold", shared}};
  return r;
}

}  // namespace tetverify
