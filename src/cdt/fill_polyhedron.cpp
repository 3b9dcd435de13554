#include "cdt/fill_polyhedron.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>

namespace tetmesh::cdt {
namespace {

bool has_corner(const FillTri& t, VertexId v) { return t[0] == v || t[1] == v || t[2] == v; }

FillTri sorted(FillTri t) {
  std::sort(t.begin(), t.end());
  return t;
}

// Axis-aligned bounds of a few points: disjoint boxes prove that closed sets do not touch, so
// the exact tests of Ears::inside() run only where the boxes overlap. (touches() alone counts
// any coplanar edge as touching; one whose box misses the face's no longer blocks an ear.)
struct Box {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  void add(const double* p) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  bool meets(const Box& o) const {
    for (int k = 0; k < 3; ++k)
      if (hi[k] < o.lo[k] || o.hi[k] < lo[k]) return false;
    return true;
  }
  bool holds(const double* p) const {
    for (int k = 0; k < 3; ++k)
      if (p[k] < lo[k] || hi[k] < p[k]) return false;
    return true;
  }
};

// Entries keyed by a pair of vertex ids (open addressing, linear probing): the entries of one
// key come back in the order they were added. Ears are peeled thousands of times on small
// polyhedra, where sorting the edges to find faces that share one cost most of the time.
class PairTable {
 public:
  explicit PairTable(std::size_t entries) { resize(entries); }
  void add(VertexId u, VertexId w, int id) {
    if (2 * (log_.size() + 1) > slots_.size()) {
      resize(2 * (log_.size() + 1));
      for (const Slot& s : log_) place(s);
    }
    log_.push_back({u, w, id});
    place(log_.back());
  }
  // Calls f(id) for every entry under (u, w), oldest first.
  template <class F>
  void for_each(VertexId u, VertexId w, F&& f) const {
    for (std::size_t h = hash(u, w); slots_[h].id >= 0; h = (h + 1) & mask_)
      if (slots_[h].u == u && slots_[h].w == w) f(slots_[h].id);
  }
  // The oldest entry under (u, w), or -1.
  int first(VertexId u, VertexId w) const {
    for (std::size_t h = hash(u, w); slots_[h].id >= 0; h = (h + 1) & mask_)
      if (slots_[h].u == u && slots_[h].w == w) return slots_[h].id;
    return -1;
  }
  bool contains(VertexId u, VertexId w) const { return first(u, w) >= 0; }

 private:
  struct Slot {
    VertexId u = -1, w = -1;
    int id = -1;
  };
  void resize(std::size_t entries) {
    std::size_t size = 16;
    while (size < 2 * entries) size *= 2;
    slots_.assign(size, Slot{});
    mask_ = size - 1;
  }
  void place(const Slot& s) {
    std::size_t h = hash(s.u, s.w);
    while (slots_[h].id >= 0) h = (h + 1) & mask_;
    slots_[h] = s;
  }
  std::size_t hash(VertexId u, VertexId w) const {
    const std::uint64_t key = static_cast<std::uint64_t>(static_cast<std::uint32_t>(u)) << 32 |
                              static_cast<std::uint32_t>(w);
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 40) & mask_;
  }
  std::vector<Slot> slots_;
  std::vector<Slot> log_;  // every entry in the order added (to rebuild when growing)
  std::size_t mask_ = 0;
};

}  // namespace

// The polyhedron as face slots: a peeled or cancelled face is marked dead, a new one appended,
// so the live faces keep peel_ear()'s list order. Edges and corners are counted over the live
// faces (one with count 0 is gone). Candidates are the ears (face i, its edge k = a-b, a later
// face j holding b-a); each peel lists them as peel_ear()'s scan does and sorts them the same
// way (so ties fall as they did), but each is made once, with its angle, and remembers why it
// failed its last test, while that still holds.
struct EarPeeler::State {
  struct Face {
    FillTri v;
    bool alive;
    Box box;
  };
  struct Edge {
    VertexId u, w;
    int count;
    Box box;
  };
  struct Corner {
    VertexId v;
    int count;
    int cone_blocker;  // a live face that does not see it: no cone from it (-1: none known)
  };
  enum Why : int { kUntested, kForever, kCorner, kEdge, kFaceCrossed, kFaceTwice };
  struct Candidate {
    double angle;
    int i, k, j;
    VertexId a, b, c, d;
    Why why;
    int blocker;  // corner, edge or face index, by `why`
  };

