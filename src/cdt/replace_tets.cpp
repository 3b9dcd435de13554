// CdtMesh::replace_tets: the one primitive behind every flip.
#include <algorithm>
#include <map>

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
  struct Outer {
    FaceHandle outside;
    int mark;
  };
  std::map<Triple, Outer> outer;
  for (TetId t : old) {
    for (int f = 0; f < 4; ++f) {
      const FaceHandle h = delaunay::face_handle(t, f);
      const TetId n = delaunay::tet_of(m.neighbor(h));
      if (std::find(old.begin(), old.end(), n) != old.end()) continue;
      outer[face_key(m.vertices(t), f)] = {m.neighbor(h), mark_[static_cast<std::size_t>(h)]};
    }
  }
  ++epoch_;
  for (TetId t : old) touch_corners(t);
  for (TetId t : old) m.kill_tet(t);
  std::vector<TetId> ids(fresh.size());
  for (auto& id : ids) id = m.new_tet();
  grow_marks();
  std::map<Triple, FaceHandle> inner;
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    VertexId* c = m.vertices(ids[i]);
    std::copy(fresh[i].begin(), fresh[i].end(), c);
    for (int f = 0; f < 4; ++f) {
      const FaceHandle h = delaunay::face_handle(ids[i], f);
      const Triple key = face_key(c, f);
      auto o = outer.find(key);
      if (o != outer.end()) {
        m.link(h, o->second.outside);
        mark_[static_cast<std::size_t>(h)] = o->second.mark;
        outer.erase(o);
        continue;
      }
      mark_[static_cast<std::size_t>(h)] = kNoSubface;
      auto in = inner.find(key);
      if (in == inner.end()) {
        inner.emplace(key, h);
      } else {
        m.link(h, in->second);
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
