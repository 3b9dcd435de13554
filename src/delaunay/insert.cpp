#include "delaunay/insert.h"

#include <algorithm>

#include "delaunay/locate.h"
#include "memory/huge_pages.h"

namespace tetmesh::delaunay {
namespace {

constexpr std::uint32_t kStampLimit = 0xFFFFFFF0u;

// Index of the lowest set bit of a nonzero 4-bit set.
constexpr int kLowestBit[16] = {0, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0};

bool same_point(const double* a, const double* b) {
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

}  // namespace

Inserter::Inserter(TetMesh& mesh, const Ownership& own) : mesh_(mesh), own_(own) {
  stamp_ = own.stamps;
  stamp_size_ = own.stamp_capacity;
  in_stamp_ = own.first_stamp;
  cursor_ = own.cursor;
}

void Inserter::restart() {
  rng_ = kFirstRandom;
  // Stamps of earlier builds are all below in_stamp_, so they never read as current.
  if (!vertex_mark_.empty() && vertex_mark_.size() < mesh_.num_points() + 1)
    vertex_mark_.resize(mesh_.num_points() + 1);
}

void Inserter::prepare_stamps() {
  if (own_.part) return;  // the shared array covers every slot the cursor can hand out
  if (stamp_size_ < mesh_.num_slots()) {
    memory::reserve_huge(own_stamps_, mesh_.num_slots() + mesh_.num_slots() / 2);
    own_stamps_.resize(mesh_.num_slots() + mesh_.num_slots() / 2, 0);
    stamp_ = own_stamps_.data();
    stamp_size_ = own_stamps_.size();
  }
}

// Kept small so that it inlines into grow_cavity: ghost tets, the rare case, go out of line.
inline bool Inserter::in_conflict(TetId t, const double* p) const {
  const VertexId* v = mesh_.vertices(t);
  if ((v[0] | v[1] | v[2] | v[3]) < 0) return ghost_in_conflict(t, p);  // only the ghost is < 0
  const double* a = mesh_.point(v[0]);
  return in_sphere(a, mesh_.point(v[1]), mesh_.point(v[2]), mesh_.point(v[3]), p) > 0;
}

bool Inserter::ghost_in_conflict(TetId t, const double* p) const {
  const VertexId* v = mesh_.vertices(t);
  const int g = mesh_.ghost_corner(t);
  const double* q[4];
  for (int c = 0; c < 4; ++c) q[c] = c == g ? p : mesh_.point(v[c]);
  const double side = positive_orient(q[0], q[1], q[2], q[3]);
  if (side != 0) return side > 0;
  // p on the plane of the hull face: the ghost follows the real tet behind the face, whose
  // circumsphere meets that plane in the face's circumcircle. This keeps the cavity a ball.
  const TetId inner = tet_of(mesh_.neighbor(t, g));
  const VertexId* w = mesh_.vertices(inner);
  return in_sphere(mesh_.point(w[0]), mesh_.point(w[1]), mesh_.point(w[2]), mesh_.point(w[3]),
                   p) > 0;
}

int Inserter::local_id(VertexId v) {
  const std::size_t slot = static_cast<std::size_t>(v + 1);
  VertexMark& mark = vertex_mark_[slot];
  // Written without a branch: whether a vertex is new to the cavity is a coin toss.
  const std::uint32_t fresh = mark.stamp != in_stamp_ ? 1u : 0u;
  const std::uint32_t next = static_cast<std::uint32_t>(std::min(num_local_, 255));
  const std::uint32_t id = mark.local ^ ((mark.local ^ next) & (0u - fresh));  // fresh ? next : old
  mark.local = id;
  mark.stamp = in_stamp_;
  num_local_ += static_cast<int>(fresh);
  return static_cast<int>(id);
}

bool Inserter::grow_cavity(TetId first, VertexId v) {
  const double* p = mesh_.point(v);
  const std::uint32_t in = in_stamp_, out = in_stamp_ + 1;
  cavity_.clear();
  boundary_.clear();
  stamp_[first] = in;
  cavity_.push_back(first);
  for (std::size_t k = 0; k < cavity_.size(); ++k) {
    const TetId c = cavity_[k];
    // The faces of c whose neighbour is not in the cavity yet, as a bit set: looping over its
    // bits branches once per tet on the count instead of once per face on an unpredictable test.
    FaceHandle across[4];
    unsigned todo = 0;
    for (int f = 0; f < 4; ++f) {
      across[f] = mesh_.neighbor(c, f);
      todo |= (stamp_[tet_of(across[f])] != in ? 1u : 0u) << f;
    }
    while (todo != 0) {
      const int f = kLowestBit[todo];
      todo &= todo - 1;
      const FaceHandle h = across[f];
      const TetId n = tet_of(h);
      if (stamp_[n] != out) {
        if (in_conflict(n, p)) {
          // n shares face h with the cavity tet c, whose corners are ours: only the corner
          // opposite that face can be another part's (or the ghost).
          if (own_.part) {
            const VertexId far = mesh_.vertices(n)[face_of(h)];
            if (far != kGhost && (own_.part[far] & own_.mask) != own_.me) return false;
          }
          stamp_[n] = in;
          cavity_.push_back(n);
          // n's neighbours are tested when n leaves the queue: fetch them meanwhile (the
          // record of the tet tested is the main cache miss of the search).
          for (int g = 0; g < 4; ++g) {
            const TetId next = tet_of(mesh_.neighbor(n, g));
            mesh_.prefetch(next);
#if defined(__GNUC__)
            __builtin_prefetch(stamp_ + next);
#endif
          }
          continue;
        }
        stamp_[n] = out;
      }
      BoundaryFace b;
      const VertexId* cv = mesh_.vertices(c);
      std::copy(cv, cv + 4, b.corners);
      b.corners[f] = v;
      b.outside = h;
      b.face = f;
      boundary_.push_back(b);
    }
  }
  return true;
}

void Inserter::link_inner_face(FaceHandle h, VertexId a, VertexId b) {
  if (a > b) std::swap(a, b);
  // +1 keeps the ghost (-1) non-negative; key 0 marks an empty slot (two ghosts never pair).
  const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a + 1)) << 32) |
                            static_cast<std::uint32_t>(b + 1);
  std::uint32_t s = static_cast<std::uint32_t>((key * 0x9E3779B97F4A7C15ull) >> 32) & edge_mask_;
  for (;;) {
    if (edge_keys_[s] == 0) {
      edge_keys_[s] = key;
      edge_faces_[s] = h;
      edge_used_.push_back(s);
      return;
    }
    if (edge_keys_[s] == key) {
      mesh_.link(h, edge_faces_[s]);
      return;
    }
    s = (s + 1) & edge_mask_;
  }
}

