// Recovering a facet's missing subfaces by cavity retriangulation (part of step 2 of
// recovery.h, after the 2D flips; Si and Gaertner, "Meshing piecewise linear complexes by
// constrained Delaunay tetrahedralizations", 2005; Si and Shewchuk 2014 for why the result is
// the CDT when the mesh was one: tets that do not cross the new facet stay constrained
// Delaunay).
//
// The steps, each in its own function:
//  1. collect R, the connected missing region around the seed subface (cavity_region.h);
//  2. collect the cavity, the tets crossing R (cavity_tets.h);
//  3. split it by R into a part above the facet and a part below;
//  4. fill each part: the cone from its apex when it has a single vertex off R (most do),
//     else the Delaunay tetrahedralization of its vertices (cavity_fill.h);
//  5. check that the fills meet on one triangulation of R, which with the faces the mesh
//     already has on R outside the cavity triangulates R exactly (same outline, each face
//     turning like the facet: where R's points are cocircular the facet's 2D triangulation and
//     the 3D perturbation may pick different ones); a boundary face a fill lacks instead
//     enlarges its part by the tet behind it (when that tet lies wholly on the part's side),
//     and the round repeats from 3;
//  6. commit: when no vertex, subsegment or marked face is lost, replace the cavity's tets and
//     adopt the fills' triangulation of R as its subfaces.
// Anything unexpected gives up with the mesh unchanged, and the caller falls back to a Steiner
// point.
#include <algorithm>
#include <optional>
#include <unordered_set>

#include "cdt/cavity_fill.h"
#include "cdt/cavity_region.h"
#include "cdt/cavity_tets.h"
#include "cdt/recovery.h"

