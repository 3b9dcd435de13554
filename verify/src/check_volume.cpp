// volume: the tets' total signed volume equals the domain's, exactly. For a point set the
// domain is the convex hull of the input points (CGAL's hull); for a PLC it is the volume the
// facets enclose minus the holes, computed from the facets alone (plc_domain.h).
//
// Summing 6 million tet volumes in rationals takes minutes, so the sum is rewritten exactly:
// a tet's signed volume is the sum of the signed volumes of the cones from the origin over its
// 4 outward faces; over the whole mesh a face listed in opposite directions by two tets
// cancels, so sum(tet volumes) = sum over MeshTopology::net_faces of weight * cone volume.
// This is an identity for any tet list, valid or not, and leaves only the boundary to sum.
#include <cmath>
#include <sstream>

#include "checks.h"
#include "exact_geometry.h"

namespace tetverify {
namespace {

std::array<double, 9> corners(const std::vector<double>& xyz, const std::array<int, 3>& f) {
  std::array<double, 9> c;
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) c[3 * k + i] = xyz[3 * static_cast<std::size_t>(f[k]) + i];
  return c;
}

// Total area of the mesh's boundary faces, each times the bound of the facet it lies on
// (PlcFacets::bound_of; rounded).
double bounded_boundary_area(Context& ctx) {
  const PlcFacets& plc = ctx.plc();
  double sum = 0;
  for (int tf : ctx.topology().boundary) {
    std::array<int, 3> v = outward_face(ctx.mesh(), tf);
    const double *a = ctx.point(v[0]), *b = ctx.point(v[1]), *c = ctx.point(v[2]);
    double u[3], w[3];
    for (int k = 0; k < 3; ++k) u[k] = b[k] - a[k], w[k] = c[k] - a[k];
    sum += plc.bound_of(plc.face_facet[tf]) *
           std::hypot(u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                      u[0] * w[1] - u[1] * w[0]) / 2;
  }
  return sum;
}

bool boundary_has_steiner_points(Context& ctx) {
  const PlcFacets& plc = ctx.plc();
  for (int tf : ctx.topology().boundary)
    for (int v : outward_face(ctx.mesh(), tf))
      if (plc.steiner[v]) return true;
  return false;
}

// The PLC's enclosed volume minus holes, from the facets alone (plc_domain.h).
CheckResult check_plc_volume(Context& ctx) {
  const PlcFacets& plc = ctx.plc();
  const exact::PlcDomain& domain = plc.domain;
  if (!domain.problem.empty()) return not_applicable("volume", domain.problem);
  CheckResult r;
  r.name = "volume";
  Offenders out(r, ctx.request().max_offenders);
  std::vector<exact::WeightedTriangle> mesh_faces;
  for (const auto& [f, weight] : ctx.topology().net_faces)
    mesh_faces.push_back({corners(ctx.mesh().points, f), weight});
  double mesh_volume = 0, plc_volume = 0, difference = 0;
  int cmp = exact::compare_cone_volumes(mesh_faces, domain.boundary, &mesh_volume, &plc_volume,
                                        &difference);
  std::ostringstream note;
  note.precision(17);
  note << "mesh volume " << mesh_volume << (cmp == 0 ? " == " : " != ")
       << "PLC volume minus holes " << plc_volume << " (exact comparison)";
  // Boundary vertices off their facets by at most the bound (their facet's) move the volume by at most the
  // boundary's area times the bound (factor 2 for room).
  const double slack = 2 * bounded_boundary_area(ctx);
  const bool tolerated = (plc.tolerant || boundary_has_steiner_points(ctx)) &&
                         std::fabs(difference) <= slack;
  if (cmp != 0) {
    note.precision(3);
    note << "; difference " << difference << (tolerated ? " within " : ", more than ") << slack
         << " (2 x bound x boundary area: Steiner points" << (plc.tolerant ? ", tolerance" : "")
         << ")";
  }
  r.note = note.str();
  if (cmp != 0 && !tolerated)
    out.item("mesh", -1, {},
             std::string("total tet volume is ") + (cmp < 0 ? "smaller" : "larger") +
                 " than the PLC's: " + note.str());
  r.counts = {{"tets", static_cast<long long>(ctx.mesh().num_tets())},
              {"facet_triangles", plc.facet_triangles},
              {"shells", domain.shells},
              {"bounded_cells", domain.bounded_cells},
              {"hole_cells", domain.hole_cells}};
  return r;
}

}  // namespace

CheckResult check_volume(Context& ctx) {
  if (!ctx.indices_ok) return not_applicable("volume", "indices are invalid");
  if (ctx.input_is_plc()) return check_plc_volume(ctx);
  CheckResult r;
  r.name = "volume";
  Offenders out(r, ctx.request().max_offenders);

  std::vector<exact::WeightedTriangle> mesh_faces, hull_faces;
  for (const auto& [f, weight] : ctx.topology().net_faces)
    mesh_faces.push_back({corners(ctx.mesh().points, f), weight});
  const ReferenceDelaunay& ref = ctx.hull();
  for (const std::array<int, 3>& f : ref.hull) hull_faces.push_back({corners(ctx.distinct_input(), f), 1});

  double mesh_volume = 0, hull_volume = 0;
  int cmp = exact::compare_cone_volumes(mesh_faces, hull_faces, &mesh_volume, &hull_volume);
  std::ostringstream note;
  note.precision(17);
  note << "mesh volume " << mesh_volume << (cmp == 0 ? " == " : " != ") << "convex hull volume "
       << hull_volume << " (exact comparison)";
  r.note = note.str();
  if (cmp != 0)
    out.item("mesh", -1, {},
             std::string("total tet volume is ") + (cmp < 0 ? "smaller" : "larger") +
                 " than the convex hull's: " + note.str());
  r.counts = {{"tets", static_cast<long long>(ctx.mesh().num_tets())},
              {"uncancelled_faces", static_cast<long long>(mesh_faces.size())},
              {"hull_faces", static_cast<long long>(hull_faces.size())}};
  return r;
}

}  // namespace tetverify
