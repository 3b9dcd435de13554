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
  explicit PairTable(std::size_t entries) {
    std::size_t size = 16;
    while (size < 2 * entries) size *= 2;
    slots_.assign(size, Slot{});
    mask_ = size - 1;
  }
  void add(VertexId u, VertexId w, int id) {
    std::size_t h = hash(u, w);
    while (slots_[h].id >= 0) h = (h + 1) & mask_;
    slots_[h] = {u, w, id};
  }
  // Calls f(id) for every entry under (u, w), oldest first.
  template <class F>
  void for_each(VertexId u, VertexId w, F&& f) const {
    for (std::size_t h = hash(u, w); slots_[h].id >= 0; h = (h + 1) & mask_)
      if (slots_[h].u == u && slots_[h].w == w) f(slots_[h].id);
  }
  bool contains(VertexId u, VertexId w) const {
    for (std::size_t h = hash(u, w); slots_[h].id >= 0; h = (h + 1) & mask_)
      if (slots_[h].u == u && slots_[h].w == w) return true;
    return false;
  }

 private:
  struct Slot {
    VertexId u = -1, w = -1;
    int id = -1;
  };
  std::size_t hash(VertexId u, VertexId w) const {
    const std::uint64_t key = static_cast<std::uint64_t>(static_cast<std::uint32_t>(u)) << 32 |
                              static_cast<std::uint32_t>(w);
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 40) & mask_;
  }
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
};

class Ears {
 public:
  Ears(const CdtMesh& mesh, const std::vector<FillTri>& faces)
      : mesh_(mesh), faces_(faces), directed_(3 * faces.size()), undirected_(3 * faces.size()) {
    PairTable corner_seen(3 * faces.size());
    for (std::size_t i = 0; i < faces.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        const VertexId v = faces[i][static_cast<std::size_t>(k)];
        if (!corner_seen.contains(v, v)) {
          corner_seen.add(v, v, 0);
          corners_.push_back(v);
        }
        VertexId u = v, w = faces[i][static_cast<std::size_t>((k + 1) % 3)];
        directed_.add(u, w, static_cast<int>(3 * i) + k);
        if (u > w) std::swap(u, w);
        if (!undirected_.contains(u, w)) {
          undirected_.add(u, w, 0);
          edges_.push_back({u, w});
        }
      }
    for (const auto& e : edges_) edge_boxes_.push_back(box_of({e[0], e[1]}));
    for (const FillTri& f : faces) face_boxes_.push_back(box_of({f[0], f[1], f[2]}));
  }

