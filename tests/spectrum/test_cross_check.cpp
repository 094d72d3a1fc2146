#include <cmath>
#include <thread>

#include "cubemono/spectrum/cross_check.h"
#include "test_support.h"

using namespace cubemono;

namespace {

struct Problem {
  std::shared_ptr<const CubeLattice> lattice;
  GaugeField f;
  std::vector<GaugeRotation> ops;
  SpectrumResult s;
  Problem(int nd, long M, std::size_t count)
      : lattice(std::make_shared<const CubeLattice>(cube_lattice(nd))),
        f(gauge_field(lattice, Rational(M))),
        ops(gauge_rotations(f)),
        s(lowest_manifolds(M, nd, count)) {}
};

}  // namespace

TEST_CASE("the MPFR cross-check confirms every label, and the degeneracies, to high precision", "[projection]") {
  for (auto [nd, M] : {std::pair<int, long>{6, 3}, {7, 2}}) {
    INFO("N_d = " << nd << ", M = " << M);
    Problem p(nd, M, 5);
    CrossCheckOptions o;
    o.bits = 160;
    std::vector<CrossCheck> c = cross_check_labels(p.s, p.f, p.ops, HamiltonianKind::Continuum, o);
    REQUIRE(c.size() == p.s.manifolds.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
      INFO("manifold " << i + 1 << ": " << p.s.manifolds[i].label.value_or("-") << " / " << c[i].label.value_or("-") << " " << c[i].detail);
      CHECK(c[i].agreement == Verdict::Holds);
      CHECK(c[i].label == p.s.manifolds[i].label);
      // 160 bits is 1e-48; the bound is dominated by the allowance d N 2^(40-bits) ~ 1e-32.
      CHECK(c[i].bound < 1e-28);
      CHECK(c[i].integer_distance < c[i].bound);
      // Group theory says the manifold is exactly degenerate: its eigenvalues agree to ~2^-160.
      CHECK(c[i].spread < 1e-40);
      // The refined energy is the double one to within the double residuals (Hermitian: error <= residual).
      CHECK(std::abs(std::stod(c[i].energy) - p.s.manifolds[i].energy) <= 2 * p.s.manifolds[i].max_residual + 1e-12);
      CHECK(c[i].energy.size() >= 30);
    }
  }
}

TEST_CASE("the precision is the one asked for, in bits, and cross-checks at two precisions run at once", "[projection]") {
  Problem p(6, 3, 3);
  std::vector<CrossCheck> at128, at256;
  auto run = [&](int bits, std::vector<CrossCheck>& out) {
    CrossCheckOptions o;
    o.bits = bits;
    o.threads = 1;
    out = cross_check_labels(p.s, p.f, p.ops, HamiltonianKind::Continuum, o);
  };
  std::thread other([&] { run(256, at256); });
  run(128, at128);
  other.join();
  REQUIRE(at128.size() == p.s.manifolds.size());
  REQUIRE(at256.size() == p.s.manifolds.size());
  for (std::size_t i = 0; i < at128.size(); ++i) {
    INFO("manifold " << i + 1);
    CHECK(at128[i].bits == 128);  // two limbs
    CHECK(at256[i].bits == 256);  // four limbs (Boost's digits10 precision made it 257)
    CHECK(at128[i].label == p.s.manifolds[i].label);
    CHECK(at256[i].label == p.s.manifolds[i].label);
    // Each reaches its own rounding floor: the allowance d N 2^(40-bits) sets the bound.
    CHECK(at128[i].bound < 1e-20);
    CHECK(at256[i].bound < 1e-60);
    CHECK(at256[i].bound < at128[i].bound * 1e-30);
    // The two energies agree to the 128-bit one's residual (30 digits printed).
    CHECK(std::abs(std::stod(at128[i].energy) - std::stod(at256[i].energy)) < 1e-12);
    CHECK(at128[i].energy.substr(0, 20) == at256[i].energy.substr(0, 20));
  }
}

