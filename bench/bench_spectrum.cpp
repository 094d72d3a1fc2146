// cubemono's side of the spectrum benchmark (bench/run_spectrum_bench.sh runs the SciPy peer on
// the same matrices in the same run). Two workloads:
//   table3: Table III of the paper, N_d = 18, M = 0..9, ten manifolds each: build, solve, label.
//   nd80:   N_d = 80, M = 4, the lowest 10 eigenpairs: build H, the symmetry operators and the
//           C4 sectors, solve.
// Prints "time_s", the number of states found and the peak resident memory of this process.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "cli/process_tuning.h"
#include "cubemono/spectrum/spectrum.h"

using namespace cubemono;

namespace {

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // kilobytes on Linux
}

}  // namespace

int main(int argc, char** argv) {
  cli::use_huge_pages(argv);  // as the cubemono tool does
  cli::keep_freed_memory();
  std::string work = argc > 1 ? argv[1] : "table3";
  // --threads T: cores to use (default: all), to show how much of the ratio is parallelism.
  SpectrumOptions options;
  options.keep_vectors = false;  // as the peer, which overwrites each M's eigenvectors with the next
  const bool threads_given = argc == 4 && std::string(argv[2]) == "--threads";
  if ((work != "table3" && work != "nd80") || (argc > 2 && !threads_given)) {
    std::fprintf(stderr, "usage: bench_spectrum table3|nd80 [--threads T]\n");
    return 2;
  }
  if (threads_given) options.eigen.threads = static_cast<unsigned>(std::stoul(argv[3]));
  auto start = std::chrono::steady_clock::now();
  std::string states;
  if (work == "table3") {
    for (const SpectrumResult& s : lowest_manifolds_for_each(18, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, 10, options)) {
      if (s.solver.status != SolverStatus::Converged) return 1;
      std::size_t n = 0;
      for (const Manifold& m : s.manifolds) n += m.degeneracy;
      states += (states.empty() ? "" : ",") + std::to_string(n);
    }
  } else {  // nd80
    auto lattice = std::make_shared<const CubeLattice>(cube_lattice(80));
    GaugeField f = gauge_field(lattice, Rational(4));
    std::vector<GaugeRotation> ops = gauge_rotations(f);
    SparseHermitian h = build_hamiltonian(f);
    SectorResult r = lowest_eigenpairs_in_sectors(h, symmetry_sectors(f, ops), 10, options.eigen);
    if (r.result.status != SolverStatus::Converged) return 1;
    states = std::to_string(r.result.values.size());
    std::printf("lowest:");
    for (Eigen::Index i = 0; i < r.result.values.size(); ++i) std::printf(" %.9f", r.result.values[i]);
    std::printf("\n");
  }
  double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("cubemono %s: time_s %.3f states %s peak_rss_mb %.0f threads %s\n", work.c_str(), t, states.c_str(), peak_rss_mb(),
              options.eigen.threads ? std::to_string(options.eigen.threads).c_str() : "all");
  return 0;
}
