#include "cdt/mesh_plc.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "cdt/carve_domain.h"
#include "cdt/cdt_check.h"
#include "cdt/cdt_mesh.h"
#include "cdt/insert_extra_points.h"
#include "cdt/recovery.h"
#include "cdt/restore_delaunay.h"
#include "cdt/suppress_steiner.h"
#include "io/c_number.h"
#include "output/plc_output.h"
#include "plc/facet_triangles.h"
#include "plc/intersections.h"
#include "plc/loose_points.h"
#include "plc/merge_coplanar.h"
#include "plc/plc.h"
#include "plc/plc_text.h"
#include "tetmesh/error.h"

namespace tetmesh::cdt {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// "7", or "7 (bar.off:16)" when the facet's place in the file is known.
std::string facet_name(const plc::Plc& plc, int facet) {
  const int input = plc.facets[static_cast<std::size_t>(facet)].input_facet;
  return std::to_string(input + plc.first_number) + plc::facet_place_note(plc.sources, input);
}

// Refuses a self-intersecting PLC up front, naming the first pairs of facets (each pair once;
// "touch" only when no triangle pair of the two facets crosses or overlaps).
void refuse_intersections(const plc::Plc& plc, const std::vector<plc::FacetTriangle>& tris) {
  constexpr std::size_t kShown = 5, kLooked = 256;
  const std::vector<plc::Intersection> found =
      plc::find_intersections(plc.points.data(), plc.num_vertices(), tris, kLooked);
  if (found.empty()) return;
  std::vector<std::pair<std::pair<int, int>, std::string>> pairs;
  for (const plc::Intersection& x : found) {
    int fa = tris[static_cast<std::size_t>(x.triangle_a)].facet;
    int fb = tris[static_cast<std::size_t>(x.triangle_b)].facet;
    if (fa > fb) std::swap(fa, fb);
    auto it = std::find_if(pairs.begin(), pairs.end(),
                           [&](const auto& p) { return p.first == std::make_pair(fa, fb); });
    if (it == pairs.end()) {
      if (pairs.size() < kShown + 1) pairs.push_back({{fa, fb}, x.what});
    } else if (it->second == "touch") {
      it->second = x.what;
    }
  }
  std::string message = "the PLC intersects itself:";
  for (std::size_t i = 0; i < pairs.size() && i < kShown; ++i)
    message += (i ? "; " : " ") + std::string("facets ") + facet_name(plc, pairs[i].first.first) +
               " and " + facet_name(plc, pairs[i].first.second) + " " + pairs[i].second;
  if (pairs.size() > kShown || found.size() == kLooked) message += "; ...";
  throw Error(ErrorKind::Infeasible, message + " (-d lists every pair)");
}

// Largest distance of a Steiner point from its segment's line or facet's plane, in doubles
// (a report, not a decision).
double largest_steiner_offset(const CdtMesh& mesh, const plc::Plc& plc) {
  auto cross = [](const double* u, const double* w, double* c) {
    c[0] = u[1] * w[2] - u[2] * w[1];
    c[1] = u[2] * w[0] - u[0] * w[2];
    c[2] = u[0] * w[1] - u[1] * w[0];
  };
  auto dot = [](const double* u, const double* w) { return u[0] * w[0] + u[1] * w[1] + u[2] * w[2]; };
  double worst = 0;
  for (std::size_t v = mesh.num_input_points(); v < mesh.num_points(); ++v) {
    const VertexId id = static_cast<VertexId>(v);
    const double* p = mesh.point(id);
    const double* a = nullptr;
    double u[3], w[3], n[3], d = 0;
    if (mesh.kind(id) == PointKind::OnSegment) {
      const plc::Segment& s = plc.segments[static_cast<std::size_t>(mesh.owner(id))];
      a = plc.point(s.a);
      for (int k = 0; k < 3; ++k) {
        u[k] = plc.point(s.b)[k] - a[k];
        w[k] = p[k] - a[k];
      }
      cross(u, w, n);  // |u x w| / |u|: the distance from the segment's line
      d = std::sqrt(dot(n, n) / dot(u, u));
    } else if (mesh.kind(id) == PointKind::OnFacet) {
      const auto& tri = plc.facets[static_cast<std::size_t>(mesh.owner(id))].plane;
      a = plc.point(tri[0]);
      for (int k = 0; k < 3; ++k) {
        u[k] = plc.point(tri[1])[k] - a[k];
        w[k] = plc.point(tri[2])[k] - a[k];
      }
      cross(u, w, n);  // the plane's normal
      const double q[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
      d = std::fabs(dot(n, q)) / std::sqrt(dot(n, n));
    }
    if (d > worst) worst = d;
  }
  return worst;
}

// "3.1e-17 (0.56 ulp of 0.5)": the offset, and in units in the last place of the largest
// input coordinate, the scale the 8-ulp verification bound uses.
std::string offset_text(double offset, const plc::Plc& plc) {
  double largest = 0;
  for (double c : plc.points) largest = std::max(largest, std::fabs(c));
  const double ulp = std::nextafter(largest, INFINITY) - largest;
  return io::c_number(offset, 'g', 3) + " (" + io::c_number(ulp > 0 ? offset / ulp : 0.0, 'g', 3) +
         " ulp of " + io::c_number(largest, 'g', 3) + ")";
}

// Recovery places Steiner points at a + t (b - a) and compares points by their differences:
// an extent beyond the largest double makes those infinite (a PLC spanning -1.47e308 to
// 1.47e308 ran without end in insphere on infinite points). Refused up front instead.
void refuse_overflowing_extent(const plc::Plc& plc) {
  if (plc.num_vertices() == 0) return;
  for (int k = 0; k < 3; ++k) {
    double lo = plc.point(0)[k], hi = lo;
    for (std::size_t v = 0; v < plc.num_vertices(); ++v) {
      lo = std::min(lo, plc.point(static_cast<int>(v))[k]);
      hi = std::max(hi, plc.point(static_cast<int>(v))[k]);
    }
    if (!std::isfinite(hi - lo))
      throw Error(ErrorKind::Input, std::string("the PLC's ") + "xyz"[k] + " coordinates span " +
                                        io::c_number(lo, 'g', 3) + " to " +
                                        io::c_number(hi, 'g', 3) +
                                        ", wider than the largest double; scale the input down");
  }
}

// -Y: eight far corners around the PLC, so that no PLC face is on the convex hull and every
// Steiner point -Y takes out again has tets on both sides (suppress_steiner.h). They lie
// outside the domain, so no output tet uses them. The margin (1000 times the PLC's size) is cut
// so that the corners, and their differences with every point, stay finite: at 1e306 the far
// corners were infinite (flat tets, an Internal error).
void enclose_in_box(CdtMesh& mesh) {
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) lo[k] = hi[k] = mesh.point(0)[k];
  for (std::size_t v = 0; v < mesh.num_points(); ++v)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], mesh.point(static_cast<VertexId>(v))[k]);
      hi[k] = std::max(hi[k], mesh.point(static_cast<VertexId>(v))[k]);
    }
  double size = 0;
  for (int k = 0; k < 3; ++k) size = std::max(size, hi[k] - lo[k]);
  const double limit = std::numeric_limits<double>::max() / 4;
  double margin = 1000 * size;
  for (int k = 0; k < 3; ++k) margin = std::min({margin, limit - hi[k], lo[k] + limit});
  if (!(margin >= size))
    throw Error(ErrorKind::Input,
                "-Y: the PLC's coordinates (up to " +
                    io::c_number(std::max({std::fabs(lo[0]), std::fabs(lo[1]), std::fabs(lo[2]),
                                           std::fabs(hi[0]), std::fabs(hi[1]), std::fabs(hi[2])}),
                                 'g', 3) +
                    ") leave no room in the double range for the box -Y encloses it in");
  for (int corner = 0; corner < 8; ++corner) {
    double xyz[3];
    for (int k = 0; k < 3; ++k) xyz[k] = (corner >> k & 1) ? hi[k] + margin : lo[k] - margin;
    const VertexId v = mesh.add_point(xyz, PointKind::InVolume, -1);
    if (mesh.insert_vertex(v) != InsertStatus::Inserted)
      throw Error(ErrorKind::Internal, "-Y: a corner of the enclosing box could not be inserted");
  }
}

}  // namespace

