#include "delaunay/locate.h"

namespace tetmesh::delaunay {
namespace {

// `enter(t, f)` decides whether the walk may step into tet t through its face f (f = -1 for
// the start); when it may not, the walk returns -1.
template <class MayEnter>
TetId walk(const TetMesh& mesh, const double* p, TetId start, std::uint32_t& rng,
           const MayEnter& enter) {
  if (!enter(start, -1)) return -1;
  TetId t = start;
  int entered = -1;  // face of t we came through: p is known to be on its inner side
  for (;;) {
    const VertexId* v = mesh.vertices(t);
    const double* q[4] = {mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3])};
    // xorshift32 (Marsaglia 2003): two bits pick the first face to test.
    rng ^= rng << 13;
    rng ^= rng >> 17;
    rng ^= rng << 5;
    const int first = static_cast<int>(rng >> 30);
    int exit_face = -1;
    for (int k = 0; k < 4; ++k) {
      const int f = (first + k) & 3;
      if (f == entered) continue;
      const double* saved = q[f];
      q[f] = p;
      const bool beyond = positive_orient(q[0], q[1], q[2], q[3]) < 0;
      q[f] = saved;
      if (beyond) {
        exit_face = f;
        break;
      }
    }
    if (exit_face < 0) return t;
    const FaceHandle h = mesh.neighbor(t, exit_face);
    t = tet_of(h);
    if (!enter(t, face_of(h))) return -1;
    if (mesh.is_ghost(t)) return t;
    entered = face_of(h);
  }
}

}  // namespace

TetId locate(const TetMesh& mesh, const double* p, TetId start, std::uint32_t& rng) {
  return walk(mesh, p, start, rng, [](TetId, int) { return true; });
}

TetId locate_owned(const TetMesh& mesh, const double* p, TetId start, std::uint32_t& rng,
                   const std::uint8_t* part, std::uint8_t mask, std::uint8_t me) {
  // The ghost vertex belongs to both parts (insert.h), so the walk may end in a ghost tet of
  // the part; the start must be a real tet of the part.
  auto mine = [&](VertexId v) { return v == kGhost || (part[v] & mask) == me; };
  return walk(mesh, p, start, rng, [&](TetId t, int through) {
    const VertexId* v = mesh.vertices(t);
    // Entered from a tet of the part: the face's corners are the part's, only the far one
    // needs a look.
    if (through >= 0) return mine(v[through]);
    return v[0] >= 0 && v[1] >= 0 && v[2] >= 0 && v[3] >= 0 && mine(v[0]) && mine(v[1]) &&
           mine(v[2]) && mine(v[3]);
  });
}

}  // namespace tetmesh::delaunay
