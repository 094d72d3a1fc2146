// Benchmark: verify-branching's whole run for M = 0..Mmax (default 30), and where the time goes:
// the exact half, the double-precision solves (one M per core), the ball-arithmetic proofs and the
// MPFR cross-check of the lowest Landau levels. Peer: the same lattice half at 256 bits (the
// precision of the README's spectrum --cross-check examples) instead of verify-branching's 128,
// timed side by side in this run.
//   bench_verify_branching [Mmax] [N_d]     (N_d 0: the rule, l_B/h >= 3 and N_d >= 8)
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "cubemono/analysis/lowest_landau_level.h"
#include "cubemono/group/branching.h"

#include "bench_support.h"

using namespace cubemono;

namespace {

struct Run {
  double wall = 0, solves = 0, proofs = 0, cross_checks = 0;
  std::size_t manifolds = 0, agreeing = 0;
  std::vector<LllVerification> levels;
};

Run lattice_half(long mmax, const LllOptions& options) {
  Run r;
  r.wall = bench::best_of(1, [&] { r.levels = verify_lowest_landau_levels(mmax, options); });
  for (const LllVerification& l : r.levels) {
    r.solves += l.solve_seconds;
    r.proofs += l.proof_seconds;
    r.cross_checks += l.cross_check_seconds;
    r.manifolds += l.manifolds.size();
    r.agreeing += l.verdict == Verdict::Holds ? 1 : 0;
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const long mmax = argc > 1 ? std::atol(argv[1]) : 30;
  const int nd = argc > 2 ? std::atoi(argv[2]) : 0;
  LllOptions options;
  if (nd > 0) options.nd = nd;
  const double exact = bench::best_of(3, [&] { verify_branching(mmax); });
  const Run run = lattice_half(mmax, options);
  LllOptions peer_options = options;
  peer_options.bits = 256;
  const Run peer = lattice_half(mmax, peer_options);

  std::printf("verify-branching M = 0..%ld, N_d %s\n", mmax, nd > 0 ? std::to_string(nd).c_str() : "by the rule");
  std::printf("  exact half: %.4f s (best of 3)\n", exact);
  std::printf("  lattice half: %.3f s wall; %zu of %zu levels agree, %zu manifolds\n", run.wall, run.agreeing,
              run.levels.size(), run.manifolds);
  std::printf("    double solves: %.3f s summed over M (one core each, M values concurrent)\n", run.solves);
  std::printf("    ball-arithmetic proofs: %.3f s summed over M (one core each, M values concurrent)\n", run.proofs);
  std::printf("    MPFR cross-check at 128 bits: %.3f s summed over M (one core each, M values concurrent), %.4f s per manifold\n",
              run.cross_checks, run.manifolds ? run.cross_checks / static_cast<double>(run.manifolds) : 0.0);
  std::printf("  per M: M N_d manifolds solve_s proof_s cross_check_s\n");
  for (const LllVerification& l : run.levels)
    std::printf("    %3ld %3d %3zu %8.4f %8.4f %8.4f\n", l.M, l.nd, l.manifolds.size(), l.solve_seconds, l.proof_seconds,
                l.cross_check_seconds);
  std::printf("peer: the same lattice half at 256 bits: %.3f s wall (cross-check %.3f s); ratio %.2fx\n", peer.wall,
              peer.cross_checks, peer.wall / run.wall);
  return 0;
}
