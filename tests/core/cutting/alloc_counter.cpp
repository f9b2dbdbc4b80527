// Replaces the global operator new of the test binary with a counting one, so a
// test can check that a hot path does not allocate. In its own file: inlined into
// a caller, GCC pairs malloc/free against new/delete and warns.
#include <atomic>
#include <cstdlib>
#include <new>

#include "alloc_counter.h"

namespace {
std::atomic<long> gAllocations{0};
}

long cl::cutting::testing::allocationCount() { return gAllocations.load(); }

void* operator new(std::size_t n) {
  ++gAllocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
