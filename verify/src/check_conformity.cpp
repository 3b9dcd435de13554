// conformity: every input facet is exactly the union of the mesh faces lying on it, and the
// mesh's boundary lies on facets. segments: every polygon edge of every facet is a union of
// mesh edges.
//
// Why area is enough: a face is "on" facet F when its corners are exactly on F's plane and its
// centroid is inside F's region (plc_facets.cpp). Faces of a valid mesh have disjoint
// interiors; when the segments check passes, every polygon edge is a chain of mesh edges, so
// no mesh face's interior meets the region's boundary, and each face on the plane is wholly
// inside or wholly outside the region. Then the faces found inside cover the region exactly
// when their total area equals the region's (compared in exact rationals). A mesh edge or
// face crossing the facet transversally would split a covering face, so it cannot happen
// either: with validity, passing both checks proves the facet is a union of mesh faces.
#include <string>

#include "checks.h"

namespace tetverify {
namespace {

std::string facet_name(const Context& ctx, int f) { return "facet " + ctx.label(f); }

// Where to find a facet: the corners of its first polygon (at most 8).
std::vector<double> facet_corners(const Context& ctx, std::size_t f) {
  std::vector<double> xyz;
  const auto& polygons = ctx.input()->facets[f].polygons;
  if (polygons.empty()) return xyz;
  for (std::size_t k = 0; k < polygons[0].size() && k < 8; ++k) {
    const double* p = &ctx.input()->points[3 * static_cast<std::size_t>(polygons[0][k])];
    xyz.insert(xyz.end(), p, p + 3);
  }
  return xyz;
}

}  // namespace

CheckResult check_conformity(Context& ctx) {
  if (!ctx.input_is_plc()) return not_applicable("conformity", "the input is not a PLC");
  if (!ctx.indices_ok) return not_applicable("conformity", "indices are invalid");
  CheckResult r;
  r.name = "conformity";
  Offenders out(r, ctx.request().max_offenders);
  PlcFacets& plc = ctx.plc();
  const std::size_t nf = plc.regions.size();
  long long unusable = 0, uncovered = 0, faces_on_facets = 0, outside = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    const exact::FacetRegion& region = plc.regions[f];
    faces_on_facets += static_cast<long long>(plc.facet_faces[f].size());
    if (!region.problem().empty()) {
      ++unusable;
      out.item("facet", static_cast<long long>(f), facet_corners(ctx, f),
               "not a planar facet: " + region.problem());
      continue;
    }
    double covered = 0, area = 0;
    int cmp = region.compare_area(&covered, &area);
    if (cmp == 0) continue;
    // TetGen drops facets with no tet on either side (inside holes or outside the domain):
    // a facet no mesh face lies on is right when no tet meets it.
    if (plc.outside[f]) {
      ++outside;
      continue;
    }
    ++uncovered;
    out.item("facet", static_cast<long long>(f), facet_corners(ctx, f),
             "the " + std::to_string(plc.facet_faces[f].size()) + " mesh faces on it cover area " +
                 number_text(covered) + (cmp < 0 ? " < " : " > ") + "its area " +
                 number_text(area) + " (exact comparison)");
  }
  for (const auto& [tf, f] : plc.straddling)
    out.face(ctx, -1, outward_face(ctx.mesh(), tf),
             "lies on the plane of " + facet_name(ctx, f) + " and crosses one of its edges");
  long long off_facets = 0;
  for (int tf : ctx.topology().boundary)
    if (!plc.is_constraint(tf)) {
      ++off_facets;
      out.face(ctx, -1, outward_face(ctx.mesh(), tf),
               "boundary face of tet " + ctx.label(tf / 4) + " lies on no facet");
    }
  r.counts = {{"facets", static_cast<long long>(nf)},
              {"faces_on_facets", faces_on_facets},
              {"facets_not_covered", uncovered},
              {"facets_outside_domain", outside},
              {"facets_not_planar", unusable},
              {"faces_crossing_edges", static_cast<long long>(plc.straddling.size())},
              {"boundary_faces_off_facets", off_facets}};
  return r;
}

CheckResult check_segments(Context& ctx) {
  if (!ctx.input_is_plc()) return not_applicable("segments", "the input is not a PLC");
  if (!ctx.indices_ok) return not_applicable("segments", "indices are invalid");
  CheckResult r;
  r.name = "segments";
  Offenders out(r, ctx.request().max_offenders);
  PlcFacets& plc = ctx.plc();
  const tetmesh::MeshData& input = *ctx.input();
  auto xyz = [&](int i) {
    const double* p = &input.points[3 * static_cast<std::size_t>(i)];
    return std::vector<double>{p[0], p[1], p[2]};
  };
  // Every facet point is a mesh vertex (isolated points included).
  long long missing_points = 0;
  std::vector<char> reported(input.num_points(), 0);
  for (std::size_t f = 0; f < input.facets.size(); ++f)
    for (const auto& poly : plc.outside[f] ? std::vector<std::vector<int>>{}
                                           : input.facets[f].polygons)
      for (int i : poly)
        if (plc.input_vertex[i] < 0 && !reported[i]) {
          reported[i] = 1;
          ++missing_points;
          out.item("input point", i, xyz(i),
                   "corner of " + facet_name(ctx, static_cast<int>(f)) + " is not a mesh vertex");
        }
  long long broken = 0, mesh_edges = 0;
  long long outside = 0;
  for (const PlcFacets::Segment& s : plc.segments) {
    if (plc.outside[s.facet]) {
      ++outside;
      continue;
    }
    if (!s.chain.empty()) {
      mesh_edges += static_cast<long long>(s.chain.size()) - 1;
      continue;
    }
    int va = plc.input_vertex[s.a], vb = plc.input_vertex[s.b];
    if (va < 0 || vb < 0 || va == vb) continue;  // reported above, or a zero-length edge
    ++broken;
    out.edge(ctx, va, vb,
             "edge of " + facet_name(ctx, s.facet) +
                 " is not a union of mesh edges (no mesh edge continues it from vertex " +
                 ctx.label(s.stuck) + ")");
  }
  r.counts = {{"segments", static_cast<long long>(plc.segments.size())},
              {"mesh_edges_on_segments", mesh_edges},
              {"segments_not_covered", broken},
              {"segments_of_facets_outside_domain", outside},
              {"facet_points_missing", missing_points}};
  return r;
}

}  // namespace tetverify
