// The checker's own lattice, gauge field, rotations and eigenvectors (certify/independent_*.h)
// against the generator's code paths (lattice/, spectrum/), which only tests may use side by
// side: the same spectrum (gauge invariance), the same labels (the gauge-invariant form of the
// sign rule), and a ball-arithmetic proof of each lowest Landau level equal to the exact branching.
#include <Eigen/Eigenvalues>

#include "cubemono/analysis/lowest_landau_level.h"
#include "cubemono/ball/level_proof.h"
#include "cubemono/certify/independent_eigenvectors.h"
#include "cubemono/certify/independent_lattice.h"
#include "cubemono/group/branching.h"
#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/spectrum/spectrum.h"
#include "test_support.h"

using namespace cubemono;

namespace {

Eigen::VectorXd dense_spectrum(const Eigen::MatrixXcd& m) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(m, Eigen::EigenvaluesOnly).eigenvalues();
}

Eigen::MatrixXcd dense_independent(const checker::IndependentLattice& l) {
  const double scale = static_cast<double>(l.n) * l.n;
  const auto n = static_cast<Eigen::Index>(l.sites.size());
  Eigen::MatrixXcd h = Eigen::MatrixXcd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) h(i, i) = scale * static_cast<double>(l.neighbours[static_cast<std::size_t>(i)].size());
  for (std::size_t e = 0; e < l.links.size(); ++e) {
    const auto z = -scale * std::polar(1.0, -M_PI * static_cast<double>(l.theta[e]) / static_cast<double>(l.D));
    h(l.links[e][0], l.links[e][1]) += z;
    h(l.links[e][1], l.links[e][0]) += std::conj(z);
  }
  return h;
}

// The character table and class operators of the group of M for the ball proof, from the
// generator's character table (tests may) and the checker's own operators.
ball::ClassData class_data(long M, const std::vector<checker::IndependentOperator>& ops) {
  const CubeGroup& g = group_for_monopole(M);
  ball::ClassData c = class_table_data(M);
  for (const auto& cls : g.classes) {
    const Quat& q = g.lifts[cls.front()];
    bool found = false;
    for (const auto& op : ops)
      if (op.q == q || (M % 2 == 0 && op.q == -q)) {
        c.operators.push_back(op.u);
        found = true;
        break;
      }
    REQUIRE(found);
  }
  return c;
}

}  // namespace

TEST_CASE("the independent lattice carries B/n^2 through every plaquette and closes exactly for integer M", "[independent]") {
  for (int nd : {2, 3, 4, 7, 10})
    for (long M : {0L, 1L, 5L, 12L}) {
      INFO("N_d = " << nd << ", M = " << M);
      const checker::IndependentLattice l = checker::independent_lattice(M, nd);
      CHECK(l.sites.size() == cube_site_count(nd));
      CHECK(l.links.size() == static_cast<std::size_t>(12 * (nd - 1) * (nd - 1)));
      CHECK(checker::independent_operators(l).size() == 48);
    }
  CHECK_THROWS_AS(checker::independent_lattice(2, 1), std::invalid_argument);
  CHECK_THROWS_AS(checker::independent_lattice(-1, 5), std::invalid_argument);
}

TEST_CASE("the independent H has the generator's spectrum (another gauge, another site order)", "[independent]") {
  for (int nd : {3, 4, 6})
    for (long M : {0L, 1L, 4L, 7L}) {
      INFO("N_d = " << nd << ", M = " << M);
      const Eigen::VectorXd a = dense_spectrum(dense_independent(checker::independent_lattice(M, nd)));
      const Eigen::VectorXd b = dense_spectrum(Eigen::MatrixXcd(build_hamiltonian(gauge_field(cube_lattice(nd), Rational(M)))));
      REQUIRE(a.size() == b.size());
      CHECK((a - b).cwiseAbs().maxCoeff() < 1e-9 * (nd - 1) * (nd - 1));
    }
}

TEST_CASE("the independent path proves every lowest Landau level equal to the generator's labels and the branching", "[independent]") {
  for (int nd : {5, 6, 8, 9})
    for (long M = 0; M <= 9; ++M) {
      INFO("N_d = " << nd << ", M = " << M);
      const checker::IndependentLattice l = checker::independent_lattice(M, nd);
      const auto ops = checker::independent_operators(l);
      const checker::IndependentSpectrum s = checker::independent_lowest_states(l, static_cast<int>(M) + 1);
      REQUIRE(s.converged);
      // The level's manifolds: the first ones holding M + 1 states.
      std::vector<Eigen::MatrixXcd> level;
      int states = 0;
      for (std::size_t k = 0; k < s.manifolds.size() && states < M + 1; ++k) {
        level.push_back(s.manifolds[k]);
        states += s.degeneracies[k];
      }
      if (states != M + 1) continue;  // the count cuts a multiplet at this coarse N_d
      ball::PhaseTable phases(l.D, ball::kProofPrecision);
      const ball::HermitianBallMatrix h = checker::independent_hamiltonian(l, phases);
      // tau halfway to the next eigenvalue of a dense solve (an independent one).
      const Eigen::VectorXd e = dense_spectrum(dense_independent(l));
      const double top = e[M], next = e[M + 1];
      if (next - top < 1e-6) continue;
      const ball::LevelProof p = ball::prove_level(h, level, ball::Arb(0.5 * (top + next)), class_data(M, ops), M, phases);
      INFO(p.detail);
      REQUIRE(p.separated);
      // The generator's labels of the same manifolds.
      SpectrumOptions o;
      o.keep_vectors = false;
      const SpectrumResult g = lowest_manifolds(M, nd, p.manifolds.size() + 1, o);
      for (const ball::ManifoldProof& m : p.manifolds) {
        const Manifold& gm = g.manifolds[static_cast<std::size_t>(m.first_basis)];
        if (m.decomposition.empty() || m.bases != 1 || !gm.label || gm.degeneracy != static_cast<std::size_t>(m.degeneracy)) continue;
        CHECK(m.decomposition == gm.multiplicity);
      }
      if (p.labelled) CHECK(p.content == branching(M).multiplicity);
    }
}
