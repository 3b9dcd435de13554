#include "cdt/segment_flips.h"

#include <algorithm>
#include <array>
#include <vector>

#include "predicates/predicates.h"

namespace tetmesh::cdt {
namespace {

using delaunay::face_handle;
using delaunay::face_of;
using delaunay::kFaceCorners;
using delaunay::tet_of;
using Corners = std::array<VertexId, 4>;
using Triple = std::array<VertexId, 3>;

// Rings larger than this are not fanned (2(n - 2) tets, n fans to try).
constexpr std::size_t kMaxRing = 8;

Triple face_key(const VertexId* c, int f) {
  Triple t{c[kFaceCorners[f][0]], c[kFaceCorners[f][1]], c[kFaceCorners[f][2]]};
  std::sort(t.begin(), t.end());
  return t;
}

class SegmentFlipper {
 public:
  SegmentFlipper(CdtMesh& mesh, const std::unordered_set<std::uint64_t>& subsegments,
                 SegmentFlipStats& stats)
      : mesh_(mesh), subsegments_(subsegments), stats_(stats) {}

  // One flip that brings a-b closer, looked for among the tets around a.
  bool step(VertexId a, VertexId b) {
    const delaunay::TetMesh& m = mesh_.tets();
    std::vector<TetId> star;
    mesh_.for_each_tet_around(a, [&](TetId t) { star.push_back(t); });
    VertexId edge_x = -1, edge_y = -1;
    for (TetId t : star) {
      if (m.is_ghost(t)) continue;
      const VertexId* c = m.vertices(t);
      int i = 0;
      while (c[i] != a) ++i;
      const int* f = kFaceCorners[i];
      // (p, q, r, a) is positive; b in place of p, q or r tells which side of the plane
      // through a and the other two b lies on: the ray a->b leaves t through face p-q-r when
      // all three are positive.
      double s[3];
      int zeros = 0, negative = 0;
      for (int k = 0; k < 3; ++k) {
        const double* p[4] = {mesh_.point(c[f[0]]), mesh_.point(c[f[1]]), mesh_.point(c[f[2]]),
                              mesh_.point(a)};
        p[k] = mesh_.point(b);
        s[k] = delaunay::positive_orient(p[0], p[1], p[2], p[3]);
        if (s[k] == 0) ++zeros;
        if (s[k] < 0) ++negative;
      }
      if (negative > 0) continue;
      if (zeros == 0) return flip_face(t, i, a);
      if (zeros >= 2) return false;  // a-b runs along an edge of t: a vertex on the segment
      // a-b crosses the face's edge opposite the corner whose plane holds b.
      for (int k = 0; k < 3; ++k)
        if (s[k] == 0) {
          edge_x = c[f[(k + 1) % 3]];
          edge_y = c[f[(k + 2) % 3]];
        }
    }
    return edge_x >= 0 && remove_edge(edge_x, edge_y, a);
  }

 private:
  // 2-3 flip of t with the tet across its face opposite corner i (a); when their union is not
  // convex, the removal of the reflex edge instead.
  bool flip_face(TetId t, int i, VertexId a) {
    const delaunay::TetMesh& m = mesh_.tets();
    const FaceHandle h = face_handle(t, i);
    if (mesh_.face_mark(h) != kNoSubface) return false;
    const FaceHandle across = m.neighbor(h);
    const TetId u = tet_of(across);
    if (m.is_ghost(u)) return false;
    const VertexId* c = m.vertices(t);
    const VertexId e = m.vertices(u)[face_of(across)];
    std::vector<Corners> three;
    std::vector<int> reflex;
    for (int k = 0; k < 3; ++k) {
      Corners n{c[0], c[1], c[2], c[3]};
      n[static_cast<std::size_t>(kFaceCorners[i][k])] = e;
      if (orient(n) <= 0) reflex.push_back(k);
      three.push_back(n);
    }
    if (reflex.empty()) {
      if (!delaunay_neutral({t, u}, three)) return false;
      mesh_.replace_tets({t, u}, three);
      ++stats_.flips23;
      return true;
    }
    for (int k : reflex) {
      const VertexId x = c[kFaceCorners[i][(k + 1) % 3]], y = c[kFaceCorners[i][(k + 2) % 3]];
      if (remove_edge(x, y, a)) return true;
    }
    return false;
  }

