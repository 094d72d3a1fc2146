#include <algorithm>
#include <cstdio>
#include <map>
#include <tuple>

#include "cubemono/group/branching.h"
#include "cubemono/group/character_table.h"
#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/numeric/multiplet_span.h"
#include "cubemono/output/format.h"
#include "cubemono/output/spectrum_report.h"
#include "cubemono/spectrum/irrep_sectors.h"
#include "cubemono/spectrum/sectors.h"
#include "cubemono/spectrum/spectrum.h"
#include "test_support.h"

using namespace cubemono;

TEST_CASE("Table III: all 100 entries at N_d = 18 (energies to 3 decimals, labels, degeneracies)", "[spectrum]") {
  auto rows = test::reference_rows("table3_spectrum.txt");
  REQUIRE(rows.size() == 100);
  std::map<long, SpectrumResult> columns;
  for (long M = 0; M <= 9; ++M) {
    columns[M] = lowest_manifolds(M, 18, 10);
    REQUIRE(columns[M].solver.status == SolverStatus::Converged);
    REQUIRE(columns[M].manifolds.size() == 10);
  }
  for (const auto& row : rows) {
    long M = std::stol(row[0]);
    std::size_t k = std::stoul(row[1]) - 1;
    const Manifold& m = columns[M].manifolds[k];
    // fixed() as the reports print it: an energy zero to rounding (M = 0's constant state) is
    // "0.000" whichever sign the rounding gave it.
    const std::string energy = fixed(m.energy, 3);
    INFO("M = " << M << ", manifold " << k + 1 << ": " << energy << " " << m.label.value_or("-") << " (" << m.degeneracy << ")");
    CHECK(energy == row[2]);
    CHECK(m.label == row[3]);
    CHECK(std::to_string(m.degeneracy) == row[4]);
    CHECK(m.label_bound < 1e-6);
  }
}

TEST_CASE("M = 4 at N_d = 18: T2 and E are near-degenerate, separate, and each certified", "[spectrum]") {
  SpectrumResult s = lowest_manifolds(4, 18, 3);
  REQUIRE(s.manifolds.size() == 3);
  const Manifold &t2 = s.manifolds[0], &e = s.manifolds[1];
  CHECK(t2.label == "T2");
  CHECK(e.label == "E");
  CHECK(t2.near_degenerate);
  CHECK(e.near_degenerate);
  CHECK_FALSE(s.manifolds[2].near_degenerate);
  CHECK(t2.gap_above == Approx(0.000763).margin(2e-6));
  // The gap is ten thousand times the bound needed to tell the two apart.
  CHECK(t2.label_bound < 1e-6);
}

TEST_CASE("the sector solver, by spectrum's sectors or by irrep rows, and the full-matrix solver agree", "[spectrum]") {
  // N_d = 12: the rows are solved densely; N_d = 30 (rows of 200 to 650 states): by Lanczos.
  for (auto [nd, M, rows] : {std::tuple<int, long, bool>{12, 0, false}, {12, 3, false}, {12, 8, false}, {12, 0, true}, {12, 3, true},
                             {30, 4, true}, {30, 5, true}, {30, 4, false}}) {
    SpectrumOptions full, by;
    full.method = SolverMethod::Full;
    by.method = rows ? SolverMethod::Rows : SolverMethod::Sectors;
    SpectrumResult a = lowest_manifolds(M, nd, 6, by), b = lowest_manifolds(M, nd, 6, full);
    REQUIRE(a.solver.status == SolverStatus::Converged);
    // By default even M is solved in one row of each irrep too (spectrum_sectors), odd M by C4 and U_x.
    CHECK((a.solver.detail.find("one row of each irrep") != std::string::npos) == (rows || M % 2 == 0));
    REQUIRE(a.manifolds.size() == b.manifolds.size());
    for (std::size_t i = 0; i < a.manifolds.size(); ++i) {
      INFO("N_d = " << nd << ", M = " << M << (rows ? " by rows" : " by spectrum's sectors") << ", manifold " << i);
      CHECK(a.manifolds[i].degeneracy == b.manifolds[i].degeneracy);
      // Both converge to residuals below 1e-12 ||H|| (about 1e-9 here): energies agree far better than 1e-7.
      CHECK(std::abs(a.manifolds[i].energy - b.manifolds[i].energy) < 1e-7);
      CHECK(a.manifolds[i].label == b.manifolds[i].label);
    }
  }
}

