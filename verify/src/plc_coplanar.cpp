#include "plc_coplanar.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "context.h"

namespace tetverify {
namespace {

// One polygon edge of one facet: its end points as distinct input ids (lo < hi), and whether
// the polygon runs from lo to hi.
struct EdgeUse {
  int lo, hi, facet;
  bool forward;
  bool operator<(const EdgeUse& o) const {
    return lo != o.lo ? lo < o.lo : (hi != o.hi ? hi < o.hi : facet < o.facet);
  }
};

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

bool mergeable(const tetmesh::Facet& f, const exact::FacetRegion& region) {
  return f.polygons.size() == 1 && f.polygons[0].size() >= 3 && f.holes.empty() &&
         region.problem().empty();
}

int marker(const tetmesh::MeshData& input, int f) {
  return input.facet_markers.empty() ? 0 : input.facet_markers[f];
}

bool on_plane_of(const std::vector<double>& xyz, const exact::FacetRegion& plane,
                 const std::vector<int>& polygon) {
  for (int i : polygon)
    if (!plane.on_plane(&xyz[3 * static_cast<std::size_t>(i)])) return false;
  return true;
}

std::vector<EdgeUse> edge_uses(Context& ctx) {
  const tetmesh::MeshData& input = *ctx.input();
  std::vector<EdgeUse> uses;
  for (std::size_t f = 0; f < input.facets.size(); ++f)
    for (const auto& poly : input.facets[f].polygons) {
      const std::size_t edges = poly.size() == 2 ? 1 : (poly.size() > 2 ? poly.size() : 0);
      for (std::size_t k = 0; k < edges; ++k) {
        int a = ctx.distinct_id(&input.points[3 * static_cast<std::size_t>(poly[k])]);
        int b = ctx.distinct_id(
            &input.points[3 * static_cast<std::size_t>(poly[(k + 1) % poly.size()])]);
        if (a == b) continue;  // a zero-length edge
        uses.push_back({std::min(a, b), std::max(a, b), static_cast<int>(f), a < b});
      }
    }
  std::sort(uses.begin(), uses.end());
  return uses;
}

// Facets f and g (both mergeable, f's plane holding g) lie on opposite sides of their common
// edge: in f's projection (exactly coplanar facets project along the same axis), a polygon's
// interior is left of its directed edges when its signed area is positive.
bool opposite_sides(const std::vector<double>& xyz, const PlcFacets& plc,
                    const tetmesh::MeshData& input, const EdgeUse& uf, const EdgeUse& ug) {
  const exact::FacetRegion& projection = plc.regions[uf.facet];
  if (plc.regions[ug.facet].axis() != projection.axis()) return false;
  int of = projection.polygon_orientation(xyz, input.facets[uf.facet].polygons[0]);
  int og = projection.polygon_orientation(xyz, input.facets[ug.facet].polygons[0]);
  int side_f = of * (uf.forward ? 1 : -1), side_g = og * (ug.forward ? 1 : -1);
  return side_f != 0 && side_f == -side_g;
}

// Whether the centroid of (a, b, c) may lie in the box: a filter before the exact location,
// with a margin far above the rounding of the centroid's coordinates.
bool centroid_near_box(const std::array<double, 6>& box, const double* a, const double* b,
                       const double* c) {
  for (int k = 0; k < 3; ++k) {
    const double centroid = (a[k] + b[k] + c[k]) / 3;
    const double margin =
        1e-9 * (std::fabs(box[k]) + std::fabs(box[3 + k]) + std::fabs(centroid));
    if (centroid < box[k] - margin || centroid > box[3 + k] + margin) return false;
  }
  return true;
}

// The union of the members as one region; kept edges are its constraints.
void build_group_region(Context& ctx, PlcFacets& plc, const std::vector<int>& members) {
  const tetmesh::MeshData& input = *ctx.input();
  const std::vector<double>& xyz = input.points;
  auto at = [&](int i) { return &xyz[3 * static_cast<std::size_t>(i)]; };
  // Kept edges: (distinct ids, smaller first; input ids), each once.
  std::vector<std::array<int, 4>> kept;
  for (int m : members) {
    const std::vector<int>& poly = input.facets[m].polygons[0];
    for (std::size_t k = 0; k < poly.size(); ++k) {
      int p = poly[k], q = poly[(k + 1) % poly.size()];
      int a = ctx.distinct_id(at(p)), b = ctx.distinct_id(at(q));
      std::array<int, 2> key{std::min(a, b), std::max(a, b)};
      if (a != b && !std::binary_search(plc.dropped_edges.begin(), plc.dropped_edges.end(), key))
        kept.push_back({key[0], key[1], p, q});
    }
  }
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end(),
                         [](const auto& x, const auto& y) { return x[0] == y[0] && x[1] == y[1]; }),
             kept.end());
  std::vector<std::vector<int>> polygons;
  double perimeter = 0;
  for (const std::array<int, 4>& e : kept) {
    const int p = e[2], q = e[3];
    polygons.push_back({p, q});
    perimeter += std::hypot(at(p)[0] - at(q)[0], at(p)[1] - at(q)[1], at(p)[2] - at(q)[2]);
  }
  // Corners on no kept edge stay points of the region (the mesher keeps them as vertices).
  for (int m : members)
    for (int v : input.facets[m].polygons[0]) polygons.push_back({v});
  // No kept edge meets the interior of a triangle of the union's triangulation, and the kept
  // edges bound the union (dropped edges have members on both sides), so each triangle lies
  // wholly inside the union or wholly outside it: its centroid decides. The triangle may cross
  // dropped edges; its centroid on a member's border is on a dropped edge, inside the union.
  exact::FacetRegion::InsideTest inside = [&](const std::array<int, 3>& t) {
    const double *a = at(t[0]), *b = at(t[1]), *c = at(t[2]);
    for (int m : members)
      if (centroid_near_box(plc.bbox[m], a, b, c) &&
          plc.regions[m].locate_centroid(a, b, c) >= 0)
        return true;
    return false;
  };
  plc.group_regions.emplace_back(xyz, polygons, std::vector<double>{}, 0, 0, &inside);
  plc.group_perimeter.push_back(perimeter);
}

}  // namespace