  // Replaces the ring of tets around edge x-y by the tets from x and from y over a fan
  // triangulation of the ring's polygon (`prefer`'s fan first). On the hull the polygon holds
  // the ghost vertex g; a fan from a neighbour of g then has one ghost triangle (g's two
  // neighbours p, q and g): the hull faces x-y-p, x-y-q become x-p-q, y-p-q, which needs
  // x, y, p, q coplanar with p-q crossing x-y.
  bool remove_edge(VertexId x, VertexId y, VertexId prefer) {
    const delaunay::TetMesh& m = mesh_.tets();
    if (subsegments_.count(edge_key(x, y))) return false;
    const std::vector<TetId> ring = mesh_.star_of_edge(x, y);
    const std::size_t n = ring.size();
    if (n < 3 || n > kMaxRing) return false;
    // The ring polygon: from u to w when (x, y, u, w) is positive, i.e. an even permutation of
    // the tet's stored (positive) corners, which holds for ghost tets too.
    std::vector<std::pair<VertexId, VertexId>> next;
    for (TetId t : ring) {
      const VertexId* c = m.vertices(t);
      int at[4] = {-1, -1, -1, -1};  // stored positions of x, y, u, w
      VertexId other[2];
      int k = 0;
      for (int j = 0; j < 4; ++j) {
        if (c[j] == x) {
          at[0] = j;
        } else if (c[j] == y) {
          at[1] = j;
        } else {
          at[2 + k] = j;
          other[k++] = c[j];
          // The face opposite this corner holds x and y: an inner face of the ring.
          if (mesh_.face_mark(face_handle(t, j)) != kNoSubface) return false;
        }
      }
      int inversions = 0;
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
          if (at[i] > at[j]) ++inversions;
      if (inversions % 2 == 0)
        next.push_back({other[0], other[1]});
      else
        next.push_back({other[1], other[0]});
    }
    std::vector<VertexId> cycle = {next[0].first};
    for (std::size_t step = 0; step < n; ++step) {
      const auto it = std::find_if(next.begin(), next.end(),
                                   [&](const auto& e) { return e.first == cycle.back(); });
      if (it == next.end()) return false;
      cycle.push_back(it->second);
    }
    if (cycle.back() != cycle.front()) return false;
    cycle.pop_back();
    {
      std::vector<VertexId> distinct = cycle;
      std::sort(distinct.begin(), distinct.end());
      if (std::unique(distinct.begin(), distinct.end()) != distinct.end()) return false;
    }
    const auto ghost_at = std::find(cycle.begin(), cycle.end(), delaunay::kGhost);
    const bool hull = ghost_at != cycle.end();
    if (hull && !hull_flip_allowed(x, y, cycle, static_cast<std::size_t>(ghost_at - cycle.begin())))
      return false;
    std::vector<std::size_t> apexes;
    for (std::size_t j = 0; j < n; ++j)
      if (cycle[j] == prefer) apexes.push_back(j);
    for (std::size_t j = 0; j < n; ++j)
      if (cycle[j] != prefer && cycle[j] != delaunay::kGhost) apexes.push_back(j);
    for (std::size_t j : apexes) {
      if (hull && cycle[(j + 1) % n] != delaunay::kGhost && cycle[(j + n - 1) % n] != delaunay::kGhost)
        continue;  // g in two triangles of this fan
      std::vector<Corners> fresh;
      std::vector<char> ghost;
      double sign_x = 0;
      bool consistent = true;
      for (std::size_t i = 1; i + 1 < n && consistent; ++i) {
        const VertexId p = cycle[j], q = cycle[(j + i) % n], r = cycle[(j + i + 1) % n];
        fresh.push_back({x, p, q, r});
        fresh.push_back({y, p, q, r});
        const bool g = q == delaunay::kGhost || r == delaunay::kGhost;
        ghost.push_back(g);
        ghost.push_back(g);
        if (g) continue;
        const double ox = orient(fresh[fresh.size() - 2]), oy = orient(fresh.back());
        if (ox == 0 || oy == 0 || (ox > 0) == (oy > 0)) consistent = false;
        if (sign_x == 0) sign_x = ox;
        if ((ox > 0) != (sign_x > 0)) consistent = false;
      }
      if (!consistent || sign_x == 0) continue;
      // Every x tet has the same orientation, every y tet the other: make them positive.
      for (std::size_t i = 0; i < fresh.size(); ++i)
        if ((i % 2 == 0) == (sign_x < 0)) std::swap(fresh[i][2], fresh[i][3]);
      if (!delaunay_neutral(ring, fresh, ghost)) continue;
      mesh_.replace_tets(ring, fresh);
      ++stats_.edge_removals;
      return true;
    }
    // No fan fits: take a ring vertex w out of the ring by the 2-3 flip across x-y-w (its two
    // ring neighbours joined), then try the smaller ring. n falls each time: bounded.
    for (std::size_t i = 0; i < n && n > 3; ++i) {
      const VertexId w = cycle[i], before = cycle[(i + n - 1) % n], after = cycle[(i + 1) % n];
      if (w == prefer || w == delaunay::kGhost || before == delaunay::kGhost ||
          after == delaunay::kGhost)
        continue;
      if (flip23_across(x, y, w, before, after)) return remove_edge(x, y, prefer);
    }
    return false;
  }

