#include <Eigen/Dense>

#include "cubemono/group/branching.h"
#include "cubemono/lattice/gauge_rotation.h"
#include "cubemono/lattice/lattice_checks.h"
#include "cubemono/lattice/hamiltonian.h"
#include "test_support.h"

using namespace cubemono;

namespace {

// Multiplicities of the irreps in the span of the columns of w (orthonormal), from the traces of
// the gauge-modified rotations restricted to it. Double precision: the traces of unitary
// operators on a few states carry errors near 1e-12 here, so 1e-6 separates integers safely.
std::vector<long> decompose_subspace(const GaugeField& f, const std::vector<GaugeRotation>& ops, const Eigen::MatrixXcd& w) {
  const CubeGroup& g = cached_binary_octahedral();
  const CharacterTable& t = cached_character_table(g);
  std::vector<std::complex<double>> chi;
  for (const auto& cls : g.classes) {
    const GaugeRotation& u = ops[cls.front()];
    Eigen::MatrixXcd uw(w.rows(), w.cols());
    for (Eigen::Index i = 0; i < w.rows(); ++i) uw.row(u.image[i]) = w.row(i) * unit_phase(u.phase[u.image[i]], f.D);
    chi.push_back((w.adjoint() * uw).trace());
  }
  std::vector<long> n;
  for (std::size_t i = 0; i < t.irr.size(); ++i) {
    std::complex<double> s = 0;
    for (std::size_t c = 0; c < chi.size(); ++c) s += static_cast<double>(t.class_sizes[c]) * t.irr[i][c].to_double() * chi[c];
    s /= static_cast<double>(t.order);
    long m = std::lround(s.real());
    REQUIRE(std::abs(s - std::complex<double>(m, 0)) < 1e-6);
    n.push_back(m);
  }
  return n;
}

// The branching of M in 2O irrep order (O's irreps are the first five of 2O's).
std::vector<long> table_iv(long M) {
  std::vector<long> m = branching(M).multiplicity;
  m.resize(8, 0);
  return m;
}

}  // namespace

TEST_CASE("gauge-modified rotations pass every exact check on a sample of N_d and M", "[gauge_rotation]") {
  for (int nd : {2, 3, 4, 7, 10}) {
    CubeLattice l = cube_lattice(nd);
    for (long M : {0L, 1L, 2L, 3L, 6L, 11L, 30L}) {
      GaugeField f = gauge_field(l, Rational(M));
      std::vector<GaugeRotation> ops = gauge_rotations(f);
      REQUIRE(ops.size() == 48);
      const CheckList checks = gauge_rotation_checks(f, ops);
      CHECK(checks.size() == 5u);  // a list that came back empty would pass the loop
      for (const Check& c : checks.checks()) {
        INFO("N_d = " << nd << ", M = " << M << ": " << c.name << " " << c.detail);
        CHECK(c.holds());
      }
    }
  }
}

TEST_CASE("lattice_checks: pass for integer M, fail with the plaquette named for M = 1/2", "[gauge_rotation]") {
  CHECK(lattice_checks(Rational(4), 6).verdict() == Verdict::Holds);
  CheckList r = lattice_checks(make_rational(1, 2), 6);
  CHECK(r.verdict() == Verdict::Fails);
  bool named = false;
  for (const Check& c : r.checks()) named = named || (c.fails() && c.name.find("plaquette 127 on face x=-1/2") != std::string::npos);
  CHECK(named);
  CHECK_THROWS_AS(gauge_rotations(gauge_field(cube_lattice(4), make_rational(1, 2))), std::invalid_argument);
}