TEST_CASE("onsite = continuum / (N_d-1)^2, and Hofstadter manifolds are labelled", "[spectrum]") {
  SpectrumOptions onsite;
  onsite.kind = HamiltonianKind::Onsite;
  SpectrumResult c = lowest_manifolds(5, 10, 4), o = lowest_manifolds(5, 10, 4, onsite);
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK(o.manifolds[i].energy * 81.0 == Approx(c.manifolds[i].energy).epsilon(1e-10));
    CHECK(o.manifolds[i].label == c.manifolds[i].label);
  }
  SpectrumOptions hof;
  hof.kind = HamiltonianKind::Hofstadter;
  SpectrumResult h = lowest_manifolds(24, 12, 6, hof);
  REQUIRE(h.solver.status == SolverStatus::Converged);
  for (const Manifold& m : h.manifolds) {
    CHECK(m.label.has_value());
    CHECK(m.energy >= -4.0);  // Gershgorin: |A_U| row sums are at most 4
  }
}

TEST_CASE("a basis that is not an invariant subspace is reported unresolved, never forced", "[spectrum]") {
  auto lattice = std::make_shared<const CubeLattice>(cube_lattice(6));
  GaugeField f = gauge_field(lattice, Rational(3));
  std::vector<GaugeRotation> ops = gauge_rotations(f);
  Eigen::MatrixXcd random = Eigen::MatrixXcd::Random(lattice->sites.size(), 4);
  Eigen::HouseholderQR<Eigen::MatrixXcd> qr(random);
  Eigen::MatrixXcd basis = qr.householderQ() * Eigen::MatrixXcd::Identity(lattice->sites.size(), 4);
  Eigen::VectorXd values = Eigen::VectorXd::Constant(4, 3.0), residuals = Eigen::VectorXd::Constant(4, 1e-14);
  // Claimed tiny residuals, so the bound is small and the non-integer traces decide.
  Manifold m = label_manifold(f, ops, basis, values, residuals, 1.0, 1.0, 0.0);
  CHECK_FALSE(m.label.has_value());
  CHECK(m.multiplicity.empty());
  CHECK(m.traces.size() == 8);
  CHECK_FALSE(m.detail.empty());
  // And a large residual makes the bound itself too large to decide.
  Manifold loose = label_manifold(f, ops, basis, values, Eigen::VectorXd::Constant(4, 0.5), 1.0, 1.0, 0.0);
  CHECK_FALSE(loose.label.has_value());
  CHECK(loose.label_bound >= 0.5);
}

TEST_CASE("C4 sectors: orthonormal bases spanning the space, eigenvectors of C4", "[spectrum]") {
  for (int nd : {5, 6}) {
    auto lattice = std::make_shared<const CubeLattice>(cube_lattice(nd));
    GaugeField f = gauge_field(lattice, Rational(nd == 5 ? 3 : 2));
    std::vector<GaugeRotation> ops = gauge_rotations(f);
    const GaugeRotation* c4 = &ops.at(element_index(cached_binary_octahedral(), generator_q4()));
    std::vector<Sector> sectors = c4_sectors(f, *c4);
    std::size_t total = 0;
    for (const Sector& s : sectors) {
      Eigen::MatrixXcd b = Eigen::MatrixXcd(s.basis);
      total += b.cols();
      CHECK((b.adjoint() * b - Eigen::MatrixXcd::Identity(b.cols(), b.cols())).cwiseAbs().maxCoeff() < 1e-14);
      Eigen::MatrixXcd ub(b.rows(), b.cols());
      for (Eigen::Index i = 0; i < b.rows(); ++i) ub.row(c4->image[i]) = b.row(i) * unit_phase(c4->phase[c4->image[i]], f.D);
      CHECK((ub - s.eigenvalue * b).cwiseAbs().maxCoeff() < 1e-14);
    }
    CHECK(total == lattice->sites.size());
    // Only the real eigenvalues' sectors (+-1 for even M, none for odd M): the same ones.
    const std::vector<Sector> real = c4_sectors(f, *c4, true);
    std::size_t r = 0;
    for (const Sector& s : sectors) {
      if (std::abs(s.eigenvalue.imag()) > 1e-9) continue;
      REQUIRE(r < real.size());
      CHECK(real[r].eigenvalue == s.eigenvalue);
      CHECK(Eigen::MatrixXcd(real[r].basis) == Eigen::MatrixXcd(s.basis));
      ++r;
    }
    CHECK(r == real.size());
    CHECK(real.size() == (nd == 5 ? 0u : 2u));
  }
}

