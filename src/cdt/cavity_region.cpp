#include "cdt/cavity_region.h"

#include <algorithm>
#include <unordered_map>

#include "plc/projection.h"
#include "predicates/predicates.h"

namespace tetmesh::cdt {
namespace {

int sign(double x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); }

int projected_sign(const double* a, const double* b, const double* c, int axis) {
  const plc::Point2 qa = plc::drop_axis(a, axis), qb = plc::drop_axis(b, axis),
                    qc = plc::drop_axis(c, axis);
  return sign(predicates::orient2d(qa.data(), qb.data(), qc.data()));
}

std::vector<Triple> sorted_triples(std::vector<Triple> tris) {
  for (Triple& t : tris) std::sort(t.begin(), t.end());
  std::sort(tris.begin(), tris.end());
  return tris;
}

// The directed boundary edges of a set of consistently oriented triangles (interior edges
// cancel), sorted.
std::vector<std::pair<VertexId, VertexId>> outline(const std::vector<Triple>& tris) {
  std::vector<std::pair<VertexId, VertexId>> edges;
  for (const Triple& t : tris)
    for (std::size_t k = 0; k < 3; ++k) edges.emplace_back(t[k], t[(k + 1) % 3]);
  std::sort(edges.begin(), edges.end());
  std::vector<std::pair<VertexId, VertexId>> kept;
  for (const auto& e : edges)
    if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(e.second, e.first)))
      kept.push_back(e);
  return kept;
}

}  // namespace

bool same_triangles(std::vector<Triple> a, std::vector<Triple> b) {
  return sorted_triples(std::move(a)) == sorted_triples(std::move(b));
}

std::optional<MissingRegion> MissingRegion::collect(
    const CdtMesh& mesh, const plc::PlcFacet& facet, const double* const plane[3], int seed,
    const std::vector<std::pair<int, Triple>>& missing,
    const std::unordered_set<std::uint64_t>& subsegments) {
  MissingRegion r(mesh);
  // Breadth first from the seed across the missing subfaces' shared edges.
  std::unordered_map<std::uint64_t, std::vector<int>> by_edge;
  std::unordered_map<int, Triple> corners_of;
  for (const auto& [id, v] : missing) {
    corners_of.emplace(id, v);
    for (std::size_t k = 0; k < 3; ++k) by_edge[edge_key(v[k], v[(k + 1) % 3])].push_back(id);
  }
  r.ids_.push_back(seed);
  r.id_set_.insert(seed);
  if (!corners_of.count(seed)) return std::nullopt;  // the caller found it missing
  for (std::size_t i = 0; i < r.ids_.size(); ++i) {
    const Triple v = corners_of.at(r.ids_[i]);
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint64_t key = edge_key(v[k], v[(k + 1) % 3]);
      if (subsegments.count(key)) continue;
      const auto it = by_edge.find(key);
      if (it == by_edge.end()) continue;
      for (int other : it->second)
        if (r.id_set_.insert(other).second) r.ids_.push_back(other);
    }
  }
  for (int id : r.ids_) {
    r.corners_.push_back(corners_of.at(id));
    for (VertexId v : r.corners_.back()) r.vertices_.push_back(v);
  }
  std::sort(r.vertices_.begin(), r.vertices_.end());
  r.vertices_.erase(std::unique(r.vertices_.begin(), r.vertices_.end()), r.vertices_.end());

  for (int k = 0; k < 3; ++k) r.plane_[k] = plane[k];
  r.axis_ = facet.drop_axis;
  r.plane_turn_ = projected_sign(plane[0], plane[1], plane[2], r.axis_);
  if (r.plane_turn_ == 0) return std::nullopt;
  r.up_.reserve(r.corners_.size());
  for (const Triple& s : r.corners_) {
    const int turn = r.turn(s);
    if (turn == 0) return std::nullopt;
    r.up_.push_back(turn == r.plane_turn_ ? s : Triple{s[0], s[2], s[1]});
  }
  r.outline_ = outline(r.up_);
  return r;
}

bool MissingRegion::has_vertex(VertexId v) const {
  return std::binary_search(vertices_.begin(), vertices_.end(), v);
}

int MissingRegion::side(VertexId v) const {
  if (has_vertex(v)) return 0;
  const auto it = side_cache_.find(v);
  if (it != side_cache_.end()) return it->second;
  const int s = sign(delaunay::positive_orient(plane_[0], plane_[1], plane_[2], mesh_->point(v)));
  side_cache_.emplace(v, s);
  return s;
}

int MissingRegion::turn(const Triple& t) const {
  return projected_sign(mesh_->point(t[0]), mesh_->point(t[1]), mesh_->point(t[2]), axis_);
}

Triple MissingRegion::upward(Triple t) const {
  if (turn(t) != plane_turn_) std::swap(t[1], t[2]);
  return t;
}

bool MissingRegion::covers(const Triple& t) const {
  if (!has_vertex(t[0]) || !has_vertex(t[1]) || !has_vertex(t[2])) return false;
  double centroid[3];
  for (int k = 0; k < 3; ++k)
    centroid[k] = (mesh_->point(t[0])[k] + mesh_->point(t[1])[k] + mesh_->point(t[2])[k]) / 3;
  const plc::Point2 q = plc::drop_axis(centroid, axis_);
  for (const Triple& u : up_) {
    const plc::Point2 a = plc::drop_axis(mesh_->point(u[0]), axis_),
                      b = plc::drop_axis(mesh_->point(u[1]), axis_),
                      c = plc::drop_axis(mesh_->point(u[2]), axis_);
    const int s1 = sign(predicates::orient2d(a.data(), b.data(), q.data()));
    const int s2 = sign(predicates::orient2d(b.data(), c.data(), q.data()));
    const int s3 = sign(predicates::orient2d(c.data(), a.data(), q.data()));
    if ((s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0)) return true;
  }
  return false;
}

bool MissingRegion::triangulated_by(const std::vector<Triple>& faces) const {
  for (const Triple& t : faces)
    if (turn(t) != plane_turn_) return false;
  const std::vector<Triple> keys = sorted_triples(faces);
  if (std::adjacent_find(keys.begin(), keys.end()) != keys.end()) return false;
  return outline(faces) == outline_;
}

}  // namespace tetmesh::cdt
