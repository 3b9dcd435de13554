#include "cdt/restore_delaunay.h"

#include <unordered_set>

#include "predicates/predicates.h"

namespace tetmesh::cdt {
namespace {

using delaunay::face_handle;
using delaunay::face_of;
using delaunay::kFaceCorners;
using delaunay::tet_of;

bool has(const VertexId* c, VertexId v) { return c[0] == v || c[1] == v || c[2] == v || c[3] == v; }

class Flipper {
 public:
  Flipper(CdtMesh& mesh, const std::vector<std::vector<VertexId>>& chains, bool flips44)
      : mesh_(mesh), flips44_(flips44) {
    for (const auto& chain : chains)
      for (std::size_t i = 0; i + 1 < chain.size(); ++i)
        subsegments_.insert(edge_key(chain[i], chain[i + 1]));
  }

  FlipStats run(const std::vector<TetId>* only, const std::vector<char>* kept) {
    const delaunay::TetMesh& m = mesh_.tets();
    auto wanted = [&](std::size_t t) { return !kept || (t < kept->size() && (*kept)[t]); };
    if (only) {
      for (TetId t : *only)
        if (!m.is_dead(t) && wanted(static_cast<std::size_t>(t))) push_faces(t);
    } else {
      for (std::size_t t = 0; t < m.num_slots(); ++t)
        if (!m.is_dead(static_cast<TetId>(t)) && wanted(t)) push_faces(static_cast<TetId>(t));
    }
    const std::size_t budget = 100 * m.num_slots() + 1000;
    std::size_t flips = 0;
    while (!stack_.empty() && flips < budget) {
      const FaceHandle h = stack_.back();
      stack_.pop_back();
      if (try_flip(h)) ++flips;
    }
    stats_.stuck += stack_.size();  // faces left unexamined when the budget ran out
    return stats_;
  }

 private:
  void push_faces(TetId t) {
    for (int f = 0; f < 4; ++f) stack_.push_back(face_handle(t, f));
  }
  double orient(const std::array<VertexId, 4>& c) const {
    return delaunay::positive_orient(mesh_.point(c[0]), mesh_.point(c[1]), mesh_.point(c[2]),
                                     mesh_.point(c[3]));
  }

  bool try_flip(FaceHandle h) {
    const delaunay::TetMesh& m = mesh_.tets();
    const TetId t = tet_of(h);
    const int f = face_of(h);
    if (m.is_dead(t) || m.is_ghost(t) || mesh_.face_mark(h) != kNoSubface) return false;
    const FaceHandle across = m.neighbor(h);
    const TetId u = tet_of(across);
    if (m.is_ghost(u)) return false;
    const VertexId* c = m.vertices(t);
    const VertexId d = c[f];
    const VertexId e = m.vertices(u)[face_of(across)];
    // Our positive tets have orient3d < 0 (tet_mesh.h): swap two corners for insphere.
    if (predicates::insphere(mesh_.point(c[1]), mesh_.point(c[0]), mesh_.point(c[2]),
                             mesh_.point(c[3]), mesh_.point(e)) <= 0)
      return false;
    // 2-3: t with one face corner replaced by e, for each of the three.
    std::array<VertexId, 4> base{c[0], c[1], c[2], c[3]};
    std::vector<std::array<VertexId, 4>> three;
    int reflex = -1, flat = -1;
    for (int k = 0; k < 3; ++k) {
      std::array<VertexId, 4> n = base;
      n[static_cast<std::size_t>(kFaceCorners[f][k])] = e;
      const double o = orient(n);
      if (o <= 0 && reflex < 0) reflex = o < 0 ? k : 3;  // 3: flat, no simple flip
      if (o == 0 && flat < 0) flat = k;
      three.push_back(n);
    }
    if (reflex < 0) {
      for (TetId n : mesh_.replace_tets({t, u}, three)) push_faces(n);
      ++stats_.flips23;
      return true;
    }
    if (reflex == 3) {
      if (flips44_ && flat >= 0 && try_flip44(t, u, f, flat, d, e)) return true;
      ++stats_.stuck;
      return false;
    }
    // 3-2 around the reflex edge a-b (the face edge opposite corner x of the face).
    const VertexId x = c[kFaceCorners[f][reflex]];
    const VertexId a = c[kFaceCorners[f][(reflex + 1) % 3]];
    const VertexId b = c[kFaceCorners[f][(reflex + 2) % 3]];
    if (subsegments_.count(edge_key(a, b))) {
      ++stats_.stuck;
      return false;
    }
    std::vector<TetId>& ring = ring_;
    if (ring_around(t, a, b, 3, ring) != 3) {
      ++stats_.stuck;
      return false;
    }
    TetId w = -1;
    for (TetId r : ring)
      if (r != t && r != u) w = r;
    if (w < 0 || m.is_ghost(w) || !has(m.vertices(w), d) || !has(m.vertices(w), e)) {
      ++stats_.stuck;
      return false;
    }
    // The faces around a-b inside the ring must be unmarked: (a, b, d) and (a, b, e).
    for (TetId r : {t, u, w}) {
      const VertexId* rc = m.vertices(r);
      for (int k = 0; k < 4; ++k) {
        if (rc[k] == a || rc[k] == b) continue;
        // Face k of r contains a and b, so it is one of the ring's inner faces.
        if (mesh_.face_mark(face_handle(r, k)) != kNoSubface) {
          ++stats_.stuck;
          return false;
        }
      }
    }
    std::array<VertexId, 4> ta{x, d, e, a}, tb{x, d, e, b};
    const double oa = orient(ta), ob = orient(tb);
    if (oa == 0 || ob == 0) {
      ++stats_.stuck;
      return false;
    }
    if (oa < 0) std::swap(ta[0], ta[1]);
    if (ob < 0) std::swap(tb[0], tb[1]);
    for (TetId n : mesh_.replace_tets({t, u, w}, {ta, tb})) push_faces(n);
    ++stats_.flips32;
    return true;
  }