TEST_CASE("U_x splits the self-conjugate C4 sectors: orthonormal halves, eigenvectors of C4 and U_x", "[spectrum]") {
  for (auto [nd, M] : {std::pair<int, long>{5, 2}, {6, 4}, {7, 3}}) {
    INFO("N_d = " << nd << ", M = " << M);
    auto lattice = std::make_shared<const CubeLattice>(cube_lattice(nd));
    GaugeField f = gauge_field(lattice, Rational(M));
    std::vector<GaugeRotation> ops = gauge_rotations(f);
    const CubeGroup& g = cached_binary_octahedral();
    const GaugeRotation& c4 = ops.at(element_index(g, generator_q4()));
    const GaugeRotation& cx = ops.at(element_index(g, Quat{QSqrt2(), QSqrt2(1), QSqrt2(), QSqrt2()}));
    auto apply = [&](const GaugeRotation& u, const Eigen::MatrixXcd& b) {
      Eigen::MatrixXcd ub(b.rows(), b.cols());
      for (Eigen::Index i = 0; i < b.rows(); ++i) ub.row(u.image[i]) = b.row(i) * unit_phase(u.phase[u.image[i]], f.D);
      return ub;
    };
    std::vector<Sector> sectors = symmetry_sectors(f, ops);
    // Even M: two real C4 eigenvalues split in two, one conjugate pair; odd M: two conjugate pairs.
    CHECK(sectors.size() == (M % 2 == 0 ? 6u : 4u));
    std::size_t total = 0, split = 0, mirrored = 0;
    Eigen::MatrixXcd all(lattice->sites.size(), 0);
    for (const Sector& s : sectors) {
      Eigen::MatrixXcd b = Eigen::MatrixXcd(s.basis);
      total += b.cols();
      Eigen::MatrixXcd joined(all.rows(), all.cols() + b.cols());
      joined << all, b;
      all = joined;
      // Sums of a few unit phases in double precision: exact to a few ulps.
      CHECK((b.adjoint() * b - Eigen::MatrixXcd::Identity(b.cols(), b.cols())).cwiseAbs().maxCoeff() < 1e-14);
      CHECK((apply(c4, b) - s.eigenvalue * b).cwiseAbs().maxCoeff() < 1e-14);
      if (s.c2x_eigenvalue != 0) {
        ++split;
        CHECK(std::abs(s.eigenvalue.imag()) < 1e-14);
        CHECK((apply(cx, b) - s.c2x_eigenvalue * b).cwiseAbs().maxCoeff() < 1e-14);
      }
      if (s.mirror_of >= 0) ++mirrored;
    }
    CHECK(total == lattice->sites.size());
    CHECK(split == (M % 2 == 0 ? 4u : 0u));
    CHECK(mirrored == (M % 2 == 0 ? 1u : 2u));
    // Together the sectors are one orthonormal basis of the whole space.
    CHECK((all.adjoint() * all - Eigen::MatrixXcd::Identity(all.cols(), all.cols())).cwiseAbs().maxCoeff() < 1e-13);
  }
}

