// Recovering a facet's missing subfaces by cavity retriangulation (part of step 2 of
// recovery.h, after the 2D flips; Si and Gaertner, "Meshing piecewise linear complexes by
// constrained Delaunay tetrahedralizations", 2005; Si and Shewchuk 2014 for why the result is
// the CDT when the mesh was one: tets that do not cross the new facet stay constrained
// Delaunay).
//
// The missing region R is the connected set of the facet's missing subfaces around the one
// asked for (joined across edges that are not subsegments). Its boundary edges are mesh edges
// (subsegments, or edges of present subfaces), so a tet whose interior meets R's interior has
// an edge crossing a subface of R, and its cut by R lies inside R. Those tets form the cavity;
// R splits it into a part above the facet and a part below. Each part is filled by the
// Delaunay tetrahedralization of its vertices (cavity_fill.h). R's own triangulation is the
// fills' choice: where R's points are cocircular the facet's 2D triangulation and the 3D
// perturbation may pick different ones, so the faces the two fills meet on (plus any faces the
// mesh already has on R outside the cavity) must triangulate R exactly (same outline, each
// turning like the facet), and then replace R's subfaces. A boundary face of a part that its
// fill lacks enlarges that part by the tet behind it (when that tet lies wholly on the part's
// side); anything else unexpected gives up, and the caller falls back to a Steiner point.
// Before the mesh changes the new tets are checked: no vertex is lost, no subsegment or marked
// face disappears.
#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include "cdt/cavity_fill.h"
#include "cdt/recovery.h"
#include "plc/projection.h"
#include "predicates/predicates.h"

namespace tetmesh::cdt {
namespace {

using delaunay::face_handle;
using delaunay::kFaceCorners;
using delaunay::tet_of;
using Triple = std::array<VertexId, 3>;

constexpr std::size_t kMaxCavityTets = 20000;
constexpr int kMaxEnlargements = 64;

int sign(double x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); }

// The exact sign of orient3d: the inline filter first, the adaptive predicate when it cannot tell.
int orient_sign(const double* a, const double* b, const double* c, const double* d) {
  const int s = delaunay::fast::orient3d_sign(a, b, c, d);
  return s != 0 ? s : sign(predicates::orient3d(a, b, c, d));
}

Triple rotated(const Triple& t) {
  const std::size_t m = t[0] < t[1] ? (t[0] < t[2] ? 0 : 2) : (t[1] < t[2] ? 1 : 2);
  return {t[m], t[(m + 1) % 3], t[(m + 2) % 3]};
}

}  // namespace

CavityFill Recovery::cone_fill(VertexId apex, const std::vector<Triple>& base_up, bool below,
                               const std::vector<Triple>& boundary) const {
  CavityFill out;
  std::vector<Triple> sides;
  for (const Triple& u : base_up) {
    const Triple b = below ? Triple{u[0], u[2], u[1]} : u;  // oriented into this part
    if (delaunay::positive_orient(mesh_.point(b[0]), mesh_.point(b[1]), mesh_.point(b[2]),
                                  mesh_.point(apex)) <= 0)
      return out;
    const std::array<VertexId, 4> t{b[0], b[1], b[2], apex};
    for (int k = 0; k < 3; ++k)
      sides.push_back(rotated({t[static_cast<std::size_t>(kFaceCorners[k][0])],
                               t[static_cast<std::size_t>(kFaceCorners[k][1])],
                               t[static_cast<std::size_t>(kFaceCorners[k][2])]}));
    out.tets.push_back(t);
    out.region_faces.push_back(b);
  }
  // Faces between two cone tets come in opposite pairs; the others must be the boundary.
  std::sort(sides.begin(), sides.end());
  std::vector<Triple> outer;
  for (const Triple& x : sides)
    if (!std::binary_search(sides.begin(), sides.end(), rotated({x[0], x[2], x[1]})))
      outer.push_back(x);
  std::vector<Triple> expected;
  for (const Triple& x : boundary) expected.push_back(rotated(x));
  std::sort(expected.begin(), expected.end());
  if (std::adjacent_find(outer.begin(), outer.end()) != outer.end() || outer != expected)
    return out;
  out.ok = true;
  return out;
}

const std::unordered_set<std::uint64_t>& Recovery::subsegment_keys() {
  if (subsegment_keys_version_ != chains_version_) {
    subsegment_keys_.clear();
    for (const auto& chain : chains_)
      for (std::size_t i = 0; i + 1 < chain.size(); ++i)
        subsegment_keys_.insert(edge_key(chain[i], chain[i + 1]));
    subsegment_keys_version_ = chains_version_;
  }
  return subsegment_keys_;
}

