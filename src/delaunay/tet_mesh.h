// TetMesh — the compact tetrahedron store of the Delaunay core.
//
// Layout. Tet t is one 32-byte record (half a cache line, so a tet never straddles two): its
// 4 corner vertex ids, then its 4 face handles. A face handle is `tet * 4 + face`; face f of a
// tet is the triangle opposite its corner f, so the handle stored for face f names the tet
// across it AND which of that tet's faces it is. Adjacency is mutual: neighbor(neighbor(h))
// == h for every live handle h. The inserter adds a 4-byte stamp, well under the 48-byte
// budget. (Corners and neighbours in one record: the walk and the cavity search read both.)
//
// Orientation. A tet (v0,v1,v2,v3) is positive when v3 lies on the side of triangle v0 v1 v2
// that its normal (v1-v0)x(v2-v0) points to, i.e. its signed volume is > 0. This is how Debian's
// tetgen writes .ele files, and the output is copied from this store without reordering. With
// Shewchuk's sign convention (predicates.h) it means orient3d(v0,v1,v2,v3) < 0, so the helper
// positive_orient() below negates it. Every live tet is positive.
//
// Face numbering. kFaceCorners[f] lists face f's corners ordered so that (face, v_f) is a
// positive tet: seen from v_f (inside) the face is counterclockwise, its normal points inward.
// A hull face written from its tet therefore has an inward normal, as in tetgen's .face.
//
// Ghost vertex. The outside of the convex hull is tiled by ghost tets: each hull triangle
// (a,b,c) is glued to a tet whose fourth corner is the ghost vertex kGhost, a formal point
// beyond every hull face. Ghost tets obey the same orientation and adjacency rules (the ghost
// may sit in any corner), so every face has exactly two tets and inserting a point outside the
// hull is the same cavity operation as inside: a ghost tet conflicts with p when p lies strictly
// beyond its hull face (or on that face's plane and inside the circumsphere of the real tet
// behind it). The ghost has no coordinates: never ask point(kGhost).
//
// Deleted tets keep their slot, marked by kDeadVertex in corner 0, and their ids go on a free
// list that new_tet() reuses first, so refinement can insert without the store growing.
//
// Concurrency. Two inserters may run at once when each touches only its own tets (see
// parallel_insert.h). Each then takes fresh slots through its own SlotCursor, from its own
// chunks (a fixed, interleaved sequence of chunk numbers, so the slots a thread uses do not
// depend on the other's timing), and keeps its own free list. A chunk may then have an unused
// tail: fill_ counts the slots handed out in each chunk, and slots past it count as dead
// without their (untouched) memory being read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "delaunay/fast_predicates.h"
#include "predicates/predicates.h"

namespace tetmesh::delaunay {

using VertexId = std::int32_t;
using TetId = std::int32_t;
using FaceHandle = std::int32_t;  // tet * 4 + face

constexpr VertexId kGhost = -1;
constexpr VertexId kDeadVertex = -2;
constexpr FaceHandle kNoFace = -1;

// Corners of face f (opposite corner f), ordered so that (face..., corner f) is positive.
constexpr int kFaceCorners[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};

constexpr FaceHandle face_handle(TetId t, int f) { return t * 4 + f; }
constexpr TetId tet_of(FaceHandle h) { return h >> 2; }
constexpr int face_of(FaceHandle h) { return h & 3; }

// > 0 when (a,b,c,d) is positive in the sense above; exact sign (the inline filter answers
// almost every call, the library's exact orient3d the rest).
inline double positive_orient(const double* a, const double* b, const double* c,
                              const double* d) {
  const int s = fast::orient3d_sign(a, b, c, d);
  return s != 0 ? -s : -predicates::orient3d(a, b, c, d);
}

// > 0 when e is strictly inside the circumsphere of the positive tet (a,b,c,d) after symbolic
// perturbation (never 0 for a non-flat tet). Swapping a and b turns our positive tets into
// Shewchuk's positive ones, for which insphere > 0 means inside.
inline int in_sphere(const double* a, const double* b, const double* c, const double* d,
                     const double* e) {
  const int s = fast::insphere_sign(b, a, c, d, e);
  return s != 0 ? s : predicates::insphere_sos(b, a, c, d, e);
}

class TetMesh {
 public:
  // `points` (3 doubles a point) must outlive the mesh; vertex ids index it.
  TetMesh(const double* points, std::size_t num_points);

