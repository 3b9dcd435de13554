// CdtMesh::replace_tets: the one primitive behind every flip.
#include <algorithm>
#include <utility>

#include "cdt/cdt_mesh.h"
#include "tetmesh/error.h"

namespace tetmesh::cdt {
namespace {

using Triple = std::array<VertexId, 3>;

Triple face_key(const VertexId* corners, int f) {
  Triple t{corners[delaunay::kFaceCorners[f][0]], corners[delaunay::kFaceCorners[f][1]],
           corners[delaunay::kFaceCorners[f][2]]};
  std::sort(t.begin(), t.end());
  return t;
}

}  // namespace

std::vector<TetId> CdtMesh::replace_tets(const std::vector<TetId>& old,
                                         const std::vector<std::array<VertexId, 4>>& fresh) {
  delaunay::TetMesh& m = *mesh_;
  // A flip touches a handful of tets: faces are matched by linear search in short lists.
  struct Outer {
    Triple key;
    FaceHandle outside;
    int mark;
  };
  std::vector<Outer> outer;
  outer.reserve(4 * old.size());
  auto find_key = [](auto& list, const Triple& key) {
    return std::find_if(list.begin(), list.end(), [&](const auto& e) { return e.key == key; });
  };
  for (TetId t : old) {
    for (int f = 0; f < 4; ++f) {
      const FaceHandle h = delaunay::face_handle(t, f);
      const TetId n = delaunay::tet_of(m.neighbor(h));
      if (std::find(old.begin(), old.end(), n) != old.end()) continue;
      const Outer o{face_key(m.vertices(t), f), m.neighbor(h), mark_[static_cast<std::size_t>(h)]};
      auto it = find_key(outer, o.key);
      if (it == outer.end())
        outer.push_back(o);
      else
        *it = o;
    }
  }
  ++epoch_;
  for (TetId t : old) touch_corners(t);
  for (TetId t : old) m.kill_tet(t);
  std::vector<TetId> ids(fresh.size());
  for (auto& id : ids) id = m.new_tet();
  grow_marks();
  struct Inner {
    Triple key;
    FaceHandle face;
  };
  std::vector<Inner> inner;
  inner.reserve(4 * fresh.size());
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    VertexId* c = m.vertices(ids[i]);
    std::copy(fresh[i].begin(), fresh[i].end(), c);
    for (int f = 0; f < 4; ++f) {
      const FaceHandle h = delaunay::face_handle(ids[i], f);
      const Triple key = face_key(c, f);
      auto o = find_key(outer, key);
      if (o != outer.end()) {
        m.link(h, o->outside);
        mark_[static_cast<std::size_t>(h)] = o->mark;
        outer.erase(o);
        continue;
      }
      mark_[static_cast<std::size_t>(h)] = kNoSubface;
      auto in = find_key(inner, key);
      if (in == inner.end()) {
        inner.push_back({key, h});
      } else {
        m.link(h, in->face);
        inner.erase(in);
      }
    }
  }
  if (!outer.empty() || !inner.empty())
    throw Error(ErrorKind::Internal, "CDT flip: the new tets do not fill the old ones' region");
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    for (VertexId w : fresh[i])
      if (w >= 0) vertex_tet_[static_cast<std::size_t>(w)] = ids[i];
    if (!m.is_ghost(ids[i])) last_ = ids[i];
  }
  return ids;
}

}  // namespace tetmesh::cdt
