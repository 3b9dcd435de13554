#include "memory/huge_pages.h"

#include <cstdint>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace tetmesh::memory {

void advise_huge_pages(const void* begin, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes < kHugePageBytes) return;
  const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(begin);
  const std::uintptr_t first = (start + kHugePageBytes - 1) & ~(kHugePageBytes - 1);
  const std::uintptr_t last = (start + bytes) & ~(kHugePageBytes - 1);
  if (last <= first) return;
  // A refusal (old kernel, huge pages disabled) only means small pages: ignore the result.
  (void)madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)begin;
  (void)bytes;
#endif
}

void* allocate_huge(std::size_t bytes) {
  void* p = ::operator new (bytes, std::align_val_t{kHugePageBytes});
  advise_huge_pages(p, bytes);
  return p;
}

void free_huge(void* p) noexcept { ::operator delete (p, std::align_val_t{kHugePageBytes}); }

}  // namespace tetmesh::memory
