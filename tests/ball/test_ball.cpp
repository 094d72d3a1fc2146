// The ball-arithmetic kernel against matrices whose spectra are known in closed form, and against
// dense double-precision diagonalization on the checker's own lattice.
#include <cmath>

#include <Eigen/Eigenvalues>

#include "cubemono/ball/inertia.h"
#include "cubemono/ball/level_proof.h"
#include "cubemono/ball/subspace.h"
#include "test_support.h"

using namespace cubemono;
using namespace cubemono::ball;

namespace {

// The cycle of L sites with flux phi = pi k / D through it, as one link of phase k:
// H = 2 I - (T e^{i phi} + h.c.) with eigenvalues 2 - 2 cos((2 pi j + phi) / L), j = 0..L-1.
HermitianBallMatrix cycle(int L, long long k, PhaseTable& phases) {
  HermitianBallMatrix h(L, kProofPrecision);
  for (int i = 0; i < L; ++i) h.add_diagonal(i, 2);
  for (int i = 0; i + 1 < L; ++i) h.add_pair(i, i + 1, -1, 0, phases);
  h.add_pair(L - 1, 0, -1, k, phases);  // H_{L-1,0} = -exp(i pi k/D): the whole flux on one link
  h.finish();
  return h;
}

std::vector<double> cycle_spectrum(int L, double phi) {
  std::vector<double> out;
  for (int j = 0; j < L; ++j) out.push_back(2 - 2 * std::cos((2 * M_PI * j + phi) / L));
  std::sort(out.begin(), out.end());
  return out;
}

Eigen::MatrixXcd dense(const HermitianBallMatrix& h) {
  Eigen::MatrixXcd m = Eigen::MatrixXcd::Zero(h.size(), h.size());
  for (int i = 0; i < h.size(); ++i)
    for (std::size_t e = 0; e < h.columns(i).size(); ++e) {
      const acb_srcptr z = h.values(i)[e].get();
      m(i, h.columns(i)[e]) = {arf_get_d(arb_midref(acb_realref(z)), ARF_RND_NEAR), arf_get_d(arb_midref(acb_imagref(z)), ARF_RND_NEAR)};
    }
  return m;
}

}  // namespace

TEST_CASE("phases are balls that hold exp(i pi k / D)", "[ball]") {
  PhaseTable phases(12, kProofPrecision);
  for (long long k : {0LL, 1LL, 5LL, 12LL, 23LL, -7LL, 100LL}) {
    const Acb& z = phases(k);
    Arb re(std::cos(M_PI * static_cast<double>(k) / 12)), im(std::sin(M_PI * static_cast<double>(k) / 12));
    // The double values are within 1e-15 of the balls' centres, and the balls are tiny.
    arb_add_error_2exp_si(re.get(), -48);
    arb_add_error_2exp_si(im.get(), -48);
    CHECK(arb_overlaps(acb_realref(z.get()), re.get()));
    CHECK(arb_overlaps(acb_imagref(z.get()), im.get()));
    CHECK(mag_cmp_2exp_si(arb_radref(acb_realref(z.get())), -120) < 0);
  }
  // exp(i pi) = -1 exactly inside the ball; exp(i pi / 2) = i.
  CHECK(arb_contains_si(acb_realref(phases(12).get()), -1));
  CHECK(arb_contains_zero(acb_imagref(phases(6).get())) == 0);
  CHECK(arb_contains_si(acb_imagref(phases(6).get()), 1));
}

