#include "delaunay/parallel_insert.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>
#include <thread>

#include "delaunay/insert.h"
#include "delaunay/locate.h"

namespace tetmesh::delaunay {
namespace {

// Stamps of part k start at (k + 1) * kStampRange and stay below the next range (an inserter
// uses two stamps an attempt and defers every point once its range is used up: Ownership::
// stamp_end), so the ranges never meet, and both stay far below the value at which an
// inserter would clear them.
constexpr std::uint32_t kStampRange = std::uint32_t{1} << 30;

// A live *real* tet of the part: a walk start (unlike Inserter::owned, which also takes the
// part's ghost tets, no walk may start from a ghost).
bool owned_by(const TetMesh& mesh, TetId t, const std::uint8_t* part, std::uint8_t mask,
              std::uint8_t me) {
  if (t < 0 || mesh.is_dead(t)) return false;
  const VertexId* v = mesh.vertices(t);
  for (int c = 0; c < 4; ++c)
    if (v[c] < 0 || (part[v[c]] & mask) != me) return false;
  return true;
}

struct Part {
  std::unique_ptr<Inserter> inserter;
  TetMesh::SlotCursor cursor;
  std::vector<VertexId> todo, deferred;  // this round's points; those it had to leave
  TetId start = -1;
  std::exception_ptr error;
};

// A tet of the part to start its first walk from: located (sequentially, before the threads
// start) for the first points of its list until one lands in a tet of the part.
TetId first_start(const TetMesh& mesh, const std::vector<VertexId>& todo, TetId seed,
                  const std::uint8_t* part, std::uint8_t mask, std::uint8_t me) {
  std::uint32_t rng = 12345u;
  for (std::size_t i = 0; i < todo.size() && i < 64; ++i) {
    const TetId t = locate(mesh, mesh.point(todo[i]), seed, rng);
    if (owned_by(mesh, t, part, mask, me)) return t;
  }
  return -1;
}

// Inserts the part's points. `progress` (on the calling thread only) is told the points done,
// `weight` per point of this part (2 while the other part runs alongside); a cancellation sets
// `stop`, which both parts poll.
void run_part(Part& pt, std::vector<VertexId>& duplicate_of, std::atomic<bool>& stop,
              report::Progress* progress = nullptr, std::size_t done_before = 0,
              std::size_t weight = 1) {
  try {
    pt.deferred.clear();
    TetId start = pt.start;
    for (std::size_t i = 0; i < pt.todo.size(); ++i) {
      if (progress) {
        progress->note(done_before + weight * i);
        if (progress->cancelled()) stop.store(true, std::memory_order_relaxed);
      }
      if (stop.load(std::memory_order_relaxed)) return;
      const VertexId v = pt.todo[i];
      if (start < 0) {
        pt.deferred.push_back(v);
        continue;
      }
      const InsertResult r = pt.inserter->insert(v, start);
      if (r.deferred) {
        pt.deferred.push_back(v);
      } else if (r.duplicate_of >= 0) {
        duplicate_of[static_cast<std::size_t>(v)] = r.duplicate_of;
      } else {
        start = r.tet;
      }
    }
    pt.start = start;
  } catch (...) {
    pt.error = std::current_exception();
  }
}

}  // namespace

std::size_t two_part_stamp_capacity(const TetMesh& mesh, std::size_t chunks_per_part) {
  return (mesh.first_free_chunk() + 2 * chunks_per_part) * TetMesh::kChunkSize;
}

TwoPartResult insert_two_parts(TetMesh& mesh, const TwoPartJob& job,
                               std::vector<VertexId>& duplicate_of) {
  Part parts[2];
  const std::size_t base = mesh.first_free_chunk();
  for (std::uint8_t k = 0; k < 2; ++k) {
    Ownership own;
    own.part = job.part;
    own.stamps = job.stamps;
    own.stamp_capacity = two_part_stamp_capacity(mesh, job.chunks_per_part);
    own.first_stamp = 2 + (k + 1u) * kStampRange;
    own.stamp_end = own.first_stamp + kStampRange - 2;
    own.cursor = &parts[k].cursor;
    parts[k].inserter = std::make_unique<Inserter>(mesh, own);
    parts[k].cursor.next_chunk = base + k;
    parts[k].cursor.step = 2;
    parts[k].cursor.chunk_limit = base + 2 * job.chunks_per_part;
  }

  std::vector<std::size_t> bounds = {job.begin};
  for (std::size_t s : job.rounds)
    if (s > job.begin && s < job.end) bounds.push_back(s);
  bounds.push_back(job.end);
  // Two rounds with no new points: the last round's deferred points (near its cut) retried
  // under the other cut, where most are inside a part, then the rest under the first again.
  bounds.push_back(job.end);
  bounds.push_back(job.end);
  std::vector<VertexId> carried;  // deferred in the last round, retried first in this one
  TetId seed = job.seed;
  std::atomic<bool> stop{false};
  for (std::size_t r = 0; r + 1 < bounds.size(); ++r) {
    const std::uint8_t mask = static_cast<std::uint8_t>(1u << (r & 1));
    for (std::uint8_t k = 0; k < 2; ++k) {
      Part& pt = parts[k];
      const std::uint8_t me = static_cast<std::uint8_t>(k * mask);
      pt.inserter->set_part(mask, me);
      pt.todo.clear();
      for (VertexId v : carried)
        if ((job.part[v] & mask) == me) pt.todo.push_back(v);
      for (std::size_t v = bounds[r]; v < bounds[r + 1]; ++v)
        if ((job.part[v] & mask) == me) pt.todo.push_back(static_cast<VertexId>(v));
      pt.start = first_start(mesh, pt.todo, seed, job.part, mask, me);
    }
    const std::size_t done_before = std::min(bounds[r], job.end - carried.size());
    if (job.threads >= 2) {
      std::thread other([&] { run_part(parts[1], duplicate_of, stop); });
      run_part(parts[0], duplicate_of, stop, job.progress, done_before, 2);
      other.join();
    } else {
      run_part(parts[0], duplicate_of, stop, job.progress, done_before);
      run_part(parts[1], duplicate_of, stop, job.progress, done_before + parts[0].todo.size());
    }
    for (Part& pt : parts)
      if (pt.error) std::rethrow_exception(pt.error);
    if (job.progress) job.progress->throw_if_cancelled();
    carried.resize(parts[0].deferred.size() + parts[1].deferred.size());
    std::merge(parts[0].deferred.begin(), parts[0].deferred.end(), parts[1].deferred.begin(),
               parts[1].deferred.end(), carried.begin());
    // Each part's last start is a live real tet (only its own insertions could delete it).
    for (const Part& pt : parts)
      if (pt.start >= 0 && !mesh.is_dead(pt.start)) seed = pt.start;
  }

  TwoPartResult result;
  result.deferred = std::move(carried);
  result.last = seed;
  for (Part& pt : parts) result.large_cavities += pt.inserter->large_cavities();
  TetMesh::SlotCursor cursors[2] = {std::move(parts[0].cursor), std::move(parts[1].cursor)};
  mesh.end_concurrent(cursors, 2);
  return result;
}

}  // namespace tetmesh::delaunay
