// regions: tets connected without crossing a facet (a region) carry one attribute; the region
// containing each region point carries that point's attribute; with -AA every region has a
// distinct nonzero attribute. holes: no tet contains a hole point (closed tets, exact).
#include <map>
#include <string>

#include "checks.h"

namespace tetverify {
namespace {

std::vector<double> xyz(const double* p) { return {p[0], p[1], p[2]}; }

}  // namespace

CheckResult check_regions(Context& ctx) {
  if (!ctx.input_is_plc()) return not_applicable("regions", "the input is not a PLC");
  if (!ctx.indices_ok) return not_applicable("regions", "indices are invalid");
  const tetmesh::MeshData& m = ctx.mesh();
  const tetmesh::MeshData& input = *ctx.input();
  CheckResult r;
  r.name = "regions";
  Offenders out(r, ctx.request().max_offenders);
  if (m.num_tet_attributes < 1 || m.tet_attributes.size() < m.num_tets()) {
    // Without -A TetGen writes no attributes; with -AA they are required.
    if (ctx.request().region_attribute_mode != 2)
      return not_applicable("regions", "the tets carry no attribute (meshed without -A)");
    out.item("mesh", -1, {}, "the tets carry no attribute (.ele without an attribute column)");
    return r;
  }
  const PlcFacets& plc = ctx.plc();
  auto attr = [&](std::size_t t) { return m.tet_attributes[t * m.num_tet_attributes]; };
  const int nc = plc.num_components;

  // Expected attribute per region: the region point's, else the most common one.
  std::vector<std::map<double, long long>> seen(nc);
  for (std::size_t t = 0; t < m.num_tets(); ++t)
    if (plc.component[t] >= 0) ++seen[plc.component[t]][attr(t)];
  std::vector<double> expected(nc, 0);
  std::vector<int> given_by(nc, -1);  // the region point that fixes it
  for (int c = 0; c < nc; ++c) {
    long long best = -1;
    for (const auto& [a, n] : seen[c])
      if (n > best) best = n, expected[c] = a;
  }
  long long unlocated = 0, conflicting = 0;
  for (std::size_t k = 0; k < plc.region_tets.size(); ++k) {
    const double* p = &input.regions[5 * k];
    double want = input.regions[5 * k + 3];
    if (plc.region_tets[k].empty()) {
      ++unlocated;
      out.item("region point", static_cast<long long>(k), xyz(p), "lies in no tet");
      continue;
    }
    for (int t : plc.region_tets[k]) {
      int c = plc.component[t];
      if (given_by[c] >= 0 && expected[c] != want) {
        ++conflicting;
        out.item("region point", static_cast<long long>(k), xyz(p),
                 "its region also holds region point " + ctx.label(given_by[c]) +
                     " with another attribute");
      }
      if (given_by[c] < 0) given_by[c] = static_cast<int>(k), expected[c] = want;
    }
  }
  long long wrong = 0;
  for (std::size_t t = 0; t < m.num_tets(); ++t) {
    int c = plc.component[t];
    // A sliver flat on an interior facet is on both regions' side of it.
    if (c < 0 || attr(t) == expected[c] || plc.flat_on_facet[t]) continue;
    ++wrong;
    out.tet(ctx, t,
            "attribute " + number_text(attr(t), 17) + ", but its region has attribute " +
                number_text(expected[c], 17) +
                (given_by[c] >= 0 ? " (region point " + ctx.label(given_by[c]) + ")"
                                  : " (most of its tets)"));
  }
  long long clashes = 0;
  if (ctx.request().region_attribute_mode == 2) {
    std::map<double, int> owner;
    for (int c = 0; c < nc; ++c) {
      std::size_t first = 0;
      while (plc.component[first] != c) ++first;
      if (expected[c] == 0) {
        ++clashes;
        out.tet(ctx, first, "region has attribute 0 (with -AA every region has a nonzero one)");
      } else if (!owner.emplace(expected[c], c).second) {
        ++clashes;
        out.tet(ctx, first,
                "region shares attribute " + number_text(expected[c], 17) +
                    " with another region (with -AA they are distinct)");
      }
    }
  }
  r.counts = {{"regions", nc},
              {"region_points", static_cast<long long>(input.num_regions())},
              {"region_points_in_no_tet", unlocated},
              {"conflicting_region_points", conflicting},
              {"tets_with_wrong_attribute", wrong},
              {"regions_not_distinct", clashes}};
  return r;
}

CheckResult check_holes(Context& ctx) {
  if (!ctx.input_is_plc()) return not_applicable("holes", "the input is not a PLC");
  if (!ctx.indices_ok) return not_applicable("holes", "indices are invalid");
  CheckResult r;
  r.name = "holes";
  Offenders out(r, ctx.request().max_offenders);
  const PlcFacets& plc = ctx.plc();
  long long filled = 0;
  for (std::size_t h = 0; h < plc.hole_tets.size(); ++h) {
    if (plc.hole_tets[h].empty()) continue;
    ++filled;
    for (int t : plc.hole_tets[h])
      out.tet(ctx, static_cast<std::size_t>(t),
              "contains hole point " + ctx.label(static_cast<long long>(h)) + " (" +
                  number_text(ctx.input()->holes[3 * h], 17) + ", " +
                  number_text(ctx.input()->holes[3 * h + 1], 17) + ", " +
                  number_text(ctx.input()->holes[3 * h + 2], 17) + ")");
  }
  r.counts = {{"holes", static_cast<long long>(plc.hole_tets.size())}, {"holes_with_tets", filled}};
  return r;
}

}  // namespace tetverify