void find_coplanar_groups(Context& ctx, PlcFacets& plc, bool merge) {
  const tetmesh::MeshData& input = *ctx.input();
  const int nf = static_cast<int>(input.facets.size());
  plc.coplanar_group.assign(nf, -1);
  if (!merge) return;
  const std::vector<EdgeUse> uses = edge_uses(ctx);
  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t first = 0; first < uses.size();) {
    std::size_t last = first;
    while (last < uses.size() && uses[last].lo == uses[first].lo && uses[last].hi == uses[first].hi)
      ++last;
    if (last - first == 2) {
      const EdgeUse &uf = uses[first], &ug = uses[first + 1];
      const int f = uf.facet, g = ug.facet;
      if (f != g && mergeable(input.facets[f], plc.regions[f]) &&
          mergeable(input.facets[g], plc.regions[g]) && marker(input, f) == marker(input, g) &&
          on_plane_of(input.points, plc.regions[f], input.facets[g].polygons[0]) &&
          opposite_sides(input.points, plc, input, uf, ug)) {
        plc.dropped_edges.push_back({uf.lo, uf.hi});
        parent[find_root(parent, std::max(f, g))] = find_root(parent, std::min(f, g));
      }
    }
    first = last;
  }
  std::vector<std::vector<int>> members(nf);
  for (int f = 0; f < nf; ++f) members[find_root(parent, f)].push_back(f);
  for (int root = 0; root < nf; ++root) {
    if (members[root].size() < 2) continue;
    const int index = static_cast<int>(plc.coplanar_groups.size());
    for (int f : members[root]) plc.coplanar_group[f] = index;
    plc.coplanar_groups.push_back(members[root]);
  }
  std::sort(plc.dropped_edges.begin(), plc.dropped_edges.end());
  for (const std::vector<int>& g : plc.coplanar_groups) build_group_region(ctx, plc, g);
}

bool is_dropped_edge(Context& ctx, const PlcFacets& plc, int a, int b) {
  if (plc.dropped_edges.empty()) return false;
  const std::vector<double>& xyz = ctx.input()->points;
  int x = ctx.distinct_id(&xyz[3 * static_cast<std::size_t>(a)]);
  int y = ctx.distinct_id(&xyz[3 * static_cast<std::size_t>(b)]);
  std::array<int, 2> key{std::min(x, y), std::max(x, y)};
  return std::binary_search(plc.dropped_edges.begin(), plc.dropped_edges.end(), key);
}

}  // namespace tetverify
