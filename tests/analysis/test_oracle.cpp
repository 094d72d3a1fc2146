#include <algorithm>
#include <cmath>
#include <memory>

#include <Eigen/Dense>

#include "cubemono/analysis/oracle.h"
#include "cubemono/surface/tetrahedron_spectrum.h"
#include "cubemono/output/analysis_report.h"
#include "test_support.h"

using namespace cubemono;

namespace {

// The lowest eigenvalues at N_d = 10, M = 5 (2O: doublets and quartets), seven manifolds, from an
// independent solver: LAPACK-style dense diagonalization of H (Eigen), grouped where neighbours
// differ by less than 1e-6 (||H|| ~ 650: far above the dense rounding, far below the gaps).
std::vector<double> own_values(std::vector<std::size_t>& degeneracy) {
  const GaugeField f = gauge_field(Rational(5), 10);
  const Eigen::VectorXd all =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(Eigen::MatrixXcd(build_hamiltonian(f)), Eigen::EigenvaluesOnly).eigenvalues();
  degeneracy.clear();
  std::vector<double> out;
  for (Eigen::Index i = 0; i < all.size() && degeneracy.size() <= 7; ++i) {
    if (i == 0 || all[i] - all[i - 1] > 1e-6) degeneracy.push_back(0);
    if (degeneracy.size() > 7) break;
    ++degeneracy.back();
    out.push_back(all[i]);
  }
  if (degeneracy.size() > 7) degeneracy.pop_back();
  return out;
}

}  // namespace

TEST_CASE("oracle: a complete list passes, in any order and perturbed within the tolerance", "[oracle]") {
  std::vector<std::size_t> deg;
  std::vector<double> v = own_values(deg);
  std::reverse(v.begin(), v.end());
  for (double& x : v) x += 1e-9;  // an external solver's rounding
  OracleReport r = compare_with_spectrum(v, 5, 10, HamiltonianKind::Continuum, 0);
  CHECK(r.consistent());
  REQUIRE(r.manifolds.size() == deg.size());
  for (std::size_t k = 0; k < deg.size(); ++k) {
    CHECK(r.manifolds[k].found == deg[k]);
    CHECK(r.manifolds[k].match == Match::Complete);
  }
  CHECK(r.max_deviation < 2e-9);
  CHECK(r.tolerance == Approx(1e-8 * 8 * 81));  // 1e-8 times Gershgorin's 8 (N_d - 1)^2
  CHECK(text_oracle(r).find("verdict: PASS") != std::string::npos);
}

TEST_CASE("oracle: names a dropped partner, a cut multiplet, a ghost and a stray value", "[oracle]") {
  std::vector<std::size_t> deg;
  const std::vector<double> v = own_values(deg);
  REQUIRE(deg[1] >= 2);
  {  // drop one partner of the second manifold
    std::vector<double> w = v;
    w.erase(w.begin() + static_cast<long>(deg[0]));
    OracleReport r = compare_with_spectrum(w, 5, 10, HamiltonianKind::Continuum, 0);
    CHECK_FALSE(r.consistent());
    CHECK(r.missing == 1);
    CHECK(r.manifolds[1].match == Match::Missing);
    CHECK(r.manifolds[1].found + 1 == r.manifolds[1].degeneracy);
  }
  {  // stop one value short: the top multiplet is cut
    std::vector<double> w(v.begin(), v.end() - 1);
    OracleReport r = compare_with_spectrum(w, 5, 10, HamiltonianKind::Continuum, 0);
    CHECK_FALSE(r.consistent());
    CHECK(r.cut);
    CHECK(r.missing == 0);
    CHECK(r.manifolds.back().match == Match::Cut);
  }
  {  // a ghost copy of the lowest eigenvalue
    std::vector<double> w = v;
    w.push_back(v[0] + 1e-10);
    OracleReport r = compare_with_spectrum(w, 5, 10, HamiltonianKind::Continuum, 0);
    CHECK(r.extra == 1);
    CHECK(r.manifolds[0].match == Match::Extra);
    CHECK(r.manifolds[0].found == r.manifolds[0].degeneracy + 1);
  }
  {  // a value between two manifolds
    std::vector<double> w = v;
    w.push_back(0.5 * (v[0] + v[deg[0]]));
    OracleReport r = compare_with_spectrum(w, 5, 10, HamiltonianKind::Continuum, 0);
    REQUIRE(r.unmatched.size() == 1);
    CHECK_FALSE(r.consistent());
  }
  {  // the whole lowest manifold missing
    std::vector<double> w(v.begin() + static_cast<long>(deg[0]), v.end());
    OracleReport r = compare_with_spectrum(w, 5, 10, HamiltonianKind::Continuum, 0);
    CHECK(r.manifolds[0].match == Match::Missing);
    CHECK(r.manifolds[0].found == 0);
  }
}

