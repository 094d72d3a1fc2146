#pragma once
// Process-wide settings of the command-line tools and benchmarks (never of the library, which
// leaves such policy to the program that links it).
#include <gmp.h>
#include <malloc.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <new>
#include <string>

namespace cubemono::cli {

// The solver frees and reallocates Krylov bases and factors of a few hundred kilobytes per
// sector and per M. glibc serves those with mmap and gives them back with munmap (or trims the
// heap), so the next allocation faults every page in again: about a seventh of the Table III run.
// Keeping freed memory in the process for reuse removes that; the cost is that the resident size
// does not shrink before exit, which does not matter for a tool that runs one job and exits.
// The worker threads (two sectors at a time) get arenas of their own otherwise: heaps that are
// shrunk as soon as their blocks are freed, so the next sector faults its pages in again (about
// 15000 faults and a fifth of spectrum --M 4 --Nd 160); one shared arena keeps them, and two
// threads allocating a few blocks per Lanczos step hardly contend for its lock.
inline void keep_freed_memory() {
  mallopt(M_MMAP_THRESHOLD, 64 << 20);   // blocks below 64 MiB come from the heap
  mallopt(M_TRIM_THRESHOLD, 256 << 20);  // and the heap is not trimmed below 256 MiB free
  mallopt(M_ARENA_MAX, 1);               // one heap for every thread
}

// The first touch of freshly allocated memory (4 KiB page faults) is a quarter to a third of a
// large spectrum solve on a virtual machine; glibc's malloc backs its memory with transparent huge
// pages (2 MiB, 512 times fewer faults) when the tunable glibc.malloc.hugetlb=1 is set, which glibc
// reads only at start-up. So the tool restarts itself once with the tunable added (about a
// millisecond). CUBEMONO_NO_HUGEPAGES=1 turns this off; a glibc or kernel without the feature
// ignores the tunable, and a failed restart just goes on without it.
inline void use_huge_pages(char** argv) {
#if defined(__SANITIZE_ADDRESS__)
  return;  // AddressSanitizer has its own allocator
#endif
  constexpr const char* kTunable = "glibc.malloc.hugetlb=1";
  if (std::getenv("CUBEMONO_NO_HUGEPAGES") != nullptr || std::getenv("CUBEMONO_HUGEPAGES_SET") != nullptr) return;
  const char* old = std::getenv("GLIBC_TUNABLES");
  if (old != nullptr && std::strstr(old, "glibc.malloc.hugetlb") != nullptr) return;
  const std::string tunables = old != nullptr && *old ? std::string(old) + ":" + kTunable : std::string(kTunable);
  setenv("GLIBC_TUNABLES", tunables.c_str(), 1);
  setenv("CUBEMONO_HUGEPAGES_SET", "1", 1);  // never more than one restart
  execv("/proc/self/exe", argv);
  // Not restarted (no /proc, say): go on as we are, with the environment as it was.
  if (old != nullptr) setenv("GLIBC_TUNABLES", old, 1);
  else unsetenv("GLIBC_TUNABLES");
}

// GMP's default allocation functions abort the process ("GNU MP: Cannot allocate memory", exit
// 134) when memory runs out; these throw std::bad_alloc instead, which the command line answers as
// "out of memory", exit 2. GMP's manual leaves the state of a computation interrupted that way
// undefined (it may leak what it held): the tools only unwind to report and exit, and x86-64 code
// carries the unwind tables that let the exception pass GMP's frames.
inline void* gmp_allocate(std::size_t n) {
  if (void* p = std::malloc(n)) return p;
  throw std::bad_alloc();
}
inline void* gmp_reallocate(void* p, std::size_t, std::size_t n) {
  if (void* q = std::realloc(p, n)) return q;
  throw std::bad_alloc();
}
inline void gmp_free(void* p, std::size_t) { std::free(p); }
inline void throw_when_gmp_runs_out() { mp_set_memory_functions(gmp_allocate, gmp_reallocate, gmp_free); }

}  // namespace cubemono::cli
