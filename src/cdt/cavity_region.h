// The missing region R of a facet that cavity retriangulation recovers (cavity_recovery.cpp),
// and the facet-plane geometry the cavity's steps ask about it.
//
// R is the connected set of the facet's missing subfaces around a seed, joined across edges
// that are not subsegments: its boundary edges are then mesh edges (subsegments, or edges of
// present subfaces). Decisions are exact: sides of the facet's plane by orient3d on the PLC's
// three plane points, turns and containment by orient2d in the facet's projection.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "cdt/cdt_mesh.h"
#include "plc/plc.h"

namespace tetmesh::cdt {

using Triple = std::array<VertexId, 3>;

// True when a and b hold the same triangles, whatever their order and orientation.
bool same_triangles(std::vector<Triple> a, std::vector<Triple> b);

class MissingRegion {
 public:
  // `missing`: the facet's missing subfaces (id, corners), in the facet's order; the seed is
  // among them. `plane`: the PLC's three points spanning the facet's plane. Empty when the
  // plane or a subface of R is flat in the facet's projection (nothing to orient by).
  static std::optional<MissingRegion> collect(const CdtMesh& mesh, const plc::PlcFacet& facet,
                                              const double* const plane[3], int seed,
                                              const std::vector<std::pair<int, Triple>>& missing,
                                              const std::unordered_set<std::uint64_t>& subsegments);

  // R's subfaces: ids in the order the search met them (seed first), their corners as stored,
  // and the same triangles oriented towards the upper side (where positive_orient(plane, x) > 0).
  const std::vector<int>& ids() const { return ids_; }
  bool has_id(int id) const { return id_set_.count(id) > 0; }
  const std::vector<Triple>& corners() const { return corners_; }
  const std::vector<Triple>& up() const { return up_; }
  // R's vertices, sorted.
  const std::vector<VertexId>& vertices() const { return vertices_; }
  bool has_vertex(VertexId v) const;
  // +1 above the facet's plane, -1 below, 0 on it; R's own vertices are on it by definition
  // (they may be a few ulps off when they are Steiner points). Cached: a cavity asks often.
  int side(VertexId v) const;
  // The sign of triangle t's turn in the facet's projection; equal to plane_turn() when t is
  // oriented upward.
  int turn(const Triple& t) const;
  int plane_turn() const { return plane_turn_; }
  // t oriented upward (t itself or t with two corners swapped).
  Triple upward(Triple t) const;
  // A triangle of R's vertices lies on R when its centroid (rounded: a choice, checked by
  // triangulated_by) lies in a subface of R, in the projection.
  bool covers(const Triple& t) const;
  // `faces` (upward) triangulate R: each turns like the plane, none twice, and together they
  // have R's outline, so they cover R exactly once.
  bool triangulated_by(const std::vector<Triple>& faces) const;

 private:
  explicit MissingRegion(const CdtMesh& mesh) : mesh_(&mesh) {}
  const CdtMesh* mesh_;
  std::vector<int> ids_;
  std::unordered_set<int> id_set_;
  std::vector<Triple> corners_, up_;
  std::vector<VertexId> vertices_;
  const double* plane_[3] = {nullptr, nullptr, nullptr};
  int axis_ = 0, plane_turn_ = 0;
  std::vector<std::pair<VertexId, VertexId>> outline_;  // R's directed boundary edges
  mutable std::unordered_map<VertexId, int> side_cache_;
};

}  // namespace tetmesh::cdt