TEST_CASE("irrep rows, and spectrum's sectors for even M: one row of each irrep of O or 2O, checked against the 48 stored operators", "[spectrum]") {
  // The rows are built from C4 and C3 alone, orbit by orbit, and spectrum's T1 and T2 sectors
  // from C4 and U_x, their irreps read off the characters; the checks use every operator of
  // gauge_rotations (each the product of the generators along its own word) directly.
  for (auto [nd, M, mixed] : {std::tuple<int, long, bool>{5, 2, false}, {6, 4, false}, {7, 3, false}, {6, 1, false}, {8, 0, false},
                              {5, 2, true}, {6, 4, true}, {8, 0, true}, {7, 6, true}}) {
    INFO("N_d = " << nd << ", M = " << M << (mixed ? ", spectrum_sectors" : ", irrep_sectors"));
    auto lattice = std::make_shared<const CubeLattice>(cube_lattice(nd));
    GaugeField f = gauge_field(lattice, Rational(M));
    std::vector<GaugeRotation> ops = gauge_rotations(f);
    const CubeGroup& g = cached_binary_octahedral();
    const CharacterTable& table = cached_character_table(g);
    const std::size_t n = lattice->sites.size();
    auto apply = [&](const GaugeRotation& u, const Eigen::MatrixXcd& b) {
      Eigen::MatrixXcd ub(b.rows(), b.cols());
      for (Eigen::Index i = 0; i < b.rows(); ++i) ub.row(u.image[i]) = b.row(i) * unit_phase(u.phase[u.image[i]], f.D);
      return ub;
    };
    const std::vector<Sector> sectors = mixed ? spectrum_sectors(f, ops) : irrep_sectors(f, ops);
    CHECK(sectors.size() == (M % 2 == 0 ? 5u : 3u));
    CHECK(represented_states(sectors) == n);
    // On one thread the same sectors (no result depends on how the work was shared), and every
    // sector takes its partners from one set of generator matrices.
    const std::vector<Sector> serial = mixed ? spectrum_sectors(f, ops, 1) : irrep_sectors(f, ops, 1);
    REQUIRE(serial.size() == sectors.size());
    for (std::size_t i = 0; i < sectors.size(); ++i) {
      CHECK(serial[i].irrep == sectors[i].irrep);
      CHECK(Eigen::MatrixXcd(serial[i].basis) == Eigen::MatrixXcd(sectors[i].basis));
      CHECK(sectors[i].partners == sectors[0].partners);
    }
    if (mixed) {
      // T1 and T2 in the D4 sectors of U_x = +-1 (their C4 and U_x eigenvalues checked below and
      // their content by the projectors), A1, A2 and E as rows.
      std::vector<std::string> names;
      for (const Sector& s : sectors) names.push_back(s.irrep + (s.c2x_eigenvalue != 0 ? "/D4" : ""));
      std::sort(names.begin(), names.end());
      CHECK(names == std::vector<std::string>{"A1", "A2", "E", "T1/D4", "T2/D4"});
    }
    // The solved share: 10/24 of N for O, 8/24 for 2O, up to the sites on the axes.
    CHECK(static_cast<double>(solved_states(sectors)) <= 0.45 * static_cast<double>(n));
    const GaugeRotation& c4 = ops.at(element_index(g, generator_q4()));
    Eigen::MatrixXcd all(n, 0);
    for (const Sector& s : sectors) {
      INFO("row of " << s.irrep);
      const std::size_t irrep = table.irrep_index(s.irrep);
      const Eigen::MatrixXcd b(s.basis);
      CHECK(s.multiplicity == table.dimension(irrep));
      // Sums of at most 48 unit phases in double precision: orthonormal to 1e-13.
      CHECK((b.adjoint() * b - Eigen::MatrixXcd::Identity(b.cols(), b.cols())).cwiseAbs().maxCoeff() < 1e-13);
      CHECK((apply(c4, b) - s.eigenvalue * b).cwiseAbs().maxCoeff() < 1e-13);
      if (s.c2x_eigenvalue != 0) CHECK((apply(ops.at(element_index(g, Quat{QSqrt2(), QSqrt2(1), QSqrt2(), QSqrt2()})), b) -
                                        s.c2x_eigenvalue * b).cwiseAbs().maxCoeff() < 1e-13);
      // The character projector of the irrep, from all 48 operators, leaves the row as it is.
      Eigen::MatrixXcd projected = Eigen::MatrixXcd::Zero(b.rows(), b.cols());
      std::complex<double> trace_sum = 0;
      for (std::size_t e = 0; e < ops.size(); ++e) {
        const double chi = table.irr[irrep][static_cast<std::size_t>(g.class_of[e])].to_double();
        projected += chi * apply(ops[e], b);
        std::complex<double> trace = 0;  // tr U(g): the phases of the sites g fixes
        for (std::size_t i = 0; i < n; ++i)
          if (ops[e].image[i] == static_cast<int>(i)) trace += unit_phase(ops[e].phase[i], f.D);
        trace_sum += chi * trace;
      }
      projected *= static_cast<double>(s.multiplicity) / 48.0;
      CHECK((projected - b).cwiseAbs().maxCoeff() < 1e-12);
      // Its dimension is the multiplicity of the irrep in the operators' representation,
      // (1/|G|) sum_g chi(g)^* tr U(g), from the traces of the stored operators.
      CHECK(std::abs(trace_sum / 48.0 - static_cast<double>(b.cols())) < 1e-9);
      Eigen::MatrixXcd joined(n, all.cols() + b.cols());
      joined << all, b;
      all = joined;
    }
    // The rows of different irreps are orthogonal.
    CHECK((all.adjoint() * all - Eigen::MatrixXcd::Identity(all.cols(), all.cols())).cwiseAbs().maxCoeff() < 1e-13);
  }
}

