// Transparent huge pages for the big arrays of a run.
//
// Why. Meshing a million points writes a few hundred MiB of fresh memory (tet store, stamps,
// output arrays). With 4 KiB pages every first touch is a page fault, and on virtual machines
// those are slow: they cost a third of a 1M-point run here. Linux can back a range with 2 MiB
// pages, 512 times fewer faults, when the range is marked MADV_HUGEPAGE (the usual system
// setting "madvise" gives huge pages only to marked ranges). The hint changes no result; on
// other systems, or when the kernel refuses, it does nothing.
#pragma once

#include <cstddef>
#include <vector>

namespace tetmesh::memory {

// Ranges smaller than this are left alone: they would get at most one huge page.
constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

// Asks for huge pages on the whole 2 MiB-aligned pages inside [begin, begin + bytes). Call it
// before the memory is first written: pages already touched stay small.
void advise_huge_pages(const void* begin, std::size_t bytes);

// Memory for `bytes` bytes aligned to a huge page, advised, uninitialised; release with
// free_huge(). Throws std::bad_alloc.
void* allocate_huge(std::size_t bytes);
void free_huge(void* p) noexcept;

// v.reserve(n), then the hint on the new storage: the elements resize() or push_back() later
// add land on huge pages. Use it on vectors that are about to grow big from empty. A vector
// below the allocator's mmap threshold (glibc: up to 32 MiB once it has raised it) may sit in
// the ordinary heap; the mark then outlives the vector on that range, which can only make later
// allocations there use huge pages too (memory, never results).
template <class T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
  if (n <= v.capacity()) return;
  v.reserve(n);
  advise_huge_pages(v.data() + v.size(), (v.capacity() - v.size()) * sizeof(T));
}

}  // namespace tetmesh::memory
