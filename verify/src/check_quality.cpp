// radius_edge: circumradius <= q * shortest edge for every tet, compared exactly
// (R^2 <= q^2 L^2 in rationals); max_volume: every tet's volume <= a, exactly.
#include <algorithm>
#include <string>

#include "checks.h"
#include "exact_geometry.h"

namespace tetverify {
namespace {

// Runs `holds(a, b, c, d, bound, &measure)` on every positive tet.
template <class Test>
CheckResult bound_check(Context& ctx, const std::string& name, const std::string& measure,
                        double bound, Test holds) {
  if (!ctx.indices_ok) return not_applicable(name, "indices are invalid");
  CheckResult r;
  r.name = name;
  Offenders out(r, ctx.request().max_offenders);
  long long tested = 0, over = 0, skipped = 0;
  double worst = 0;
  for (std::size_t t = 0; t < ctx.mesh().num_tets(); ++t) {
    if (ctx.tet_sign.size() == ctx.mesh().num_tets() && ctx.tet_sign[t] <= 0) {
      ++skipped;  // flat or negative: orientation reports it
      continue;
    }
    const int* c = ctx.tet(t);
    double value = 0;
    bool ok = holds(ctx.point(c[0]), ctx.point(c[1]), ctx.point(c[2]), ctx.point(c[3]), bound,
                    &value);
    ++tested;
    worst = std::max(worst, value);
    if (!ok) {
      ++over;
      out.tet(ctx, t, measure + " " + number_text(value) + " exceeds " + number_text(bound));
    }
  }
  r.note = "largest " + measure + " " + number_text(worst) + ", bound " + number_text(bound);
  r.counts = {{"tets_tested", tested}, {"over_bound", over}, {"skipped_not_positive", skipped}};
  return r;
}

}  // namespace

CheckResult check_radius_edge(Context& ctx) {
  return bound_check(ctx, "radius_edge", "radius-edge ratio", ctx.request().max_radius_edge,
                     exact::radius_edge_at_most);
}

CheckResult check_max_volume(Context& ctx) {
  return bound_check(ctx, "max_volume", "volume", ctx.request().max_volume, exact::volume_at_most);
}

}  // namespace tetverify
