#include "tetverify/verify_mesh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "tetmesh/error.h"

#include "checks.h"

namespace tetverify {
namespace {

using CheckFunction = CheckResult (*)(Context&);
struct NamedCheck {
  const char* name;
  CheckFunction run;
};

// Beyond this magnitude the checks' rounded measures (areas, volumes, Steiner bounds, in
// doubles) and their interval filters (up to 8th powers of coordinates, e.g. radius-edge)
// overflow: infinities, NaN (0 x inf) and wrong certain answers. Refused rather than guessed.
constexpr double kLargestCoordinate = 1e30;

void refuse_huge_coordinates(const std::vector<double>& xyz, const char* what, int first_number) {
  for (std::size_t i = 0; i < xyz.size(); ++i)
    if (std::fabs(xyz[i]) > kLargestCoordinate) {
      char text[64];
      std::snprintf(text, sizeof text, "%.17g", xyz[i]);
      throw tetmesh::Error(tetmesh::ErrorKind::Input,
                           std::string("coordinates too large to verify: ") + what + " " +
                               std::to_string(static_cast<long long>(i / 3) + first_number) +
                               " has coordinate " + text +
                               " (the exact checks need |coordinates| <= 1e30, past which "
                               "their rounded measures and filters overflow)");
    }
}

}  // namespace

std::vector<CheckResult> verify_mesh(const tetmesh::MeshData& mesh, const tetmesh::MeshData* input,
                                     const VerifyRequest& req) {
  if (input) check_input_plc(*input);
  CheckResult finite = check_finite_points(mesh, req.max_offenders);
  if (!finite.passed) return {finite};
  refuse_huge_coordinates(mesh.points, "mesh point", mesh.first_number);
  if (input) refuse_huge_coordinates(input->points, "input point", input->first_number);
  Context ctx(mesh, input, req);
  std::vector<CheckResult> out;
  auto wanted = [&req](const char* name) {
    return req.checks.empty() ||
           std::find(req.checks.begin(), req.checks.end(), name) != req.checks.end();
  };
  auto timed = [&ctx](CheckFunction check) {
    auto start = std::chrono::steady_clock::now();
    CheckResult r = check(ctx);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  auto run = [&](std::initializer_list<NamedCheck> checks) {
    for (const NamedCheck& c : checks)
      if (wanted(c.name)) out.push_back(timed(c.run));
  };
  // indices and orientation run whenever anything does: the other checks rely on them.
  CheckResult indices = timed(check_indices);
  CheckResult orientation = timed(check_orientation);
  if (req.validity) {
    if (wanted("indices") || !ctx.indices_ok) out.push_back(std::move(indices));
    if (wanted("orientation")) out.push_back(std::move(orientation));
    run({{"face_sharing", check_face_sharing},
         {"closed_boundary", check_closed_boundary},
         {"neighbors", check_neighbors},
         {"trifaces", check_trifaces},
         {"volume", check_volume}});
  } else if (!ctx.indices_ok) {
    out.push_back(std::move(indices));
  }
  const bool plc = ctx.input_is_plc();
  if (plc && req.plc_conformity)
    run({{"conformity", check_conformity},
         {"segments", check_segments},
         {"face_markers", check_face_markers}});
  if (plc && req.boundary_steiner > 0)
    run({{"boundary_steiner", check_boundary_steiner}});
  if (plc && req.cdt) run({{"constrained_delaunay", check_constrained_delaunay}});
  if (plc && req.regions) run({{"regions", check_regions}, {"holes", check_holes}});
  if (req.delaunay) {
    if (plc) {
      if (wanted("delaunay"))
        out.push_back(not_applicable("delaunay",
                                     "the input is a PLC: use the cdt request "
                                     "(tetcheck --cdt) for constrained Delaunay"));
    } else {
      run({{"delaunay", check_delaunay},
           {"vertex_set", check_vertex_set},
           {"convex_hull", check_convex_hull},
           {"cgal_identity", check_cgal_identity}});
    }
  }
  if (req.max_radius_edge > 0) run({{"radius_edge", check_radius_edge}});
  if (req.max_volume > 0) run({{"max_volume", check_max_volume}});
  if (req.size_bounds) {
    run({{"tet_volume_bounds", check_tet_volume_bounds}});
    if (plc)
      run({{"region_volume", check_region_volume},
           {"facet_area", check_facet_area},
           {"segment_length", check_segment_length}});
  }
  return out;
}

}  // namespace tetverify