TEST_CASE("Sylvester's count in ball arithmetic equals the closed-form count of a cycle with flux", "[ball]") {
  PhaseTable phases(60, kProofPrecision);
  for (int L : {3, 7, 20, 64})
    for (long long k : {0LL, 7LL, 30LL, 59LL}) {
      const HermitianBallMatrix h = cycle(L, k, phases);
      const std::vector<double> exact = cycle_spectrum(L, M_PI * static_cast<double>(k) / 60);
      // Between consecutive distinct eigenvalues the count is the number below.
      for (std::size_t j = 0; j + 1 < exact.size(); ++j) {
        if (exact[j + 1] - exact[j] < 1e-6) continue;
        // Not the midpoint: for some j it is 2, where the first pivot (H_00 - tau) is exactly 0 and
        // the unpivoted LDL^H is undecided (the next test).
        const double tau = 0.4 * exact[j] + 0.6 * exact[j + 1];
        INFO("L = " << L << ", k = " << k << ", tau = " << tau);
        const InertiaCount c = eigenvalues_below(h, Arb(tau));
        REQUIRE(c.below.has_value());
        CHECK(*c.below == static_cast<long>(j + 1));
      }
      CHECK(*eigenvalues_below(h, Arb(-0.5)).below == 0);
      CHECK(*eigenvalues_below(h, Arb(4.5)).below == L);
    }
}

TEST_CASE("a shift on an eigenvalue gives a count that brackets it, never a wrong statement", "[ball]") {
  PhaseTable phases(1, kProofPrecision);
  // Flux 0: the eigenvalue 0 of the constant vector is exact; at tau = 0 the count may take it or
  // not, and the error bound e says so: #{lambda < -e} = 0 <= count <= #{lambda < e} = 1.
  const HermitianBallMatrix h = cycle(8, 0, phases);
  const InertiaCount c = eigenvalues_below(h, Arb(0.0));
  if (c.below) {
    CHECK(*c.below >= 0);
    CHECK(*c.below <= 1);
    CHECK(c.error < 1e-12);
  }
  // The level proof does not accept it: the lowest state is not below tau - e.
  Eigen::MatrixXcd x = Eigen::MatrixXcd::Constant(8, 1, 1 / std::sqrt(8.0));
  ClassData trivial;
  trivial.order = 1;
  trivial.class_sizes = {1};
  trivial.irrep_names = {"A"};
  trivial.dimensions = {1};
  trivial.spinorial = {false};
  trivial.characters = {{QSqrt2(1)}};
  PhasePermutation identity;
  for (int i = 0; i < 8; ++i) {
    identity.image.push_back(i);
    identity.phase.push_back(0);
  }
  trivial.operators = {identity};
  const LevelProof p = prove_level(h, {x}, Arb(0.0), trivial, 0, phases);
  CHECK(!p.separated);
}

TEST_CASE("Kahan's enclosure holds the exact eigenvalue, and its radius follows the basis's error", "[ball]") {
  const int L = 40;
  PhaseTable phases(60, kProofPrecision);
  const HermitianBallMatrix h = cycle(L, 13, phases);
  const double phi = M_PI * 13 / 60.0;
  // The exact eigenvector of j = 3: x_m = exp(i (2 pi j + phi) m / L) / sqrt L (with the flux on
  // the last link, the gauge puts it in the boundary condition).
  for (double noise : {0.0, 1e-9, 1e-5}) {
    Eigen::MatrixXcd x(L, 1);
    for (int m = 0; m < L; ++m) x(m, 0) = std::polar(1.0 / std::sqrt(double(L)), (2 * M_PI * 3 + phi) * m / L) + (m == 5 ? noise : 0.0);
    const Subspace s(h, x);
    REQUIRE(s.usable());
    Arb exact(2 - 2 * std::cos((2 * M_PI * 3 + phi) / L));
    arb_add_error_2exp_si(exact.get(), -50);
    INFO("noise " << noise << ": " << interval_text(s.enclosure()));
    CHECK(arb_overlaps(s.enclosure().get(), exact.get()));
    // The radius is of the order of the residual: 2 |noise| at most, rounding otherwise.
    const double radius = mag_get_d(arb_radref(s.enclosure().get()));
    CHECK(radius <= 4 * noise + 1e-13);
  }
  // A vector far from every eigenvector: the Gram defect is fine, the enclosure is wide.
  Eigen::MatrixXcd bad = Eigen::MatrixXcd::Zero(L, 1);
  bad(0, 0) = 1;
  const Subspace wide(h, bad);
  REQUIRE(wide.usable());
  CHECK(mag_get_d(arb_radref(wide.enclosure().get())) > 0.5);
  // Not near-orthonormal: refused.
  Eigen::MatrixXcd twice = Eigen::MatrixXcd::Zero(L, 2);
  twice(0, 0) = twice(0, 1) = 1;
  CHECK(!Subspace(h, twice).usable());
}

