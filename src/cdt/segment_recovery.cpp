// Step 1 of recovery.h: every subsegment an edge of the mesh, by splitting.
#include <algorithm>
#include <cmath>
#include <string>

#include "cdt/recovery.h"
#include "cdt/segment_flips.h"
#include "cdt/split_beside_vertex.h"
#include "io/c_number.h"
#include "tetmesh/error.h"

namespace tetmesh::cdt {
namespace {

double distance(const double* a, const double* b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// Where to split a-b, as a fraction of the way from a. With exactly one input endpoint the
// split lies on a sphere of power-of-two radius around it (concentric shells), between a
// quarter and three quarters of the length; otherwise at the middle.
double split_fraction(const CdtMesh& mesh, VertexId a, VertexId b) {
  const bool a_input = mesh.kind(a) == PointKind::Input;
  const bool b_input = mesh.kind(b) == PointKind::Input;
  if (a_input == b_input) return 0.5;
  const double length = distance(mesh.point(a), mesh.point(b));
  if (!(length > 0)) return 0.5;
  const double shell = std::exp2(std::round(std::log2(length / 2)));
  double t = shell / length;
  if (t < 0.25 || t > 0.75) t = 0.5;
  return a_input ? t : 1 - t;
}

}  // namespace

Recovery::Recovery(const plc::Plc& plc, CdtMesh& mesh, long max_steiner,
                   report::Progress* progress)
    : plc_(plc), mesh_(mesh), progress_(progress ? *progress : idle_progress_) {
  const std::size_t n = plc.num_vertices() + plc.segments.size();
  budget_ = max_steiner >= 0 ? static_cast<std::size_t>(max_steiner) : 50 * n + 100000;
  chains_.resize(plc.segments.size());
  chain_seen_.assign(plc.segments.size(), {-1});
  for (std::size_t s = 0; s < plc.segments.size(); ++s)
    chains_[s] = {plc.segments[s].a, plc.segments[s].b};
  facet_segments_.resize(plc.facets.size());
  for (std::size_t s = 0; s < plc.segments.size(); ++s)
    for (int f : plc.segments[s].facets)
      facet_segments_[static_cast<std::size_t>(f)].push_back(static_cast<int>(s));
  facet_points_.resize(plc.facets.size());
  for (std::size_t f = 0; f < plc.facets.size(); ++f)
    for (const auto& polygon : plc.facets[f].polygons)
      if (polygon.size() == 1) facet_points_[f].push_back(polygon[0]);
  facet_subfaces_.resize(plc.facets.size());
  facet_dirty_.assign(plc.facets.size(), 1);
}

void Recovery::charge_steiner_point() {
  if (steiner_ >= budget_) {
    throw Error(ErrorKind::Infeasible,
                "boundary recovery needs more than " + std::to_string(budget_) +
                    " Steiner points (the -S budget); the PLC may have features far smaller "
                    "than its size, or raise -S");
  }
  ++steiner_;
}

void Recovery::split_subsegment(int segment, std::size_t index) {
  std::vector<VertexId>& chain = chains_[static_cast<std::size_t>(segment)];
  const VertexId a = chain[index], b = chain[index + 1];
  // Copies: add_point below may move the point array (a failed try then retries from here).
  const double pa[3] = {mesh_.point(a)[0], mesh_.point(a)[1], mesh_.point(a)[2]};
  const double pb[3] = {mesh_.point(b)[0], mesh_.point(b)[1], mesh_.point(b)[2]};
  // A few fallback fractions for the rare split point that rounds onto a vertex or that no
  // valid cavity accepts; after the first that rounds onto a vertex, points beside it.
  std::vector<Point3> tries;
  for (double t : {split_fraction(mesh_, a, b), 0.5, 0.375, 0.625, 0.3, 0.7})
    tries.push_back({pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1]),
                     pa[2] + t * (pb[2] - pa[2])});
  const plc::Segment& whole = plc_.segments[static_cast<std::size_t>(segment)];
  bool blocked = false;
  Point3 blocker{};
  for (std::size_t i = 0; i < tries.size(); ++i) {
    const Point3 x = tries[i];
    if ((x[0] == pa[0] && x[1] == pa[1] && x[2] == pa[2]) ||
        (x[0] == pb[0] && x[1] == pb[1] && x[2] == pb[2]))
      continue;
    for (int f : plc_.segments[static_cast<std::size_t>(segment)].facets) {
      unmark_facet_subfaces_near(f, x.data(), a, b);
    }
    const VertexId s = mesh_.add_point(x.data(), PointKind::OnSegment, segment);
    const InsertStatus status = mesh_.insert_vertex(s, mesh_.tet_of_vertex(a));
    if (status == InsertStatus::Duplicate && !blocked) {
      blocked = true;
      blocker = x;
      const std::vector<Point3> beside = split_points_beside(
          x.data(), plc_.point(whole.a), plc_.point(whole.b), pa, pb);
      tries.insert(tries.begin() + static_cast<std::ptrdiff_t>(i) + 1, beside.begin(),
                   beside.end());
    }
    if (status != InsertStatus::Inserted) {
      mesh_.drop_last_point();
      continue;
    }
    charge_steiner_point();
    ++stats_.steiner_on_segments;
    if (protect_) ++not_cdt_steps_;
    const bool keys_current = subsegment_keys_version_ == chains_version_;
    chain.insert(chain.begin() + static_cast<std::ptrdiff_t>(index) + 1, s);
    ++chains_version_;
    if (keys_current) {  // kept up to date here: the flips ask for them after every split
      subsegment_keys_.erase(edge_key(a, b));
      subsegment_keys_.insert(edge_key(a, s));
      subsegment_keys_.insert(edge_key(s, b));
      subsegment_keys_version_ = chains_version_;
    }
    auto& seen = chain_seen_[static_cast<std::size_t>(segment)];
    seen[index] = -1;
    seen.insert(seen.begin() + static_cast<std::ptrdiff_t>(index) + 1, -1);
    for (int f : plc_.segments[static_cast<std::size_t>(segment)].facets)
      facet_dirty_[static_cast<std::size_t>(f)] = 1;
    return;
  }
  const int first = plc_.first_number;
  auto number = [&](int v) {
    return std::to_string(plc_.input_of_vertex[static_cast<std::size_t>(v)] + first);
  };
  const std::string name = "segment " + number(whole.a) + "-" + number(whole.b);
  if (!blocked)
    throw Error(ErrorKind::Infeasible,
                "cannot split " + name + ": no split point near its middle can be inserted");
  // The vertex the split rounded onto (searched only here, on the way out).
  std::string vertex = "a Steiner point";
  for (std::size_t v = 0; v < plc_.num_vertices(); ++v)
    if (plc_.point(static_cast<int>(v))[0] == blocker[0] &&
        plc_.point(static_cast<int>(v))[1] == blocker[1] &&
        plc_.point(static_cast<int>(v))[2] == blocker[2])
      vertex = "point " + number(static_cast<int>(v));
  throw Error(ErrorKind::Infeasible,
              "cannot split " + name + ": " + vertex + " at (" + io::c_number(blocker[0], 'g', 17) +
                  ", " + io::c_number(blocker[1], 'g', 17) + ", " +
                  io::c_number(blocker[2], 'g', 17) +
                  ") lies within rounding of it and no split point near it can be inserted");
}