TEST_CASE("eigenspace_irrep_content: Frobenius reciprocity on D4 in O, and eigenvalues of no character refused", "[spectrum]") {
  const CubeGroup& g = cached_binary_octahedral();
  IrrepRowGroup group;
  group.table = &g.table;
  set_irrep_characters(group, cached_character_table(g), g.class_of);
  const int c4 = element_index(g, generator_q4()), c2x = element_index(g, Quat{QSqrt2(), QSqrt2(1), QSqrt2(), QSqrt2()});
  const int minus_one = element_index(g, Quat{QSqrt2(-1), QSqrt2(), QSqrt2(), QSqrt2()});
  const CharacterTable& table = cached_character_table(g);
  // The regular representation of O is sum_Gamma d_Gamma Gamma, and restricted to the dicyclic
  // group H = <C4, U_x> of order 16 in 2O it holds each one-dimensional character of H/{+-1} = D4
  // [2O : H] = 3 times: sum_Gamma d_Gamma m_Gamma(psi) = 3 for each of the four (the spinorial
  // irreps, chi(-1) = -d, hold none of them).
  std::map<std::string, int> alone;
  for (double lambda : {1.0, -1.0})
    for (double mu : {1.0, -1.0}) {
      INFO("lambda = " << lambda << ", mu = " << mu);
      const std::vector<int> content = eigenspace_irrep_content(group, {{c4, lambda}, {c2x, mu}});
      REQUIRE(content.size() == table.irrep_names.size());
      int regular = 0, irreps = 0;
      for (std::size_t i = 0; i < content.size(); ++i) {
        regular += static_cast<int>(table.dimension(i)) * content[i];
        irreps += content[i];
        const double at_minus_one = table.irr[i][static_cast<std::size_t>(g.class_of[static_cast<std::size_t>(minus_one)])].to_double();
        if (at_minus_one < 0) CHECK(content[i] == 0);
      }
      CHECK(regular == 3);
      if (irreps == 1)
        for (std::size_t i = 0; i < content.size(); ++i)
          if (content[i] == 1) ++alone[table.irrep_names[i]];
    }
  // Two of the four hold a three-dimensional irrep alone (T1 -> A2 + E, T2 -> B2 + E), one each.
  CHECK(alone == std::map<std::string, int>{{"T1", 1}, {"T2", 1}});
  // U_x C4 U_x^-1 = C4^-1: a common eigenvector has a real C4 eigenvalue, so lambda = i is refused.
  CHECK_THROWS_AS(eigenspace_irrep_content(group, {{c4, std::complex<double>(0, 1)}, {c2x, 1.0}}), std::logic_error);
}

TEST_CASE("multiplet_span: a row vector's partners are its irrep's multiplet, and a mixture of two irreps is refused", "[spectrum]") {
  auto lattice = std::make_shared<const CubeLattice>(cube_lattice(6));
  GaugeField f = gauge_field(lattice, Rational(4));
  const std::vector<GaugeRotation> ops = gauge_rotations(f);
  const CubeGroup& g = cached_binary_octahedral();
  const CharacterTable& table = cached_character_table(g);
  const std::vector<Sector> sectors = irrep_sectors(f, ops);
  auto row = [&](const std::string& name) { return *std::find_if(sectors.begin(), sectors.end(), [&](const Sector& s) { return s.irrep == name; }); };
  const Sector& t1 = row("T1");
  const Sector& a1 = row("A1");
  const Eigen::VectorXcd v = Eigen::MatrixXcd(t1.basis).col(0) + 0.5 * Eigen::MatrixXcd(t1.basis).col(1);
  const Eigen::MatrixXcd q = multiplet_span(v, *t1.partners, 3);
  REQUIRE(q.cols() == 3);
  CHECK((q.adjoint() * q - Eigen::MatrixXcd::Identity(3, 3)).norm() < 1e-12);
  // The span contains v and is T1's: the character projector from all 48 operators keeps it.
  CHECK((v - q * (q.adjoint() * v)).norm() < 1e-12 * v.norm());
  const std::size_t t1_index = table.irrep_index("T1");
  Eigen::MatrixXcd projected = Eigen::MatrixXcd::Zero(q.rows(), 3);
  for (std::size_t e = 0; e < ops.size(); ++e)
    projected += table.irr[t1_index][static_cast<std::size_t>(g.class_of[e])].to_double() * Eigen::MatrixXcd(operator_matrix(f, ops[e]) * q);
  CHECK((projected * (3.0 / 48.0) - q).norm() < 1e-12);
  // A1 + T1 spans four directions, not three.
  const Eigen::VectorXcd mixed = Eigen::MatrixXcd(t1.basis).col(0) + Eigen::MatrixXcd(a1.basis).col(0);
  CHECK_THROWS_AS(multiplet_span(mixed, *t1.partners, 3), std::logic_error);
  CHECK_THROWS_AS(multiplet_span(Eigen::VectorXcd::Zero(v.size()), *t1.partners, 3), std::invalid_argument);
}