void Inserter::link_by_local_edges() {
  // Seen from p every boundary triangle (kFaceCorners order) is counterclockwise, so the two
  // triangles on a boundary edge traverse it in opposite directions: the new face holding
  // a->b is glued to the one holding b->a. The boundary is a closed surface, so every directed
  // edge has its reverse in this cavity: record all of them first, then each face reads its
  // partner. No entry needs clearing (stale ones are never read) and no branch guesses which
  // of the two faces came first.
  FaceHandle* table = edge_slots_.data();
  for (const BoundaryFace& b : boundary_) {
    const int* fc = kFaceCorners[b.face];
    const int l0 = b.local[0], l1 = b.local[1], l2 = b.local[2];
    // The face opposite corner fc[2] holds p and the boundary edge fc[0] -> fc[1], and so on.
    table[l0 * kMaxLocal + l1] = face_handle(b.tet, fc[2]);
    table[l1 * kMaxLocal + l2] = face_handle(b.tet, fc[0]);
    table[l2 * kMaxLocal + l0] = face_handle(b.tet, fc[1]);
  }
  for (const BoundaryFace& b : boundary_) {
    const int* fc = kFaceCorners[b.face];
    const int l0 = b.local[0], l1 = b.local[1], l2 = b.local[2];
    mesh_.set_neighbor(face_handle(b.tet, fc[2]), table[l1 * kMaxLocal + l0]);
    mesh_.set_neighbor(face_handle(b.tet, fc[0]), table[l2 * kMaxLocal + l1]);
    mesh_.set_neighbor(face_handle(b.tet, fc[1]), table[l0 * kMaxLocal + l2]);
  }
}

