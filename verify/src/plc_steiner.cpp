#include "plc_steiner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "context.h"

namespace tetverify {
namespace {

// One unit in the last place of x >= 0.
double ulp(double x) {
  if (x == 0) return std::numeric_limits<double>::denorm_min();
  return std::nextafter(x, std::numeric_limits<double>::infinity()) - x;
}

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Every point of facet g within plc.bound of facet f's plane (exact comparisons).
bool points_near_plane(const Context& ctx, const PlcFacets& plc, int f, int g) {
  const std::vector<double>& xyz = ctx.input()->points;
  for (const auto& poly : ctx.input()->facets[g].polygons)
    for (int i : poly) {
      double d = 0;
      if (!plc.regions[f].near_plane(&xyz[3 * static_cast<std::size_t>(i)], plc.bound, &d))
        return false;
    }
  return true;
}

}  // namespace

void set_steiner_bound(Context& ctx, PlcFacets& plc) {
  const std::vector<int>& ids = ctx.mesh_distinct_ids();
  plc.steiner.assign(ids.size(), 0);
  for (std::size_t v = 0; v < ids.size(); ++v)
    if (ids[v] < 0) plc.steiner[v] = 1, ++plc.num_steiner;
  const std::vector<double>& xyz = ctx.input()->points;
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) lo[k] = std::numeric_limits<double>::infinity(), hi[k] = -lo[k];
  for (std::size_t i = 0; i < xyz.size(); ++i) {
    plc.scale = std::max(plc.scale, std::fabs(xyz[i]));
    lo[i % 3] = std::min(lo[i % 3], xyz[i]);
    hi[i % 3] = std::max(hi[i % 3], xyz[i]);
  }
  const VerifyRequest& req = ctx.request();
  plc.scale_ulp = ulp(plc.scale);
  plc.bound = std::max(0.0, req.steiner_ulps) * plc.scale_ulp;
  plc.rounding_bound = plc.bound;
  plc.tolerant = req.tolerance > 0;
  if (plc.tolerant && !xyz.empty())
    plc.bound = std::max(plc.bound,
                         req.tolerance * std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]));
}

void find_merged_facets(const Context& ctx, PlcFacets& plc) {
  const int nf = static_cast<int>(plc.regions.size());
  plc.merge_group.resize(nf);
  for (int f = 0; f < nf; ++f) plc.merge_group[f] = plc.group_front(f);
  if (!plc.tolerant) return;
  // Segments by their end points (mesh vertices, so duplicate input points agree).
  std::map<std::pair<int, int>, std::vector<int>> by_ends;
  auto ends = [&](const PlcFacets::Segment& s) {
    int a = plc.input_vertex[s.a], b = plc.input_vertex[s.b];
    return std::make_pair(std::min(a, b), std::max(a, b));
  };
  for (std::size_t k = 0; k < plc.segments.size(); ++k) {
    const PlcFacets::Segment& s = plc.segments[k];
    if (plc.input_vertex[s.a] >= 0 && plc.input_vertex[s.b] >= 0)
      by_ends[ends(s)].push_back(static_cast<int>(k));
  }
  // Exact groups (plc_coplanar.h) are joined as wholes.
  std::vector<int> parent(plc.merge_group);
  for (PlcFacets::Segment& s : plc.segments) {
    if (!s.chain.empty() || s.dropped || plc.input_vertex[s.a] < 0 || plc.input_vertex[s.b] < 0)
      continue;
    auto it = by_ends.find(ends(s));
    if (it == by_ends.end()) continue;
    std::vector<int> facets;
    for (int k : it->second) facets.push_back(plc.segments[k].facet);
    std::sort(facets.begin(), facets.end());
    facets.erase(std::unique(facets.begin(), facets.end()), facets.end());
    if (facets.size() < 2) continue;
    bool coplanar = true;
    for (int f : facets)
      for (int g : facets)
        coplanar =
            coplanar &&
            (f == g || (plc.regions[f].problem().empty() && points_near_plane(ctx, plc, f, g)));
    if (!coplanar) continue;
    for (int k : it->second) plc.segments[k].merged = true;
    for (int f : facets) parent[find_root(parent, f)] = find_root(parent, facets[0]);
  }
  std::map<int, std::vector<int>> groups;
  for (int f = 0; f < nf; ++f) groups[find_root(parent, f)].push_back(f);
  for (auto& [root, members] : groups) {
    // A group that is one exact group stays compared as such (exactly, check_conformity.cpp).
    bool one_exact_group = true;
    for (int f : members)
      one_exact_group = one_exact_group && plc.group_front(f) == members.front();
    if (one_exact_group) continue;
    for (int f : members) plc.merge_group[f] = members.front();
    plc.merged.push_back(members);
  }
}

}  // namespace tetverify
