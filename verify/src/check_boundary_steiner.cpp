// boundary_steiner: the promise of -Y / -YY (manual 3.2.8), checked on the mesh alone. With
// -Y no mesh face on a facet that bounds the domain (a facet holding some boundary face of
// the mesh) and no edge along such a facet's segments has a corner that is a Steiner point (a
// vertex at no input point's exact coordinates); with -YY the same for every facet and segment.
#include <string>
#include <vector>

#include "checks.h"

namespace tetverify {
namespace {

std::string point_text(const Context& ctx, int v) {
  const double* p = ctx.point(v);
  return "Steiner point " + ctx.label(v) + " (" + number_text(p[0], 17) + ", " +
         number_text(p[1], 17) + ", " + number_text(p[2], 17) + ")";
}

}  // namespace

CheckResult check_boundary_steiner(Context& ctx) {
  const int level = ctx.request().boundary_steiner;
  if (!ctx.input_is_plc()) return not_applicable("boundary_steiner", "the input is not a PLC");
  if (!ctx.indices_ok) return not_applicable("boundary_steiner", "indices are invalid");
  CheckResult r;
  r.name = "boundary_steiner";
  Offenders out(r, ctx.request().max_offenders);
  const MeshTopology& topo = ctx.topology();
  const PlcFacets& plc = ctx.plc();
  const std::size_t nf = ctx.input()->facets.size();

  // The facets to keep free of Steiner points, by their group's front (face_facet's facet).
  std::vector<char> kept(nf, level >= 2 ? 1 : 0);
  if (level < 2)
    for (int tf : topo.boundary)
      if (plc.is_constraint(tf)) kept[static_cast<std::size_t>(plc.face_facet[tf])] = 1;
  auto is_kept = [&](int f) { return kept[static_cast<std::size_t>(plc.group_front(f))] != 0; };

  std::vector<char> named(ctx.mesh().num_points(), 0);  // each Steiner point reported once
  long long faces = 0, faces_hit = 0, edges = 0, edges_hit = 0, points = 0, facets = 0;
  for (std::size_t f = 0; f < nf; ++f) facets += is_kept(static_cast<int>(f));
  for (std::size_t tf = 0; tf < topo.partner.size(); ++tf) {
    const int p = topo.partner[tf];
    if (p == kCrowded || (p >= 0 && p < static_cast<int>(tf))) continue;  // once per face
    const int f = plc.face_facet[tf];
    if (f == kNoFacet || !is_kept(f)) continue;
    ++faces;
    const std::array<int, 3> v = outward_face(ctx.mesh(), static_cast<int>(tf));
    bool hit = false;
    for (int x : v) {
      if (!plc.steiner[static_cast<std::size_t>(x)]) continue;
      hit = true;
      if (named[static_cast<std::size_t>(x)]) continue;
      named[static_cast<std::size_t>(x)] = 1;
      ++points;
      out.face(ctx, -1, v,
               point_text(ctx, x) + " is a corner of this face on facet " + ctx.label(f) +
                   (level >= 2 ? "" : ", which bounds the domain") + " (" +
                   (level >= 2 ? "-YY" : "-Y") + ": no Steiner point there)");
    }
    faces_hit += hit;
  }
  for (const PlcFacets::Segment& s : plc.segments) {
    if (s.chain.empty() || !is_kept(s.facet)) continue;
    for (std::size_t i = 1; i < s.chain.size(); ++i) {
      ++edges;
      const int a = s.chain[i - 1], b = s.chain[i];
      const bool hit = plc.steiner[static_cast<std::size_t>(a)] || plc.steiner[static_cast<std::size_t>(b)];
      edges_hit += hit;
      for (int x : {a, b}) {
        if (!plc.steiner[static_cast<std::size_t>(x)] || named[static_cast<std::size_t>(x)]) continue;
        named[static_cast<std::size_t>(x)] = 1;
        ++points;
        out.edge(ctx, a, b,
                 point_text(ctx, x) + " splits the segment " + ctx.label(s.a) + "-" +
                     ctx.label(s.b) + " of facet " + ctx.label(s.facet) + " (input points)");
      }
    }
  }
  r.note = std::string(level >= 2 ? "-YY: every facet and segment" : "-Y: the facets bounding the domain") +
           " (" + std::to_string(facets) + " of " + std::to_string(nf) + " facets)";
  r.counts = {{"facets_checked", facets},
              {"faces_checked", faces},
              {"faces_with_steiner_points", faces_hit},
              {"segment_edges_checked", edges},
              {"segment_edges_with_steiner_points", edges_hit},
              {"steiner_points", points}};
  return r;
}

}  // namespace tetverify
