#include "util/memory.h"

#include <cstdlib>  // defines __GLIBC__ (through <features.h>) on glibc systems

#if defined(__GLIBC__)
#include <malloc.h>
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

}  // namespace cl::util