MeshData mesh_plc(const Options& options, const MeshData& in, const LogSink& log,
                  report::Progress& progress) {
  const bool talk = !options.quiet && static_cast<bool>(log);
  const Clock::time_point start = Clock::now();
  if (talk) log("Opening the PLC: checking facets and segments...");
  progress.begin("plc", 0);
  plc::Plc plc = plc::build_plc(in, options);
  refuse_overflowing_extent(plc);
  const std::vector<plc::FacetTriangle> facet_triangles = plc::facet_triangles(plc);
  refuse_intersections(plc, facet_triangles);
  const std::size_t adopted = plc::adopt_loose_points(plc, facet_triangles);
  const std::size_t merged = options.no_merge ? 0 : plc::merge_coplanar_facets(plc);
  const double t_plc = seconds_since(start);

  if (talk) log("Delaunizing vertices...");
  Clock::time_point phase = Clock::now();
  progress.begin("delaunay", plc.num_vertices());
  CdtMesh mesh(plc.points, &progress);
  if (options.no_boundary_split > 0) enclose_in_box(mesh);
  const double t_delaunay = seconds_since(phase);

  if (talk) log("Recovering segments and facets...");
  phase = Clock::now();
  Recovery recovery(plc, mesh, options.max_steiner, &progress);
  recovery.run();
  SuppressStats suppressed;
  FlipStats suppress_flips;
  if (options.no_boundary_split > 0) {
    if (talk) log("Removing Steiner points from the boundary (-Y)...");
    const Domain conforming = carve_domain(mesh, plc, recovery.subfaces(), 0);
    InteriorRetries retries;
    suppressed = suppress_boundary_steiner(mesh, plc, recovery, conforming,
                                           options.no_boundary_split, &retries);
    // The interior points that replaced them sit close to the facets: flip towards Delaunay.
    if (suppressed.from_segments + suppressed.from_facets > 0) {
      // Flips change the stars of the interior points: try them again after each round, and
      // flip once more after the last removal.
      // Only the domain: the far box around it goes when the mesh is carved.
      for (int round = 0; round < 5; ++round) {
        const std::vector<char> kept = domain_tets(mesh, plc, recovery);
        const FlipStats f = restore_delaunay(mesh, recovery.segment_chains(), true, nullptr, &kept);
        suppress_flips.flips23 += f.flips23;
        suppress_flips.flips32 += f.flips32;
        suppress_flips.flips44 += f.flips44;
        if (round == 4) break;
        const std::size_t gone =
            remove_added_interior_points(mesh, plc, recovery, suppressed.first_added, &retries, true);
        suppressed.volume_removed += gone;
        if (gone == 0) break;
      }
    }
  }
  const double t_recovery = seconds_since(phase);

  if (talk) log("Removing exterior tetrahedra and holes, assigning regions...");
  phase = Clock::now();
  progress.begin("regions", 0);
  Domain domain = carve_domain(mesh, plc, recovery.subfaces(), options.region_attributes);
  ExtraPoints extra;
  if (options.insert_points && !in.add_points.empty()) {
    extra = insert_extra_points(mesh, domain, in.add_points);
    // A cavity left incomplete by a facet in the way leaves a face to flip (restore_delaunay.h).
    restore_delaunay(mesh, recovery.segment_chains());
    domain = carve_domain(mesh, plc, recovery.subfaces(), options.region_attributes);
  }
  const double t_carve = seconds_since(phase);

  if (options.check >= 1 && options.no_boundary_split > 0) {
    const BoundarySteinerCheck b =
        check_boundary_steiner(mesh, plc, recovery, domain, options.no_boundary_split);
    const std::string y = options.no_boundary_split >= 2 ? "-YY" : "-Y";
    if (b.violations > 0)
      throw Error(ErrorKind::Internal, y + " left Steiner points on the boundary it keeps: " +
                                           std::to_string(b.violations) +
                                           " faces and segment edges; " + b.first);
    if (talk)
      log("Checking " + y + ": " + std::to_string(b.faces) + " faces and " +
          std::to_string(b.segment_edges) + " segment edges of the kept facets have no Steiner " +
          "point: ok.");
  }
  if (options.check >= 2) {
    const CdtCheck c = check_constrained_delaunay(mesh, domain);
    // -Y trades the property for the boundary: the interior points that replace boundary
    // Steiner points, and the flips after them, need not restore it (reported, not required).
    if (c.violations > 0 && options.no_boundary_split == 0)
      throw Error(ErrorKind::Internal, "the mesh is not constrained Delaunay: " +
                                           std::to_string(c.violations) + " faces fail; " + c.first);
    if (talk && c.violations == 0)
      log("Checking constrained Delaunay property: " + std::to_string(c.checked_faces) +
          " faces off the facets locally Delaunay: ok.");
    if (talk && c.violations > 0)
      log("Checking constrained Delaunay property: " + std::to_string(c.violations) + " of " +
          std::to_string(c.checked_faces) +
          " faces off the facets are not locally Delaunay (not required with -Y).");
  }
  progress.begin("output", 0);
  MeshData out = output::build_plc_output(options, in, plc, mesh, recovery, domain);
  progress.end();
  if (talk) {
    const RecoveryStats& s = recovery.stats();
    std::size_t facets_in = in.facets.size();
    log("");
    log("Statistics:");
    log("");
    log("  Input points: " + std::to_string(in.num_points()));
    if (plc.duplicate_points > 0)
      log("  Duplicate points merged: " + std::to_string(plc.duplicate_points));
    log("  Input facets: " + std::to_string(facets_in));
    if (adopted > 0)
      log("  Points inside facets added to them: " + std::to_string(adopted));
    if (merged > 0)
      log("  Coplanar facets merged: " + std::to_string(merged) + " (-M keeps them apart)");
    log("  Segments: " + std::to_string(plc.segments.size()));
    log("  Input holes: " + std::to_string(plc.holes.size() / 3));
    log("  Input regions: " + std::to_string(plc.regions.size() / 5));
    log("");
    log("  Mesh points: " + std::to_string(out.num_points()));
    log("  Mesh tetrahedra: " + std::to_string(out.num_tets()));
    log("  Mesh faces on facets: " + std::to_string(out.num_trifaces()));
    // Net of what -Y took out again; volume points only where a kept tet uses them.
    std::vector<char> used(mesh.num_points(), 0);
    for (std::size_t t = 0; t < domain.region.size(); ++t)
      if (domain.region[t] >= 0)
        for (int k = 0; k < 4; ++k)
          used[static_cast<std::size_t>(mesh.tets().vertices(static_cast<TetId>(t))[k])] = 1;
    std::size_t in_volume = 0;
    for (std::size_t v = mesh.num_input_points(); v < mesh.num_points(); ++v)
      if (used[v] && mesh.kind(static_cast<VertexId>(v)) == PointKind::InVolume &&
          mesh.owner(static_cast<VertexId>(v)) < 0)  // -i points are counted below
        ++in_volume;
    log("  Steiner points on segments: " +
        std::to_string(s.steiner_on_segments - suppressed.from_segments));
    log("  Steiner points on facets: " +
        std::to_string(s.steiner_on_facets - suppressed.from_facets));
    log("  Steiner points in the volume: " + std::to_string(in_volume));
    if (options.no_boundary_split > 0)
      log("  -Y: " + std::to_string(suppressed.from_segments) + " segment and " +
          std::to_string(suppressed.from_facets) +
          " facet Steiner points of the recovery taken out again, " +
          std::to_string(suppressed.volume_points) + " points put off the boundary instead (" +
          std::to_string(suppressed.volume_removed) + " removed again, " +
          std::to_string(in_volume) + " inside the domain), then " +
          std::to_string(suppress_flips.flips23 + suppress_flips.flips32 + suppress_flips.flips44) +
          " flips (" + std::to_string(suppress_flips.flips44) + " of them 4-4)");
    if (options.insert_points)
      log("  Added points (-i): " + std::to_string(extra.inserted) + " inserted, " +
          std::to_string(extra.outside) + " outside the domain, " +
          std::to_string(extra.duplicate) + " on a vertex, " + std::to_string(extra.on_facet) +
          " on a facet, " + std::to_string(extra.refused) + " with no valid cavity (left out)");
    if (options.verbose > 0) {
      if (s.cavities + s.cavity_failures + s.region_retriangulated > 0)
        log("  Facet recovery by cavities: " + std::to_string(s.cavities) + " retriangulated (" +
            std::to_string(s.cavity_tets) + " tets, " + std::to_string(s.region_retriangulated) +
            " facet regions re-triangulated as the mesh has them), " +
            std::to_string(s.cavity_failures) + " gave up (a Steiner point instead); flips after: " +
            std::to_string(s.flips23 + s.flips32) + ", " + std::to_string(s.unflippable) +
            " faces not flippable");
      if (s.segments_missing > 0)
        log("  Segments missing from the Delaunay mesh: " + std::to_string(s.segments_missing) +
            " (" + std::to_string(s.segments_cospherical) + " only by cospherical points; " +
            "split points on those " + std::to_string(s.steiner_on_cospherical) +
            ", on the others " + std::to_string(s.steiner_on_other_missing) +
            "); subsegments recovered by flips: " + std::to_string(s.subsegments_flipped) +
            " (" + std::to_string(s.segment_flips23) + " 2-3 flips, " +
            std::to_string(s.segment_edge_removals) + " edge removals)");
      log("  Largest Steiner point offset from its segment or facet: " +
          offset_text(largest_steiner_offset(mesh, plc), plc));
      log("  Regions: " + std::to_string(domain.attribute.size()) +
          ", hole points used: " + std::to_string(domain.holes_used));
      // Not std::to_string(double): that is "%f" in the program's locale.
      const auto seconds = [](double t) { return io::c_number(t, 'f', 6); };
      log("  Time: PLC checks " + seconds(t_plc) + " s, Delaunay " + seconds(t_delaunay) +
          " s, recovery " + seconds(t_recovery) + " s, carving " + seconds(t_carve) + " s");
    }
  }
  return out;
}

}  // namespace tetmesh::cdt
