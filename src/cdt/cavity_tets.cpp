#include "cdt/cavity_tets.h"

#include <algorithm>

#include "predicates/predicates.h"

namespace tetmesh::cdt {
namespace {

using delaunay::face_handle;
using delaunay::kFaceCorners;
using delaunay::tet_of;

int sign(double x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); }

// The exact sign of orient3d: the inline filter first, the adaptive predicate when it cannot tell.
int orient_sign(const double* a, const double* b, const double* c, const double* d) {
  const int s = delaunay::fast::orient3d_sign(a, b, c, d);
  return s != 0 ? s : sign(predicates::orient3d(a, b, c, d));
}

// Which tets cross R. Bounding boxes of R's subfaces first: an edge whose box misses a
// subface's box cannot cross it (double comparisons, exact).
class CrossingTest {
 public:
  CrossingTest(const CdtMesh& mesh, const MissingRegion& region) : mesh_(mesh), region_(region) {
    boxes_.reserve(region.corners().size());
    for (const Triple& s : region.corners()) {
      std::array<double, 6> b{};
      for (int k = 0; k < 3; ++k) {
        b[static_cast<std::size_t>(k)] = std::min({point(s[0])[k], point(s[1])[k], point(s[2])[k]});
        b[static_cast<std::size_t>(k + 3)] = std::max({point(s[0])[k], point(s[1])[k], point(s[2])[k]});
      }
      boxes_.push_back(b);
    }
  }

  bool operator()(TetId t) const {
    const VertexId* c = mesh_.tets().vertices(t);
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (c[i] >= 0 && c[j] >= 0 && edge_crosses(c[i], c[j])) return true;
    return false;
  }

 private:
  const double* point(VertexId v) const { return mesh_.point(v); }

  bool edge_crosses(VertexId p, VertexId q) const {
    const double* pp = point(p);
    const double* pq = point(q);
    const std::vector<Triple>& subfaces = region_.corners();
    for (std::size_t r = 0; r < subfaces.size(); ++r) {
      const std::array<double, 6>& b = boxes_[r];
      bool apart = false;
      for (int k = 0; k < 3 && !apart; ++k)
        apart = std::max(pp[k], pq[k]) < b[static_cast<std::size_t>(k)] ||
                std::min(pp[k], pq[k]) > b[static_cast<std::size_t>(k + 3)];
      if (apart) continue;
      const Triple& s = subfaces[r];
      if (p == s[0] || p == s[1] || p == s[2] || q == s[0] || q == s[1] || q == s[2]) continue;
      const double *a = point(s[0]), *e = point(s[1]), *d = point(s[2]);
      const int op = orient_sign(a, e, d, pp);
      const int oq = orient_sign(a, e, d, pq);
      if (op == 0 || oq == 0 || op == oq) continue;
      // p-q passes through the plane; it crosses the closed triangle when it turns the same
      // way (or not at all) around each of its edges.
      const int e1 = orient_sign(pp, pq, a, e);
      const int e2 = orient_sign(pp, pq, e, d);
      const int e3 = orient_sign(pp, pq, d, a);
      if ((e1 >= 0 && e2 >= 0 && e3 >= 0) || (e1 <= 0 && e2 <= 0 && e3 <= 0)) return true;
    }
    return false;
  }

  const CdtMesh& mesh_;
  const MissingRegion& region_;
  std::vector<std::array<double, 6>> boxes_;
};

}  // namespace

std::optional<Cavity> collect_cavity(const CdtMesh& mesh, const MissingRegion& region,
                                     std::size_t max_tets) {
  const delaunay::TetMesh& m = mesh.tets();
  const CrossingTest crosses(mesh, region);
  Cavity cavity;
  std::unordered_set<TetId> looked;
  auto consider = [&](TetId t) {
    if (m.is_ghost(t) || !looked.insert(t).second) return;
    if (crosses(t)) cavity.add(t);
  };
  // A crossing tet has a vertex of R or is joined to one that does through crossing tets.
  for (VertexId v : region.vertices()) {
    std::vector<TetId> around;
    mesh.for_each_tet_around(v, [&](TetId t) { around.push_back(t); });
    for (TetId t : around) consider(t);
  }
  for (std::size_t i = 0; i < cavity.tets.size() && cavity.tets.size() <= max_tets; ++i)
    for (int k = 0; k < 4; ++k) consider(tet_of(m.neighbor(cavity.tets[i], k)));
  if (cavity.tets.size() > max_tets) return std::nullopt;
  return cavity;
}