  // Index pairs (i, j) of faces sharing edge f_i[k]-f_i[k+1] the other way round, with the
  // angle between them at that edge, smallest first.
  bool peel(std::vector<FillTri>& faces, std::vector<FillTet>& out) const {
    struct Candidate {
      double angle;
      std::size_t i, j;
      int k;
    };
    std::vector<Candidate> candidates;
    for (std::size_t i = 0; i < faces_.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        const VertexId a = faces_[i][static_cast<std::size_t>(k)];
        const VertexId b = faces_[i][static_cast<std::size_t>((k + 1) % 3)];
        // The later faces holding b->a, in the order of (face, position).
        directed_.for_each(b, a, [&](int id) {
          const std::size_t j = static_cast<std::size_t>(id / 3);
          if (j <= i) return;
          const VertexId c = faces_[i][static_cast<std::size_t>((k + 2) % 3)];
          const VertexId d = faces_[j][static_cast<std::size_t>((id % 3 + 2) % 3)];
          if (c != d) candidates.push_back({angle(a, b, c, d), i, j, k});
        });
      }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& x, const Candidate& y) { return x.angle < y.angle; });
    for (const Candidate& e : candidates) {
      const FillTri& f = faces_[e.i];
      const VertexId a = f[static_cast<std::size_t>(e.k)], b = f[static_cast<std::size_t>((e.k + 1) % 3)];
      const VertexId c = f[static_cast<std::size_t>((e.k + 2) % 3)];
      VertexId d = -1;
      for (VertexId v : faces_[e.j])
        if (v != a && v != b) d = v;
      const FillTet tet{f[0], f[1], f[2], d};
      if (!inside(tet, a, b, c, d)) continue;
      // The polyhedron left: the two faces go, the tet's faces a-c-d and b-c-d come in facing
      // away from the tet (towards what is left), or cancel against a face already there.
      std::vector<FillTri> rest;
      for (std::size_t n = 0; n < faces_.size(); ++n)
        if (n != e.i && n != e.j) rest.push_back(faces_[n]);
      bool ok = true;
      for (VertexId keep : {a, b}) {
        const VertexId other = keep == a ? b : a;
        FillTri t{keep, c, d};
        if (orient(t, other) > 0) t = {c, keep, d};  // facing away from `other`: out of the tet
        auto same = std::find_if(rest.begin(), rest.end(),
                                 [&](const FillTri& r) { return sorted(r) == sorted(t); });
        if (same == rest.end()) {
          rest.push_back(t);
        } else if (orient(*same, other) > 0) {
          rest.erase(same);  // its reverse: the face between the tet and the rest vanishes
        } else {
          ok = false;  // the same face twice the same way: not a polyhedron any more
        }
      }
      if (!ok) continue;
      out.push_back(tet);
      faces = rest;
      return true;
    }
    return false;
  }

 private:
  double orient(const FillTri& f, VertexId apex) const {
    return delaunay::positive_orient(mesh_.point(f[0]), mesh_.point(f[1]), mesh_.point(f[2]),
                                     mesh_.point(apex));
  }
  double orient(VertexId a, VertexId b, VertexId c, VertexId d) const { return orient({a, b, c}, d); }

  // Angle at edge a-b between the half-planes towards c and towards d (doubles, for order).
  double angle(VertexId a, VertexId b, VertexId c, VertexId d) const {
    const double *pa = mesh_.point(a), *pb = mesh_.point(b);
    double e[3], u[3], w[3], ee = 0, ue = 0, we = 0;
    for (int k = 0; k < 3; ++k) {
      e[k] = pb[k] - pa[k];
      u[k] = mesh_.point(c)[k] - pa[k];
      w[k] = mesh_.point(d)[k] - pa[k];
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

  // Tet a-b-c-d (faces a-b-c and b-a-d on the polyhedron) lies inside it, touching nothing else.
  bool inside(const FillTet& tet, VertexId a, VertexId b, VertexId c, VertexId d) const {
    if (orient(tet[0], tet[1], tet[2], tet[3]) <= 0) return false;
    const FillTri fresh[2] = {{a, c, d}, {b, c, d}};
    const Box tet_box = box_of({a, b, c, d});
    const Box fresh_boxes[2] = {box_of({a, c, d}), box_of({b, c, d})};
    auto in_tet = [&](VertexId v) { return v == a || v == b || v == c || v == d; };
    for (VertexId v : corners_) {
      if (in_tet(v) || !tet_box.holds(mesh_.point(v))) continue;
      // In the closed tet: on the inner side of (or on) all four faces.
      const double o0 = orient(tet[0], tet[1], tet[2], v), o1 = orient(tet[0], tet[3], tet[1], v);
      const double o2 = orient(tet[1], tet[3], tet[2], v), o3 = orient(tet[2], tet[3], tet[0], v);
      if (o0 >= 0 && o1 >= 0 && o2 >= 0 && o3 >= 0) return false;
    }
    const bool cd_known = undirected_.contains(std::min(c, d), std::max(c, d));
    for (std::size_t n = 0; n < edges_.size(); ++n) {
      const auto& e = edges_[n];
      for (int side = 0; side < 2; ++side) {
        const FillTri& t = fresh[side];
        const int shared = has_corner(t, e[0]) + has_corner(t, e[1]);
        if (shared == 0 && edge_boxes_[n].meets(fresh_boxes[side]) && touches(e[0], e[1], t))
          return false;
        // An edge from a corner of the new face lying in its plane may run inside it.
        if (shared == 1) {
          const VertexId far = has_corner(t, e[0]) ? e[1] : e[0];
          if (orient(t, far) == 0) return false;
        }
      }
    }
    const Box cd_box = box_of({c, d});
    if (!cd_known)
      for (std::size_t n = 0; n < faces_.size(); ++n) {
        const FillTri& f = faces_[n];
        const int shared = has_corner(f, c) + has_corner(f, d);
        if (shared == 0 && face_boxes_[n].meets(cd_box) && touches(c, d, f)) return false;
        if (shared == 1 && orient(f, has_corner(f, c) ? d : c) == 0) return false;
      }
    return true;
  }

  Box box_of(std::initializer_list<VertexId> vs) const {
    Box b;
    for (VertexId v : vs) b.add(mesh_.point(v));
    return b;
  }

  const CdtMesh& mesh_;
  const std::vector<FillTri>& faces_;
  PairTable directed_;    // every face edge a->b, by its id 3 * face + position
  PairTable undirected_;  // every edge once, smaller end first
  std::vector<VertexId> corners_;
  std::vector<std::array<VertexId, 2>> edges_;
  std::vector<Box> edge_boxes_, face_boxes_;
};

}  // namespace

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
  const std::vector<FillTri> current = faces;
  return Ears(mesh, current).peel(faces, out);
}

bool fill_by_ears_and_cone(const CdtMesh& mesh, std::vector<FillTri> faces, int max_ears,
                           std::vector<FillTet>& out) {
  std::vector<FillTet> tets;
  for (int ears = 0;; ++ears) {
    if (faces.empty() || fill_by_corner_cone(mesh, faces, tets)) {
      out.insert(out.end(), tets.begin(), tets.end());
      return true;
    }
    if (ears == max_ears || !peel_ear(mesh, faces, tets)) return false;
  }
}

}  // namespace tetmesh::cdt