  // The 2-3 flip of the tets x-y-before-w and x-y-w-after across face x-y-w (a new edge
  // before-after), when their union is convex and the flip keeps what it must.
  bool flip23_across(VertexId x, VertexId y, VertexId w, VertexId before, VertexId after) {
    const delaunay::TetMesh& m = mesh_.tets();
    const FaceHandle h = mesh_.find_face(x, y, w);
    if (h == delaunay::kNoFace || mesh_.face_mark(h) != kNoSubface) return false;
    const TetId t = tet_of(h);
    const FaceHandle across = m.neighbor(h);
    const TetId u = tet_of(across);
    if (m.is_ghost(t) || m.is_ghost(u)) return false;
    const VertexId d = m.vertices(t)[face_of(h)], e = m.vertices(u)[face_of(across)];
    if (!((d == before && e == after) || (d == after && e == before))) return false;
    const VertexId* c = m.vertices(t);
    std::vector<Corners> three;
    for (int k = 0; k < 3; ++k) {
      Corners n{c[0], c[1], c[2], c[3]};
      n[static_cast<std::size_t>(kFaceCorners[face_of(h)][k])] = e;
      if (orient(n) <= 0) return false;
      three.push_back(n);
    }
    if (!delaunay_neutral({t, u}, three)) return false;
    mesh_.replace_tets({t, u}, three);
    ++stats_.flips23;
    return true;
  }

  // The hull part of an edge removal (see remove_edge): x, y and g's neighbours p, q coplanar,
  // x and y on either side of line p-q and p and q on either side of line x-y (in that plane;
  // tested against a real ring vertex w off it).
  bool hull_flip_allowed(VertexId x, VertexId y, const std::vector<VertexId>& cycle,
                         std::size_t g) const {
    const std::size_t n = cycle.size();
    const VertexId p = cycle[(g + n - 1) % n], q = cycle[(g + 1) % n];
    if (orient({x, y, p, q}) != 0) return false;
    for (std::size_t k = 0; k < n; ++k) {
      const VertexId w = cycle[k];
      if (w == delaunay::kGhost || w == p || w == q) continue;
      if (orient({w, x, y, p}) == 0) continue;
      const double s1 = orient({w, p, q, x}), s2 = orient({w, p, q, y});
      const double s3 = orient({w, x, y, p}), s4 = orient({w, x, y, q});
      return s1 * s2 < 0 && s3 * s4 < 0;
    }
    return false;
  }

