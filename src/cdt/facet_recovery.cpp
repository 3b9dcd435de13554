// Step 2 of recovery.h: every facet a union of marked mesh faces.
#include <algorithm>
#include <array>
#include <map>
#include <string>

#include "cdt/recovery.h"
#include "cdt/restore_delaunay.h"
#include "plc/projection.h"
#include "plc/triangulate_2d.h"
#include "predicates/predicates.h"
#include "tetmesh/error.h"

namespace tetmesh::cdt {
namespace {

using Triple = std::array<VertexId, 3>;

Triple sorted(const VertexId* v) {
  Triple t{v[0], v[1], v[2]};
  std::sort(t.begin(), t.end());
  return t;
}

// Circumcentre of triangle abc (in its plane), in floating point: only a Steiner point's
// position, never a decision.
void circumcentre(const double* a, const double* b, const double* c, double* out) {
  double ab[3], ac[3];
  for (int k = 0; k < 3; ++k) {
    ab[k] = b[k] - a[k];
    ac[k] = c[k] - a[k];
  }
  auto cross = [](const double* u, const double* v, double* w) {
    w[0] = u[1] * v[2] - u[2] * v[1];
    w[1] = u[2] * v[0] - u[0] * v[2];
    w[2] = u[0] * v[1] - u[1] * v[0];
  };
  double n[3], n_ab[3], ac_n[3];
  cross(ab, ac, n);
  cross(n, ab, n_ab);
  cross(ac, n, ac_n);
  const double ab2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
  const double ac2 = ac[0] * ac[0] + ac[1] * ac[1] + ac[2] * ac[2];
  const double n2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  for (int k = 0; k < 3; ++k) out[k] = a[k] + (ac2 * n_ab[k] + ab2 * ac_n[k]) / (2 * n2);
}

bool inside_diametral_sphere(const double* a, const double* b, const double* p) {
  double dot = 0;
  for (int k = 0; k < 3; ++k) dot += (p[k] - a[k]) * (p[k] - b[k]);
  return dot < 0;
}

}  // namespace

plc::Graph2d Recovery::facet_graph(int facet, const std::vector<VertexId>& verts) const {
  const std::size_t f = static_cast<std::size_t>(facet);
  const plc::PlcFacet& pf = plc_.facets[f];
  plc::Graph2d graph;
  graph.xy.reserve(2 * verts.size());
  std::size_t chain_edges = 0;
  for (int s : facet_segments_[f]) {
    const std::size_t n = chains_[static_cast<std::size_t>(s)].size();
    chain_edges += n > 0 ? n - 1 : 0;
  }
  graph.edges.reserve(2 * chain_edges);
  for (VertexId v : verts) {
    const plc::Point2 q = plc::drop_axis(mesh_.point(v), pf.drop_axis);
    graph.xy.push_back(q[0]);
    graph.xy.push_back(q[1]);
  }
  auto local = [&](VertexId v) {
    return static_cast<int>(std::lower_bound(verts.begin(), verts.end(), v) - verts.begin());
  };
  for (int s : facet_segments_[f]) {
    const auto& chain = chains_[static_cast<std::size_t>(s)];
    for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
      graph.edges.push_back(local(chain[i]));
      graph.edges.push_back(local(chain[i + 1]));
    }
  }
  for (std::size_t h = 0; h + 2 < pf.holes.size(); h += 3) {
    const plc::Point2 q = plc::drop_axis(&pf.holes[h], pf.drop_axis);
    graph.holes.push_back(q[0]);
    graph.holes.push_back(q[1]);
  }
  return graph;
}

