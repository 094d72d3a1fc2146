#pragma once
/// \file parallel_for.h
/// parallel_for: independent pieces of work (the symmetry sectors of one Hamiltonian, the M values
/// of a table) spread over the cores with plain std::thread, the calling thread taking a share.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace cubemono {

/// Runs f(0..n-1) on up to `threads` threads (0: one per core), the caller being one of them.
/// Results must not depend on the order (each f(i) writes only its own outputs). The first
/// exception thrown by any f(i) is rethrown after all have finished.
template <class F>
void parallel_for(std::size_t n, unsigned threads, F f) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, n));
  if (threads <= 1) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    for (std::size_t i; (i = next++) < n;) {
      try {
        f(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

/// parallel_for that reports: progress(done, n) after each piece, never two calls at once (so a
/// progress callback that prints needs no lock of its own). An empty progress is allowed.
template <class F, class Progress>
void parallel_for_with_progress(std::size_t n, unsigned threads, F f, const Progress& progress) {
  std::mutex progress_mutex;
  std::size_t done = 0;
  parallel_for(n, threads, [&](std::size_t i) {
    f(i);
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++done;
    if (progress) progress(done, n);
  });
}

}  // namespace cubemono