  State(const CdtMesh& mesh, const std::vector<FillTri>& initial)
      : mesh(mesh), directed(3 * initial.size()), edge_index(3 * initial.size()),
        corner_index(3 * initial.size()), face_index(initial.size()), pool_index(3 * initial.size()) {
    for (const FillTri& f : initial) add_face(f);
  }

  const CdtMesh& mesh;
  std::vector<Face> faces;
  std::vector<Edge> edges;
  std::vector<Corner> corners;
  std::vector<Candidate> pool;  // every candidate made so far
  PairTable directed;      // every face edge a->b ever added, by its id 3 * face + position
  PairTable edge_index;    // edge (smaller end, larger end) -> index in edges
  PairTable corner_index;  // (v, v) -> index in corners
  PairTable face_index;    // a face's two smallest corners -> face indices (third checked)
  PairTable pool_index;    // (3 i + k, j) -> index in pool

  double orient(const FillTri& f, VertexId apex) const {
    return delaunay::positive_orient(mesh.point(f[0]), mesh.point(f[1]), mesh.point(f[2]),
                                     mesh.point(apex));
  }
  double orient(VertexId a, VertexId b, VertexId c, VertexId d) const { return orient({a, b, c}, d); }
  Box box_of(std::initializer_list<VertexId> vs) const {
    Box b;
    for (VertexId v : vs) b.add(mesh.point(v));
    return b;
  }

  int edge_of(VertexId u, VertexId w) const {
    if (u > w) std::swap(u, w);
    return edge_index.first(u, w);
  }
  bool edge_alive(VertexId u, VertexId w) const {
    const int e = edge_of(u, w);
    return e >= 0 && edges[static_cast<std::size_t>(e)].count > 0;
  }

  // Appends a face.
  void add_face(const FillTri& f) {
    const int n = static_cast<int>(faces.size());
    faces.push_back({f, true, box_of({f[0], f[1], f[2]})});
    for (int k = 0; k < 3; ++k) {
      const VertexId u = f[static_cast<std::size_t>(k)], w = f[static_cast<std::size_t>((k + 1) % 3)];
      directed.add(u, w, 3 * n + k);
      const VertexId lo = std::min(u, w), hi = std::max(u, w);
      int e = edge_index.first(lo, hi);
      if (e < 0) {
        e = static_cast<int>(edges.size());
        edge_index.add(lo, hi, e);
        edges.push_back({lo, hi, 0, box_of({lo, hi})});
      }
      ++edges[static_cast<std::size_t>(e)].count;
      int c = corner_index.first(u, u);
      if (c < 0) {
        c = static_cast<int>(corners.size());
        corner_index.add(u, u, c);
        corners.push_back({u, 0, -1});
      }
      ++corners[static_cast<std::size_t>(c)].count;
    }
    const FillTri key = sorted(f);
    face_index.add(key[0], key[1], n);
  }

  // The candidates in peel_ear()'s order: the scan over face i, its edge k, the later faces j
  // holding that edge reversed (in the order added), then sorted by angle alone as peel_ear()
  // sorts them. Returns indices into pool.
  std::vector<int> ordered_candidates() {
    std::vector<int> order;
    for (std::size_t fi = 0; fi < faces.size(); ++fi) {
      if (!faces[fi].alive) continue;
      const int i = static_cast<int>(fi);
      const FillTri& f = faces[fi].v;
      for (int k = 0; k < 3; ++k) {
        const VertexId a = f[static_cast<std::size_t>(k)], b = f[static_cast<std::size_t>((k + 1) % 3)];
        const VertexId c = f[static_cast<std::size_t>((k + 2) % 3)];
        directed.for_each(b, a, [&](int id) {
          const int j = id / 3;
          if (j <= i || !faces[static_cast<std::size_t>(j)].alive) return;
          const VertexId d = faces[static_cast<std::size_t>(j)].v[static_cast<std::size_t>((id % 3 + 2) % 3)];
          if (c == d) return;
          int at = pool_index.first(3 * i + k, j);
          if (at < 0) {
            at = static_cast<int>(pool.size());
            pool_index.add(3 * i + k, j, at);
            pool.push_back({angle(a, b, c, d), i, k, j, a, b, c, d, kUntested, -1});
          }
          order.push_back(at);
        });
      }
    }
    std::sort(order.begin(), order.end(),
              [&](int x, int y) { return pool[static_cast<std::size_t>(x)].angle < pool[static_cast<std::size_t>(y)].angle; });
    return order;
  }