void Recovery::triangulate_facet(int facet) {
  const std::size_t f = static_cast<std::size_t>(facet);
  // Sized once: most facets are triangles, and growing by push_back reallocated three times.
  std::size_t count = facet_points_[f].size();
  for (int s : facet_segments_[f]) count += chains_[static_cast<std::size_t>(s)].size();
  std::vector<VertexId> verts;
  verts.reserve(count);
  verts.insert(verts.end(), facet_points_[f].begin(), facet_points_[f].end());
  for (int s : facet_segments_[f]) {
    const std::vector<VertexId>& chain = chains_[static_cast<std::size_t>(s)];
    verts.insert(verts.end(), chain.begin(), chain.end());
  }
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());

  const std::vector<int> tris = plc::triangulate_2d(facet_graph(facet, verts));

  // Keep the ids (and marks) of subfaces that survive; retire the others. The old subfaces by
  // corners, sorted, the first of equal corners kept; each can be taken over once.
  std::vector<std::pair<Triple, int>> old;
  old.reserve(facet_subfaces_[f].size());
  for (int id : facet_subfaces_[f]) old.emplace_back(sorted(subfaces_[static_cast<std::size_t>(id)].v), id);
  auto by_corners = [](const std::pair<Triple, int>& x, const std::pair<Triple, int>& y) {
    return x.first < y.first;
  };
  std::stable_sort(old.begin(), old.end(), by_corners);
  old.erase(std::unique(old.begin(), old.end(),
                        [](const auto& x, const auto& y) { return x.first == y.first; }),
            old.end());
  std::vector<char> taken(old.size(), 0);
  std::vector<int> now;
  now.reserve(tris.size() / 3);
  for (std::size_t i = 0; i + 2 < tris.size(); i += 3) {
    Subface sf;
    for (int k = 0; k < 3; ++k) sf.v[k] = verts[static_cast<std::size_t>(tris[i + k])];
    sf.facet = facet;
    const std::pair<Triple, int> key{sorted(sf.v), 0};
    const auto it = std::lower_bound(old.begin(), old.end(), key, by_corners);
    const std::size_t at = static_cast<std::size_t>(it - old.begin());
    if (it != old.end() && it->first == key.first && !taken[at]) {
      now.push_back(it->second);
      taken[at] = 1;
      continue;
    }
    now.push_back(static_cast<int>(subfaces_.size()));
    subfaces_.push_back(sf);
    subface_marked_.push_back(0);
    subface_seen_.push_back(-1);
  }
  for (std::size_t i = 0; i < old.size(); ++i) {
    if (taken[i]) continue;
    const int id = old[i].second;
    unmark_subface(id);
    subfaces_[static_cast<std::size_t>(id)].facet = -1;
  }
  facet_subfaces_[f] = std::move(now);
}

void Recovery::unmark_subface(int id) {
  if (!subface_marked_[static_cast<std::size_t>(id)]) return;
  subface_marked_[static_cast<std::size_t>(id)] = 0;
  const Subface& sf = subfaces_[static_cast<std::size_t>(id)];
  const FaceHandle h = mesh_.find_face(sf.v[0], sf.v[1], sf.v[2]);
  if (h != delaunay::kNoFace && mesh_.face_mark(h) == id) mesh_.set_face_mark(h, kNoSubface);
}

void Recovery::unmark_facet_subfaces_near(int facet, const double* p, VertexId a, VertexId b) {
  const std::size_t f = static_cast<std::size_t>(facet);
  const int axis = plc_.facets[f].drop_axis;
  const plc::Point2 q = plc::drop_axis(p, axis);
  for (int id : facet_subfaces_[f]) {
    if (!subface_marked_[static_cast<std::size_t>(id)]) continue;
    const Subface& sf = subfaces_[static_cast<std::size_t>(id)];
    const bool has_a = sf.v[0] == a || sf.v[1] == a || sf.v[2] == a;
    const bool has_b = sf.v[0] == b || sf.v[1] == b || sf.v[2] == b;
    plc::Point2 t[3];
    for (int k = 0; k < 3; ++k) t[k] = plc::drop_axis(mesh_.point(sf.v[k]), axis);
    // Subfaces are counterclockwise in the facet's projection (triangulate_2d).
    const bool near = predicates::incircle(t[0].data(), t[1].data(), t[2].data(), q.data()) > 0;
    if ((a >= 0 && has_a && has_b) || near) unmark_subface(id);
  }
}

