#pragma once
// Shared by the benchmarks: the best wall time of a few repeats (the least disturbed by the
// other work on a shared machine).
#include <algorithm>
#include <chrono>
#include <vector>

namespace cubemono::bench {

template <class F>
double best_of(int repeats, F f) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    auto start = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return *std::min_element(t.begin(), t.end());
}

}  // namespace cubemono::bench
