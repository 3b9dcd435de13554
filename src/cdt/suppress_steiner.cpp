#include "cdt/suppress_steiner.h"

#include <string>
#include <vector>

#include "cdt/remove_boundary_vertex.h"
#include "cdt/restore_delaunay.h"
#include "io/c_number.h"
#include "plc/plc_text.h"
#include "tetmesh/error.h"

namespace tetmesh::cdt {
namespace {

constexpr int kPersistentEars = 64;  // ears per part of a star in the last pass

// Facets with a subface between a kept tet and a removed one (or the hull).
std::vector<char> facets_bounding_domain(const CdtMesh& mesh, const Recovery& recovery,
                                         const Domain& domain) {
  std::vector<char> bounding(recovery.facet_subfaces().size(), 0);
  auto kept = [&](TetId t) { return domain.region[static_cast<std::size_t>(t)] >= 0; };
  for (std::size_t f = 0; f < bounding.size(); ++f)
    for (int id : recovery.facet_subfaces()[f]) {
      const Subface& sf = recovery.subfaces()[static_cast<std::size_t>(id)];
      const FaceHandle h = mesh.find_face(sf.v[0], sf.v[1], sf.v[2]);
      if (h == delaunay::kNoFace) continue;
      const TetId t = delaunay::tet_of(h), u = delaunay::tet_of(mesh.tets().neighbor(h));
      if (kept(t) != kept(u)) {
        bounding[f] = 1;
        break;
      }
    }
  return bounding;
}

}  // namespace

std::vector<char> domain_tets(const CdtMesh& mesh, const plc::Plc& plc, const Recovery& recovery) {
  const Domain domain = carve_domain(mesh, plc, recovery.subfaces(), 0);
  std::vector<char> kept(domain.region.size(), 0);
  for (std::size_t t = 0; t < kept.size(); ++t) kept[t] = domain.region[t] >= 0;
  return kept;
}

std::size_t remove_added_interior_points(CdtMesh& mesh, const plc::Plc& plc, Recovery& recovery,
                                         std::size_t first, InteriorRetries* retries,
                                         bool domain_only) {
  InteriorRetries local;
  if (!retries) retries = &local;
  auto star_of = [&](VertexId v) {
    std::vector<VertexId> star;
    mesh.for_each_tet_around(v, [&](TetId t) {
      star.push_back(t);
      const VertexId* c = mesh.tets().vertices(t);
      star.insert(star.end(), c, c + 4);
    });
    return star;
  };
  std::vector<char> kept;
  if (domain_only && first < mesh.num_points()) kept = domain_tets(mesh, plc, recovery);
  // An interior point's star has no marked face through it, so it lies in one part of the mesh;
  // removals in other parts do not move it from its part.
  auto in_domain = [&](VertexId v) {
    const TetId t = mesh.tet_of_vertex(v);
    return t >= 0 && static_cast<std::size_t>(t) < kept.size() && kept[static_cast<std::size_t>(t)];
  };
  std::vector<VertexId> inner;
  for (std::size_t v = first; v < mesh.num_points(); ++v)
    if (mesh.kind(static_cast<VertexId>(v)) == PointKind::InVolume &&
        mesh.owner(static_cast<VertexId>(v)) < 0 && (!domain_only || in_domain(static_cast<VertexId>(v))))
      inner.push_back(static_cast<VertexId>(v));
  // In passes: a removal changes its neighbours' stars.
  std::size_t removed = 0;
  for (bool progress = true; progress;) {
    progress = false;
    std::vector<VertexId> kept;
    for (VertexId v : inner) {
      std::vector<VertexId> star = star_of(v);
      auto known = retries->failed_star.find(v);
      if (known != retries->failed_star.end() && known->second == star) {
        kept.push_back(v);
        continue;
      }
      if (remove_interior_vertex(mesh, plc, recovery, v, kInteriorEars).removed) {
        ++removed;
        progress = true;
        retries->failed_star.erase(v);
      } else {
        kept.push_back(v);
        retries->failed_star[v] = std::move(star);
      }
    }
    inner = kept;
  }
  return removed;
}

SuppressStats suppress_boundary_steiner(CdtMesh& mesh, const plc::Plc& plc, Recovery& recovery,
                                        const Domain& domain, int level,
                                        InteriorRetries* retries) {
  std::vector<char> facet_kept = facets_bounding_domain(mesh, recovery, domain);
  if (level >= 2) facet_kept.assign(facet_kept.size(), 1);
  std::vector<char> segment_kept(plc.segments.size(), level >= 2 ? 1 : 0);
  for (std::size_t s = 0; s < plc.segments.size(); ++s)
    for (int f : plc.segments[s].facets)
      if (facet_kept[static_cast<std::size_t>(f)]) segment_kept[s] = 1;

  auto is_protected = [&](VertexId v) {
    const int owner = mesh.owner(v);
    switch (mesh.kind(v)) {
      case PointKind::OnSegment: return segment_kept[static_cast<std::size_t>(owner)] != 0;
      case PointKind::OnFacet: return facet_kept[static_cast<std::size_t>(owner)] != 0;
      default: return false;
    }
  };
  SuppressStats stats;
  stats.first_added = mesh.num_points();
  std::vector<VertexId> todo;
  for (std::size_t v = mesh.num_input_points(); v < mesh.num_points(); ++v)
    if (is_protected(static_cast<VertexId>(v))) todo.push_back(static_cast<VertexId>(v));
  // A removal changes its neighbours' stars, so a point that failed is tried again after the
  // others, while a pass removes something. When a pass removes nothing, the mesh is flipped
  // towards Delaunay (which changes the stars) and the points left are tried again; then once
  // more peeling many more ears: a thin part of a star, such as the wedge between two facets at
  // a small dihedral angle, can have no point that sees all of it (an empty kernel) and still
  // be filled by ears (the twisted prism of corpora/regressions). These stages come last, so
  // that what the default finds is never changed by them.
  std::string why;
  VertexId culprit = -1;
  enum Stage { kDefault, kFlipped, kPersistent, kStuck };
  int stage = kDefault;
  while (!todo.empty()) {
    std::vector<VertexId> failed;
    for (VertexId v : todo) {
      const PointKind kind = mesh.kind(v);
      const VertexRemoval r =
          remove_boundary_vertex(mesh, plc, recovery, v, stage == kPersistent ? kPersistentEars : kDefaultEars);
      if (!r.removed) {
        failed.push_back(v);
        why = r.why;
        culprit = v;
        continue;
      }
      ++(kind == PointKind::OnSegment ? stats.from_segments : stats.from_facets);
      stats.volume_points += r.volume_points;
    }
    if (failed.size() == todo.size()) {
      if (++stage == kStuck) break;
      // Taking out the interior points added so far, and flips, change the stars of the
      // points left; then ears, many more of them.
      if (stage == kFlipped) {
        stats.volume_removed += remove_added_interior_points(mesh, plc, recovery, stats.first_added, retries);
        restore_delaunay(mesh, recovery.segment_chains(), true);
        stats.volume_removed += remove_added_interior_points(mesh, plc, recovery, stats.first_added, retries);
      }
    } else {
      stage = kDefault;
    }
    todo = failed;
  }
  if (todo.empty()) {
    stats.volume_removed +=
        remove_added_interior_points(mesh, plc, recovery, stats.first_added, retries, true);
    return stats;
  }
  const double* p = mesh.point(culprit);
  auto point_name = [&](int v) {
    return std::to_string(plc.input_of_vertex[static_cast<std::size_t>(v)] + plc.first_number);
  };
  std::string where;
  if (mesh.kind(culprit) == PointKind::OnSegment) {
    const plc::Segment& s = plc.segments[static_cast<std::size_t>(mesh.owner(culprit))];
    where = "segment " + point_name(s.a) + "-" + point_name(s.b);
  } else {
    const int input = plc.facets[static_cast<std::size_t>(mesh.owner(culprit))].input_facet;
    where = "facet " + std::to_string(input + plc.first_number) +
            plc::facet_place_note(plc.sources, input);
  }
  throw Error(ErrorKind::Infeasible,
              std::string(level >= 2 ? "-YY" : "-Y") + ": " + std::to_string(todo.size()) +
                  " Steiner point(s) cannot be kept off the boundary; the one at (" +
                  io::c_number(p[0], 'g', 17) + ", " + io::c_number(p[1], 'g', 17) + ", " +
                  io::c_number(p[2], 'g', 17) + ") on " + where + ": " + why);
}

}  // namespace tetmesh::cdt
