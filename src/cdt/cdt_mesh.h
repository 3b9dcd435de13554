// CdtMesh — the tetrahedralization a -p run works on: the Delaunay core's TetMesh (layout,
// orientation, face numbering and ghost vertex as tet_mesh.h says) plus what constraints need.
//
// Points. Input vertices come first (ids 0..n-1, never moved); Steiner points are appended,
// each with its kind and owner (the PLC segment or facet it was put on; for a point added by
// -i, its index in the -i list). Coordinates are
// doubles: a Steiner point is the rounding of a point on its segment or facet, so it may sit
// a few ulps off it. Every predicate is then evaluated exactly on those doubles, so the mesh is
// always a valid tetrahedralization of the points it holds.
//
// Constraint marks. face_mark(h) is the id of the subface (a triangle of a PLC facet) that the
// face with handle h is, or kNoSubface. A marked face is recorded on both of its tets, and
// insertion never lets a cavity cross one (insert_vertex). Recovery (recovery.h) marks the
// subfaces once they are all present; insertions after that (-i) keep them.
//
// Vertex -> tet. Every vertex in the mesh has tet_of_vertex(v), a live tet having it as a
// corner, kept up to date by insert_vertex; the star queries (find_edge, find_face) start there.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "delaunay/tet_mesh.h"
#include "report/progress.h"

namespace tetmesh::cdt {

using delaunay::FaceHandle;
using delaunay::TetId;
using delaunay::VertexId;

// Removed: a boundary Steiner point that -Y took out again (in no tet; never output).
enum class PointKind : std::uint8_t { Input, OnSegment, OnFacet, InVolume, Removed };

constexpr int kNoSubface = -1;

// A key for the unordered edge a-b (the ghost vertex, -1, included).
inline std::uint64_t edge_key(VertexId a, VertexId b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a + 1)) << 32) |
         static_cast<std::uint32_t>(b + 1);
}

enum class InsertStatus {
  Inserted,
  Duplicate,     // the point coincides with a vertex; nothing changed
  NotVisible,    // no valid cavity: the point lies on a constraint face or rounding inverted it
  LosesVertex,   // the cavity would swallow a vertex; nothing changed
};

class CdtMesh {
 public:
  // The Delaunay tetrahedralization of `points` (3 doubles each, distinct, not all coplanar).
  // `progress` (may be null) is told the points inserted and may cancel the build.
  explicit CdtMesh(std::vector<double> points, report::Progress* progress = nullptr);

  delaunay::TetMesh& tets() { return *mesh_; }
  const delaunay::TetMesh& tets() const { return *mesh_; }
  const double* point(VertexId v) const { return points_.data() + 3 * static_cast<std::size_t>(v); }
  std::size_t num_points() const { return points_.size() / 3; }
  std::size_t num_input_points() const { return num_input_; }
  const std::vector<double>& points() const { return points_; }
  PointKind kind(VertexId v) const { return kind_[static_cast<std::size_t>(v)]; }
  int owner(VertexId v) const { return owner_[static_cast<std::size_t>(v)]; }

  // Appends a Steiner point (not yet in the tetrahedralization: call insert_vertex). May move
  // the point array: pointers from point() do not survive it.
  VertexId add_point(const double xyz[3], PointKind kind, int owner);
  // Forgets the last point added when its insertion failed.
  void drop_last_point();
  // Marks Steiner point v Removed once no tet has it as a corner (replace_tets took its star).
  void forget_vertex(VertexId v);

  // Bowyer-Watson insertion of vertex v that never crosses a marked face (the constrained
  // cavity: tets whose circumsphere holds v, reached from the tet containing v through
  // unmarked faces). Tets whose boundary face v cannot see are left out of the cavity, so the
  // new tets are always positive on v's rounded coordinates. Changes nothing unless Inserted.
  InsertStatus insert_vertex(VertexId v, TetId hint = -1);

  // Replaces the tets `old` (a connected set) by tets with the corners `fresh`, which must fill
  // the same region (a flip): faces on the region's boundary keep their neighbours and marks.
  // The caller has checked that every fresh tet is positive. Returns the new tet ids.
  std::vector<TetId> replace_tets(const std::vector<TetId>& old,
                                  const std::vector<std::array<VertexId, 4>>& fresh);

  int face_mark(FaceHandle h) const { return mark_[static_cast<std::size_t>(h)]; }
  // Marks (or with kNoSubface unmarks) the face h on both of its tets.
  void set_face_mark(FaceHandle h, int subface);