bool Recovery::recover_by_cavity(int facet, int seed) {
  const std::size_t f = static_cast<std::size_t>(facet);
  const delaunay::TetMesh& m = mesh_.tets();
  const std::unordered_set<std::uint64_t>& subsegments = subsegment_keys();

  // 1. R: the missing subfaces joined to the seed across edges that are not subsegments.
  std::unordered_map<std::uint64_t, std::vector<int>> by_edge;
  for (int id : facet_subfaces_[f]) {
    if (subface_marked_[static_cast<std::size_t>(id)]) continue;
    FaceHandle h = delaunay::kNoFace;
    if (subface_present(id, h)) continue;
    const Subface& sf = subfaces_[static_cast<std::size_t>(id)];
    for (int k = 0; k < 3; ++k) by_edge[edge_key(sf.v[k], sf.v[(k + 1) % 3])].push_back(id);
  }
  std::vector<int> region{seed};
  std::unordered_set<int> in_region{seed};
  for (std::size_t i = 0; i < region.size(); ++i) {
    const Subface& sf = subfaces_[static_cast<std::size_t>(region[i])];
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t key = edge_key(sf.v[k], sf.v[(k + 1) % 3]);
      if (subsegments.count(key)) continue;
      for (int other : by_edge[key])
        if (in_region.insert(other).second) region.push_back(other);
    }
  }
  std::vector<VertexId> region_vertices;
  for (int id : region)
    for (VertexId v : subfaces_[static_cast<std::size_t>(id)].v) region_vertices.push_back(v);
  std::sort(region_vertices.begin(), region_vertices.end());
  region_vertices.erase(std::unique(region_vertices.begin(), region_vertices.end()),
                        region_vertices.end());
  auto in_r = [&](VertexId v) {
    return std::binary_search(region_vertices.begin(), region_vertices.end(), v);
  };

  // 2. The cavity: tets with an edge that crosses a subface of R (strictly from one side of its
  // plane to the other, through the closed triangle).
  // Bounding boxes of R's subfaces: an edge whose box misses a subface's box cannot cross it
  // (double comparisons, exact).
  std::vector<std::array<double, 6>> boxes;
  boxes.reserve(region.size());
  for (int id : region) {
    const VertexId* s = subfaces_[static_cast<std::size_t>(id)].v;
    std::array<double, 6> b{};
    for (int k = 0; k < 3; ++k) {
      b[static_cast<std::size_t>(k)] = std::min({mesh_.point(s[0])[k], mesh_.point(s[1])[k], mesh_.point(s[2])[k]});
      b[static_cast<std::size_t>(k + 3)] = std::max({mesh_.point(s[0])[k], mesh_.point(s[1])[k], mesh_.point(s[2])[k]});
    }
    boxes.push_back(b);
  }
  auto crosses = [&](TetId t) {
    const VertexId* c = m.vertices(t);
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const VertexId p = c[i], q = c[j];
        if (p < 0 || q < 0) continue;
        const double* pp = mesh_.point(p);
        const double* pq = mesh_.point(q);
        for (std::size_t r = 0; r < region.size(); ++r) {
          const std::array<double, 6>& b = boxes[r];
          bool apart = false;
          for (int k = 0; k < 3 && !apart; ++k)
            apart = std::max(pp[k], pq[k]) < b[static_cast<std::size_t>(k)] ||
                    std::min(pp[k], pq[k]) > b[static_cast<std::size_t>(k + 3)];
          if (apart) continue;
          const VertexId* s = subfaces_[static_cast<std::size_t>(region[r])].v;
          if (p == s[0] || p == s[1] || p == s[2] || q == s[0] || q == s[1] || q == s[2]) continue;
          const double *a = mesh_.point(s[0]), *e = mesh_.point(s[1]), *d = mesh_.point(s[2]);
          const int op = orient_sign(a, e, d, pp);
          const int oq = orient_sign(a, e, d, pq);
          if (op == 0 || oq == 0 || op == oq) continue;
          const int e1 = orient_sign(pp, pq, a, e);
          const int e2 = orient_sign(pp, pq, e, d);
          const int e3 = orient_sign(pp, pq, d, a);
          if ((e1 >= 0 && e2 >= 0 && e3 >= 0) || (e1 <= 0 && e2 <= 0 && e3 <= 0)) return true;
        }
      }
    return false;
  };
  std::vector<TetId> old;
  std::unordered_set<TetId> in_old, looked;
  auto consider = [&](TetId t) {
    if (m.is_ghost(t) || !looked.insert(t).second) return;
    if (crosses(t)) {
      old.push_back(t);
      in_old.insert(t);
    }
  };
  for (VertexId v : region_vertices) {
    std::vector<TetId> around;
    mesh_.for_each_tet_around(v, [&](TetId t) { around.push_back(t); });
    for (TetId t : around) consider(t);
  }
  for (std::size_t i = 0; i < old.size() && old.size() <= kMaxCavityTets; ++i)
    for (int k = 0; k < 4; ++k) consider(tet_of(m.neighbor(old[i], k)));
  if (old.size() > kMaxCavityTets) return false;

  // 3. Sides of the facet's plane: R's vertices are on it; every other vertex of the cavity
  // must be strictly above or below.
  const plc::PlcFacet& pf = plc_.facets[f];
  const double* p0 = plc_.point(pf.plane[0]);
  const double* p1 = plc_.point(pf.plane[1]);
  const double* p2 = plc_.point(pf.plane[2]);
  std::unordered_map<VertexId, int> side_cache;
  auto side = [&](VertexId v) {
    if (in_r(v)) return 0;
    auto it = side_cache.find(v);
    if (it != side_cache.end()) return it->second;
    const int s = sign(delaunay::positive_orient(p0, p1, p2, mesh_.point(v)));
    side_cache.emplace(v, s);
    return s;
  };
  // R's subfaces oriented towards the upper side (the side where positive_orient(p0, p1, p2, x)
  // > 0), decided in the facet's projection.
  const int axis = pf.drop_axis;
  auto projected_sign = [&](const double* a, const double* b, const double* c) {
    const plc::Point2 qa = plc::drop_axis(a, axis), qb = plc::drop_axis(b, axis),
                      qc = plc::drop_axis(c, axis);
    return sign(predicates::orient2d(qa.data(), qb.data(), qc.data()));
  };
  const int plane_turn = projected_sign(p0, p1, p2);
  if (plane_turn == 0) return false;
  std::vector<Triple> up;
  up.reserve(region.size());
  for (int id : region) {
    const VertexId* s = subfaces_[static_cast<std::size_t>(id)].v;
    const int turn = projected_sign(mesh_.point(s[0]), mesh_.point(s[1]), mesh_.point(s[2]));
    if (turn == 0) return false;
    up.push_back(turn == plane_turn ? Triple{s[0], s[1], s[2]} : Triple{s[0], s[2], s[1]});
  }

  // A triangle of R's vertices lies on R when its centroid (rounded: a choice, checked below)
  // lies in a subface of R, in the facet's projection.
  auto on_region = [&](const Triple& t) {
    if (!in_r(t[0]) || !in_r(t[1]) || !in_r(t[2])) return false;
    double centroid[3];
    for (int k = 0; k < 3; ++k)
      centroid[k] = (mesh_.point(t[0])[k] + mesh_.point(t[1])[k] + mesh_.point(t[2])[k]) / 3;
    const plc::Point2 q = plc::drop_axis(centroid, axis);
    for (const Triple& u : up) {
      const plc::Point2 a = plc::drop_axis(mesh_.point(u[0]), axis),
                        b = plc::drop_axis(mesh_.point(u[1]), axis),
                        c = plc::drop_axis(mesh_.point(u[2]), axis);
      const int s1 = sign(predicates::orient2d(a.data(), b.data(), q.data()));
      const int s2 = sign(predicates::orient2d(b.data(), c.data(), q.data()));
      const int s3 = sign(predicates::orient2d(c.data(), a.data(), q.data()));
      if ((s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0)) return true;
    }
    return false;
  };
  // The directed boundary edges of a set of upward triangles (interior edges cancel).
  auto outline = [](const std::vector<Triple>& tris) {
    std::vector<std::pair<VertexId, VertexId>> edges;
    for (const Triple& t : tris)
      for (std::size_t k = 0; k < 3; ++k) edges.emplace_back(t[k], t[(k + 1) % 3]);
    std::sort(edges.begin(), edges.end());
    std::vector<std::pair<VertexId, VertexId>> kept;
    for (const auto& e : edges)
      if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(e.second, e.first)))
        kept.push_back(e);
    return kept;
  };
  auto sorted_triples = [](std::vector<Triple> tris) {
    for (Triple& t : tris) std::sort(t.begin(), t.end());
    std::sort(tris.begin(), tris.end());
    return tris;
  };
  // `faces` (upward) triangulate R: each turns like the plane in the projection, none twice,
  // and together they have R's outline (so they cover R exactly once).
  const std::vector<std::pair<VertexId, VertexId>> region_outline = outline(up);
  auto triangulates_region = [&](const std::vector<Triple>& faces) {
    for (const Triple& t : faces)
      if (projected_sign(mesh_.point(t[0]), mesh_.point(t[1]), mesh_.point(t[2])) != plane_turn)
        return false;
    const std::vector<Triple> keys = sorted_triples(faces);
    if (std::adjacent_find(keys.begin(), keys.end()) != keys.end()) return false;
    return outline(faces) == region_outline;
  };
  // Adopts `faces` (upward, triangulating R) as R's subfaces when they differ from them.
  auto adopt = [&](const std::vector<Triple>& faces) {
    if (sorted_triples(faces) == sorted_triples(up)) return;
    std::vector<int>& list = facet_subfaces_[f];
    list.erase(std::remove_if(list.begin(), list.end(),
                              [&](int id) { return in_region.count(id) > 0; }),
               list.end());
    for (int id : region) subfaces_[static_cast<std::size_t>(id)].facet = -1;
    for (const Triple& t : faces) {
      list.push_back(static_cast<int>(subfaces_.size()));
      // Stored counterclockwise in the projection, as triangulate_2d gives them.
      subfaces_.push_back({{t[0], plane_turn > 0 ? t[1] : t[2], plane_turn > 0 ? t[2] : t[1]}, facet});
      subface_marked_.push_back(0);
      subface_seen_.push_back(-1);
    }
    ++stats_.region_retriangulated;
  };

  // Where no tet crosses R, the mesh covers R with faces of its own (a triangulation of
  // cocircular points other than the facet's): those faces, outside the cavity, upward.
  auto mesh_faces_on_region = [&]() {
    std::vector<Triple> faces, keys;
    for (VertexId v : region_vertices) {
      std::vector<TetId> around;
      mesh_.for_each_tet_around(v, [&](TetId t) { around.push_back(t); });
      for (TetId t : around) {
        if (in_old.count(t)) continue;
        const VertexId* c = m.vertices(t);
        for (int k = 0; k < 4; ++k) {
          Triple tri{c[kFaceCorners[k][0]], c[kFaceCorners[k][1]], c[kFaceCorners[k][2]]};
          if (tri[0] < 0 || tri[1] < 0 || tri[2] < 0) continue;
          if (in_old.count(tet_of(m.neighbor(t, k))) || !on_region(tri)) continue;
          Triple key = tri;
          std::sort(key.begin(), key.end());
          if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
          keys.push_back(key);
          if (projected_sign(mesh_.point(tri[0]), mesh_.point(tri[1]), mesh_.point(tri[2])) !=
              plane_turn)
            std::swap(tri[1], tri[2]);
          faces.push_back(tri);
        }
      }
    }
    return faces;
  };
  if (old.empty()) {
    const std::vector<Triple> faces = mesh_faces_on_region();
    if (faces.empty() || !triangulates_region(faces)) return false;
    adopt(faces);
    return true;
  }

  // 4. Fill both parts; enlarge a part by the tet behind a boundary face its fill lacks.

  std::vector<std::array<VertexId, 4>> fresh;
  std::vector<Triple> region_faces;
  for (int round = 0;; ++round) {
    if (round > kMaxEnlargements || old.size() > kMaxCavityTets) return false;
    std::vector<Triple> faces[2];      // [0] above, [1] below, from the cavity's tets
    std::vector<FaceHandle> behind[2];  // the handle of each such face on its cavity tet
    std::vector<VertexId> verts[2];
    for (TetId t : old) {
      const VertexId* c = m.vertices(t);
      for (int k = 0; k < 4; ++k) {
        const int s = side(c[k]);
        if (s == 0 && !in_r(c[k])) return false;
        if (s != 0) verts[s > 0 ? 0 : 1].push_back(c[k]);
        const FaceHandle h = face_handle(t, k);
        const bool inner = in_old.count(tet_of(m.neighbor(h))) > 0;
        if (inner) {
          if (mesh_.face_mark(h) != kNoSubface) return false;  // would be lost
          continue;
        }
        const Triple tri{c[kFaceCorners[k][0]], c[kFaceCorners[k][1]], c[kFaceCorners[k][2]]};
        int lo = 1, hi = -1;
        for (VertexId w : tri) {
          lo = std::min(lo, side(w));
          hi = std::max(hi, side(w));
        }
        int part = -1;
        if (lo >= 0 && hi > 0) part = 0;
        if (hi <= 0 && lo < 0) part = 1;
        if (part < 0) return false;
        faces[part].push_back(tri);
        behind[part].push_back(h);
      }
    }
    CavityFill fill[2];
    VertexId apex[2] = {-1, -1};
    for (int part = 0; part < 2; ++part) {
      verts[part].insert(verts[part].end(), region_vertices.begin(), region_vertices.end());
      std::sort(verts[part].begin(), verts[part].end());
      verts[part].erase(std::unique(verts[part].begin(), verts[part].end()), verts[part].end());
      if (verts[part].size() == region_vertices.size() + 1)
        for (VertexId v : verts[part])
          if (!in_r(v)) apex[part] = v;
    }
    // A part with a single vertex off R (most cavities) is a cone from it over R: filled
    // directly, over R's subfaces or over the other part's triangulation of R, and checked
    // the same way (positive tets whose outer faces are exactly the part's boundary).
    const bool outside_faces = apex[0] >= 0 || apex[1] >= 0 ? !mesh_faces_on_region().empty() : true;
    for (int part = 0; part < 2; ++part)
      if (apex[part] < 0 || outside_faces) fill[part] = fill_cavity(mesh_, verts[part], faces[part], on_region);
    for (int part = 0; part < 2; ++part) {
      if (apex[part] < 0 || outside_faces) continue;
      const int other = 1 - part;
      std::vector<Triple> base = up;
      if (apex[other] < 0) {
        if (!fill[other].ok) continue;
        base = fill[other].region_faces;
        if (other == 1)
          for (Triple& t : base) std::swap(t[1], t[2]);
      }
      fill[part] = cone_fill(apex[part], base, part == 1, faces[part]);
      if (!fill[part].ok) fill[part] = fill_cavity(mesh_, verts[part], faces[part], on_region);
    }
    if (fill[0].ok && fill[1].ok) {
      // Both fills must meet on one triangulation of R.
      std::vector<Triple> below = fill[1].region_faces;
      for (Triple& t : below) std::swap(t[1], t[2]);
      if (sorted_triples(below) != sorted_triples(fill[0].region_faces)) return false;
      for (const Triple& t : mesh_faces_on_region()) fill[0].region_faces.push_back(t);
      if (!triangulates_region(fill[0].region_faces)) return false;
      region_faces = std::move(fill[0].region_faces);
      fresh = std::move(fill[0].tets);
      fresh.insert(fresh.end(), fill[1].tets.begin(), fill[1].tets.end());
      break;
    }
    if (fill[0].missing.empty() && fill[1].missing.empty()) return false;
    for (int part = 0; part < 2; ++part) {
      for (int i : fill[part].missing) {
        const FaceHandle h = behind[part][static_cast<std::size_t>(i)];
        const TetId n = tet_of(m.neighbor(h));
        if (mesh_.face_mark(h) != kNoSubface || m.is_ghost(n)) return false;
        if (in_old.count(n)) continue;
        for (int k = 0; k < 4; ++k) {
          const int s = side(m.vertices(n)[k]);
          if (part == 0 ? s < 0 : s > 0) return false;
        }
        old.push_back(n);
        in_old.insert(n);
      }
    }
  }

  // 5. Nothing the old tets held may be lost: vertices, subsegments, marked faces (checked
  // above for the cavity's inner faces; its boundary faces are kept by replace_tets).
  std::unordered_set<VertexId> new_vertices;
  std::unordered_set<std::uint64_t> new_edges;
  for (const auto& t : fresh)
    for (int i = 0; i < 4; ++i) {
      new_vertices.insert(t[static_cast<std::size_t>(i)]);
      for (int j = i + 1; j < 4; ++j)
        new_edges.insert(edge_key(t[static_cast<std::size_t>(i)], t[static_cast<std::size_t>(j)]));
    }
  for (TetId t : old) {
    const VertexId* c = m.vertices(t);
    for (int i = 0; i < 4; ++i) {
      if (!new_vertices.count(c[i])) return false;
      for (int j = i + 1; j < 4; ++j) {
        const std::uint64_t key = edge_key(c[i], c[j]);
        if (subsegments.count(key) && !new_edges.count(key)) return false;
      }
    }
  }
  mesh_.replace_tets(old, fresh);
  adopt(region_faces);
  ++stats_.cavities;
  stats_.cavity_tets += fresh.size();
  return true;
}

}  // namespace tetmesh::cdt
