#include "util/memory.h"

#include <cstdlib>  // defines __GLIBC__ (through <features.h>) on glibc systems

#if defined(__GLIBC__)
#include <malloc.h>
#endif
// ASan (GCC's macro, clang's feature test) owns the allocator: leave it alone.
#if defined(__SANITIZE_ADDRESS__)
#define CL_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CL_UNDER_ASAN 1
#endif
#endif
#if defined(__GLIBC__) && defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#endif

namespace cl::util {

void keepFreedMemoryForReuse(long maxBlockBytes) {
#if defined(__GLIBC__)
  // Blocks below the mmap threshold come from the heap and are reused after
  // free; a trim threshold above it keeps the heap top from being released.
  // glibc refuses an mmap threshold above 32 MB on 64-bit systems.
  const long cap = 32L << 20;
  const int block = static_cast<int>(maxBlockBytes < cap ? maxBlockBytes : cap);
  mallopt(M_MMAP_THRESHOLD, block);
  mallopt(M_TRIM_THRESHOLD, 4 * block);
#else
  (void)maxBlockBytes;
#endif
}

void useHugePagesForHeap(long reserveBytes) {
#if defined(__GLIBC__) && defined(__linux__) && !defined(CL_UNDER_ASAN)
  if (reserveBytes <= 0) return;
  // Grow the heap once by the whole reserve (address space only: nothing is
  // touched), then ask for transparent huge pages on it, as glibc's own
  // glibc.malloc.hugetlb=1 tunable does. The pad stays, so trimming keeps the
  // reserve and never hands the advised range back.
  mallopt(M_TOP_PAD, static_cast<int>(reserveBytes));
  // Larger than what the heap has left, smaller than the mmap threshold: the heap
  // grows by it plus the pad.
  void* probe = std::malloc(1u << 20);
  if (!probe) return;
  const std::uintptr_t page = 2u << 20;
  const auto lo = (reinterpret_cast<std::uintptr_t>(probe) + page - 1) & ~(page - 1);
  const auto hi = reinterpret_cast<std::uintptr_t>(sbrk(0));
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
  std::free(probe);
#else
  (void)reserveBytes;
#endif
}

}  // namespace cl::util