  // 4-4: d, e and the face edge a-b opposite corner `flat` are coplanar, a-b has four tets
  // around it (t, u and two across the plane a-b-d-e, with apex y), and d-e crosses a-b: a-b
  // is replaced by d-e. e lies inside the circle of a, b, d in that plane, so the tets across
  // it are not Delaunay either.
  bool try_flip44(TetId t, TetId u, int f, int flat, VertexId d, VertexId e) {
    const delaunay::TetMesh& m = mesh_.tets();
    const VertexId* c = m.vertices(t);
    const VertexId x = c[kFaceCorners[f][flat]];
    const VertexId a = c[kFaceCorners[f][(flat + 1) % 3]];
    const VertexId b = c[kFaceCorners[f][(flat + 2) % 3]];
    if (subsegments_.count(edge_key(a, b))) return false;
    const std::vector<TetId> ring = mesh_.star_of_edge(a, b);
    if (ring.size() != 4) return false;
    std::vector<TetId> across;
    for (TetId r : ring)
      if (r != t && r != u) across.push_back(r);
    if (across.size() != 2) return false;
    VertexId y = -1;
    for (TetId r : ring) {
      if (m.is_ghost(r)) return false;
      const VertexId* rc = m.vertices(r);
      for (int k = 0; k < 4; ++k) {
        if (rc[k] == a || rc[k] == b) continue;
        if (mesh_.face_mark(face_handle(r, k)) != kNoSubface) return false;
        if (r != t && r != u && rc[k] != d && rc[k] != e) y = rc[k];
      }
    }
    if (y < 0 || y == x) return false;
    for (TetId r : across)
      if (!has(m.vertices(r), y) || !(has(m.vertices(r), d) || has(m.vertices(r), e))) return false;
    std::array<std::array<VertexId, 4>, 4> four = {{{d, e, x, a}, {d, e, x, b}, {d, e, y, a}, {d, e, y, b}}};
    double o[4];
    for (int k = 0; k < 4; ++k) o[k] = orient(four[static_cast<std::size_t>(k)]);
    // a and b on either side of the plane d-e-x (and of d-e-y), x and y on either side of a-b-d-e.
    if (!(o[0] * o[1] < 0 && o[2] * o[3] < 0 && o[0] * o[2] < 0)) return false;
    for (int k = 0; k < 4; ++k)
      if (o[k] < 0) std::swap(four[static_cast<std::size_t>(k)][0], four[static_cast<std::size_t>(k)][1]);
    for (TetId n : mesh_.replace_tets({t, u, across[0], across[1]}, {four[0], four[1], four[2], four[3]}))
      push_faces(n);
    ++stats_.flips44;
    return true;
  }

  // The tets around edge a-b (t has it), walked across the faces through a-b: the set
  // star_of_edge(a, b) gives, without searching a's whole star (hundreds of tets where -Y
  // re-filled big stars: torus.STL). Stops once it holds more than `limit`.
  std::size_t ring_around(TetId t, VertexId a, VertexId b, std::size_t limit,
                          std::vector<TetId>& ring) const {
    const delaunay::TetMesh& m = mesh_.tets();
    ring.clear();
    TetId cur = t;
    int came = -1;  // the face of cur we entered by
    do {
      ring.push_back(cur);
      if (ring.size() > limit) break;
      const VertexId* c = m.vertices(cur);
      int through[2] = {-1, -1}, n = 0;  // cur's two faces through a-b
      for (int k = 0; k < 4 && n < 2; ++k)
        if (c[k] != a && c[k] != b) through[n++] = k;
      if (n != 2) break;  // not a tet of the edge: leave it to the caller's checks
      const FaceHandle across = m.neighbor(face_handle(cur, came == through[0] ? through[1] : through[0]));
      came = face_of(across);
      cur = tet_of(across);
    } while (cur != t);
    return ring.size();
  }

  CdtMesh& mesh_;
  const bool flips44_;
  std::vector<TetId> ring_;
  std::unordered_set<std::uint64_t> subsegments_;
  std::vector<FaceHandle> stack_;
  FlipStats stats_;
};

}  // namespace

FlipStats restore_delaunay(CdtMesh& mesh, const std::vector<std::vector<VertexId>>& chains,
                           bool flips44, const std::vector<TetId>* only,
                           const std::vector<char>* kept) {
  return Flipper(mesh, chains, flips44).run(only, kept);
}

}  // namespace tetmesh::cdt
