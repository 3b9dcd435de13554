#include "delaunay/export_tets.h"

#include <algorithm>
#include <cstddef>
#include <thread>

#include "memory/huge_pages.h"

namespace tetmesh::delaunay {
namespace {

// Runs f(begin, end) on [begin, end) split in two, the upper half on a second thread.
template <class F>
void in_two(std::size_t begin, std::size_t end, unsigned threads, const F& f) {
  if (threads < 2 || end - begin < 4096) {
    f(begin, end);
    return;
  }
  const std::size_t mid = begin + (end - begin) / 2;
  std::thread other([&] { f(mid, end); });
  f(begin, mid);
  other.join();
}

// Output rows are written chunk by chunk: the arrays grow by one chunk's tets, then the chunk
// (with `release`) is freed, so the output's pages become resident only as the mesh's go away.
// Exactly one of neighbors and hull_faces is given.
void export_impl(const TetMesh& mesh, TetMesh* release, unsigned threads, std::vector<int>& tets,
                 std::vector<int>* neighbors, std::vector<std::uint8_t>* hull_faces) {
  const std::size_t slots = mesh.num_slots();
  constexpr std::size_t kBlock = TetMesh::kChunkSize;
  const std::size_t blocks = (slots + kBlock - 1) / kBlock;
  auto real = [&](std::size_t t) {
    const TetId id = static_cast<TetId>(t);
    return !mesh.is_dead(id) && !mesh.is_ghost(id);
  };
  // Output row of every real tet: counted per block (two threads), then numbered.
  std::vector<std::size_t> first_row(blocks + 1, 0);
  in_two(0, blocks, threads, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t b = b0; b < b1; ++b) {
      std::size_t c = 0;
      for (std::size_t t = b * kBlock; t < std::min(slots, (b + 1) * kBlock); ++t) c += real(t);
      first_row[b + 1] = c;
    }
  });
  for (std::size_t b = 0; b < blocks; ++b) first_row[b + 1] += first_row[b];
  std::vector<int> index;
  memory::reserve_huge(index, slots);
  index.assign(slots, -1);
  in_two(0, blocks, threads, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t b = b0; b < b1; ++b) {
      int row = static_cast<int>(first_row[b]);
      for (std::size_t t = b * kBlock; t < std::min(slots, (b + 1) * kBlock); ++t)
        if (real(t)) index[t] = row++;
    }
  });
  const std::size_t count = first_row[blocks];
  tets.clear();
  memory::reserve_huge(tets, 4 * count);
  if (neighbors) {
    neighbors->clear();
    memory::reserve_huge(*neighbors, 4 * count);
  } else {
    hull_faces->clear();
    memory::reserve_huge(*hull_faces, count);
  }
  for (std::size_t b = 0; b < blocks; ++b) {
    tets.resize(4 * first_row[b + 1]);
    if (neighbors) {
      neighbors->resize(4 * first_row[b + 1]);
    } else {
      hull_faces->resize(first_row[b + 1]);
    }
    in_two(b * kBlock, std::min(slots, (b + 1) * kBlock), threads, [&](std::size_t t0, std::size_t t1) {
      for (std::size_t t = t0; t < t1; ++t) {
        if (index[t] < 0) continue;
        const std::size_t row = static_cast<std::size_t>(index[t]);
        const TetId id = static_cast<TetId>(t);
        const VertexId* v = mesh.vertices(id);
        for (int c = 0; c < 4; ++c) tets[4 * row + c] = v[c];
        if (neighbors) {
          for (int c = 0; c < 4; ++c)
            (*neighbors)[4 * row + c] =
                index[static_cast<std::size_t>(tet_of(mesh.neighbor(id, c)))];
        } else {
          // A hull face's neighbour is a ghost tet: among live tets, exactly those without a row.
          unsigned mask = 0;
          for (int c = 0; c < 4; ++c)
            mask |= (index[static_cast<std::size_t>(tet_of(mesh.neighbor(id, c)))] < 0 ? 1u : 0u)
                    << c;
          (*hull_faces)[row] = static_cast<std::uint8_t>(mask);
        }
      }
    });
    if (release) release->release_below((b + 1) * kBlock);
  }
  if (release) release->release_below(slots + TetMesh::kChunkSize);
}

}  // namespace

void export_tets(const TetMesh& mesh, std::vector<int>& tets, std::vector<int>& neighbors,
                 unsigned threads) {
  export_impl(mesh, nullptr, threads, tets, &neighbors, nullptr);
}

void export_and_release_tets(TetMesh& mesh, std::vector<int>& tets, std::vector<int>& neighbors,
                             unsigned threads) {
  export_impl(mesh, &mesh, threads, tets, &neighbors, nullptr);
}

void export_and_release_tets(TetMesh& mesh, std::vector<int>& tets,
                             std::vector<std::uint8_t>& hull_faces, unsigned threads) {
  export_impl(mesh, &mesh, threads, tets, nullptr, &hull_faces);
}

}  // namespace tetmesh::delaunay