  void kill_face(int n) {
    Face& face = faces[static_cast<std::size_t>(n)];
    face.alive = false;
    for (int k = 0; k < 3; ++k) {
      const VertexId u = face.v[static_cast<std::size_t>(k)], w = face.v[static_cast<std::size_t>((k + 1) % 3)];
      --edges[static_cast<std::size_t>(edge_of(u, w))].count;
      --corners[static_cast<std::size_t>(corner_index.first(u, u))].count;
    }
  }

  // The first live face with the corners of t (any order), or -1.
  int live_face_like(const FillTri& t) const {
    const FillTri key = sorted(t);
    int found = -1;
    face_index.for_each(key[0], key[1], [&](int n) {
      if (found < 0 && faces[static_cast<std::size_t>(n)].alive && sorted(faces[static_cast<std::size_t>(n)].v) == key)
        found = n;
    });
    return found;
  }

  // fill_by_corner_cone() on the live faces: the same cone. A corner that some live face
  // does not see is passed over until that face goes.
  bool cone(std::vector<FillTet>& out) {
    VertexId best = -1;
    double best_shape = -1;
    for (Corner& corner : corners) {
      if (corner.count == 0) continue;
      if (corner.cone_blocker >= 0 && faces[static_cast<std::size_t>(corner.cone_blocker)].alive) continue;
      corner.cone_blocker = -1;
      const VertexId v = corner.v;
      for (std::size_t n = 0; n < faces.size() && corner.cone_blocker < 0; ++n)
        if (faces[n].alive && !has_corner(faces[n].v, v) && !(orient(faces[n].v, v) > 0))
          corner.cone_blocker = static_cast<int>(n);
      if (corner.cone_blocker >= 0) continue;
      double worst = 1e300;
      for (const Face& f : faces)
        if (f.alive && !has_corner(f.v, v)) worst = std::min(worst, tet_shape(mesh, {f.v[0], f.v[1], f.v[2], v}));
      if (worst > best_shape || (worst == best_shape && v < best)) {
        best_shape = worst;
        best = v;
      }
    }
    if (best_shape < 0) return false;
    const std::size_t before = out.size();
    for (const Face& f : faces)
      if (f.alive && !has_corner(f.v, best)) out.push_back({f.v[0], f.v[1], f.v[2], best});
    return out.size() > before;
  }

  // Whether the reason the candidate last failed still holds (it would fail again).
  bool still_blocked(const Candidate& e) const {
    const std::size_t b = static_cast<std::size_t>(e.blocker);
    switch (e.why) {
      case kUntested: return false;
      case kForever: return true;
      case kCorner: return corners[b].count > 0;
      case kEdge: return edges[b].count > 0;
      case kFaceCrossed: return faces[b].alive && !edge_alive(e.c, e.d);
      case kFaceTwice: return faces[b].alive;
    }
    return false;
  }

  bool peel(std::vector<FillTet>& out) {
    for (int at : ordered_candidates()) {
      Candidate& e = pool[static_cast<std::size_t>(at)];
      if (still_blocked(e)) continue;
      const FillTri& f = faces[static_cast<std::size_t>(e.i)].v;
      const FillTet tet{f[0], f[1], f[2], e.d};
      if (!inside(tet, e)) continue;
      // The polyhedron left: the two faces go, the tet's faces a-c-d and b-c-d come in facing
      // away from the tet (towards what is left), or cancel against a face already there.
      FillTri fresh[2];
      int same[2];
      bool ok = true;
      for (int side = 0; side < 2 && ok; ++side) {
        const VertexId keep = side == 0 ? e.a : e.b, other = side == 0 ? e.b : e.a;
        FillTri t{keep, e.c, e.d};
        if (orient(t, other) > 0) t = {e.c, keep, e.d};  // facing away from `other`: out of the tet
        fresh[side] = t;
        same[side] = live_face_like(t);
        if (same[side] >= 0 && !(orient(faces[static_cast<std::size_t>(same[side])].v, other) > 0)) {
          ok = false;  // the same face twice the same way: not a polyhedron any more
          e.why = kFaceTwice;
          e.blocker = same[side];
        }
      }
      if (!ok) continue;
      out.push_back(tet);
      const int i = e.i, j = e.j;
      kill_face(i);
      kill_face(j);
      for (int side = 0; side < 2; ++side) {
        if (same[side] >= 0)
          kill_face(same[side]);  // its reverse: the face between the tet and the rest vanishes
        else
          add_face(fresh[side]);
      }
      return true;
    }
    return false;
  }

