// delaunay: every interior face is locally Delaunay — the apex of one tet is not strictly
// inside the circumsphere of the other (exact insphere). By the Delaunay lemma a valid
// tetrahedralization whose faces are all locally Delaunay is a Delaunay tetrahedralization.
// vertex_set: the vertices used by tets are exactly the input points, minus exact duplicates.
#include <algorithm>
#include <string>

#include "checks.h"
#include "exact_geometry.h"

namespace tetverify {

LocalDelaunayCounts local_delaunay_faces(Context& ctx, Offenders& out, const std::string& failure,
                                         const PlcFacets* plc) {
  const MeshTopology& topo = ctx.topology();
  LocalDelaunayCounts n;
  for (std::size_t tf = 0; tf < topo.partner.size(); ++tf) {
    int p = topo.partner[tf];
    if (p < static_cast<int>(tf)) continue;  // boundary, crowded, or seen from the other side
    if (plc && plc->is_constraint(static_cast<int>(tf))) {
      ++n.constraints;
      continue;
    }
    std::size_t t = tf / 4, u = static_cast<std::size_t>(p) / 4;
    if (ctx.tet_sign[t] <= 0 || ctx.tet_sign[u] <= 0) {
      ++n.skipped_not_positive;  // orientation reports these tets; their spheres have no inside
      continue;
    }
    const int* c = ctx.tet(t);
    int apex = ctx.tet(u)[p % 4];
    int s = exact::insphere(ctx.point(c[0]), ctx.point(c[1]), ctx.point(c[2]), ctx.point(c[3]),
                            ctx.point(apex));
    ++n.tested;
    if (s == 0) ++n.cospherical;
    if (s > 0) {
      // The 5 points of the failed test: the face, then the apexes of t and u.
      std::array<int, 3> f = outward_face(ctx.mesh(), static_cast<int>(tf));
      out.face(ctx, -1, f,
               failure + ": point " + ctx.label(apex) + " of tet " + ctx.label(u) +
                   " is inside the circumsphere of tet " + ctx.label(t),
               {c[tf % 4], apex});
    }
  }
  return n;
}

CheckResult check_delaunay(Context& ctx) {
  if (!ctx.indices_ok) return not_applicable("delaunay", "indices are invalid");
  CheckResult r;
  r.name = "delaunay";
  Offenders out(r, ctx.request().max_offenders);
  const LocalDelaunayCounts n = local_delaunay_faces(ctx, out, "not locally Delaunay", nullptr);
  ctx.cospherical_faces = n.cospherical;
  r.counts = {{"interior_faces_tested", n.tested},
              {"cospherical", n.cospherical},
              {"skipped_not_positive", n.skipped_not_positive}};
  if (n.skipped_not_positive > 0) r.note = "faces of flat or negative tets were not tested";
  return r;
}

CheckResult check_vertex_set(Context& ctx) {
  if (!ctx.indices_ok) return not_applicable("vertex_set", "indices are invalid");
  CheckResult r;
  r.name = "vertex_set";
  Offenders out(r, ctx.request().max_offenders);
  const tetmesh::MeshData& m = ctx.mesh();
  const std::vector<double>& distinct = ctx.distinct_input();
  const std::size_t nd = distinct.size() / 3;

  std::vector<char> used(m.num_points(), 0);
  for (std::size_t t = 0; t < m.num_tets(); ++t)
    for (int k = 0; k < 4; ++k) used[ctx.tet(t)[k]] = 1;
  std::vector<int> owner(nd, -1);  // the mesh vertex at each distinct input point
  long long foreign = 0, doubled = 0, vertices = 0;
  for (std::size_t v = 0; v < used.size(); ++v) {
    if (!used[v]) continue;
    ++vertices;
    int id = ctx.mesh_distinct_ids()[v];
    if (id < 0) {
      ++foreign;
      out.point(ctx, static_cast<int>(v), "mesh vertex is not an input point");
    } else if (owner[id] >= 0) {
      ++doubled;
      out.point(ctx, static_cast<int>(v),
                "same position as mesh vertex " + ctx.label(owner[id]));
    } else {
      owner[id] = static_cast<int>(v);
    }
  }
  long long missing = 0;
  for (std::size_t i = 0; i < nd; ++i)
    if (owner[i] < 0) {
      ++missing;
      out.item("input point", -1, {distinct[3 * i], distinct[3 * i + 1], distinct[3 * i + 2]},
               "input point is not a vertex of any tet");
    }
  r.counts = {{"input_points", static_cast<long long>(ctx.input_points().size() / 3)},
              {"distinct_input_points", static_cast<long long>(nd)},
              {"used_vertices", vertices},
              {"not_input", foreign},
              {"duplicate_vertices", doubled},
              {"input_unused", missing}};
  return r;
}

}  // namespace tetverify