std::vector<Triple> mesh_faces_on_region(const CdtMesh& mesh, const MissingRegion& region,
                                         const Cavity& cavity) {
  const delaunay::TetMesh& m = mesh.tets();
  std::vector<Triple> faces, keys;
  for (VertexId v : region.vertices()) {
    std::vector<TetId> around;
    mesh.for_each_tet_around(v, [&](TetId t) { around.push_back(t); });
    for (TetId t : around) {
      if (cavity.contains(t)) continue;
      const VertexId* c = m.vertices(t);
      for (int k = 0; k < 4; ++k) {
        const Triple tri{c[kFaceCorners[k][0]], c[kFaceCorners[k][1]], c[kFaceCorners[k][2]]};
        if (tri[0] < 0 || tri[1] < 0 || tri[2] < 0) continue;
        if (cavity.contains(tet_of(m.neighbor(t, k))) || !region.covers(tri)) continue;
        Triple key = tri;
        std::sort(key.begin(), key.end());
        if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
        keys.push_back(key);
        faces.push_back(region.upward(tri));
      }
    }
  }
  return faces;
}

std::optional<CavityParts> split_cavity(const CdtMesh& mesh, const Cavity& cavity,
                                        const MissingRegion& region) {
  const delaunay::TetMesh& m = mesh.tets();
  CavityParts parts;
  for (TetId t : cavity.tets) {
    const VertexId* c = m.vertices(t);
    for (int k = 0; k < 4; ++k) {
      const int s = region.side(c[k]);
      if (s == 0 && !region.has_vertex(c[k])) return std::nullopt;
      if (s != 0) parts.vertices[s > 0 ? 0 : 1].push_back(c[k]);
      const FaceHandle h = face_handle(t, k);
      if (cavity.contains(tet_of(m.neighbor(h)))) {
        if (mesh.face_mark(h) != kNoSubface) return std::nullopt;  // would be lost
        continue;
      }
      const Triple tri{c[kFaceCorners[k][0]], c[kFaceCorners[k][1]], c[kFaceCorners[k][2]]};
      int lo = 1, hi = -1;
      for (VertexId w : tri) {
        lo = std::min(lo, region.side(w));
        hi = std::max(hi, region.side(w));
      }
      int part = -1;
      if (lo >= 0 && hi > 0) part = 0;
      if (hi <= 0 && lo < 0) part = 1;
      if (part < 0) return std::nullopt;
      parts.boundary[part].push_back(tri);
      parts.behind[part].push_back(h);
    }
  }
  const std::vector<VertexId>& on_region = region.vertices();
  for (int part = 0; part < 2; ++part) {
    std::vector<VertexId>& verts = parts.vertices[part];
    verts.insert(verts.end(), on_region.begin(), on_region.end());
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    if (verts.size() == on_region.size() + 1)
      for (VertexId v : verts)
        if (!region.has_vertex(v)) parts.apex[part] = v;
  }
  return parts;
}

bool enlarge_cavity(const CdtMesh& mesh, const CavityParts& parts, const CavityFill fill[2],
                    const MissingRegion& region, Cavity& cavity) {
  const delaunay::TetMesh& m = mesh.tets();
  if (fill[0].missing.empty() && fill[1].missing.empty()) return false;
  for (int part = 0; part < 2; ++part) {
    for (int i : fill[part].missing) {
      const FaceHandle h = parts.behind[part][static_cast<std::size_t>(i)];
      const TetId n = tet_of(m.neighbor(h));
      if (mesh.face_mark(h) != kNoSubface || m.is_ghost(n)) return false;
      if (cavity.contains(n)) continue;
      // The tet must lie wholly on the part's side: the parts stay apart.
      for (int k = 0; k < 4; ++k) {
        const int s = region.side(m.vertices(n)[k]);
        if (part == 0 ? s < 0 : s > 0) return false;
      }
      cavity.add(n);
    }
  }
  return true;
}

bool keeps_everything(const CdtMesh& mesh, const Cavity& cavity,
                      const std::vector<std::array<VertexId, 4>>& fresh,
                      const std::unordered_set<std::uint64_t>& subsegments) {
  std::unordered_set<VertexId> new_vertices;
  std::unordered_set<std::uint64_t> new_edges;
  for (const auto& t : fresh)
    for (std::size_t i = 0; i < 4; ++i) {
      new_vertices.insert(t[i]);
      for (std::size_t j = i + 1; j < 4; ++j) new_edges.insert(edge_key(t[i], t[j]));
    }
  for (TetId t : cavity.tets) {
    const VertexId* c = mesh.tets().vertices(t);
    for (int i = 0; i < 4; ++i) {
      if (!new_vertices.count(c[i])) return false;
      for (int j = i + 1; j < 4; ++j) {
        const std::uint64_t key = edge_key(c[i], c[j]);
        if (subsegments.count(key) && !new_edges.count(key)) return false;
      }
    }
  }
  return true;
}

}  // namespace tetmesh::cdt
