#include "cdt/cdt_mesh.h"

#include "delaunay/build_delaunay.h"
#include "tetmesh/error.h"

namespace tetmesh::cdt {

using delaunay::kGhost;
using delaunay::kNoFace;

CdtMesh::CdtMesh(std::vector<double> points, report::Progress* progress)
    : points_(std::move(points)) {
  num_input_ = points_.size() / 3;
  kind_.assign(num_input_, PointKind::Input);
  owner_.assign(num_input_, -1);
  delaunay::BuildOptions build;
  build.threads = 1;  // the CDT then works on one thread; keep the start the same everywhere
  build.progress = progress;
  delaunay::DelaunayResult dt = delaunay::build_delaunay(points_.data(), num_input_, build);
  for (std::size_t i = 0; i < dt.duplicate_of.size(); ++i)
    if (dt.duplicate_of[i] >= 0)
      throw Error(ErrorKind::Internal, "CDT: input vertex " + std::to_string(i) +
                                           " is a duplicate; the PLC should have merged it");
  mesh_ = std::make_unique<delaunay::TetMesh>(std::move(dt.mesh));
  mesh_->rebind_points(points_.data(), num_input_);
  vertex_tet_.assign(num_input_, -1);
  touched_.assign(num_input_, 0);
  vertex_stamp_.assign(num_input_, 0);
  for (std::size_t t = 0; t < mesh_->num_slots(); ++t) {
    const TetId id = static_cast<TetId>(t);
    if (mesh_->is_dead(id)) continue;
    for (int c = 0; c < 4; ++c) {
      const VertexId v = mesh_->vertices(id)[c];
      if (v >= 0) vertex_tet_[static_cast<std::size_t>(v)] = id;
    }
  }
  grow_marks();
}

void CdtMesh::grow_marks() {
  const std::size_t slots = mesh_->num_slots();
  if (mark_.size() < 4 * slots) mark_.resize(4 * slots + 4 * (slots / 2), kNoSubface);
  if (stamp_.size() < slots) stamp_.resize(slots + slots / 2, 0);
}

std::uint32_t CdtMesh::next_stamp() const {
  if (++stamp_now_ == 0) {  // wrapped: old stamps could collide with new ones
    std::fill(stamp_.begin(), stamp_.end(), 0);
    stamp_now_ = 1;
  }
  return stamp_now_;
}

std::uint32_t CdtMesh::next_vertex_stamp() {
  if (++vertex_stamp_now_ == 0) {
    std::fill(vertex_stamp_.begin(), vertex_stamp_.end(), 0);
    vertex_stamp_now_ = 1;
  }
  return vertex_stamp_now_;
}

VertexId CdtMesh::add_point(const double xyz[3], PointKind kind, int owner) {
  if (num_points() >= static_cast<std::size_t>(INT32_MAX / 2))
    throw Error(ErrorKind::Infeasible, "the mesh needs more points than 32-bit ids allow");
  points_.insert(points_.end(), xyz, xyz + 3);
  kind_.push_back(kind);
  owner_.push_back(owner);
  vertex_tet_.push_back(-1);
  touched_.push_back(0);
  vertex_stamp_.push_back(0);
  mesh_->rebind_points(points_.data(), num_points());
  return static_cast<VertexId>(num_points() - 1);
}

void CdtMesh::drop_last_point() {
  points_.resize(points_.size() - 3);
  kind_.pop_back();
  owner_.pop_back();
  vertex_tet_.pop_back();
  touched_.pop_back();
  vertex_stamp_.pop_back();
  mesh_->rebind_points(points_.data(), num_points());
}

void CdtMesh::forget_vertex(VertexId v) {
  kind_[static_cast<std::size_t>(v)] = PointKind::Removed;
  owner_[static_cast<std::size_t>(v)] = -1;
  vertex_tet_[static_cast<std::size_t>(v)] = -1;
}

void CdtMesh::touch_corners(TetId t) {
  for (int c = 0; c < 4; ++c) {
    const VertexId w = mesh_->vertices(t)[c];
    if (w >= 0) touched_[static_cast<std::size_t>(w)] = epoch_;
  }
}

void CdtMesh::set_face_mark(FaceHandle h, int subface) {
  mark_[static_cast<std::size_t>(h)] = subface;
  mark_[static_cast<std::size_t>(mesh_->neighbor(h))] = subface;
}

std::vector<TetId> CdtMesh::star(VertexId v) const {
  std::vector<TetId> out;
  search_star(v, [&](TetId t) {
    out.push_back(t);
    return false;
  });
  return out;
}

bool CdtMesh::find_edge(VertexId u, VertexId v) const {
  return search_star(u, [&](TetId t) {
    const VertexId* c = mesh_->vertices(t);
    return c[0] == v || c[1] == v || c[2] == v || c[3] == v;
  });
}

std::vector<TetId> CdtMesh::star_of_edge(VertexId u, VertexId v) const {
  std::vector<TetId> out;
  for (TetId t : star(u)) {
    const VertexId* c = mesh_->vertices(t);
    if (c[0] == v || c[1] == v || c[2] == v || c[3] == v) out.push_back(t);
  }
  return out;
}

// The first tet of a's star holding edge ab, then the ring of tets around that edge (each
// shares a face a, b, x with the next), which holds every tet with face abc: a few tets instead
// of most of the star, and no star search at all when ab is an edge but abc no face (missing
// subfaces). Either side's handle of the face may come back; every caller treats both alike.
FaceHandle CdtMesh::find_face(VertexId a, VertexId b, VertexId c) const {
  TetId start = -1;
  search_star(a, [&](TetId t) {
    const VertexId* w = mesh_->vertices(t);
    if (w[0] != b && w[1] != b && w[2] != b && w[3] != b) return false;
    start = t;
    return true;
  });
  if (start < 0) return kNoFace;
  TetId t = start;
  VertexId came = -2;  // the third vertex of the face we entered t through (none at start)
  for (std::size_t steps = 0; steps <= mesh_->num_slots(); ++steps) {
    const VertexId* w = mesh_->vertices(t);
    int other[2], n = 0;
    for (int k = 0; k < 4; ++k)
      if (w[k] != a && w[k] != b) other[n++] = k;
    for (int i = 0; i < 2; ++i)
      if (w[other[i]] == c) return delaunay::face_handle(t, other[1 - i]);
    // Leave through the face a, b, x that we did not come in through (it is opposite the
    // corner we came through).
    const int out = w[other[0]] == came ? other[0] : other[1];
    came = w[other[0] == out ? other[1] : other[0]];
    t = delaunay::tet_of(mesh_->neighbor(t, out));
    if (t == start) return kNoFace;
  }
  throw Error(ErrorKind::Internal, "CDT: the tets around an edge do not close up");
}

TetId CdtMesh::some_real_tet() const {
  if (last_ >= 0 && !mesh_->is_dead(last_) && !mesh_->is_ghost(last_)) return last_;
  for (std::size_t v = 0; v < vertex_tet_.size(); ++v) {
    const TetId t = vertex_tet_[v];
    if (t < 0) continue;
    for (TetId s : star(static_cast<VertexId>(v)))
      if (!mesh_->is_ghost(s)) return s;
  }
  throw Error(ErrorKind::Internal, "CDT: the mesh has no real tet");
}

bool CdtMesh::in_conflict(TetId t, const double* p) const {
  const VertexId* v = mesh_->vertices(t);
  const int g = mesh_->ghost_corner(t);
  if (g < 0)
    return delaunay::in_sphere(point(v[0]), point(v[1]), point(v[2]), point(v[3]), p) > 0;
  // A ghost tet conflicts when p is strictly beyond its hull face, or on that face's plane and
  // inside the circumsphere of the real tet behind it (tet_mesh.h).
  const double* q[4];
  for (int c = 0; c < 4; ++c) q[c] = c == g ? p : point(v[c]);
  const double side = delaunay::positive_orient(q[0], q[1], q[2], q[3]);
  if (side != 0) return side > 0;
  const TetId inner = delaunay::tet_of(mesh_->neighbor(t, g));
  const VertexId* w = mesh_->vertices(inner);
  return delaunay::in_sphere(point(w[0]), point(w[1]), point(w[2]), point(w[3]), p) > 0;
}

}  // namespace tetmesh::cdt