  // Insertions and flips so far, and the last one whose changed tets had v as a corner. A mesh
  // edge or face can only have disappeared since epoch E if all its vertices were touched
  // after E: recovery uses that to skip re-checking what nothing has come near.
  std::int64_t epoch() const { return epoch_; }
  std::int64_t touched(VertexId v) const { return touched_[static_cast<std::size_t>(v)]; }

  TetId tet_of_vertex(VertexId v) const { return vertex_tet_[static_cast<std::size_t>(v)]; }
  // True when u-v is an edge of the mesh.
  bool find_edge(VertexId u, VertexId v) const;
  // Handle of the face (a, b, c) on one of its two tets, or delaunay::kNoFace.
  FaceHandle find_face(VertexId a, VertexId b, VertexId c) const;
  // The tets having both u and v as corners (ghost tets included).
  std::vector<TetId> star_of_edge(VertexId u, VertexId v) const;
  // Calls visit(t) for every tet (ghost tets included) that has v as a corner.
  template <class Visit>
  void for_each_tet_around(VertexId v, Visit visit) const;

  // A live real tet (a start for walks).
  TetId some_real_tet() const;
  std::size_t insertions_shrunk() const { return shrunk_; }

 private:
  bool in_conflict(TetId t, const double* p) const;
  void grow_marks();
  std::vector<TetId> star(VertexId v) const;  // the tets around v
  // Visits the tets around v until visit(t) returns true; returns whether one did. Not
  // reentrant: visit must not ask the mesh for another star.
  template <class Visit>
  bool search_star(VertexId v, Visit visit) const;
  mutable std::vector<TetId> star_buffer_;

  std::vector<double> points_;
  std::size_t num_input_ = 0;
  std::vector<PointKind> kind_;
  std::vector<int> owner_;
  std::unique_ptr<delaunay::TetMesh> mesh_;
  std::vector<int> mark_;  // per face handle
  std::vector<TetId> vertex_tet_;
  // Visit stamps per tet slot for the star and cavity searches.
  mutable std::vector<std::uint32_t> stamp_;
  mutable std::uint32_t stamp_now_ = 0;
  std::uint32_t rng_ = 2463534242u;
  TetId last_ = -1;
  std::size_t shrunk_ = 0;
  std::int64_t epoch_ = 0;
  std::vector<std::int64_t> touched_;
  void touch_corners(TetId t);
  std::uint32_t next_stamp() const;
  // Visit stamps per vertex (insert_vertex's lost-vertex check).
  std::vector<std::uint32_t> vertex_stamp_;
  std::uint32_t vertex_stamp_now_ = 0;
  std::uint32_t next_vertex_stamp();

  // insert_vertex's working lists, kept between calls so that an insertion allocates nothing.
  struct BoundaryFace {
    TetId tet;  // cavity tet
    int face;   // its face on the cavity boundary
  };
  struct NewTet {
    VertexId corners[4];
    FaceHandle outside;
    int face;
    int mark;
  };
  struct InsertScratch {
    std::vector<TetId> cavity, regrown, ids;
    std::vector<BoundaryFace> boundary;
    std::vector<std::uint64_t> edges;
    std::vector<NewTet> fresh;
    std::vector<std::pair<std::uint64_t, FaceHandle>> waiting;
  };
  InsertScratch scratch_;
};

template <class Visit>
void CdtMesh::for_each_tet_around(VertexId v, Visit visit) const {
  for (TetId t : star(v)) visit(t);
}

template <class Visit>
bool CdtMesh::search_star(VertexId v, Visit visit) const {
  const TetId first = vertex_tet_[static_cast<std::size_t>(v)];
  if (first < 0) return false;
  const std::uint32_t s = next_stamp();
  std::vector<TetId>& todo = star_buffer_;
  todo.clear();
  todo.push_back(first);
  stamp_[static_cast<std::size_t>(first)] = s;
  for (std::size_t i = 0; i < todo.size(); ++i) {
    const TetId t = todo[i];
    if (visit(t)) return true;
    const VertexId* c = mesh_->vertices(t);
    for (int f = 0; f < 4; ++f) {
      if (c[f] == v) continue;  // the face opposite v does not contain v
      const TetId n = delaunay::tet_of(mesh_->neighbor(t, f));
      if (stamp_[static_cast<std::size_t>(n)] == s) continue;
      stamp_[static_cast<std::size_t>(n)] = s;
      todo.push_back(n);
    }
  }
  return false;
}

}  // namespace tetmesh::cdt
