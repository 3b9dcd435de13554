// Constrained Bowyer-Watson insertion (CdtMesh::insert_vertex).
//
// Invariant kept: the mesh stays a valid tetrahedralization (every real tet positive, adjacency
// mutual) in which every marked face survives. The cavity is grown from the tet containing p
// through unmarked faces, over tets whose circumsphere holds p (symbolic perturbation, so the
// test never ties). In a constrained Delaunay tetrahedralization that cavity is star-shaped
// from p (Shewchuk, "Constrained Delaunay tetrahedralizations and provably good boundary
// recovery", 2002, sec. 4); but p is a rounded Steiner point that may sit a few ulps on the
// wrong side of a nearby face, and the mesh may be only nearly constrained Delaunay after
// earlier corrections. So before anything changes the cavity is checked and shrunk: every
// boundary face must see p strictly on its inner side (exact orient3d on p's doubles), every
// boundary edge must be shared by exactly two boundary faces (the cavity is a ball), and no
// vertex may disappear. A tet whose boundary face fails is dropped from the cavity and the
// cavity re-grown without it; this ends because the cavity only shrinks.
#include <algorithm>

#include "cdt/cdt_mesh.h"
#include "delaunay/locate.h"
#include "tetmesh/error.h"

namespace tetmesh::cdt {
namespace {

using delaunay::face_handle;
using delaunay::kFaceCorners;
using delaunay::kGhost;
using delaunay::tet_of;

}  // namespace

InsertStatus CdtMesh::insert_vertex(VertexId v, TetId hint) {
  delaunay::TetMesh& m = *mesh_;
  const double* p = point(v);
  TetId start = hint;
  if (start < 0 || m.is_dead(start) || m.is_ghost(start)) start = some_real_tet();
  const TetId t0 = delaunay::locate(m, p, start, rng_);
  for (int c = 0; c < 4; ++c) {
    const VertexId w = m.vertices(t0)[c];
    if (w >= 0 && w != v) {
      const double* q = point(w);
      if (q[0] == p[0] && q[1] == p[1] && q[2] == p[2]) return InsertStatus::Duplicate;
    }
  }
  grow_marks();

  // Conflict region reachable without crossing marked faces.
  const std::uint32_t in = next_stamp(), out = next_stamp();
  std::vector<TetId>& cavity = scratch_.cavity;
  cavity.assign(1, t0);
  stamp_[static_cast<std::size_t>(t0)] = in;
  for (std::size_t i = 0; i < cavity.size(); ++i) {
    const TetId t = cavity[i];
    for (int f = 0; f < 4; ++f) {
      const FaceHandle h = face_handle(t, f);
      if (mark_[static_cast<std::size_t>(h)] != kNoSubface) continue;
      const TetId n = tet_of(m.neighbor(h));
      std::uint32_t& s = stamp_[static_cast<std::size_t>(n)];
      if (s == in || s == out) continue;
      if (in_conflict(n, p)) {
        s = in;
        cavity.push_back(n);
      } else {
        s = out;
      }
    }
  }

  // Shrink until star-shaped. `member` stamps the current cavity; dropped tets get `dropped`.
  std::vector<BoundaryFace>& boundary = scratch_.boundary;
  std::vector<std::uint64_t>& edges = scratch_.edges;
  bool shrunk = false;
  for (;;) {
    const std::uint32_t member = next_stamp();
    for (TetId t : cavity) stamp_[static_cast<std::size_t>(t)] = member;
    boundary.clear();
    TetId bad = -1;
    for (TetId t : cavity) {
      const VertexId* c = m.vertices(t);
      for (int f = 0; f < 4 && bad < 0; ++f) {
        const FaceHandle h = face_handle(t, f);
        const TetId n = tet_of(m.neighbor(h));
        const bool marked = mark_[static_cast<std::size_t>(h)] != kNoSubface;
        if (!marked && stamp_[static_cast<std::size_t>(n)] == member) continue;
        boundary.push_back({t, f});
        const VertexId a = c[kFaceCorners[f][0]], b = c[kFaceCorners[f][1]],
                       d = c[kFaceCorners[f][2]];
        if (a == kGhost || b == kGhost || d == kGhost) continue;  // new tet is a ghost tet
        // The new tet is the face with p as corner f: positive when p is on f's inner side.
        if (delaunay::positive_orient(point(a), point(b), point(d), p) <= 0) bad = t;
      }
      if (bad >= 0) break;
    }
    if (bad < 0) {
      // Every boundary edge must bound exactly two boundary faces: sorted, the edge keys come
      // in runs of exactly two.
      edges.clear();
      for (const BoundaryFace& bf : boundary) {
        const VertexId* c = m.vertices(bf.tet);
        for (int k = 0; k < 3; ++k) {
          const VertexId x = c[kFaceCorners[bf.face][k]];
          const VertexId y = c[kFaceCorners[bf.face][(k + 1) % 3]];
          edges.push_back(edge_key(x, y));
        }
      }
      std::sort(edges.begin(), edges.end());
      bool ball = edges.size() % 2 == 0;
      for (std::size_t i = 0; ball && i < edges.size(); i += 2)
        ball = edges[i] == edges[i + 1] && (i + 2 == edges.size() || edges[i + 2] != edges[i]);
      if (ball) break;
      // Not a ball: drop the most recently added tet that is not t0 and retry.
      bad = cavity.size() > 1 ? cavity.back() : t0;
    }
    if (bad == t0) return InsertStatus::NotVisible;
    shrunk = true;
    // Re-grow from t0 over the remaining members, so the cavity stays connected.
    const std::uint32_t keep = next_stamp();
    for (TetId t : cavity)
      if (t != bad) stamp_[static_cast<std::size_t>(t)] = keep;
    std::vector<TetId>& regrown = scratch_.regrown;
    regrown.assign(1, t0);
    const std::uint32_t seen = next_stamp();
    stamp_[static_cast<std::size_t>(t0)] = seen;
    for (std::size_t i = 0; i < regrown.size(); ++i) {
      for (int f = 0; f < 4; ++f) {
        const FaceHandle h = face_handle(regrown[i], f);
        if (mark_[static_cast<std::size_t>(h)] != kNoSubface) continue;
        const TetId n = tet_of(m.neighbor(h));
        if (stamp_[static_cast<std::size_t>(n)] != keep) continue;
        stamp_[static_cast<std::size_t>(n)] = seen;
        regrown.push_back(n);
      }
    }
    cavity.swap(regrown);
  }

  // No vertex of the cavity may be lost: each must be a corner of some boundary face.
  {
    const std::uint32_t kept = next_vertex_stamp();
    bool ghost_kept = false;
    for (const BoundaryFace& bf : boundary) {
      for (int k = 0; k < 3; ++k) {
        const VertexId w = m.vertices(bf.tet)[kFaceCorners[bf.face][k]];
        if (w < 0)
          ghost_kept = true;
        else
          vertex_stamp_[static_cast<std::size_t>(w)] = kept;
      }
    }
    for (TetId t : cavity) {
      for (int c = 0; c < 4; ++c) {
        const VertexId w = m.vertices(t)[c];
        if (w < 0 ? !ghost_kept : vertex_stamp_[static_cast<std::size_t>(w)] != kept)
          return InsertStatus::LosesVertex;
      }
    }
  }

  // Record what the new tets need, then replace the cavity.
  std::vector<NewTet>& fresh = scratch_.fresh;
  fresh.clear();
  for (const BoundaryFace& bf : boundary) {
    NewTet nt;
    std::copy(m.vertices(bf.tet), m.vertices(bf.tet) + 4, nt.corners);
    nt.corners[bf.face] = v;
    const FaceHandle h = face_handle(bf.tet, bf.face);
    nt.outside = m.neighbor(h);
    nt.face = bf.face;
    nt.mark = mark_[static_cast<std::size_t>(h)];
    fresh.push_back(nt);
  }
  // New slots first (new_tet may throw when tet handles would overflow): until the cavity is
  // killed below, a failure leaves the mesh as it was.
  std::vector<TetId>& ids = scratch_.ids;
  ids.clear();
  try {
    for (std::size_t i = 0; i < fresh.size(); ++i) ids.push_back(m.new_tet());
  } catch (...) {
    for (TetId t : ids) m.kill_tet(t);
    throw;
  }
  ++epoch_;
  for (TetId t : cavity) touch_corners(t);
  touched_[static_cast<std::size_t>(v)] = epoch_;
  for (TetId t : cavity) m.kill_tet(t);
  grow_marks();
  // The faces of new tets that hold v, by the edge they share with v: two faces per key.
  std::vector<std::pair<std::uint64_t, FaceHandle>>& waiting = scratch_.waiting;
  waiting.clear();
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    const TetId t = ids[i];
    const NewTet& nt = fresh[i];
    std::copy(nt.corners, nt.corners + 4, m.vertices(t));
    const FaceHandle own = face_handle(t, nt.face);
    m.link(own, nt.outside);
    mark_[static_cast<std::size_t>(own)] = nt.mark;
    for (int k = 0; k < 4; ++k) {
      if (k == nt.face) continue;
      const FaceHandle h = face_handle(t, k);
      mark_[static_cast<std::size_t>(h)] = kNoSubface;
      // Face k holds v and the two corners other than k and nt.face.
      VertexId e[2];
      int ne = 0;
      for (int c = 0; c < 4; ++c)
        if (c != k && c != nt.face) e[ne++] = nt.corners[c];
      waiting.emplace_back(edge_key(e[0], e[1]), h);
    }
  }
  std::sort(waiting.begin(), waiting.end());
  bool closed = waiting.size() % 2 == 0;
  for (std::size_t i = 0; closed && i < waiting.size(); i += 2) {
    closed = waiting[i].first == waiting[i + 1].first &&
             (i + 2 == waiting.size() || waiting[i + 2].first != waiting[i].first);
    if (closed) m.link(waiting[i + 1].second, waiting[i].second);
  }
  if (!closed)
    throw Error(ErrorKind::Internal, "CDT insertion: the new tets around vertex " +
                                         std::to_string(v) + " do not close up");
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    for (int c = 0; c < 4; ++c) {
      const VertexId w = fresh[i].corners[c];
      if (w >= 0) vertex_tet_[static_cast<std::size_t>(w)] = ids[i];
    }
    if (!m.is_ghost(ids[i])) last_ = ids[i];
  }
  if (shrunk) ++shrunk_;
  return InsertStatus::Inserted;
}

}  // namespace tetmesh::cdt
