// Matching a facet's triangulation to the mesh by 2D flips (part of step 2 of recovery.h).
//
// Four cocircular facet vertices (every square facet) have two Delaunay triangulations; the
// facet's 2D triangulation and the tetrahedralization's symbolic perturbation may pick
// different ones, and then the subfaces are "missing" although the mesh already covers the
// facet with the other pair. Flipping the facet's edge a-b to c-d when the mesh has both faces
// (a, c, d) and (b, c, d) adopts the mesh's choice; no Steiner point is needed.
#include <map>
#include <set>
#include <utility>

#include "cdt/recovery.h"
#include "plc/projection.h"
#include "predicates/predicates.h"

namespace tetmesh::cdt {
namespace {

std::pair<VertexId, VertexId> key(VertexId a, VertexId b) {
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

}  // namespace

bool Recovery::flip_to_mesh(int facet, int id) {
  const std::size_t f = static_cast<std::size_t>(facet);
  std::set<std::pair<VertexId, VertexId>> constraints;
  for (int s : facet_segments_[f]) {
    const auto& chain = chains_[static_cast<std::size_t>(s)];
    for (std::size_t i = 0; i + 1 < chain.size(); ++i) constraints.insert(key(chain[i], chain[i + 1]));
  }
  const Subface t = subfaces_[static_cast<std::size_t>(id)];
  const int axis = plc_.facets[f].drop_axis;
  for (int e = 0; e < 3; ++e) {
    const VertexId a = t.v[e], b = t.v[(e + 1) % 3], c = t.v[(e + 2) % 3];
    if (constraints.count(key(a, b))) continue;
    for (std::size_t slot = 0; slot < facet_subfaces_[f].size(); ++slot) {
      const int other = facet_subfaces_[f][slot];
      if (other == id) continue;
      const Subface& u = subfaces_[static_cast<std::size_t>(other)];
      int has = 0;
      VertexId d = -1;
      for (int k = 0; k < 3; ++k) {
        if (u.v[k] == a || u.v[k] == b)
          ++has;
        else
          d = u.v[k];
      }
      if (has != 2) continue;
      // a-b is crossed by c-d (the quad is strictly convex) in the facet's projection.
      const plc::Point2 pa = plc::drop_axis(mesh_.point(a), axis);
      const plc::Point2 pb = plc::drop_axis(mesh_.point(b), axis);
      const plc::Point2 pc = plc::drop_axis(mesh_.point(c), axis);
      const plc::Point2 pd = plc::drop_axis(mesh_.point(d), axis);
      const double s1 = predicates::orient2d(pc.data(), pd.data(), pa.data());
      const double s2 = predicates::orient2d(pc.data(), pd.data(), pb.data());
      if (!((s1 > 0 && s2 < 0) || (s1 < 0 && s2 > 0))) continue;
      if (mesh_.find_face(a, c, d) == delaunay::kNoFace) continue;
      if (mesh_.find_face(b, c, d) == delaunay::kNoFace) continue;
      // Replace (a, b, c) and (b, a, d) by (a, d, c) and (b, c, d), counterclockwise as before.
      unmark_subface(other);
      subfaces_[static_cast<std::size_t>(other)].facet = -1;
      subfaces_[static_cast<std::size_t>(id)].facet = -1;
      const int first = static_cast<int>(subfaces_.size());
      subfaces_.push_back({{a, d, c}, facet});
      subfaces_.push_back({{b, c, d}, facet});
      subface_marked_.push_back(0);
      subface_marked_.push_back(0);
      subface_seen_.push_back(-1);
      subface_seen_.push_back(-1);
      std::vector<int>& list = facet_subfaces_[f];
      for (int& x : list) {
        if (x == id) x = first;
        else if (x == other) x = first + 1;
      }
      return true;
    }
  }
  return false;
}

}  // namespace tetmesh::cdt