void Inserter::link_by_hash() {
  const std::size_t faces = boundary_.size();
  // The boundary is a closed triangulated sphere: 3F/2 edges. Keep the table under half full.
  std::size_t size = 16;
  while (size < 4 * faces) size *= 2;
  if (edge_keys_.size() < size) {
    edge_keys_.assign(size, 0);
    edge_faces_.assign(size, kNoFace);
  }
  edge_mask_ = static_cast<std::uint32_t>(std::min(size, edge_keys_.size()) - 1);
  // A smaller mask than the table is fine: slots beyond it stay empty.
  for (const BoundaryFace& b : boundary_) {
    const VertexId* c = b.corners;
    for (int g = 0; g < 4; ++g) {
      if (g == b.face) continue;
      // Face g holds v and the two corners that are neither g nor v's corner.
      VertexId e[2];
      int k = 0;
      for (int x = 0; x < 4; ++x)
        if (x != g && x != b.face) e[k++] = c[x];
      link_inner_face(face_handle(b.tet, g), e[0], e[1]);
    }
  }
  for (std::uint32_t s : edge_used_) edge_keys_[s] = 0;
  edge_used_.clear();
}

TetId Inserter::fill_cavity() {
  const std::size_t faces = boundary_.size();
  num_local_ = 0;
  TetId real = -1;
  for (std::size_t j = 0; j < faces; ++j) {
    BoundaryFace& b = boundary_[j];
    const TetId t = j < cavity_.size() ? cavity_[j] : (cursor_ ? mesh_.new_tet(*cursor_) : mesh_.new_tet());
    b.tet = t;
    VertexId* c = mesh_.vertices(t);
    std::copy(b.corners, b.corners + 4, c);
    mesh_.link(face_handle(t, b.face), b.outside);
    const int* fc = kFaceCorners[b.face];
    for (int k = 0; k < 3; ++k) b.local[k] = static_cast<std::uint8_t>(local_id(b.corners[fc[k]]));
    if (real < 0 && c[0] != kGhost && c[1] != kGhost && c[2] != kGhost && c[3] != kGhost) real = t;
  }
  if (num_local_ <= kMaxLocal) {
    link_by_local_edges();
  } else {
    ++large_cavities_;
    link_by_hash();
  }
  for (std::size_t j = faces; j < cavity_.size(); ++j) {
    if (cursor_) {
      mesh_.kill_tet(cavity_[j], cursor_->free);
    } else {
      mesh_.kill_tet(cavity_[j]);
    }
  }
  return real;
}

InsertResult Inserter::insert(VertexId v, TetId start) {
  prepare_stamps();
  if (vertex_mark_.empty()) {
    memory::reserve_huge(vertex_mark_, mesh_.num_points() + 1);
    vertex_mark_.resize(mesh_.num_points() + 1);
    edge_slots_.assign(kMaxLocal * kMaxLocal, kNoFace);
  }
  const double* p = mesh_.point(v);
  const TetId t = own_.part ? locate_owned(mesh_, p, start, rng_, own_.part, own_.mask, own_.me)
                            : locate(mesh_, p, start, rng_);
  if (t < 0) return {start, -1, true};
  if (!mesh_.is_ghost(t)) {
    const VertexId* w = mesh_.vertices(t);
    for (int c = 0; c < 4; ++c)
      if (same_point(mesh_.point(w[c]), p)) return {start, w[c]};
  }
  // An owned inserter's stamp range is finite: once it is used up, every point waits for the
  // one-thread pass (never reached in practice: 2^29 attempts a part).
  if (own_.part && in_stamp_ + 4 > own_.stamp_end) return {start, -1, true};
  in_stamp_ += 2;
  if (in_stamp_ >= kStampLimit) {
    // Owned stamps start far below the limit (parallel_insert.cpp), so only the sole inserter
    // ever gets here and may clear the array.
    std::fill(stamp_, stamp_ + stamp_size_, 0u);
    std::fill(vertex_mark_.begin(), vertex_mark_.end(), VertexMark{});
    in_stamp_ = 2;
  }
  if (own_.part) {
    if (!owned(t)) return {start, -1, true};
    if (!grow_cavity(t, v)) return {start, -1, true};
    const std::size_t extra = boundary_.size() > cavity_.size() ? boundary_.size() - cavity_.size() : 0;
    if (!mesh_.can_allocate(*cursor_, extra)) return {start, -1, true};
  } else {
    grow_cavity(t, v);
  }
  return {fill_cavity(), -1, false};
}

}  // namespace tetmesh::delaunay