TEST_CASE("oracle: refuses an ambiguous tolerance and empty or oversized lists", "[oracle]") {
  std::vector<std::size_t> deg;
  const std::vector<double> v = own_values(deg);
  CHECK_THROWS_WITH(compare_with_spectrum(v, 5, 10, HamiltonianKind::Continuum, 100.0), Catch::Contains("ambiguous"));
  CHECK_THROWS_AS(compare_with_spectrum({}, 5, 10, HamiltonianKind::Continuum, 0), std::invalid_argument);
  CHECK_THROWS_WITH(compare_with_spectrum(std::vector<double>(9, 1.0), 0, 2, HamiltonianKind::Continuum, 0),
                    Catch::Contains("only 8"));
}

TEST_CASE("oracle: a value beyond the Gershgorin bound is a stray at once, and the rest is solved only as far as it needs",
          "[oracle]") {
  // N_d = 30: the spectrum of the continuum Hamiltonian lies in [0, 8 (N_d - 1)^2] = [0, 6728].
  OracleReport alone = compare_with_spectrum({1e6}, 1, 30, HamiltonianKind::Continuum, 0);
  CHECK(alone.unmatched == std::vector<double>{1e6});
  CHECK(alone.manifolds.empty());
  CHECK(alone.verdict() == Verdict::Fails);
  CHECK(alone.tolerance > 0);
  // The lowest manifold (G1, two states) and the stray: one manifold compared, the stray named.
  const SpectrumResult s = lowest_manifolds(1, 30, 1);
  const double e = s.manifolds[0].energy;
  OracleReport mixed = compare_with_spectrum({e, e, 1e6, -1e6}, 1, 30, HamiltonianKind::Continuum, 0);
  CHECK(mixed.unmatched == std::vector<double>{-1e6, 1e6});
  REQUIRE(mixed.manifolds.size() == 1);
  CHECK(mixed.manifolds[0].match == Match::Complete);
}

TEST_CASE("oracle --surface: the tetrahedron's closed form passes, a dropped partner and a stray are named", "[oracle]") {
  // The values from another code path: the M = 0 mesh spectrum in closed form (the folded
  // triangular-lattice torus, tetrahedron_spectrum.h), the lowest 20 eigenvalues ending at a whole level.
  const int nd = 9;
  std::vector<double> closed = tetrahedron_mesh_eigenvalues(nd - 1);
  std::size_t keep = 20;
  while (keep < closed.size() && closed[keep] - closed[keep - 1] < 1e-9 * closed.back()) ++keep;
  closed.resize(keep);
  OracleReport r = compare_with_surface_spectrum(closed, "tetrahedron", 0, nd, 0);
  CHECK(r.verdict() == Verdict::Holds);
  CHECK(r.surface == "tetrahedron");
  CHECK(r.max_deviation < 1e-9);
  // Drop one partner of the first threefold level and add a value that is no eigenvalue.
  std::vector<double> broken = closed;
  const auto three = std::find_if(r.manifolds.begin(), r.manifolds.end(), [](const OracleManifold& m) { return m.degeneracy == 3; });
  REQUIRE(three != r.manifolds.end());
  broken.erase(std::find_if(broken.begin(), broken.end(), [&](double v) { return std::abs(v - three->energy) < 1e-6; }));
  broken.push_back(closed[3] + 0.5 * (closed[4] - closed[3]) + 1e-3);
  r = compare_with_surface_spectrum(broken, "tetrahedron", 0, nd, 0);
  CHECK(r.verdict() == Verdict::Fails);
  CHECK(r.missing == 1);
  CHECK(r.unmatched.size() == 1);
  CHECK_THROWS_AS(compare_with_surface_spectrum(closed, "cube", 0, nd, 0), std::invalid_argument);
  CHECK_THROWS_AS(compare_with_surface_spectrum(closed, "tetrahedron", 0, 300, 0), std::invalid_argument);
}