TEST_CASE("lowest_manifolds_for_each gives exactly what separate calls give", "[spectrum]") {
  const std::vector<long> Ms = {0, 1, 2, 3, 4, 5};
  std::vector<SpectrumResult> together = lowest_manifolds_for_each(9, Ms, 5);
  REQUIRE(together.size() == Ms.size());
  for (std::size_t i = 0; i < Ms.size(); ++i) {
    SpectrumResult alone = lowest_manifolds(Ms[i], 9, 5);
    CHECK(together[i].M == Ms[i]);
    REQUIRE(together[i].manifolds.size() == alone.manifolds.size());
    for (std::size_t k = 0; k < alone.manifolds.size(); ++k) {
      CHECK(together[i].manifolds[k].label == alone.manifolds[k].label);
      CHECK(together[i].manifolds[k].energy == alone.manifolds[k].energy);  // same arithmetic, bit for bit
    }
  }
  CHECK_THROWS_AS(lowest_manifolds_for_each(1, Ms, 5), std::invalid_argument);
  // Dropping the eigenvectors after labelling changes nothing else.
  SpectrumOptions light;
  light.keep_vectors = false;
  SpectrumResult lean = lowest_manifolds(3, 9, 5, light), full = lowest_manifolds(3, 9, 5);
  CHECK(lean.solver.vectors.size() == 0);
  CHECK(full.solver.vectors.cols() == full.solver.values.size());
  REQUIRE(lean.manifolds.size() == full.manifolds.size());
  for (std::size_t k = 0; k < lean.manifolds.size(); ++k) CHECK(lean.manifolds[k].label == full.manifolds[k].label);
}

TEST_CASE("level_decomposition: the lowest M + 1 states carry the branching of D^(M/2); a cut or an unlabelled manifold gives none", "[spectrum]") {
  // Against the exact group theory (group/branching.h), an independent path from the traces.
  for (long M : {0L, 3L, 4L, 5L, 8L}) {
    INFO("M = " << M);
    const SpectrumResult s = lowest_manifolds(M, 12, 6);
    const auto level = level_decomposition(s.manifolds, static_cast<std::size_t>(M) + 1);
    REQUIRE(level.has_value());
    CHECK(*level == branching(M).multiplicity);
  }
  const SpectrumResult s = lowest_manifolds(5, 12, 4);  // G2 (2) then H (4)
  REQUIRE(s.manifolds.size() >= 2);
  CHECK_FALSE(level_decomposition(s.manifolds, 3).has_value());  // ends inside H
  CHECK_FALSE(level_decomposition(s.manifolds, 0).has_value());
  std::vector<Manifold> unlabelled = s.manifolds;
  unlabelled[1].multiplicity.clear();
  CHECK_FALSE(level_decomposition(unlabelled, 6).has_value());
  CHECK(level_decomposition(unlabelled, 2).has_value());  // the G2 alone is still labelled
}

TEST_CASE("lowest_manifolds refuses bad requests before allocating", "[spectrum]") {
  CHECK_THROWS_AS(lowest_manifolds(1, 3, 0), std::invalid_argument);
  CHECK_THROWS_WITH(lowest_manifolds(1, 3, 27), Catch::Contains("only 26"));
  CHECK_THROWS_WITH(lowest_manifolds(1, 1024, 3), Catch::Contains("refused before allocating"));
}

