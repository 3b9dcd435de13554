// Size bounds of -a and .vol/.var, compared exactly:
//   tet_volume_bounds  every tet's volume <= its own .vol bound (bounds <= 0 mean none)
//   region_volume      every tet of a region <= the region's maximum volume (-a with regions)
//   facet_area         every face on a facet with a .var area bound <= that bound
//   segment_length     every mesh edge on a segment with a .var length bound <= that bound
#include <string>

#include "checks.h"
#include "exact_geometry.h"

namespace tetverify {
namespace {

CheckResult start(const std::string& name) {
  CheckResult r;
  r.name = name;
  return r;
}

bool tet_volume_ok(const Context& ctx, std::size_t t, double bound, double* volume) {
  const int* c = ctx.tet(t);
  return exact::volume_at_most(ctx.point(c[0]), ctx.point(c[1]), ctx.point(c[2]),
                               ctx.point(c[3]), bound, volume);
}

}  // namespace

CheckResult check_tet_volume_bounds(Context& ctx) {
  const tetmesh::MeshData& m = ctx.mesh();
  if (m.tet_volumes.size() != m.num_tets())
    return not_applicable("tet_volume_bounds", "no per-tet volume bounds (.vol)");
  if (!ctx.indices_ok) return not_applicable("tet_volume_bounds", "indices are invalid");
  CheckResult r = start("tet_volume_bounds");
  Offenders out(r, ctx.request().max_offenders);
  long long tested = 0, over = 0;
  for (std::size_t t = 0; t < m.num_tets(); ++t) {
    double bound = m.tet_volumes[t], volume = 0;
    if (!(bound > 0)) continue;
    ++tested;
    if (tet_volume_ok(ctx, t, bound, &volume)) continue;
    ++over;
    out.tet(ctx, t,
            "volume " + number_text(volume) + " exceeds its .vol bound " + number_text(bound));
  }
  r.counts = {{"tets_bounded", tested}, {"over_bound", over}};
  return r;
}

CheckResult check_region_volume(Context& ctx) {
  if (!ctx.input_is_plc()) return not_applicable("region_volume", "the input is not a PLC");
  if (!ctx.indices_ok) return not_applicable("region_volume", "indices are invalid");
  const tetmesh::MeshData& input = *ctx.input();
  const PlcFacets& plc = ctx.plc();
  std::vector<double> bound(plc.num_components, 0);
  std::vector<int> by(plc.num_components, -1);
  for (std::size_t k = 0; k < plc.region_tets.size(); ++k)
    for (int t : plc.region_tets[k]) {
      int c = plc.component[t];
      double b = input.regions[5 * k + 4];
      if (b > 0 && (by[c] < 0 || b < bound[c])) bound[c] = b, by[c] = static_cast<int>(k);
    }
  CheckResult r = start("region_volume");
  Offenders out(r, ctx.request().max_offenders);
  long long tested = 0, over = 0;
  for (std::size_t t = 0; t < ctx.mesh().num_tets(); ++t) {
    int c = plc.component[t];
    if (c < 0 || by[c] < 0) continue;
    ++tested;
    double volume = 0;
    if (tet_volume_ok(ctx, t, bound[c], &volume)) continue;
    ++over;
    out.tet(ctx, t,
            "volume " + number_text(volume) + " exceeds the bound " + number_text(bound[c]) +
                " of region point " + ctx.label(by[c]));
  }
  r.counts = {{"tets_bounded", tested}, {"over_bound", over}};
  return r;
}

CheckResult check_facet_area(Context& ctx) {
  if (!ctx.input_is_plc()) return not_applicable("facet_area", "the input is not a PLC");
  const tetmesh::MeshData& input = *ctx.input();
  if (input.facet_constraints.empty())
    return not_applicable("facet_area", "no facet area bounds (.var)");
  if (!ctx.indices_ok) return not_applicable("facet_area", "indices are invalid");
  CheckResult r = start("facet_area");
  Offenders out(r, ctx.request().max_offenders);
  const PlcFacets& plc = ctx.plc();
  long long tested = 0, over = 0;
  for (std::size_t f = 0; f < plc.facet_faces.size(); ++f) {
    int marker = f < input.facet_markers.size() ? input.facet_markers[f] : 0;
    double bound = -1;  // the smallest positive bound given for this marker
    for (std::size_t k = 0; k + 1 < input.facet_constraints.size(); k += 2)
      if (static_cast<int>(input.facet_constraints[k]) == marker &&
          input.facet_constraints[k + 1] > 0 &&
          (bound < 0 || input.facet_constraints[k + 1] < bound))
        bound = input.facet_constraints[k + 1];
    if (bound < 0) continue;
    for (int tf : plc.facet_faces[f]) {
      std::array<int, 3> v = outward_face(ctx.mesh(), tf);
      double area = 0;
      ++tested;
      if (exact::area_at_most(ctx.point(v[0]), ctx.point(v[1]), ctx.point(v[2]), bound, &area))
        continue;
      ++over;
      out.face(ctx, -1, v,
               "area " + number_text(area) + " on facet " + ctx.label(static_cast<long long>(f)) +
                   " exceeds its .var bound " + number_text(bound));
    }
  }
  r.counts = {{"faces_bounded", tested}, {"over_bound", over}};
  return r;
}

CheckResult check_segment_length(Context& ctx) {
  if (!ctx.input_is_plc()) return not_applicable("segment_length", "the input is not a PLC");
  const tetmesh::MeshData& input = *ctx.input();
  if (input.segment_constraints.empty())
    return not_applicable("segment_length", "no segment length bounds (.var)");
  if (!ctx.indices_ok) return not_applicable("segment_length", "indices are invalid");
  CheckResult r = start("segment_length");
  Offenders out(r, ctx.request().max_offenders);
  const PlcFacets& plc = ctx.plc();
  long long tested = 0, over = 0, unmatched = 0;
  for (std::size_t k = 0; k + 2 < input.segment_constraints.size(); k += 3) {
    int a = static_cast<int>(input.segment_constraints[k]);
    int b = static_cast<int>(input.segment_constraints[k + 1]);
    double bound = input.segment_constraints[k + 2];
    if (!(bound > 0)) continue;
    bool found = false;
    for (const PlcFacets::Segment& s : plc.segments) {
      if (!((s.a == a && s.b == b) || (s.a == b && s.b == a)) || s.chain.empty()) continue;
      found = true;
      for (std::size_t i = 0; i + 1 < s.chain.size(); ++i) {
        double length = 0;
        ++tested;
        if (exact::length_at_most(ctx.point(s.chain[i]), ctx.point(s.chain[i + 1]), bound,
                                  &length))
          continue;
        ++over;
        out.edge(ctx, s.chain[i], s.chain[i + 1],
                 "length " + number_text(length) + " exceeds the .var bound " + number_text(bound));
      }
      break;  // the same segment may be an edge of several facets
    }
    unmatched += !found;
  }
  r.counts = {{"edges_bounded", tested}, {"over_bound", over}, {"bounds_on_no_segment", unmatched}};
  return r;
}

}  // namespace tetverify
