#include "cdt/cavity_fill.h"

#include <algorithm>
#include <optional>
#include <utility>

#include "delaunay/build_delaunay.h"
#include "tetmesh/error.h"

namespace tetmesh::cdt {
namespace {

using Triple = std::array<VertexId, 3>;
using delaunay::kFaceCorners;

// The oriented triangle rotated so that its smallest id comes first: two listings of one
// triangle get the same key exactly when they have the same orientation.
Triple rotated(Triple t) {
  const int m = t[0] < t[1] ? (t[0] < t[2] ? 0 : 2) : (t[1] < t[2] ? 1 : 2);
  return {t[static_cast<std::size_t>(m)], t[static_cast<std::size_t>((m + 1) % 3)],
          t[static_cast<std::size_t>((m + 2) % 3)]};
}

Triple sorted(Triple t) {
  std::sort(t.begin(), t.end());
  return t;
}

}  // namespace

CavityFill fill_cavity(const CdtMesh& mesh, const std::vector<VertexId>& vertices,
                       const std::vector<std::array<VertexId, 3>>& boundary,
                       const std::function<bool(const std::array<VertexId, 3>&)>& on_region,
                       delaunay::DelaunayBuilder* builder) {
  CavityFill out;
  if (vertices.size() < 4 || boundary.empty()) return out;
  std::vector<double> xyz;
  xyz.reserve(3 * vertices.size());
  for (VertexId v : vertices) xyz.insert(xyz.end(), mesh.point(v), mesh.point(v) + 3);
  // Local ids: positions in `vertices`, which is sorted for the lookups below.
  std::vector<std::pair<VertexId, int>> local;
  local.reserve(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) local.emplace_back(vertices[i], static_cast<int>(i));
  std::sort(local.begin(), local.end());
  auto local_of = [&](VertexId v) {
    const auto it = std::lower_bound(local.begin(), local.end(), std::make_pair(v, -1));
    return it != local.end() && it->first == v ? it->second : -1;
  };
  // The boundary in local ids, by sorted corners (to find) and by orientation (to side).
  struct Face {
    Triple key, oriented;
    int index;
  };
  std::vector<Face> faces;
  faces.reserve(boundary.size());
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    Triple t;
    for (int k = 0; k < 3; ++k) {
      t[static_cast<std::size_t>(k)] = local_of(boundary[i][static_cast<std::size_t>(k)]);
      if (t[static_cast<std::size_t>(k)] < 0) return out;  // a corner not among the vertices
    }
    faces.push_back({sorted(t), rotated(t), static_cast<int>(i)});
  }
  auto by_key = [](const Face& a, const Face& b) { return a.key < b.key; };
  std::sort(faces.begin(), faces.end(), by_key);
  for (std::size_t i = 0; i + 1 < faces.size(); ++i)
    if (faces[i].key == faces[i + 1].key) return out;  // a triangle twice: not a closed surface
  auto find = [&](const Triple& key) -> const Face* {
    const Face probe{key, key, 0};
    const auto it = std::lower_bound(faces.begin(), faces.end(), probe, by_key);
    return it != faces.end() && it->key == key ? &*it : nullptr;
  };

  std::optional<delaunay::DelaunayBuilder> own_builder;
  if (!builder) builder = &own_builder.emplace();
  const delaunay::TetMesh* built = nullptr;
  try {
    built = &builder->build(xyz.data(), vertices.size());
  } catch (const Error&) {
    return out;  // flat vertex set: no cavity to fill
  }
  const delaunay::TetMesh& m = *built;

  // The tet on the inner side of each boundary triangle.
  std::vector<TetId> inner(faces.size(), -1);
  auto face_triple = [&](TetId t, int f) {
    const VertexId* c = m.vertices(t);
    return Triple{c[kFaceCorners[f][0]], c[kFaceCorners[f][1]], c[kFaceCorners[f][2]]};
  };
  for (std::size_t s = 0; s < m.num_slots(); ++s) {
    const TetId t = static_cast<TetId>(s);
    if (m.is_dead(t) || m.is_ghost(t)) continue;
    for (int f = 0; f < 4; ++f) {
      const Triple tri = face_triple(t, f);
      const Face* face = find(sorted(tri));
      if (face && face->oriented == rotated(tri))
        inner[static_cast<std::size_t>(face - faces.data())] = t;
    }
  }
  for (std::size_t i = 0; i < faces.size(); ++i)
    if (inner[i] < 0) out.missing.push_back(faces[i].index);
  if (!out.missing.empty() || faces.empty()) {
    std::sort(out.missing.begin(), out.missing.end());
    return out;
  }

  // Flood from the inner sides, never across the boundary.
  std::vector<char> in(m.num_slots(), 0);
  std::vector<TetId> todo;
  for (TetId t : inner)
    if (!in[static_cast<std::size_t>(t)]) {
      in[static_cast<std::size_t>(t)] = 1;
      todo.push_back(t);
    }
  auto global = [&](const Triple& t) {
    return Triple{vertices[static_cast<std::size_t>(t[0])], vertices[static_cast<std::size_t>(t[1])],
                  vertices[static_cast<std::size_t>(t[2])]};
  };
  for (std::size_t i = 0; i < todo.size(); ++i) {
    const TetId t = todo[i];
    for (int f = 0; f < 4; ++f) {
      const Triple tri = face_triple(t, f);
      if (const Face* face = find(sorted(tri))) {
        if (face->oriented != rotated(tri)) return out;  // inside on the outer side of the boundary
        continue;
      }
      if (on_region(global(tri))) {
        out.region_faces.push_back(global(tri));
        continue;
      }
      const TetId n = delaunay::tet_of(m.neighbor(t, f));
      if (m.is_ghost(n)) return out;  // leaks to the hull: the boundary is not closed
      if (in[static_cast<std::size_t>(n)]) continue;
      in[static_cast<std::size_t>(n)] = 1;
      todo.push_back(n);
    }
  }
  out.tets.reserve(todo.size());
  for (TetId t : todo) {
    const VertexId* c = m.vertices(t);
    out.tets.push_back({vertices[static_cast<std::size_t>(c[0])], vertices[static_cast<std::size_t>(c[1])],
                        vertices[static_cast<std::size_t>(c[2])], vertices[static_cast<std::size_t>(c[3])]});
  }
  out.ok = true;
  return out;
}

CavityFill cone_fill(const CdtMesh& mesh, VertexId apex, const std::vector<Triple>& base_up,
                     bool below, const std::vector<Triple>& boundary) {
  CavityFill out;
  std::vector<Triple> sides;
  for (const Triple& u : base_up) {
    const Triple b = below ? Triple{u[0], u[2], u[1]} : u;  // oriented into the cavity
    if (delaunay::positive_orient(mesh.point(b[0]), mesh.point(b[1]), mesh.point(b[2]),
                                  mesh.point(apex)) <= 0)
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

}  // namespace tetmesh::cdt
