#include <algorithm>
#include <cmath>
#include <tuple>

#include <Eigen/Dense>

#include "cubemono/analysis/butterfly.h"
#include "cubemono/output/analysis_report.h"
#include "test_support.h"

using namespace cubemono;

namespace {

Eigen::VectorXd dense_spectrum(int nd, long M, HamiltonianKind kind) {
  auto lattice = std::make_shared<const CubeLattice>(cube_lattice(nd));
  GaugeField f = gauge_field(lattice, Rational(M));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(Eigen::MatrixXcd(build_hamiltonian(f, kind)), Eigen::EigenvaluesOnly);
  return es.eigenvalues();
}

double max_difference(const std::vector<double>& a, const Eigen::VectorXd& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[static_cast<Eigen::Index>(i)]));
  return d;
}

}  // namespace

// Tolerances: dense Hermitian eigenvalues are backward stable, within a few hundred ulps of the
// matrix scale (|H| <= 4 here), so 1e-11 separates agreement from a missing or moved eigenvalue.
TEST_CASE("butterfly: the sector spectra together are the whole dense spectrum", "[butterfly]") {
  for (auto [nd, M] : {std::pair<int, long>{5, 0}, {5, 7}, {6, 12}, {4, 53}}) {
    INFO("N_d = " << nd << ", M = " << M);
    for (HamiltonianKind kind : {HamiltonianKind::Hofstadter, HamiltonianKind::Onsite}) {
      ButterflyColumn c = full_spectrum(M, nd, kind);
      Eigen::VectorXd exact = dense_spectrum(nd, M, kind);
      REQUIRE(c.energies.size() == static_cast<std::size_t>(exact.size()));
      CHECK(max_difference(c.energies, exact) < 1e-11);
      CHECK(c.flux == Approx(static_cast<double>(M) / (6.0 * (nd - 1) * (nd - 1))));
    }
  }
}

TEST_CASE("butterfly: E -> -E for the bipartite hopping matrix, broken by the onsite terms", "[butterfly]") {
  ButterflyColumn hop = full_spectrum(11, 6, HamiltonianKind::Hofstadter);
  const std::size_t n = hop.energies.size();
  double asymmetry = 0;
  for (std::size_t i = 0; i < n; ++i) asymmetry = std::max(asymmetry, std::abs(hop.energies[i] + hop.energies[n - 1 - i]));
  CHECK(asymmetry < 1e-11);
  ButterflyColumn onsite = full_spectrum(11, 6, HamiltonianKind::Onsite);
  double broken = 0;
  for (std::size_t i = 0; i < n; ++i)
    broken = std::max(broken, std::abs((onsite.energies[i] - 4) + (onsite.energies[n - 1 - i] - 4)));
  CHECK(broken > 1e-3);
}

TEST_CASE("butterfly: flux phi and 2 pi - phi per plaquette have the same spectrum", "[butterfly]") {
  // N_d = 4: the period is 6 * 9 = 54 monopole units.
  for (long M : {1L, 5L, 20L}) {
    ButterflyColumn a = full_spectrum(M, 4, HamiltonianKind::Hofstadter), b = full_spectrum(54 - M, 4, HamiltonianKind::Hofstadter);
    Eigen::VectorXd bv = Eigen::Map<Eigen::VectorXd>(b.energies.data(), static_cast<Eigen::Index>(b.energies.size()));
    CHECK(max_difference(a.energies, bv) < 1e-11);
  }
  ButterflyColumn zero = full_spectrum(0, 4, HamiltonianKind::Hofstadter), full = full_spectrum(54, 4, HamiltonianKind::Hofstadter);
  CHECK(max_difference(zero.energies, Eigen::Map<Eigen::VectorXd>(full.energies.data(), 56)) < 1e-11);
}

TEST_CASE("butterfly: refuses what it does not compute", "[butterfly]") {
  CHECK_THROWS_WITH(full_spectrum(1, 25, HamiltonianKind::Hofstadter), Catch::Contains("N_d = 25"));
  CHECK_THROWS_WITH(full_spectrum(55, 4, HamiltonianKind::Hofstadter), Catch::Contains("M = 55"));
  CHECK_THROWS_AS(full_spectrum(1, 4, HamiltonianKind::Continuum), std::invalid_argument);
  CHECK_THROWS_AS(hofstadter_butterfly(4, 3, 2, HamiltonianKind::Hofstadter), std::invalid_argument);
  std::size_t calls = 0;
  auto columns = hofstadter_butterfly(3, 0, 4, HamiltonianKind::Onsite, [&](std::size_t, std::size_t) { ++calls; });
  CHECK(columns.size() == 5);
  CHECK(calls == 5);
  CHECK(csv_butterfly(columns).rfind("M,flux,energy\n", 0) == 0);
}

TEST_CASE("torus: every plaquette carries 2 pi M / (Lx Ly), exactly, and a tampered link is caught", "[butterfly]") {
  for (auto [lx, ly, M] : {std::tuple<int, int, long>{22, 33, 7}, {3, 5, 4}, {6, 6, 36}, {4, 7, 0}}) {
    TorusField t = torus_field(lx, ly, M);
    CHECK(t.links.size() == static_cast<std::size_t>(2 * lx * ly));
    CHECK(check_torus_flux(t).holds());
  }
  TorusField t = torus_field(5, 4, 3);
  t.phase_over_pi[7] += make_rational(1, 10);
  CHECK(check_torus_flux(t).fails());
  CHECK_THROWS_AS(torus_field(2, 5, 1), std::invalid_argument);
  CHECK_THROWS_WITH(torus_field(5, 5, 26), Catch::Contains("M = 26"));
}

TEST_CASE("torus: the free spectrum, Hofstadter's q = 4 band, and the symmetries of the flux", "[butterfly]") {
  // No field: -2 cos(2 pi k / Lx) - 2 cos(2 pi l / Ly).
  std::vector<double> free;
  for (int k = 0; k < 5; ++k)
    for (int l = 0; l < 6; ++l) free.push_back(-2 * std::cos(2 * M_PI * k / 5) - 2 * std::cos(2 * M_PI * l / 6));
  std::sort(free.begin(), free.end());
  ButterflyColumn zero = torus_spectrum(5, 6, 0);
  CHECK(max_difference(zero.energies, Eigen::Map<Eigen::VectorXd>(free.data(), 30)) < 1e-11);
  // phi = 2 pi / 4 on 8 x 8: four bands of 16 states at the edges, the lowest from -2 sqrt2.
  ButterflyColumn q4 = torus_spectrum(8, 8, 16);
  CHECK(q4.energies.front() == Approx(-2 * std::sqrt(2.0)).margin(1e-12));
  CHECK(q4.energies[16] - q4.energies[15] > 1.0);
  for (int i = 0; i < 15; ++i) CHECK(q4.energies[i + 1] - q4.energies[i] < 0.2);
  // phi and 2 pi - phi; and the same torus with its sides exchanged (another gauge).
  ButterflyColumn a = torus_spectrum(4, 6, 5), b = torus_spectrum(4, 6, 19), c = torus_spectrum(6, 4, 5);
  CHECK(max_difference(a.energies, Eigen::Map<Eigen::VectorXd>(b.energies.data(), 24)) < 1e-11);
  CHECK(max_difference(a.energies, Eigen::Map<Eigen::VectorXd>(c.energies.data(), 24)) < 1e-11);
  CHECK(torus_butterfly(3, 3, 0, 9).size() == 10);
}