  const double* point(VertexId v) const { return points_ + 3 * static_cast<std::size_t>(v); }
  std::size_t num_points() const { return num_points_; }

  // Slots ever allocated (live + dead); tet ids are < num_slots().
  std::size_t num_slots() const { return store_->slots; }
  std::size_t num_live() const;

  bool is_dead(TetId t) const {
    const std::size_t s = static_cast<std::size_t>(t);
    return (s & (kChunk - 1)) >= store_->fill[s >> kChunkBits] || rec(s).v[0] == kDeadVertex;
  }
  // Corner holding the ghost vertex, or -1 for a real tet.
  int ghost_corner(TetId t) const {
    const VertexId* v = vertices(t);
    for (int c = 0; c < 4; ++c)
      if (v[c] == kGhost) return c;
    return -1;
  }
  bool is_ghost(TetId t) const { return ghost_corner(t) >= 0; }

  const VertexId* vertices(TetId t) const { return rec(static_cast<std::size_t>(t)).v; }
  VertexId* vertices(TetId t) { return rec(static_cast<std::size_t>(t)).v; }
  FaceHandle neighbor(TetId t, int f) const { return rec(static_cast<std::size_t>(t)).n[f]; }
  // A hint that tet t will be read soon (its record is then fetched while other work goes on).
  void prefetch(TetId t) const {
#if defined(__GNUC__)
    __builtin_prefetch(&rec(static_cast<std::size_t>(t)));
#else
    (void)t;
#endif
  }
  FaceHandle neighbor(FaceHandle h) const { return slot(h); }
  void set_neighbor(FaceHandle h, FaceHandle across) { slot(h) = across; }
  void link(FaceHandle a, FaceHandle b) {
    slot(a) = b;
    slot(b) = a;
  }

  // Switches the mesh to another point array: vertex v becomes original[v], which indexes
  // `points` (num_points of them). The builder inserts a copy of the points in insertion order
  // (consecutive insertions then touch neighbouring memory) and relabels at the end.
  // With threads == 2 the slots are shared between two threads.
  void relabel_vertices(const double* points, std::size_t num_points,
                        const std::vector<std::uint32_t>& original, unsigned threads = 1);

  // Points the mesh to a grown copy of its point array (the same points first, new ones after):
  // the CDT appends Steiner points to a vector that may move when it grows.
  void rebind_points(const double* points, std::size_t num_points) {
    points_ = points;
    num_points_ = num_points;
  }

  // Forgets every tet and switches to another point array, keeping the chunks allocated: the
  // next tets take slots 0, 1, ... as in a new mesh (repeated small builds, DelaunayBuilder).
  void reset(const double* points, std::size_t num_points);

  // A slot for a new tet (reused from the free list when possible); its contents are stale.
  // Throws Error{Infeasible} when tet handles would overflow 32 bits.
  TetId new_tet();
  void kill_tet(TetId t) { kill_tet(t, free_); }