bool Recovery::refine_missing_subface(int facet, int id) {
  const std::size_t f = static_cast<std::size_t>(facet);
  const Subface sf = subfaces_[static_cast<std::size_t>(id)];
  // Copies: add_point may move the point array.
  double a[3], b[3], c[3];
  for (int k = 0; k < 3; ++k) {
    a[k] = mesh_.point(sf.v[0])[k];
    b[k] = mesh_.point(sf.v[1])[k];
    c[k] = mesh_.point(sf.v[2])[k];
  }
  double centre[3];
  circumcentre(a, b, c, centre);
  // A point in a subsegment's diametral sphere splits that subsegment instead (Ruppert's
  // rule): facet points then never crowd the facet's boundary.
  auto split_encroached = [&](const double* x) {
    for (int s : facet_segments_[f]) {
      const auto& chain = chains_[static_cast<std::size_t>(s)];
      for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
        if (inside_diametral_sphere(mesh_.point(chain[i]), mesh_.point(chain[i + 1]), x)) {
          split_subsegment(s, i);
          return true;
        }
      }
    }
    return false;
  };
  if (split_encroached(centre)) return true;
  // The circumcentre must lie in the facet (in a subface, in the projection); else the
  // centroid of the missing subface, which always does.
  const int axis = plc_.facets[f].drop_axis;
  const plc::Point2 q = plc::drop_axis(centre, axis);
  bool inside = false;
  for (int other : facet_subfaces_[f]) {
    const Subface& t = subfaces_[static_cast<std::size_t>(other)];
    plc::Point2 p[3];
    for (int k = 0; k < 3; ++k) p[k] = plc::drop_axis(mesh_.point(t.v[k]), axis);
    if (predicates::orient2d(p[0].data(), p[1].data(), q.data()) >= 0 &&
        predicates::orient2d(p[1].data(), p[2].data(), q.data()) >= 0 &&
        predicates::orient2d(p[2].data(), p[0].data(), q.data()) >= 0) {
      inside = true;
      break;
    }
  }
  double centroid[3];
  for (int k = 0; k < 3; ++k) centroid[k] = (a[k] + b[k] + c[k]) / 3;
  // The centroid is not checked for encroachment: it lies inside the missing subface, and
  // splitting the subsegments it encroaches instead cascades (pinion.off: 454 -> 1588 Steiner
  // points when it was tried).
  const double* candidates[2] = {inside ? centre : centroid, centroid};
  for (const double* x : candidates) {
    unmark_facet_subfaces_near(facet, x, -1, -1);
    const VertexId v = mesh_.add_point(x, PointKind::OnFacet, facet);
    if (mesh_.insert_vertex(v, mesh_.tet_of_vertex(sf.v[0])) == InsertStatus::Inserted) {
      charge_steiner_point();
      ++stats_.steiner_on_facets;
      if (protect_) ++not_cdt_steps_;
      facet_points_[f].push_back(v);
      facet_dirty_[f] = 1;
      return true;
    }
    mesh_.drop_last_point();
  }
  throw Error(ErrorKind::Infeasible,
              "cannot recover facet " +
                  std::to_string(plc_.facets[f].input_facet + plc_.first_number) +
                  ": no Steiner point in its missing subface can be inserted");
}

bool Recovery::subface_present(int id, FaceHandle& h) {
  const Subface& sf = subfaces_[static_cast<std::size_t>(id)];
  std::int64_t& seen = subface_seen_[static_cast<std::size_t>(id)];
  const std::int64_t last =
      std::min({mesh_.touched(sf.v[0]), mesh_.touched(sf.v[1]), mesh_.touched(sf.v[2])});
  if (seen >= 0 && last <= seen) return true;
  h = mesh_.find_face(sf.v[0], sf.v[1], sf.v[2]);
  if (h == delaunay::kNoFace) return false;
  seen = mesh_.epoch();
  return true;
}

// Marks the facet's subfaces that are mesh faces; returns whether all are.
bool Recovery::mark_present_subfaces(int facet, int& missing) {
  missing = -1;
  for (int id : facet_subfaces_[static_cast<std::size_t>(facet)]) {
    if (subface_marked_[static_cast<std::size_t>(id)]) continue;
    FaceHandle h = delaunay::kNoFace;
    if (!subface_present(id, h)) {
      if (missing < 0) missing = id;
      continue;
    }
    if (!protect_) continue;  // conforming mode: marks come at the end (run())
    if (h == delaunay::kNoFace) {
      const Subface& sf = subfaces_[static_cast<std::size_t>(id)];
      h = mesh_.find_face(sf.v[0], sf.v[1], sf.v[2]);
    }
    // A face already marked by another facet's identical subface stays with it (and then
    // this subface does not count as marked: unmarking the other must not hide it).
    if (mesh_.face_mark(h) == kNoSubface) mesh_.set_face_mark(h, id);
    subface_marked_[static_cast<std::size_t>(id)] = mesh_.face_mark(h) == id ? 1 : 0;
  }
  return missing < 0;
}

