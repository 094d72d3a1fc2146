// The eigensolver's factorization against its predecessor, Eigen's SimplicialLDLT, on the
// matrix the solver factors most: one C4 x U_x sector B^* H B of the cube's continuum H (M = 4),
// in the solver's AMD order. Times the analysis, one factorization of H - sigma (sigma below the
// spectrum, as the Lanczos solves use it), one of H - tau (tau inside it, as Sylvester's count
// does) and 20 solves, as a Lanczos run makes them; best of `repeats`, each side alternating.
// Usage: bench_supernodal [N_d [repeats]]   (default 320, 3)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>

#include "cli/process_tuning.h"
#include "cubemono/lattice/gauge_rotation.h"
#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/numeric/sector_solver.h"
#include "cubemono/numeric/supernodal_ldlt.h"
#include "cubemono/spectrum/sectors.h"

using namespace cubemono;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

struct Times {
  double analyze = 1e300, factor_sigma = 1e300, factor_tau = 1e300, solves = 1e300;
  long negative = -1;
  std::size_t stored = 0, supernodes = 0;
  void keep(double a, double s, double t, double v) {
    analyze = std::min(analyze, a), factor_sigma = std::min(factor_sigma, s), factor_tau = std::min(factor_tau, t), solves = std::min(solves, v);
  }
};

}  // namespace

int main(int argc, char** argv) {
  cli::use_huge_pages(argv);
  cli::keep_freed_memory();
  const int nd = argc > 1 ? std::atoi(argv[1]) : 320;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  if (nd < 4 || repeats < 1 || argc > 3) {
    std::fprintf(stderr, "usage: bench_supernodal [N_d >= 4 [repeats >= 1]]\n");
    return 2;
  }
  auto lattice = std::make_shared<const CubeLattice>(cube_lattice(nd));
  const GaugeField f = gauge_field(lattice, Rational(4));
  const SparseHermitian h = build_hamiltonian(f, HamiltonianKind::Continuum);
  const std::vector<Sector> sectors = symmetry_sectors(f, gauge_rotations(f, sector_operator_indices()));
  const SparseHermitian hs = sector_hamiltonian(h, sectors.front().basis);
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
  Eigen::AMDOrdering<int>()(hs, inverse);
  SparseHermitian a;
  a = hs.selfadjointView<Eigen::Lower>().twistedBy(inverse.inverse());
  a.makeCompressed();
  const double sigma = -1.0, tau = 30.0;  // below the spectrum (H >= 0); inside it (M = 4: about 17 below)
  const Eigen::MatrixXcd b = Eigen::MatrixXcd::Random(a.rows(), 1);
  Times ours, eigen;
  for (int r = 0; r < repeats; ++r) {
    {
      detail::SupernodalLDLT ldlt;
      auto t = std::chrono::steady_clock::now();
      ldlt.analyze(a);
      const double ta = seconds_since(t);
      t = std::chrono::steady_clock::now();
      ldlt.factorize(a, sigma);
      const double ts = seconds_since(t);
      Eigen::MatrixXcd x = b;
      t = std::chrono::steady_clock::now();
      for (int i = 0; i < 20; ++i) ldlt.solve_in_place(x);
      const double tv = seconds_since(t);
      t = std::chrono::steady_clock::now();
      ldlt.factorize(a, tau);
      ours.keep(ta, ts, seconds_since(t), tv);
      ours.negative = ldlt.negative_pivots();
      ours.stored = ldlt.stored_entries();
      ours.supernodes = ldlt.supernodes();
    }
    {
      Eigen::SimplicialLDLT<SparseHermitian, Eigen::Upper, Eigen::NaturalOrdering<int>> ldlt;
      auto t = std::chrono::steady_clock::now();
      ldlt.analyzePattern(a);
      const double ta = seconds_since(t);
      t = std::chrono::steady_clock::now();
      ldlt.setShift(-sigma);
      ldlt.factorize(a);
      const double ts = seconds_since(t);
      Eigen::MatrixXcd x = b;
      t = std::chrono::steady_clock::now();
      for (int i = 0; i < 20; ++i) x = ldlt.solve(x);
      const double tv = seconds_since(t);
      t = std::chrono::steady_clock::now();
      ldlt.setShift(-tau);
      ldlt.factorize(a);
      eigen.keep(ta, ts, seconds_since(t), tv);
      eigen.negative = (ldlt.vectorD().real().array() < 0).count();
    }
  }
  std::printf("sector of N_d = %d, M = 4: %ld states; best of %d\n", nd, static_cast<long>(a.rows()), repeats);
  std::printf("%-26s %9s %13s %13s %11s %9s\n", "", "analyze_s", "factor_sig_s", "factor_tau_s", "20_solves_s", "negative");
  for (auto [name, t] : {std::pair<const char*, Times*>{"cubemono supernodal LDL^H", &ours}, {"Eigen SimplicialLDLT", &eigen}})
    std::printf("%-26s %9.3f %13.3f %13.3f %11.3f %9ld\n", name, t->analyze, t->factor_sigma, t->factor_tau, t->solves, t->negative);
  std::printf("cubemono's factor: %zu supernodes, %zu entries stored\n", ours.supernodes, ours.stored);
  std::printf("ratio Eigen / cubemono: factorization %.1fx, solves %.1fx\n", eigen.factor_sigma / ours.factor_sigma, eigen.solves / ours.solves);
  return 0;
}