bool Recovery::subsegment_present(int segment, std::size_t i) {
  const auto& chain = chains_[static_cast<std::size_t>(segment)];
  std::int64_t& seen = chain_seen_[static_cast<std::size_t>(segment)][i];
  const VertexId u = chain[i], w = chain[i + 1];
  if (seen >= 0 && std::min(mesh_.touched(u), mesh_.touched(w)) <= seen) return true;
  if (!mesh_.find_edge(u, w)) return false;
  seen = mesh_.epoch();
  return true;
}

bool Recovery::recover_segments(bool report) {
  bool changed = false;
  for (std::size_t s = 0; s < chains_.size(); ++s) {
    if (report) progress_.step(s);
    // A split adds one subsegment and moves on to re-check both halves.
    for (std::size_t i = 0; i + 1 < chains_[s].size();) {
      if (subsegment_present(static_cast<int>(s), i)) {
        ++i;
        continue;
      }
      if (recover_subsegment(static_cast<int>(s), i)) changed = true;
    }
  }
  return changed;
}

bool Recovery::recover_subsegment(int segment, std::size_t index) {
  // Flips enough for the cospherical clusters seen on the corpora (a handful each); the
  // bound only stops a flip sequence that goes round in circles.
  constexpr std::size_t kMaxFlips = 64;
  const auto& chain = chains_[static_cast<std::size_t>(segment)];
  const VertexId a = chain[index], b = chain[index + 1];
  // Only where a sphere through a and b may be empty (segment_flips.h): elsewhere no flip
  // that keeps the mesh Delaunay can give a-b, and the mesh is left exactly as it was.
  if (segment_flips_ && (cospherical_around(mesh_, a, b) || cospherical_around(mesh_, b, a))) {
    SegmentFlipStats flips;
    const bool found = flip_in_segment(mesh_, a, b, subsegment_keys(), kMaxFlips, flips);
    stats_.segment_flips23 += flips.flips23;
    stats_.segment_edge_removals += flips.edge_removals;
    if (found) {
      ++stats_.subsegments_flipped;
      return false;
    }
  }
  split_subsegment(segment, index);
  return true;
}

void Recovery::count_missing_segments() {
  segment_missing_.assign(chains_.size(), 0);
  for (std::size_t s = 0; s < chains_.size(); ++s) {
    // subsegment_present caches the find, so recover_segments does not search again.
    if (subsegment_present(static_cast<int>(s), 0)) continue;
    const VertexId a = chains_[s].front(), b = chains_[s].back();
    ++stats_.segments_missing;
    const bool cospherical = cospherical_around(mesh_, a, b);
    segment_missing_[s] = cospherical ? 1 : 2;
    if (cospherical) ++stats_.segments_cospherical;
  }
}

void Recovery::count_steiner_on_missing() {
  for (std::size_t s = 0; s < chains_.size(); ++s) {
    const std::size_t points = chains_[s].size() - 2;
    if (segment_missing_[s] == 1) stats_.steiner_on_cospherical += points;
    if (segment_missing_[s] == 2) stats_.steiner_on_other_missing += points;
  }
}

}  // namespace tetmesh::cdt