namespace tetmesh::cdt {
namespace {

// Bounds one attempt's work only. A give-up puts a facet Steiner point in, and the next attempt
// meets the same cavity again, so a low bound costs far more than it saves: at 20000,
// corpora/regressions/facet-crossed-by-20000-tets.poly.gz gave up 383 times (347 facet points,
// 12.6 s) where one cavity of 20204 tets recovers the facet (0 facet points, 0.19 s).
constexpr std::size_t kMaxCavityTets = std::size_t{1} << 22;
constexpr int kMaxEnlargements = 64;

// Step 4. `cones`: a part with an apex may be filled as a cone; only when the mesh has no face
// of its own on R outside the cavity (the cone's base must then be all of R). Over R's
// subfaces, or over the other part's Delaunay triangulation of R when that part has no apex;
// a cone that fails its check falls back to the Delaunay fill.
void fill_parts(const CdtMesh& mesh, const CavityParts& parts, const MissingRegion& region,
                bool cones, delaunay::DelaunayBuilder& builder, CavityFill fill[2]) {
  auto on_region = [&](const Triple& t) { return region.covers(t); };
  for (int part = 0; part < 2; ++part)
    if (parts.apex[part] < 0 || !cones)
      fill[part] = fill_cavity(mesh, parts.vertices[part], parts.boundary[part], on_region, &builder);
  if (!cones) return;
  for (int part = 0; part < 2; ++part) {
    if (parts.apex[part] < 0) continue;
    const int other = 1 - part;
    std::vector<Triple> base = region.up();
    if (parts.apex[other] < 0) {
      if (!fill[other].ok) continue;  // nothing to build on: the other part enlarges first
      base = fill[other].region_faces;
      if (other == 1)
        for (Triple& t : base) std::swap(t[1], t[2]);  // below's faces point down: turn them up
    }
    fill[part] = cone_fill(mesh, parts.apex[part], base, part == 1, parts.boundary[part]);
    if (!fill[part].ok)
      fill[part] = fill_cavity(mesh, parts.vertices[part], parts.boundary[part], on_region, &builder);
  }
}

// Step 5: the triangulation of R both fills meet on, with the mesh's own faces on R outside
// the cavity added (upward), when together they triangulate R.
std::optional<std::vector<Triple>> shared_triangulation(const CavityFill fill[2],
                                                        const MissingRegion& region,
                                                        const std::vector<Triple>& outside) {
  std::vector<Triple> below = fill[1].region_faces;
  for (Triple& t : below) std::swap(t[1], t[2]);
  if (!same_triangles(below, fill[0].region_faces)) return std::nullopt;
  std::vector<Triple> faces = fill[0].region_faces;
  faces.insert(faces.end(), outside.begin(), outside.end());
  if (!region.triangulated_by(faces)) return std::nullopt;
  return faces;
}

}  // namespace

const std::unordered_set<std::uint64_t>& Recovery::subsegment_keys() {
  if (subsegment_keys_version_ != chains_version_) {
    subsegment_keys_.clear();
    for (const auto& chain : chains_)
      for (std::size_t i = 0; i + 1 < chain.size(); ++i)
        subsegment_keys_.insert(edge_key(chain[i], chain[i + 1]));
    subsegment_keys_version_ = chains_version_;
  }
  return subsegment_keys_;
}

void Recovery::adopt_region_triangulation(int facet, const MissingRegion& region,
                                          const std::vector<Triple>& faces) {
  if (same_triangles(faces, region.up())) return;
  std::vector<int>& list = facet_subfaces_[static_cast<std::size_t>(facet)];
  list.erase(std::remove_if(list.begin(), list.end(), [&](int id) { return region.has_id(id); }),
             list.end());
  for (int id : region.ids()) subfaces_[static_cast<std::size_t>(id)].facet = -1;
  const bool ccw = region.plane_turn() > 0;
  for (const Triple& t : faces) {
    list.push_back(static_cast<int>(subfaces_.size()));
    // Stored counterclockwise in the projection, as triangulate_2d gives them.
    subfaces_.push_back({{t[0], ccw ? t[1] : t[2], ccw ? t[2] : t[1]}, facet});
    subface_marked_.push_back(0);
    subface_seen_.push_back(-1);
  }
  ++stats_.region_retriangulated;
}

bool Recovery::recover_by_cavity(int facet, int seed) {
  const std::size_t f = static_cast<std::size_t>(facet);
  const std::unordered_set<std::uint64_t>& subsegments = subsegment_keys();

  // 1. R.
  std::vector<std::pair<int, Triple>> missing;
  for (int id : facet_subfaces_[f]) {
    if (subface_marked_[static_cast<std::size_t>(id)]) continue;
    FaceHandle h = delaunay::kNoFace;
    if (subface_present(id, h)) continue;
    const VertexId* v = subfaces_[static_cast<std::size_t>(id)].v;
    missing.push_back({id, {v[0], v[1], v[2]}});
  }
  const plc::PlcFacet& pf = plc_.facets[f];
  const double* const plane[3] = {plc_.point(pf.plane[0]), plc_.point(pf.plane[1]),
                                  plc_.point(pf.plane[2])};
  const std::optional<MissingRegion> region =
      MissingRegion::collect(mesh_, pf, plane, seed, missing, subsegments);
  if (!region) return false;

  // 2. The cavity. None: the mesh may cover R with faces of its own already.
  std::optional<Cavity> cavity = collect_cavity(mesh_, *region, kMaxCavityTets);
  if (!cavity) return false;
  if (cavity->tets.empty()) {
    const std::vector<Triple> faces = mesh_faces_on_region(mesh_, *region, *cavity);
    if (faces.empty() || !region->triangulated_by(faces)) return false;
    adopt_region_triangulation(facet, *region, faces);
    return true;
  }

  // 3-5, enlarging until both parts are filled.
  std::vector<std::array<VertexId, 4>> fresh;
  std::vector<Triple> region_faces;
  for (int round = 0;; ++round) {
    if (round > kMaxEnlargements || cavity->tets.size() > kMaxCavityTets) return false;
    const std::optional<CavityParts> parts = split_cavity(mesh_, *cavity, *region);
    if (!parts) return false;
    // The mesh's faces on R outside the cavity: asked for at most once a round (the cavity
    // grows between rounds).
    std::optional<std::vector<Triple>> outside_faces;
    auto outside = [&]() -> const std::vector<Triple>& {
      if (!outside_faces) outside_faces = mesh_faces_on_region(mesh_, *region, *cavity);
      return *outside_faces;
    };
    const bool has_apex = parts->apex[0] >= 0 || parts->apex[1] >= 0;
    CavityFill fill[2];
    fill_parts(mesh_, *parts, *region, has_apex && outside().empty(), fill_builder_, fill);
    if (fill[0].ok && fill[1].ok) {
      std::optional<std::vector<Triple>> faces = shared_triangulation(fill, *region, outside());
      if (!faces) return false;
      region_faces = std::move(*faces);
      fresh = std::move(fill[0].tets);
      fresh.insert(fresh.end(), fill[1].tets.begin(), fill[1].tets.end());
      break;
    }
    if (!enlarge_cavity(mesh_, *parts, fill, *region, *cavity)) return false;
  }

  // 6.
  if (!keeps_everything(mesh_, *cavity, fresh, subsegments)) return false;
  for (TetId t : mesh_.replace_tets(cavity->tets, fresh)) fill_tets_.push_back(t);
  adopt_region_triangulation(facet, *region, region_faces);
  ++stats_.cavities;
  stats_.cavity_tets += fresh.size();
  return true;
}

}  // namespace tetmesh::cdt
