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
#include <algorithm>
#include <cmath>
#include <limits>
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

// "coplanar group {3 4 9}: " when f stands for an exact group (at most 8 members named).
std::string group_name(const Context& ctx, const PlcFacets& plc, int f) {
  const int g = plc.coplanar_group[f];
  if (g < 0) return "";
  std::string members;
  const std::vector<int>& m = plc.coplanar_groups[g];
  for (std::size_t k = 0; k < m.size() && k < 8; ++k) members += (k ? " " : "") + ctx.label(m[k]);
  if (m.size() > 8) members += " ... (" + std::to_string(m.size()) + " facets)";
  return "coplanar group {" + members + "}: ";
}

// An offset in ulps of the input's largest |coordinate|, for messages.
std::string ulps(const PlcFacets& plc, double distance) {
  return number_text(distance / plc.scale_ulp, 3) + " ulp";
}

// A merged group's faces cover the members' total area within the bound (areas in doubles:
// the members lie on different planes). 0: equal, 1: within the bound, -1: not (reported).
int check_merged_area(const Context& ctx, const PlcFacets& plc, const std::vector<int>& group,
                      Offenders& out) {
  double covered = 0, area = 0, perimeter = 0;
  std::size_t faces = 0;
  for (int f : group) {
    double c = 0, a = 0;
    plc.regions[f].compare_area(&c, &a);
    covered += plc.covered_area[f];
    area += a;
    perimeter += plc.perimeter[f];
    faces += plc.facet_faces[f].size();
  }
  const double slack = 2 * plc.bound * perimeter + 1e-12 * area;
  if (std::fabs(covered - area) <= slack) return covered != area ? 1 : 0;
  std::string members;
  for (int f : group) members += (members.empty() ? "" : " ") + ctx.label(f);
  out.item("facet", group.front(), facet_corners(ctx, group.front()),
           "merged facets {" + members + "}: the " + std::to_string(faces) +
               " mesh faces on them cover area " + number_text(covered) + ", their area is " +
               number_text(area) + " (allowed difference " + number_text(slack, 3) + ")");
  return -1;
}

// Input points must stay exact: a corner of a facet (not outside the domain) with no mesh
// vertex at its coordinates is reported with the nearest mesh vertex (a rounded copy of it
// would otherwise pass as a Steiner point). Returns how many.
long long report_moved_input_points(Context& ctx, Offenders& out) {
  const PlcFacets& plc = ctx.plc();
  const tetmesh::MeshData& input = *ctx.input();
  std::vector<char> seen(input.num_points(), 0);
  long long moved = 0;
  for (std::size_t f = 0; f < input.facets.size(); ++f) {
    if (plc.outside[f]) continue;
    for (const auto& poly : input.facets[f].polygons)
      for (int i : poly) {
        if (plc.input_vertex[i] >= 0 || seen[i]) continue;
        seen[i] = 1;
        ++moved;
        if (!out.wants_more()) {
          out.item("input point", i, {}, "");
          continue;
        }
        const double* p = &input.points[3 * static_cast<std::size_t>(i)];
        int nearest = -1;
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t v = 0; v < ctx.mesh().num_points(); ++v) {
          const double* q = ctx.point(static_cast<int>(v));
          double d = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
          if (d < best) best = d, nearest = static_cast<int>(v);
        }
        out.item("input point", i, {p[0], p[1], p[2]},
                 "corner of " + facet_name(ctx, static_cast<int>(f)) +
                     " is not a mesh vertex exactly (input points must stay exact)" +
                     (nearest >= 0 ? "; nearest mesh vertex " + ctx.label(nearest) + " is " +
                                         number_text(best, 3) + " (" + ulps(plc, best) +
                                         ") away"
                                   : std::string()));
      }
  }
  return moved;
}