  double orient(const Corners& c) const {
    return delaunay::positive_orient(mesh_.point(c[0]), mesh_.point(c[1]), mesh_.point(c[2]),
                                     mesh_.point(c[3]));
  }
  // Plain insphere: > 0 when e lies strictly inside the circumsphere of positive tet c.
  double inside(const Corners& c, VertexId e) const {
    return predicates::insphere(mesh_.point(c[1]), mesh_.point(c[0]), mesh_.point(c[2]),
                                mesh_.point(c[3]), mesh_.point(e));
  }

  // Every face of the new tets (all real) locally Delaunay, with plain insphere: against the
  // tet across the region's boundary (unless that face is marked or on the hull) and between
  // new tets.
  bool delaunay_neutral(const std::vector<TetId>& old, const std::vector<Corners>& fresh,
                        const std::vector<char>& ghost = {}) const {
    const delaunay::TetMesh& m = mesh_.tets();
    struct Outside {
      Triple key;
      VertexId apex;  // kGhost on the hull
      bool marked;
    };
    std::vector<Outside> outside;
    for (TetId t : old)
      for (int f = 0; f < 4; ++f) {
        const FaceHandle across = m.neighbor(face_handle(t, f));
        const TetId u = tet_of(across);
        if (std::find(old.begin(), old.end(), u) != old.end()) continue;
        outside.push_back({face_key(m.vertices(t), f), m.vertices(u)[face_of(across)],
                           mesh_.face_mark(face_handle(t, f)) != kNoSubface});
      }
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      const Corners& c = fresh[i];
      if (!ghost.empty() && ghost[i]) continue;  // its real face is checked from the real tet
      for (int f = 0; f < 4; ++f) {
        const Triple key = face_key(c.data(), f);
        const auto o = std::find_if(outside.begin(), outside.end(),
                                    [&](const Outside& x) { return x.key == key; });
        if (o != outside.end()) {
          if (!o->marked && o->apex >= 0 && inside(c, o->apex) > 0) return false;
          continue;
        }
        for (std::size_t j = 0; j < fresh.size(); ++j) {
          if (j == i) continue;
          const Corners& d = fresh[j];
          for (int g = 0; g < 4; ++g) {
            const VertexId apex = d[static_cast<std::size_t>(g)];
            if (face_key(d.data(), g) == key && apex >= 0 && inside(c, apex) > 0) return false;
          }
        }
      }
    }
    return true;
  }

  CdtMesh& mesh_;
  const std::unordered_set<std::uint64_t>& subsegments_;
  SegmentFlipStats& stats_;
};

}  // namespace

bool cospherical_around(const CdtMesh& mesh, VertexId a, VertexId b) {
  const delaunay::TetMesh& m = mesh.tets();
  bool found = false;
  mesh.for_each_tet_around(a, [&](TetId t) {
    if (found || m.is_ghost(t)) return;
    const VertexId* c = m.vertices(t);
    if (predicates::insphere(mesh.point(c[1]), mesh.point(c[0]), mesh.point(c[2]),
                             mesh.point(c[3]), mesh.point(b)) == 0)
      found = true;
  });
  return found;
}

bool flip_in_segment(CdtMesh& mesh, VertexId a, VertexId b,
                     const std::unordered_set<std::uint64_t>& subsegments, std::size_t max_flips,
                     SegmentFlipStats& stats) {
  SegmentFlipper flipper(mesh, subsegments, stats);
  for (std::size_t flips = 0;; ++flips) {
    if (mesh.find_edge(a, b)) return true;
    if (flips >= max_flips) return false;
    if (!flipper.step(a, b) && !flipper.step(b, a)) return false;
  }
}

}  // namespace tetmesh::cdt
