#pragma once
// Process-wide allocator settings for programs that run the engine many times.
//
// A simulation allocates its trace and reference arrays once per run (a few MB
// for 20,000 samples). glibc hands blocks that large back to the kernel when
// they are freed, so the next run page-faults every page in again; on the
// virtual machines we test on that costs four times the simulation itself
// (measured: 0.85 M samples/s with the default settings, 4.0 M samples/s with
// freed memory kept; see docs/architecture.md, "Speed"). Live tuning re-runs
// the same scenario on every edit, so the CLI, the GUI and the benchmark ask
// the allocator to keep freed memory for reuse.
namespace cl::util {

// Keeps freed memory in the process (no trimming, no per-block mmap) for
// blocks up to `maxBlockBytes` (glibc caps this at 32 MB on 64-bit systems). Safe to call more than once; a no-op on C
// libraries other than glibc.
void keepFreedMemoryForReuse(long maxBlockBytes = 32L << 20);

// Reserves `reserveBytes` of heap address space and asks the kernel to back it with
// transparent huge pages (Linux, glibc; a no-op elsewhere and under ASan).
void useHugePagesForHeap(long reserveBytes = 1L << 30);

}  // namespace cl::util