// What was tolerated: Steiner points and their largest offsets; with a tolerance, merged and
// nearly planar facets and how far the boundary moved from the input.
std::string steiner_note(Context& ctx, long long nearly_planar, long long bent,
                         double off_plane) {
  const PlcFacets& plc = ctx.plc();
  std::string note = std::to_string(plc.num_steiner) + " Steiner points; largest offset";
  auto offset = [&](const PlcFacets::Offset& o, const char* what) {
    return std::string(" from a ") + what + " " + number_text(o.distance, 3) + " (" +
           ulps(plc, o.distance) + ")" +
           (o.vertex >= 0 ? " at vertex " + ctx.label(o.vertex) : std::string());
  };
  note += offset(plc.facet_offset, "facet") + "," + offset(plc.segment_offset, "segment");
  note += "; bound " + number_text(plc.bound, 3) + " (" + ulps(plc, plc.bound) + " of " +
          number_text(plc.scale, 6) + ")";
  if (!plc.tolerant) return note;
  note += "; tolerance " + number_text(ctx.request().tolerance, 3) + " x box diagonal";
  note += "; boundary moved at most " + number_text(plc.facet_offset.distance, 3) +
          " from the input facets";
  if (nearly_planar > 0)
    note += "; " + std::to_string(nearly_planar) + " facets planar within " +
            number_text(off_plane, 3);
  if (bent > 0)
    note += " (" + std::to_string(bent) + " of them farther off than the bound, with v/l^3 <= " +
            number_text(ctx.request().tolerance, 3) + ")";
  note += "; merged facets:";
  if (plc.merged.empty()) note += " none";
  for (const auto& g : plc.merged) {
    note += " {";
    for (std::size_t k = 0; k < g.size(); ++k) note += (k ? " " : "") + ctx.label(g[k]);
    note += "}";
  }
  return note;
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
  long long unusable = 0, uncovered = 0, faces_on_facets = 0, outside = 0, within = 0;
  long long nearly_planar = 0, bent = 0;
  double off_plane = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    const exact::FacetRegion& region = plc.regions[f];
    faces_on_facets += static_cast<long long>(plc.facet_faces[f].size());
    if (!region.problem().empty()) {
      ++unusable;
      out.item("facet", static_cast<long long>(f), facet_corners(ctx, f),
               "not a planar facet: " + region.problem());
      continue;
    }
    if (region.max_off_plane() > 0) ++nearly_planar;
    if (plc.bent(static_cast<int>(f))) ++bent;
    off_plane = std::max(off_plane, region.max_off_plane());
    if (plc.merge_group[f] != static_cast<int>(f)) continue;  // compared with its group
    const std::vector<int>* group = nullptr;
    for (const auto& g : plc.merged)
      if (g.front() == static_cast<int>(f)) group = &g;
    if (group) {
      int covered = check_merged_area(ctx, plc, *group, out);
      within += covered == 1;
      uncovered += covered < 0;
      continue;
    }
    // An exact group is compared as one facet: the union of its members.
    const int g = plc.coplanar_group[f];
    const exact::FacetRegion& holder = g >= 0 ? plc.group_regions[g] : region;
    const double perimeter = g >= 0 ? plc.group_perimeter[g] : plc.perimeter[f];
    double covered = 0, area = 0;
    int cmp = holder.compare_area(&covered, &area);
    if (cmp == 0) continue;
    // TetGen drops facets with no tet on either side (inside holes or outside the domain):
    // a facet no mesh face lies on is right when no tet meets it.
    if (plc.outside[f]) {
      ++outside;
      continue;
    }
    // Rounded Steiner points on its border move the covered area by at most the border's
    // length times their offset; the factor 2 leaves room for both sides of a segment.
    const double slack = 2 * plc.bound_of(static_cast<int>(f)) * perimeter;
    const double difference = holder.area_difference();
    if ((plc.inexact[f] || plc.tolerant) && std::fabs(difference) <= slack) {
      ++within;
      continue;
    }
    ++uncovered;
    out.item("facet", static_cast<long long>(f), facet_corners(ctx, f),
             group_name(ctx, plc, static_cast<int>(f)) + "the " +
                 std::to_string(plc.facet_faces[f].size()) + " mesh faces on it cover area " +
                 number_text(covered) + (cmp < 0 ? " < " : " > ") + "its area " +
                 number_text(area) +
                 (plc.inexact[f] || plc.tolerant
                      ? " (difference " + number_text(difference, 3) + ", allowed " +
                            number_text(slack, 3) + ")"
                      : " (exact comparison)"));
  }
  for (const auto& [tf, f] : plc.straddling)
    out.face(ctx, -1, outward_face(ctx.mesh(), tf),
             "lies on the plane of " + facet_name(ctx, f) + " and crosses one of its edges" +
                 (plc.coplanar_group[f] >= 0 ? " (of its coplanar group)" : ""));
  for (const PlcFacets::Stray& s : plc.stray)
    out.point(ctx, s.vertex,
              "Steiner point " + number_text(s.distance, 3) + " (" + ulps(plc, s.distance) +
                  ") off " + facet_name(ctx, s.facet) + ", more than the bound " +
                  number_text(plc.bound_of(s.facet), 3) + " (" +
                  ulps(plc, plc.bound_of(s.facet)) + ")");
  long long off_facets = 0;
  for (int tf : ctx.topology().boundary)
    if (!plc.is_constraint(tf)) {
      ++off_facets;
      out.face(ctx, -1, outward_face(ctx.mesh(), tf),
               "boundary face of tet " + ctx.label(tf / 4) + " lies on no facet");
    }
  const long long moved = report_moved_input_points(ctx, out);
  r.note = steiner_note(ctx, nearly_planar, bent, off_plane);
  long long grouped = 0;
  for (const auto& g : plc.coplanar_groups) grouped += static_cast<long long>(g.size());
  if (!plc.coplanar_groups.empty())
    r.note += "; " + std::to_string(plc.coplanar_groups.size()) +
              " groups of exactly coplanar facets (" + std::to_string(grouped) +
              " facets) compared as one each, their shared edges not required";
  r.counts = {{"facets", static_cast<long long>(nf)},
              {"faces_on_facets", faces_on_facets},
              {"facets_not_covered", uncovered},
              {"facets_outside_domain", outside},
              {"facets_not_planar", unusable},
              {"faces_crossing_edges", static_cast<long long>(plc.straddling.size())},
              {"boundary_faces_off_facets", off_facets},
              {"steiner_points", plc.num_steiner},
              {"steiner_points_off_facets", static_cast<long long>(plc.stray.size())},
              {"input_points_not_exact", moved},
              {"facets_covered_within_bound", within},
              {"coplanar_groups", static_cast<long long>(plc.coplanar_groups.size())},
              {"facets_in_coplanar_groups", grouped},
              {"faces_over_flat_tets", plc.faces_over_flat_tets},
              {"largest_offset_ulps",
               static_cast<long long>(std::ceil(
                   std::max(plc.facet_offset.distance, plc.segment_offset.distance) /
                   plc.scale_ulp))}};
  if (plc.tolerant) {
    r.counts.push_back({"merged_facet_groups", static_cast<long long>(plc.merged.size())});
    r.counts.push_back({"facets_planar_within_tolerance", nearly_planar});
    r.counts.push_back({"facets_planar_by_flatness", bent});
  }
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
  long long broken = 0, mesh_edges = 0, merged = 0, dropped = 0;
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
    if (s.dropped) {
      ++dropped;
      continue;
    }
    if (s.merged) {
      ++merged;
      continue;
    }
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
              {"edges_inside_coplanar_groups", dropped},
              {"facet_points_missing", missing_points}};
  if (plc.tolerant) r.counts.push_back({"segments_inside_merged_facets", merged});
  if (plc.segment_offset.vertex >= 0)
    r.note = "largest offset of a Steiner point from its segment " +
             number_text(plc.segment_offset.distance, 3) + " at vertex " +
             ctx.label(plc.segment_offset.vertex) + " (bound " + number_text(plc.bound, 3) + ")";
  return r;
}

}  // namespace tetverify