TEST_CASE("Sylvester's count in ball arithmetic equals a dense solve's on a random Hermitian pattern", "[ball]") {
  // A ring with chords and random integer weights and phases: fill-in in the LDL^H, so the
  // elimination tree's pattern is exercised, against LAPACK-style dense eigenvalues.
  PhaseTable phases(17, kProofPrecision);
  const int n = 30;
  HermitianBallMatrix h(n, kProofPrecision);
  unsigned seed = 12345;
  auto next = [&]() { return seed = seed * 1103515245u + 12345u, static_cast<long>((seed >> 16) % 7); };
  for (int i = 0; i < n; ++i) h.add_diagonal(i, 6 + next());
  for (int i = 0; i < n; ++i) {
    h.add_pair(i, (i + 1) % n, -1 - next() % 3, next(), phases);
    if (i % 3 == 0) h.add_pair(i, (i + 7) % n, -1, next() + 3, phases);
  }
  h.finish();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> dense_solve(dense(h));
  const Eigen::VectorXd e = dense_solve.eigenvalues();
  for (int j = 0; j + 1 < n; ++j) {
    if (e[j + 1] - e[j] < 1e-8) continue;
    const InertiaCount c = eigenvalues_below(h, Arb(0.5 * (e[j] + e[j + 1])));
    REQUIRE(c.below.has_value());
    CHECK(*c.below == j + 1);
  }
}

TEST_CASE("prove_level proves a separated level of a cycle and refuses a level that misses a state", "[ball]") {
  // Flux pi/2 through a 12-cycle: eigenvalues 2 - 2 cos((2 pi j + pi/2)/12), all simple; with the
  // trivial group every manifold's content is its degeneracy times A.
  const int L = 12;
  PhaseTable phases(2, kProofPrecision);
  const HermitianBallMatrix h = cycle(L, 1, phases);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> solve(dense(h));
  ClassData trivial;
  trivial.order = 1;
  trivial.class_sizes = {1};
  trivial.irrep_names = {"A"};
  trivial.dimensions = {1};
  trivial.spinorial = {false};
  trivial.characters = {{QSqrt2(1)}};
  PhasePermutation identity;
  for (int i = 0; i < L; ++i) {
    identity.image.push_back(i);
    identity.phase.push_back(0);
  }
  trivial.operators = {identity};
  std::vector<Eigen::MatrixXcd> bases;
  for (int k = 0; k < 3; ++k) bases.push_back(solve.eigenvectors().col(k));
  const double tau = 0.5 * (solve.eigenvalues()[2] + solve.eigenvalues()[3]);
  const LevelProof p = prove_level(h, bases, Arb(tau), trivial, 0, phases);
  INFO(p.detail);
  REQUIRE(p.separated);
  REQUIRE(p.labelled);
  CHECK(p.content == std::vector<long>{3});
  CHECK(p.states == 3);
  for (int k = 0; k < 3; ++k) {
    Arb exact(solve.eigenvalues()[k]);
    arb_add_error_2exp_si(exact.get(), -40);
    CHECK(arb_overlaps(p.manifolds[static_cast<std::size_t>(k)].energy.get(), exact.get()));
  }
  CHECK(p.gap_lower > 0.9 * (solve.eigenvalues()[3] - solve.eigenvalues()[2]) * 0.5);
  // Two of the three states below tau: the count refuses the level.
  bases.pop_back();
  const LevelProof missing = prove_level(h, bases, Arb(tau), trivial, 0, phases);
  CHECK(!missing.separated);
  CHECK(missing.detail.find("3 eigenvalues lie below the shift") != std::string::npos);
  // tau inside the level: refused before any count.
  const LevelProof inside = prove_level(h, bases, Arb(solve.eigenvalues()[0]), trivial, 0, phases);
  CHECK(!inside.separated);
}