TEST_CASE("spectrum converges and labels every manifold across N_d in 2..80 and M in 0..30 (sample)", "[spectrum]") {
  const std::vector<std::pair<int, long>> sample = {{2, 0}, {2, 30}, {3, 17}, {9, 21}, {31, 30}, {55, 0}, {80, 30}};
  for (auto [nd, M] : sample) {
    INFO("N_d = " << nd << ", M = " << M);
    const std::size_t wanted = nd == 2 ? 3 : 6;
    SpectrumResult s = lowest_manifolds(M, nd, wanted);
    REQUIRE(s.solver.status == SolverStatus::Converged);
    std::size_t states = 0;
    for (const Manifold& m : s.manifolds) {
      CHECK(m.label.has_value());
      states += m.degeneracy;
    }
    // Sylvester at the reported shift: above every returned value, below the next one, the count
    // equal to the pairs returned, and the backward error of the count below its clearance.
    const Eigen::VectorXd& v = s.solver.values;
    if (std::isfinite(s.solver.inertia_shift)) {
      CHECK(s.solver.inertia_shift > v.maxCoeff());
      CHECK(s.solver.inertia_shift < s.solver.next_value);
    }
    CHECK(s.solver.inertia_count == v.size());
    // The manifolds asked for, made of returned pairs (the solver may return more, past the last).
    CHECK(s.manifolds.size() == wanted);
    CHECK(states <= static_cast<std::size_t>(v.size()));
    CHECK(s.solver.inertia_backward_error < s.solver.inertia_clearance);
    // Where a dense solve is affordable, an independent one: the same lowest values, and exactly
    // inertia_count of them below the shift.
    if (nd <= 9) {
      const GaugeField f = gauge_field(Rational(M), nd);
      const Eigen::VectorXd all =
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(Eigen::MatrixXcd(build_hamiltonian(f)), Eigen::EigenvaluesOnly).eigenvalues();
      for (Eigen::Index i = 0; i < v.size(); ++i) CHECK(std::abs(v[i] - all[i]) < 1e-9 * s.solver.norm_bound);
      if (std::isfinite(s.solver.inertia_shift)) CHECK((all.array() < s.solver.inertia_shift).count() == s.solver.inertia_count);
    }
    if (nd > 2) CHECK(s.manifolds.size() == 6);
  }
}

TEST_CASE("decide_label: the rule shared by the double and the MPFR labels", "[spectrum]") {
  // O irreps in table order: A1, A2, E, T1, T2.
  const std::vector<long> e_t2 = {0, 0, 1, 0, 1};
  const std::vector<double> close(5, 1e-12);
  LabelDecision ok = decide_label(4, e_t2, close, 1e-9, 0.0, 5);
  CHECK(ok.label == "E+T2");
  CHECK(ok.multiplicity == e_t2);
  CHECK(ok.detail.empty());
  std::vector<double> one_off = close;
  one_off[2] = 1e-3;
  CHECK_FALSE(decide_label(4, e_t2, one_off, 1e-9, 0.0, 5).label.has_value());
  CHECK_FALSE(decide_label(4, e_t2, close, 0.5, 0.0, 5).label.has_value());  // the bound cannot decide
  CHECK(decide_label(4, e_t2, close, 1e-9, 0.0, 6).detail == "multiplicities do not add up to the degeneracy");
  CHECK_FALSE(decide_label(4, {0, 0, -1, 0, 2}, close, 1e-9, 0.0, 4).label.has_value());
  // 2O irreps: A1, A2, E, T1, T2, G1, G2, H. An odd M admits only G1, G2, H.
  const std::vector<double> close8(8, 1e-12);
  CHECK(decide_label(5, {0, 0, 0, 0, 0, 0, 1, 1}, close8, 1e-9, 0.0, 6).label == "G2+H");
  CHECK(decide_label(5, {1, 0, 0, 0, 0, 0, 0, 1}, close8, 1e-9, 0.0, 5).detail == "an irrep of the wrong parity appears");
}

TEST_CASE("manifolds are resolved by the residuals: M = 4 at N_d = 160 is T2 and E, 1.3e-5 apart, each labelled", "[spectrum]") {
  // Before, one manifold width of 1e-10 ||H|| (2e-5 here) merged them into "E+T2". Each value is
  // within its residual (about 4e-11) of an exact eigenvalue, so 1.3e-5 is a resolved splitting.
  SpectrumOptions options;
  options.keep_vectors = false;
  const SpectrumResult s = lowest_manifolds(4, 160, 2, options);
  REQUIRE(s.solver.status == SolverStatus::Converged);
  REQUIRE(s.manifolds.size() == 2);
  CHECK(s.manifolds[0].label == std::optional<std::string>("T2"));
  CHECK(s.manifolds[1].label == std::optional<std::string>("E"));
  const double split = s.manifolds[1].energy - s.manifolds[0].energy;
  CHECK(split > 1e-5);
  CHECK(split < 2e-5);
  CHECK(s.manifolds[0].label_bound < 1e-3);
  CHECK(s.manifolds[1].label_bound < 1e-3);
}

