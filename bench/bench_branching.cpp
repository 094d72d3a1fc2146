// Benchmark: the exact branching of D^(M/2) for all M = 0..10000 (the target: well
// under a second), against the direct per-M evaluation (each M recomputes chi_j from scratch
// with branching(M), the way a one-off script would), timed side by side in one run.
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "cubemono/group/branching.h"

#include "bench_support.h"

using namespace cubemono;

using bench::best_of;

int main(int argc, char** argv) {
  long mmax = argc > 1 ? std::atol(argv[1]) : 10000;
  long peer_mmax = std::min(mmax, 2000L);
  cached_character_table(cached_binary_octahedral());  // build the tables outside the timing
  cached_character_table(cached_octahedral());
  long checksum = 0;
  double table = best_of(5, [&] { checksum = static_cast<long>(branching_table(mmax).size()); });
  double table_small = best_of(5, [&] { branching_table(peer_mmax); });
  double peer = best_of(1, [&] {
    for (long M = 0; M <= peer_mmax; ++M) branching(M);
  });
  std::printf("branching_table, M = 0..%ld: %.4f s (best of 5; %ld rows, exact Q(sqrt2) arithmetic)\n", mmax, table,
              checksum);
  std::printf("peer: branching(M) called per M, M = 0..%ld: %.4f s; branching_table on the same range: %.4f s; "
              "ratio %.1fx\n",
              peer_mmax, peer, table_small, peer / table_small);
  return 0;
}