  // Angle at edge a-b between the half-planes towards c and towards d (doubles, for order).
  double angle(VertexId a, VertexId b, VertexId c, VertexId d) const {
    const double *pa = mesh.point(a), *pb = mesh.point(b);
    double e[3], u[3], w[3], ee = 0, ue = 0, we = 0;
    for (int k = 0; k < 3; ++k) {
      e[k] = pb[k] - pa[k];
      u[k] = mesh.point(c)[k] - pa[k];
      w[k] = mesh.point(d)[k] - pa[k];
      ee += e[k] * e[k];
      ue += u[k] * e[k];
      we += w[k] * e[k];
    }
    if (ee == 0) return 4;
    double uu = 0, ww = 0, uw = 0;
    for (int k = 0; k < 3; ++k) {
      u[k] -= ue / ee * e[k];
      w[k] -= we / ee * e[k];
      uu += u[k] * u[k];
      ww += w[k] * w[k];
      uw += u[k] * w[k];
    }
    if (uu == 0 || ww == 0) return 4;
    return std::acos(std::max(-1.0, std::min(1.0, uw / std::sqrt(uu * ww))));
  }

  // Segment u-w touches triangle t (closed sets; coplanar counts as touching: the callers
  // first rule out segments whose box misses the triangle's).
  bool touches(VertexId u, VertexId w, const FillTri& t) const {
    const double ou = orient(t, u), ow = orient(t, w);
    if ((ou > 0 && ow > 0) || (ou < 0 && ow < 0)) return false;
    if (ou == 0 && ow == 0) return true;
    const double s0 = orient(u, w, t[0], t[1]), s1 = orient(u, w, t[1], t[2]), s2 = orient(u, w, t[2], t[0]);
    return (s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0);
  }

  // Tet a-b-c-d (faces a-b-c and b-a-d on the polyhedron) lies inside it, touching nothing
  // else; when not, e remembers why.
  bool inside(const FillTet& tet, Candidate& e) const {
    const VertexId a = e.a, b = e.b, c = e.c, d = e.d;
    auto fail = [&](Why why, std::size_t blocker) {
      e.why = why;
      e.blocker = static_cast<int>(blocker);
      return false;
    };
    if (orient(tet[0], tet[1], tet[2], tet[3]) <= 0) return fail(kForever, 0);
    const FillTri fresh[2] = {{a, c, d}, {b, c, d}};
    const Box tet_box = box_of({a, b, c, d});
    const Box fresh_boxes[2] = {box_of({a, c, d}), box_of({b, c, d})};
    auto in_tet = [&](VertexId v) { return v == a || v == b || v == c || v == d; };
    for (std::size_t n = 0; n < corners.size(); ++n) {
      const VertexId v = corners[n].v;
      if (corners[n].count == 0 || in_tet(v) || !tet_box.holds(mesh.point(v))) continue;
      // In the closed tet: on the inner side of (or on) all four faces.
      const double o0 = orient(tet[0], tet[1], tet[2], v), o1 = orient(tet[0], tet[3], tet[1], v);
      const double o2 = orient(tet[1], tet[3], tet[2], v), o3 = orient(tet[2], tet[3], tet[0], v);
      if (o0 >= 0 && o1 >= 0 && o2 >= 0 && o3 >= 0) return fail(kCorner, n);
    }
    const bool cd_known = edge_alive(c, d);
    for (std::size_t n = 0; n < edges.size(); ++n) {
      const Edge& edge = edges[n];
      if (edge.count == 0) continue;
      for (int side = 0; side < 2; ++side) {
        const FillTri& t = fresh[side];
        const int shared = has_corner(t, edge.u) + has_corner(t, edge.w);
        if (shared == 0 && edge.box.meets(fresh_boxes[side]) && touches(edge.u, edge.w, t))
          return fail(kEdge, n);
        // An edge from a corner of the new face lying in its plane may run inside it.
        if (shared == 1) {
          const VertexId far = has_corner(t, edge.u) ? edge.w : edge.u;
          if (orient(t, far) == 0) return fail(kEdge, n);
        }
      }
    }
    const Box cd_box = box_of({c, d});
    if (!cd_known)
      for (std::size_t n = 0; n < faces.size(); ++n) {
        if (!faces[n].alive) continue;
        const FillTri& f = faces[n].v;
        const int shared = has_corner(f, c) + has_corner(f, d);
        if (shared == 0 && faces[n].box.meets(cd_box) && touches(c, d, f)) return fail(kFaceCrossed, n);
        if (shared == 1 && orient(f, has_corner(f, c) ? d : c) == 0) return fail(kFaceCrossed, n);
      }
    return true;
  }
};