  // Fresh slots for one of several concurrent inserters: chunks first_chunk, first_chunk +
  // step, ... (fewer than chunk_limit), and its own free list.
  struct SlotCursor {
    std::size_t next = 0, end = 0;  // unused slots [next, end) of the current chunk
    std::size_t next_chunk = 0, step = 1, chunk_limit = 0;
    std::vector<TetId> free;
  };
  // True when `count` more tets can come from the cursor (a cavity is filled only then).
  bool can_allocate(const SlotCursor& cur, std::size_t count) const {
    return count <= cur.free.size() + (cur.end - cur.next) ||
           (cur.next_chunk < cur.chunk_limit && count <= kChunk);
  }
  TetId new_tet(SlotCursor& cur);
  void kill_tet(TetId t, std::vector<TetId>& free) {
    rec(static_cast<std::size_t>(t)).v[0] = kDeadVertex;
    free.push_back(t);
  }
  // The first chunk no slot has been handed out from yet.
  std::size_t first_free_chunk() const { return (store_->slots + kChunk - 1) >> kChunkBits; }
  // After the concurrent inserters are done: their free lists join the store's, and fresh
  // slots continue after the last chunk any of them used.
  void end_concurrent(SlotCursor* cursors, std::size_t count);
  // A size hint. Below kHugePagesFrom tets, chunks get no huge-page hint: a 2 MiB page would be
  // most of a small mesh's memory (a PLC of a few hundred points), and there is no fault storm
  // to save.
  void reserve(std::size_t tets);
  static constexpr std::size_t kHugePagesFrom = std::size_t{1} << 16;

  // Frees the storage of every slot below `end` (whole chunks only). Those tets must never be
  // read again: export_tets(..., release=true) uses it to hand memory over to the output
  // arrays as it goes, which keeps the peak well below "mesh + output".
  void release_below(std::size_t end);

  static constexpr std::size_t kChunkSize = std::size_t{1} << 20;  // tets a chunk

  // Empty when every invariant holds, else a sentence naming the first broken one and the tet.
  // With `delaunay`, also checks that every face is locally Delaunay (exact, perturbed insphere)
  // and that no point lies strictly beyond a hull face it is not on.
  std::string check(bool delaunay = false) const;

 private:
  // Left uninitialised: a chunk's pages are touched only when tets are created in them.
  struct alignas(32) Record {
    VertexId v[4];
    FaceHandle n[4];
  };
  // Records live in fixed chunks of 2^20 (32 MiB): growing never copies or touches memory ahead
  // of use, and the exporter can free the mesh chunk by chunk. Chunks this big are mapped
  // separately by common allocators (glibc: >= its largest mmap threshold), so freeing one
  // returns its memory to the system at once. They sit on huge pages (memory/huge_pages.h).
  static constexpr int kChunkBits = 20;
  static constexpr std::size_t kChunk = kChunkSize;
  static_assert(kChunk == std::size_t{1} << kChunkBits);
  // Enough chunks for every tet id a 32-bit face handle can name, so the table never grows.
  static constexpr std::size_t kMaxChunks = (std::size_t{1} << 29) / kChunk;
  struct Store {
    Record* chunk[kMaxChunks] = {};
    std::uint32_t fill[kMaxChunks] = {};  // slots handed out from the start of each chunk
    std::size_t slots = 0;                // slots are below this; fresh ones start here
    bool huge_pages = true;               // reserve() of a small mesh turns the hint off
    ~Store();
  };
  Record* chunk(std::size_t c) const { return store_->chunk[c]; }
  void allocate_chunk(std::size_t c);
  Record& rec(std::size_t t) { return chunk(t >> kChunkBits)[t & (kChunk - 1)]; }
  const Record& rec(std::size_t t) const { return chunk(t >> kChunkBits)[t & (kChunk - 1)]; }

  FaceHandle& slot(FaceHandle h) { return rec(static_cast<std::size_t>(tet_of(h))).n[face_of(h)]; }
  FaceHandle slot(FaceHandle h) const { return rec(static_cast<std::size_t>(tet_of(h))).n[face_of(h)]; }

  const double* points_;
  std::size_t num_points_;
  std::unique_ptr<Store> store_ = std::make_unique<Store>();
  std::vector<TetId> free_;
};

}  // namespace tetmesh::delaunay
