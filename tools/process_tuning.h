#pragma once
// Process-wide settings of the command-line tools and benchmarks (never of the library, which
// leaves such policy to the program that links it).
#include <malloc.h>

namespace cubemono::cli {

// The solver frees and reallocates Krylov bases and factors of a few hundred kilobytes per
// sector and per M. glibc serves those with mmap and gives them back with munmap (or trims the
// heap), so the next allocation faults every page in again: about a seventh of the Table III run.
// Keeping freed memory in the process for reuse removes that; the cost is that the resident size
// does not shrink before exit, which does not matter for a tool that runs one job and exits.
inline void keep_freed_memory() {
  mallopt(M_MMAP_THRESHOLD, 64 << 20);   // blocks below 64 MiB come from the heap
  mallopt(M_TRIM_THRESHOLD, 256 << 20);  // and the heap is not trimmed below 256 MiB free
}

}  // namespace cubemono::cli