EarPeeler::EarPeeler(const CdtMesh& mesh, const std::vector<FillTri>& faces)
    : state_(std::make_unique<State>(mesh, faces)) {}

EarPeeler::~EarPeeler() = default;

bool EarPeeler::peel(std::vector<FillTet>& out) { return state_->peel(out); }

bool EarPeeler::cone(std::vector<FillTet>& out) { return state_->cone(out); }

bool EarPeeler::empty() const {
  for (const State::Face& f : state_->faces)
    if (f.alive) return false;
  return true;
}

std::vector<FillTri> EarPeeler::faces() const {
  std::vector<FillTri> live;
  for (const State::Face& f : state_->faces)
    if (f.alive) live.push_back(f.v);
  return live;
}

double tet_shape(const double* const* q) {
  double u[3], v[3], w[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = q[1][k] - q[0][k];
    v[k] = q[2][k] - q[0][k];
    w[k] = q[3][k] - q[0][k];
  }
  const double six_v = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
                       u[2] * (v[0] * w[1] - v[1] * w[0]);
  double edges = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      for (int k = 0; k < 3; ++k) edges += (q[i][k] - q[j][k]) * (q[i][k] - q[j][k]);
  return std::fabs(six_v) / (edges * std::sqrt(edges));
}

double tet_shape(const CdtMesh& mesh, const FillTet& t) {
  const double* q[4];
  for (int k = 0; k < 4; ++k) q[k] = mesh.point(t[static_cast<std::size_t>(k)]);
  return tet_shape(q);
}

bool fill_by_corner_cone(const CdtMesh& mesh, const std::vector<FillTri>& faces,
                         std::vector<FillTet>& out) {
  // The corners in the order they appear; the best cone wins, the smallest corner id among
  // equally good ones (as a scan over sorted corners would pick).
  PairTable seen(3 * faces.size());
  std::vector<VertexId> corners;
  for (const FillTri& f : faces)
    for (VertexId v : f)
      if (!seen.contains(v, v)) {
        seen.add(v, v, 0);
        corners.push_back(v);
      }
  auto sees = [&](const FillTri& f, VertexId v) {
    return has_corner(f, v) || delaunay::positive_orient(mesh.point(f[0]), mesh.point(f[1]),
                                                         mesh.point(f[2]), mesh.point(v)) > 0;
  };
  VertexId best = -1;
  double best_shape = -1;
  std::size_t blocker = 0;  // the face that turned the last corner down: most often the next's
  for (VertexId v : corners) {
    bool ok = blocker >= faces.size() || sees(faces[blocker], v);
    for (std::size_t i = 0; ok && i < faces.size(); ++i)
      if (!sees(faces[i], v)) {
        ok = false;
        blocker = i;
      }
    if (!ok) continue;
    double worst = 1e300;
    for (const FillTri& f : faces)
      if (!has_corner(f, v)) worst = std::min(worst, tet_shape(mesh, {f[0], f[1], f[2], v}));
    if (worst > best_shape || (worst == best_shape && v < best)) {
      best_shape = worst;
      best = v;
    }
  }
  if (best_shape < 0) return false;
  const std::size_t before = out.size();
  for (const FillTri& f : faces)
    if (!has_corner(f, best)) out.push_back({f[0], f[1], f[2], best});
  return out.size() > before;
}

bool peel_ear(const CdtMesh& mesh, std::vector<FillTri>& faces, std::vector<FillTet>& out) {
  EarPeeler peeler(mesh, faces);
  if (!peeler.peel(out)) return false;
  faces = peeler.faces();
  return true;
}

bool fill_by_ears_and_cone(const CdtMesh& mesh, std::vector<FillTri> faces, int max_ears,
                           std::vector<FillTet>& out) {
  std::vector<FillTet> tets;
  if (faces.empty() || fill_by_corner_cone(mesh, faces, tets)) {
    out.insert(out.end(), tets.begin(), tets.end());
    return true;
  }
  EarPeeler peeler(mesh, faces);
  for (int ears = 1; ears <= max_ears; ++ears) {
    if (!peeler.peel(tets)) return false;
    if (peeler.empty() || peeler.cone(tets)) {
      out.insert(out.end(), tets.begin(), tets.end());
      return true;
    }
  }
  return false;
}

}  // namespace tetmesh::cdt