bool Recovery::recover_facets() {
  bool changed = false;
  for (std::size_t f = 0; f < plc_.facets.size(); ++f) {
    const int facet = static_cast<int>(f);
    progress_.step(f);
    for (;;) {
      // The facet's own subsegments first: a subface can only appear once its edges have.
      bool split = false;
      for (int s : facet_segments_[f]) {
        auto& chain = chains_[static_cast<std::size_t>(s)];
        for (std::size_t i = 0; i + 1 < chain.size();) {
          if (subsegment_present(s, i)) {
            ++i;
          } else if (recover_subsegment(s, i)) {
            split = true;
          }
        }
      }
      if (split || facet_dirty_[f]) {
        triangulate_facet(facet);
        facet_dirty_[f] = 0;
        changed = changed || split;
      }
      int missing = -1;
      if (mark_present_subfaces(facet, missing)) break;
      if (flip_to_mesh(facet, missing)) continue;
      if (cavity_) {
        if (recover_by_cavity(facet, missing)) {
          changed = true;  // another pass checks that nothing earlier went missing
          continue;
        }
        ++stats_.cavity_failures;
      }
      refine_missing_subface(facet, missing);
      changed = true;
    }
  }
  return changed;
}

std::vector<TetId> Recovery::tets_near_fills() const {
  const delaunay::TetMesh& m = mesh_.tets();
  std::vector<TetId> out;
  for (TetId t : fill_tets_) {
    if (m.is_dead(t)) continue;  // replaced by a later fill, whose tets are listed too
    out.push_back(t);
    for (int k = 0; k < 4; ++k) out.push_back(delaunay::tet_of(m.neighbor(t, k)));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void Recovery::run() {
  count_missing_segments();
  progress_.begin("segments", chains_.size());
  recover_segments(true);
  // Cavity mode: every segment a chain of Delaunay edges first (a split can remove a
  // subsegment found earlier); then, by the CDT theorem, the facets need no more points.
  // Constrained from here on: every subface found is marked at once.
  if (cavity_) {
    while (recover_segments()) {
    }
    protect_ = true;
  }

  // Each pass may split segments of facets already done; repeat until a pass changes nothing.
  progress_.begin("facets", plc_.facets.size());
  while (recover_facets() || recover_segments()) {
  }
  progress_.end();
  // The last pass changed nothing, so every subface is a face now: mark them all (in cavity
  // mode they are marked already; this checks it).
  protect_ = true;
  for (std::size_t f = 0; f < plc_.facets.size(); ++f) {
    int missing = -1;
    if (!mark_present_subfaces(static_cast<int>(f), missing))
      throw Error(ErrorKind::Internal, "CDT: a subface went missing after recovery");
  }
  stats_.shrunk_cavities = mesh_.insertions_shrunk();
  count_steiner_on_missing();

  // Without a shrunk cavity every insertion was exact Bowyer-Watson: the mesh is Delaunay. A
  // constrained insertion, or a cavity fill, may leave faces to flip (the fills are the CDT in
  // exact arithmetic, but their perturbation is their own; the flips are cheap).
  if (stats_.shrunk_cavities == 0 && not_cdt_steps_ == 0 && stats_.cavities == 0) return;
  // With cavity fills alone (no insertion after the first: each would count in
  // not_cdt_steps_), every face without a fill tet on either side is one of the Delaunay mesh
  // before the fills: only the fills' tets and their neighbours need looking at.
  std::vector<TetId> near_fills;
  const bool fills_only = stats_.shrunk_cavities == 0 && not_cdt_steps_ == 0;
  if (fills_only) near_fills = tets_near_fills();
  const FlipStats flips = restore_delaunay(mesh_, chains_, false, fills_only ? &near_fills : nullptr);
  stats_.flips23 = flips.flips23;
  stats_.flips32 = flips.flips32;
  stats_.unflippable = flips.stuck;
}

}  // namespace tetmesh::cdt