TEST_CASE("the refinement recovers the eigenspace from a spoiled basis", "[projection]") {
  Problem p(6, 4, 3);  // T2 at 4.0284 and E at 4.0294: near-degenerate, gap 1.1e-3
  REQUIRE(p.s.manifolds.size() == 3);
  const Manifold& t2 = p.s.manifolds[0];
  REQUIRE(t2.label == "T2");
  // Mix a fifth of the T1 manifold above (columns 5-7) and 1e-3 of the E partner into the T2
  // vectors: the residuals are then of order one and the double label's bound cannot decide.
  Eigen::MatrixXcd w = p.s.solver.vectors.leftCols(3);
  for (int c = 0; c < 3; ++c) w.col(c) += 0.2 * p.s.solver.vectors.col(5 + c);
  w.col(0) += 1e-3 * p.s.solver.vectors.col(3);
  w.col(1) += 1e-3 * p.s.solver.vectors.col(4);
  Eigen::HouseholderQR<Eigen::MatrixXcd> qr(w);
  Eigen::MatrixXcd q = qr.householderQ() * Eigen::MatrixXcd::Identity(w.rows(), 3);
  Eigen::VectorXd values = p.s.solver.values.head(3);
  Eigen::VectorXd residuals(3);
  const SparseComplex h = build_hamiltonian(p.f);
  for (int c = 0; c < 3; ++c) residuals[c] = (h * q.col(c) - values[c] * q.col(c)).norm();
  Manifold spoiled = label_manifold(p.f, p.ops, q, values, residuals, t2.gap_above, t2.gap_above, 0.0);
  CHECK_FALSE(spoiled.label.has_value());
  CrossCheckOptions o;
  o.bits = 128;
  CrossCheck c = cross_check_manifold(p.f, p.ops, HamiltonianKind::Continuum, q, t2.energy,
                                      std::min(t2.gap_below, t2.gap_above), p.s.solver.residual_tolerance, "T2", o);
  INFO(c.detail);
  CHECK(c.label == "T2");
  CHECK(c.agreement == Verdict::Holds);
  CHECK(c.bound < 1e-15);
  CHECK(c.iterations > 3);
}

TEST_CASE("the cross-check works for the Hofstadter and onsite Hamiltonians too", "[projection]") {
  for (HamiltonianKind kind : {HamiltonianKind::Hofstadter, HamiltonianKind::Onsite}) {
    auto lattice = std::make_shared<const CubeLattice>(cube_lattice(6));
    GaugeField f = gauge_field(lattice, Rational(5));
    SpectrumOptions so;
    so.kind = kind;
    SpectrumResult s = lowest_manifolds(5, 6, 3, so);
    CrossCheckOptions o;
    o.bits = 96;
    for (const CrossCheck& c : cross_check_labels(s, f, gauge_rotations(f), kind, o)) {
      CHECK(c.agreement == Verdict::Holds);
      CHECK(c.bound < 1e-10);
    }
  }
}

TEST_CASE("the cross-check refuses what it cannot use", "[projection]") {
  auto lattice = std::make_shared<const CubeLattice>(cube_lattice(5));
  GaugeField f = gauge_field(lattice, Rational(1));
  std::vector<GaugeRotation> ops = gauge_rotations(f);
  SpectrumOptions lean;
  lean.keep_vectors = false;
  SpectrumResult s = lowest_manifolds(1, 5, 2, lean);
  CHECK_THROWS_WITH(cross_check_labels(s, f, ops, HamiltonianKind::Continuum), Catch::Contains("no eigenvectors"));
  SpectrumResult full = lowest_manifolds(1, 5, 2);
  CrossCheckOptions bad;
  bad.bits = 32;
  CHECK_THROWS_WITH(cross_check_labels(full, f, ops, HamiltonianKind::Continuum, bad), Catch::Contains("32 bits"));
}
