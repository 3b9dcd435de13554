#include "delaunay/tet_mesh.h"

#include <new>

#include <algorithm>
#include <array>
#include <limits>
#include <thread>

#include "memory/huge_pages.h"
#include "tetmesh/error.h"

namespace tetmesh::delaunay {
namespace {

// Largest tet count whose face handles (tet * 4 + 3) still fit in a FaceHandle.
constexpr std::size_t kMaxTets =
    static_cast<std::size_t>(std::numeric_limits<FaceHandle>::max()) / 4;

std::string tet_name(TetId t) { return "tet " + std::to_string(t); }

std::array<VertexId, 3> sorted_face(const VertexId* v, int f) {
  std::array<VertexId, 3> s = {v[kFaceCorners[f][0]], v[kFaceCorners[f][1]],
                               v[kFaceCorners[f][2]]};
  std::sort(s.begin(), s.end());
  return s;
}

}  // namespace

TetMesh::TetMesh(const double* points, std::size_t num_points)
    : points_(points), num_points_(num_points) {}

TetMesh::Store::~Store() {
  for (Record* c : chunk) memory::free_huge(c);
}

void TetMesh::allocate_chunk(std::size_t c) {
  if (c >= kMaxChunks) {
    throw Error(ErrorKind::Infeasible,
                "the tetrahedralization needs more than " + std::to_string(kMaxTets) +
                    " tetrahedra, the limit of 32-bit face handles");
  }
  if (store_->chunk[c]) return;
  const std::size_t bytes = kChunk * sizeof(Record);
  // Same alignment either way, so that free_huge releases both.
  store_->chunk[c] = static_cast<Record*>(
      store_->huge_pages ? memory::allocate_huge(bytes)
                         : ::operator new(bytes, std::align_val_t{memory::kHugePageBytes}));
}

TetId TetMesh::new_tet() {
  if (!free_.empty()) {
    TetId t = free_.back();
    free_.pop_back();
    return t;
  }
  const std::size_t t = store_->slots;
  if (t >= kMaxTets) {
    throw Error(ErrorKind::Infeasible,
                "the tetrahedralization needs more than " + std::to_string(kMaxTets) +
                    " tetrahedra, the limit of 32-bit face handles");
  }
  allocate_chunk(t >> kChunkBits);
  store_->fill[t >> kChunkBits] = static_cast<std::uint32_t>((t & (kChunk - 1)) + 1);
  ++store_->slots;
  return static_cast<TetId>(t);
}

TetId TetMesh::new_tet(SlotCursor& cur) {
  if (!cur.free.empty()) {
    TetId t = cur.free.back();
    cur.free.pop_back();
    return t;
  }
  if (cur.next == cur.end) {
    // can_allocate() said yes, so the next chunk is within the limit.
    const std::size_t c = cur.next_chunk;
    cur.next_chunk += cur.step;
    allocate_chunk(c);
    cur.next = c * kChunk;
    cur.end = std::min(cur.next + kChunk, kMaxTets);
  }
  const std::size_t t = cur.next++;
  store_->fill[t >> kChunkBits] = static_cast<std::uint32_t>((t & (kChunk - 1)) + 1);
  return static_cast<TetId>(t);
}

void TetMesh::end_concurrent(SlotCursor* cursors, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) {
    free_.insert(free_.end(), cursors[k].free.begin(), cursors[k].free.end());
    std::vector<TetId>().swap(cursors[k].free);
  }
  std::size_t end = store_->slots;
  for (std::size_t c = 0; c < kMaxChunks; ++c)
    if (store_->fill[c] > 0) end = std::max(end, c * kChunk + store_->fill[c]);
  // Fresh slots must not land in a chunk a cursor used (its tail may still be free, but it is
  // simpler to start a new chunk).
  store_->slots = (end + kChunk - 1) / kChunk * kChunk;
}

std::size_t TetMesh::num_live() const {
  std::size_t used = 0;
  for (std::uint32_t f : store_->fill) used += f;
  return used - free_.size();
}

void TetMesh::relabel_vertices(const double* points, std::size_t num_points,
                               const std::vector<std::uint32_t>& original, unsigned threads) {
  const std::size_t slots = num_slots();
  auto relabel = [&](std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t) {
      if (is_dead(static_cast<TetId>(t))) continue;
      VertexId* v = rec(t).v;
      for (int c = 0; c < 4; ++c)
        if (v[c] >= 0) v[c] = static_cast<VertexId>(original[static_cast<std::size_t>(v[c])]);
    }
  };
  if (threads >= 2 && slots >= kChunk) {
    std::thread other([&] { relabel(slots / 2, slots); });
    relabel(0, slots / 2);
    other.join();
  } else {
    relabel(0, slots);
  }
  points_ = points;
  num_points_ = num_points;
}