TEST_CASE("the relations leave one sign: -C4 satisfies them too and differs on the top face by pi", "[gauge_rotation]") {
  CubeLattice l = cube_lattice(5);
  for (long M : {1L, 4L}) {
    GaugeField f = gauge_field(l, Rational(M));
    auto [c4, c3] = gauge_generators(f);
    auto [c4f, c3f] = gauge_generators(f, true);
    CHECK(c4f.phase[0] == reduce_phase(c4.phase[0] + f.D, f.D));
    CHECK(same_operator(c3, c3f));
    std::vector<GaugeRotation> flipped = gauge_rotations(f, true);
    const std::vector<Check> lines = gauge_rotation_checks(f, flipped).checks();
    CHECK(lines[1].holds());  // relations
    CHECK(lines[3].holds());  // group law
    CHECK(lines[4].fails());  // but not the continuum fixed-point rule
  }
}

TEST_CASE("a corrupted operator fails the link-by-link commutation check", "[gauge_rotation]") {
  GaugeField f = gauge_field(cube_lattice(4), Rational(2));
  std::vector<GaugeRotation> ops = gauge_rotations(f);
  GaugeRotation u = ops[5];
  CHECK(check_commutes_with_hamiltonian(f, u).holds());
  u.phase[3] = reduce_phase(u.phase[3] + 1, f.D);
  CHECK(check_commutes_with_hamiltonian(f, u).fails());
}

TEST_CASE("the derived sign reproduces Table IV: LLL labels at N_d = 8 for M = 0..12", "[gauge_rotation]") {
  CubeLattice l = cube_lattice(8);
  for (long M = 0; M <= 12; ++M) {
    GaugeField f = gauge_field(l, Rational(M));
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(Eigen::MatrixXcd(build_hamiltonian(f)));
    REQUIRE(es.info() == Eigen::Success);
    // The lowest M+1 states are the broadened LLL: the gap to the next state exceeds 1 here.
    CHECK(es.eigenvalues()[M + 1] - es.eigenvalues()[M] > 1.0);
    Eigen::MatrixXcd lll = es.eigenvectors().leftCols(M + 1);
    INFO("M = " << M);
    CHECK(decompose_subspace(f, gauge_rotations(f), lll) == table_iv(M));
    if (M == 0 || M == 1 || M == 2) {
      // The other sign swaps A1/A2, T1/T2, G1/G2: it would contradict the paper.
      CHECK(decompose_subspace(f, gauge_rotations(f, true), lll) != table_iv(M));
    }
  }
}

TEST_CASE("gauge_rotations of chosen elements: each equal to the full set's, the others left empty", "[gauge_rotation]") {
  // The full set is built breadth first over all 48 words; the selection builds only the words of
  // the chosen elements and their prefixes. Both must give the same operators, and a dropped prefix
  // must not be left half-built.
  for (long M : {0L, 3L, 4L}) {
    GaugeField f = gauge_field(cube_lattice(5), Rational(M));
    const std::vector<GaugeRotation> all = gauge_rotations(f);
    const std::vector<int> chosen = {47, 5, 0, 31, 17};
    const std::vector<GaugeRotation> some = gauge_rotations(f, chosen);
    // The same from generators solved beforehand (what spectrum does for its two sets).
    const std::vector<GaugeRotation> from_generators = gauge_rotations(f, gauge_generators(f), chosen);
    REQUIRE(some.size() == 48);
    REQUIRE(from_generators.size() == 48);
    for (int e = 0; e < 48; ++e) {
      INFO("M = " << M << ", element " << e);
      if (std::find(chosen.begin(), chosen.end(), e) != chosen.end()) {
        CHECK(same_operator(some[e], all[e]));
        CHECK(same_operator(from_generators[e], all[e]));
        CHECK(some[e].element == all[e].element);
        CHECK(some[e].class_name == all[e].class_name);
      } else {
        CHECK(some[e].image.empty());
        CHECK(some[e].phase.empty());
      }
    }
  }
  GaugeField f = gauge_field(cube_lattice(3), Rational(1));
  CHECK_THROWS_AS(gauge_rotations(f, std::vector<int>{48}), std::invalid_argument);
  CHECK_THROWS_AS(gauge_rotations(f, std::vector<int>{-1}), std::invalid_argument);
}
