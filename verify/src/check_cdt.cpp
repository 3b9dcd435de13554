// constrained_delaunay: every interior face that lies on no input facet is locally Delaunay
// (exact insphere). Faces on facets are constraints and may be non-Delaunay. Together with
// conformity this is the constrained Delaunay property of TetGen's -p output (before any -q
// optimisation, which flips and smooths and so does not keep it).
#include <string>

#include "checks.h"

namespace tetverify {

CheckResult check_constrained_delaunay(Context& ctx) {
  if (!ctx.input_is_plc())
    return not_applicable("constrained_delaunay", "the input is not a PLC");
  if (!ctx.indices_ok) return not_applicable("constrained_delaunay", "indices are invalid");
  CheckResult r;
  r.name = "constrained_delaunay";
  Offenders out(r, ctx.request().max_offenders);
  const LocalDelaunayCounts n =
      local_delaunay_faces(ctx, out, "on no facet and not locally Delaunay", &ctx.plc());
  r.counts = {{"interior_faces_tested", n.tested},
              {"constraint_faces", n.constraints},
              {"cospherical", n.cospherical},
              {"skipped_not_positive", n.skipped_not_positive}};
  return r;
}

}  // namespace tetverify