void TetMesh::reset(const double* points, std::size_t num_points) {
  const std::size_t used = first_free_chunk();
  std::fill(store_->fill, store_->fill + std::max<std::size_t>(used, 1), 0u);
  store_->slots = 0;
  free_.clear();
  points_ = points;
  num_points_ = num_points;
}

void TetMesh::reserve(std::size_t tets) {
  // The chunk table has a fixed size and chunks are allocated as tets are created: only the
  // huge-page hint depends on the expected size.
  store_->huge_pages = tets >= kHugePagesFrom;
}

void TetMesh::release_below(std::size_t end) {
  for (std::size_t c = 0; c < kMaxChunks && (c + 1) * kChunk <= end; ++c) {
    memory::free_huge(store_->chunk[c]);
    store_->chunk[c] = nullptr;
  }
}

std::string TetMesh::check(bool delaunay) const {
  const std::size_t n = num_slots();
  for (std::size_t ti = 0; ti < n; ++ti) {
    const TetId t = static_cast<TetId>(ti);
    if (is_dead(t)) continue;
    const VertexId* v = vertices(t);
    int ghosts = 0;
    for (int c = 0; c < 4; ++c) {
      if (v[c] == kGhost) {
        ++ghosts;
      } else if (v[c] < 0 || static_cast<std::size_t>(v[c]) >= num_points_) {
        return tet_name(t) + " corner " + std::to_string(c) + " has vertex id " +
               std::to_string(v[c]) + " out of range";
      }
      for (int d = 0; d < c; ++d)
        if (v[c] == v[d]) return tet_name(t) + " repeats vertex " + std::to_string(v[c]);
    }
    if (ghosts > 1) return tet_name(t) + " has more than one ghost corner";
    if (ghosts == 0 &&
        positive_orient(point(v[0]), point(v[1]), point(v[2]), point(v[3])) <= 0) {
      return tet_name(t) + " is not positively oriented (exact orient3d)";
    }
    for (int f = 0; f < 4; ++f) {
      const FaceHandle h = neighbor(t, f);
      if (h < 0 || static_cast<std::size_t>(tet_of(h)) >= n || is_dead(tet_of(h))) {
        return tet_name(t) + " face " + std::to_string(f) + " has no live neighbour";
      }
      if (neighbor(h) != face_handle(t, f)) {
        return tet_name(t) + " face " + std::to_string(f) + " and " + tet_name(tet_of(h)) +
               " are not mutual neighbours";
      }
      if (sorted_face(v, f) != sorted_face(vertices(tet_of(h)), face_of(h))) {
        return tet_name(t) + " face " + std::to_string(f) + " and its neighbour " +
               tet_name(tet_of(h)) + " face " + std::to_string(face_of(h)) +
               " have different corners";
      }
      if (ghosts == 1 && v[f] == kGhost && is_ghost(tet_of(h))) {
        return tet_name(t) + " hull face is glued to another ghost tet";
      }
    }
    if (!delaunay) continue;
    const int g = ghosts ? ghost_corner(t) : -1;
    for (int f = 0; f < 4; ++f) {
      const FaceHandle h = neighbor(t, f);
      const VertexId x = vertices(tet_of(h))[face_of(h)];
      if (x == kGhost) continue;
      const double* q[4];
      for (int c = 0; c < 4; ++c) q[c] = v[c] == kGhost ? nullptr : point(v[c]);
      if (g < 0) {
        if (in_sphere(q[0], q[1], q[2], q[3], point(x)) > 0) {
          return tet_name(t) + " face " + std::to_string(f) + " is not locally Delaunay: vertex " +
                 std::to_string(x) + " is inside its circumsphere";
        }
      } else if (f != g) {
        // Hull convexity at an edge: the next hull face's far vertex is not beyond this one.
        q[g] = point(x);
        if (positive_orient(q[0], q[1], q[2], q[3]) > 0) {
          return tet_name(t) + " hull is not convex: vertex " + std::to_string(x) +
                 " lies beyond its hull face";
        }
      }
    }
  }
  return {};
}

}  // namespace tetmesh::delaunay
