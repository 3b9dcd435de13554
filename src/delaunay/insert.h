// Bowyer-Watson point insertion into a TetMesh (Bowyer 1981, Watson 1981).
//
// The cavity is every tet whose circumsphere strictly contains p under symbolic perturbation
// (insphere_sos), grown by breadth-first search from the tet containing p; ghost tets join when
// p is beyond their hull face (see tet_mesh.h). Because the perturbed test never answers "on the
// sphere", the cavity is a star-shaped ball around p even for cospherical inputs, and joining p
// to each boundary face gives the unique Delaunay tetrahedralization of the perturbed points.
// All buffers live in the Inserter and are reused, so an insertion allocates nothing once the
// buffers have grown to the largest cavity seen.
#pragma once

#include <cstdint>
#include <vector>

#include "delaunay/tet_mesh.h"

namespace tetmesh::delaunay {

struct InsertResult {
  TetId tet = -1;             // a real tet incident to the new vertex (a good next walk start)
  VertexId duplicate_of = -1; // >= 0 when p coincides exactly with that vertex; mesh unchanged
  bool deferred = false;      // owned mode only: p needs a tet it does not own; mesh unchanged
};

// Owned mode, for two inserters working on one mesh at once. Every real vertex belongs to one
// part (the one whose `me` equals part[v] & mask), the ghost vertex to both, and a tet to a
// part when all four corners do (so a ghost tet belongs to the part of its hull face, and
// points outside the hull need not wait). An inserter in owned mode only walks through,
// deletes and rewrites tets of its own part; when p's walk or cavity needs any other tet it
// gives up before changing anything (deferred). That is enough to keep two inserters of
// different parts apart: a tet either owns or neighbours shares three corners with it, at
// least two of them real and of its part, so it is never deleted or relinked by the other
// part; and a face the other part relinks has three corners in that part or the ghost, at
// least two real, so it is never the face of one of ours.
struct Ownership {
  const std::uint8_t* part = nullptr;  // part of each vertex (under the mask)
  std::uint8_t mask = 0xFF;
  std::uint8_t me = 0;
  std::uint32_t* stamps = nullptr;  // shared stamp array: parts touch disjoint tets
  std::size_t stamp_capacity = 0;   // tet ids below this have a stamp (all the cursor gives)
  std::uint32_t first_stamp = 0;    // this inserter's stamps start here (disjoint ranges)
  std::uint32_t stamp_end = 0;      // owned mode: and stay below this (then points are deferred)
  TetMesh::SlotCursor* cursor = nullptr;  // this inserter's fresh slots and free list
};

class Inserter {
 public:
  explicit Inserter(TetMesh& mesh) : mesh_(mesh) {}
  Inserter(TetMesh& mesh, const Ownership& own);
  // Owned mode: switch to another division into parts (only while no other inserter runs).
  void set_part(std::uint8_t mask, std::uint8_t me) {
    own_.mask = mask;
    own_.me = me;
  }

  // After mesh.reset(): the walk's random sequence starts over, so the next build makes the
  // same tets as a new inserter would, and the vertex marks cover the new point count.
  void restart();

  // Inserts vertex v (a point of the mesh's point array), walking from the real tet `start`.
  InsertResult insert(VertexId v, TetId start);

  // Size of the last cavity (tets removed), for statistics and tests.
  std::size_t last_cavity_size() const { return cavity_.size(); }
  // Cavities too big for the dense edge table (linked through the hash table instead).
  std::size_t large_cavities() const { return large_cavities_; }

 private:
  struct BoundaryFace {
    VertexId corners[4];  // the new tet: the cavity tet's corners with p in corner `face`
    FaceHandle outside;   // handle of the face on the tet outside the cavity
    int face;
    TetId tet;              // the new tet (set by fill_cavity)
    std::uint8_t local[3];  // local numbers of corners kFaceCorners[face][0..2]
  };

  // Cavities with at most this many boundary vertices link their new tets through a dense
  // table of directed edges between local vertex numbers; bigger ones use the hash table.
  static constexpr int kMaxLocal = 64;

  bool in_conflict(TetId t, const double* p) const;
  bool ghost_in_conflict(TetId t, const double* p) const;
  // t belongs to this inserter's part (a ghost tet too, when its hull face does).
  bool owned(TetId t) const {
    const VertexId* v = mesh_.vertices(t);
    const std::uint8_t* part = own_.part;
    const std::uint8_t m = own_.mask, me = own_.me;
    auto mine = [&](VertexId x) { return x == kGhost || (part[x] & m) == me; };
    return mine(v[0]) && mine(v[1]) && mine(v[2]) && mine(v[3]);
  }
  // False when, in owned mode, the cavity would need a tet of another part.
  bool grow_cavity(TetId first, VertexId v);
  void prepare_stamps();
  TetId fill_cavity();
  void link_by_local_edges();
  void link_by_hash();
  int local_id(VertexId v);
  void link_inner_face(FaceHandle h, VertexId a, VertexId b);

  TetMesh& mesh_;
  Ownership own_;  // own_.part == nullptr: the only inserter, no ownership checks
  static constexpr std::uint32_t kFirstRandom = 2463534242u;
  std::uint32_t rng_ = kFirstRandom;
  // stamp_[t] == in_stamp_: t is in the current cavity; == in_stamp_ + 1: tested, not in it.
  // Points into own_stamps_, or into the shared array in owned mode.
  std::uint32_t* stamp_ = nullptr;
  std::size_t stamp_size_ = 0;
  std::vector<std::uint32_t> own_stamps_;
  TetMesh::SlotCursor* cursor_ = nullptr;
  std::uint32_t in_stamp_ = 0;
  std::vector<TetId> cavity_;
  std::vector<BoundaryFace> boundary_;
  // Local numbers of the current cavity's boundary vertices (index v + 1, so the ghost fits):
  // valid when stamp holds in_stamp_. One array, so a lookup is one cache line.
  struct VertexMark {
    std::uint32_t stamp = 0;
    std::uint32_t local = 0;
  };
  std::vector<VertexMark> vertex_mark_;
  int num_local_ = 0;
  std::size_t large_cavities_ = 0;
  // edge_slots_[a * kMaxLocal + b]: the new face holding directed boundary edge a->b in the
  // current cavity (entries of earlier cavities linger and are never read).
  std::vector<FaceHandle> edge_slots_;
  // Open-addressing table from a cavity-boundary edge to the new face waiting for its partner.
  std::vector<std::uint64_t> edge_keys_;
  std::vector<FaceHandle> edge_faces_;
  std::vector<std::uint32_t> edge_used_;
  std::uint32_t edge_mask_ = 0;
};

}  // namespace tetmesh::delaunay