TEST_CASE("sector_hamiltonian is B^* H B, as Eigen's sparse products give it, for every sector", "[spectrum]") {
  // Two independent paths to the same matrix: the accumulator over B's columns and two general
  // sparse products. They differ only in the order of the sums: entries agree to a few ulps of
  // ||H|| (1e-12 relative leaves room for sums of a few dozen terms).
  for (auto [nd, M] : {std::pair<int, long>{6, 4}, {7, 3}, {5, 0}}) {
    auto lattice = std::make_shared<const CubeLattice>(cube_lattice(nd));
    GaugeField f = gauge_field(lattice, Rational(M));
    const SparseHermitian h = build_hamiltonian(f, HamiltonianKind::Continuum);
    const std::vector<GaugeRotation> ops = gauge_rotations(f, sector_operator_indices());
    const double norm = gershgorin_norm(h);
    for (const Sector& s : symmetry_sectors(f, ops)) {
      INFO("N_d = " << nd << ", M = " << M << ", sector of dimension " << s.basis.cols());
      const Eigen::MatrixXcd direct = Eigen::MatrixXcd(sector_hamiltonian(h, s.basis));
      const SparseHermitian adjoint = s.basis.adjoint();
      const Eigen::MatrixXcd products = Eigen::MatrixXcd(SparseHermitian(adjoint * (h * s.basis)));
      CHECK((direct - products).cwiseAbs().maxCoeff() <= 1e-12 * norm);
      CHECK((direct - direct.adjoint()).cwiseAbs().maxCoeff() <= 1e-12 * norm);
    }
  }
}

TEST_CASE("class_actions refuses operators that were not built, and is the same on any number of threads", "[spectrum]") {
  auto lattice = std::make_shared<const CubeLattice>(cube_lattice(5));
  GaugeField f = gauge_field(lattice, Rational(3));
  const CubeGroup& g = group_for_monopole(3);
  CHECK_THROWS_AS(class_actions(f, gauge_rotations(f, sector_operator_indices()), g), std::invalid_argument);
  const std::vector<GaugeRotation> ops = gauge_rotations(f, class_operator_indices(g));
  const std::vector<ClassAction> one = class_actions(f, ops, g, 1), two = class_actions(f, ops, g, 2);
  REQUIRE(one.size() == g.classes.size());
  for (std::size_t c = 0; c < one.size(); ++c) {
    CHECK(one[c].image == two[c].image);
    CHECK(one[c].phase == two[c].phase);
  }
}

TEST_CASE("C++ takes (M, nd) in the order of the command line and Python", "[spectrum]") {
  // lowest_manifolds(M, nd, count) as `spectrum --M 4 --Nd 8` and spectrum(M=4, Nd=8): a swap
  // would solve M = 8 on N_d = 4, which this would show.
  const SpectrumResult s = lowest_manifolds(4, 8, 1);
  CHECK(s.M == 4);
  CHECK(s.nd == 8);
  CHECK(s.solver.values.size() >= 1);
}

TEST_CASE("an unresolved manifold's traces print as a+bi, the sign of a zero-to-rounding part written", "[spectrum]") {
  CHECK(signed_fixed(-1e-12, 6) == "+0.000000");  // fixed() drops the minus of "-0.000000"
  CHECK(signed_fixed(0.5, 6) == "+0.500000");
  CHECK(signed_fixed(-0.5, 6) == "-0.500000");
  SpectrumResult s;
  s.class_names = {"E", "8C3"};
  Manifold m;
  m.degeneracy = 3;
  m.detail = "traces do not decompose";
  m.traces = {{3.0, -1e-12}, {-1.0, 2e-13}};
  s.manifolds = {m};
  s.solver.status = SolverStatus::Converged;
  const std::string text = text_spectrum(s);
  INFO(text);
  CHECK(text.find("E=3.000000+0.000000i 8C3=-1.000000+0.000000i") != std::string::npos);
}
