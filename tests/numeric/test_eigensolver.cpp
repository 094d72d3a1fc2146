#include <algorithm>
#include <numeric>

#include "cubemono/numeric/memory_estimate.h"
#include "cubemono/numeric/sector_solver.h"
#include "test_support.h"

using namespace cubemono;

namespace {

// A sparse Hermitian matrix with exact degeneracies: copies of a few random 3x3 Hermitian blocks
// (each copy repeats the block's eigenvalues), scattered by a random permutation.
SparseHermitian planted(std::size_t blocks, std::size_t distinct, Eigen::VectorXd& all_values,
                        std::mt19937_64& g = test::rng()) {
  std::normal_distribution<double> gauss;
  std::vector<Eigen::Matrix3cd> kinds;
  for (std::size_t d = 0; d < distinct; ++d) {
    Eigen::Matrix3cd a;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a(i, j) = {gauss(g), gauss(g)};
    kinds.push_back(a + a.adjoint() + 20.0 * static_cast<double>(d) * Eigen::Matrix3cd::Identity());
  }
  const std::size_t n = 3 * blocks;
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), g);
  std::vector<Eigen::Triplet<std::complex<double>>> t;
  std::vector<double> values;
  for (std::size_t b = 0; b < blocks; ++b) {
    const Eigen::Matrix3cd& a = kinds[b % distinct];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) t.emplace_back(perm[3 * b + i], perm[3 * b + j], a(i, j));
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3cd> es(a);
    for (int i = 0; i < 3; ++i) values.push_back(es.eigenvalues()[i]);
  }
  std::sort(values.begin(), values.end());
  all_values = Eigen::Map<Eigen::VectorXd>(values.data(), values.size());
  SparseHermitian h(n, n);
  h.setFromTriplets(t.begin(), t.end());
  return h;
}

}  // namespace

TEST_CASE("the sparse solver finds every partner of planted degenerate multiplets", "[eigensolver]") {
  Eigen::VectorXd exact;
  // 200 blocks of 10 kinds: every eigenvalue is 20-fold degenerate, far beyond the block size.
  SparseHermitian h = planted(200, 10, exact);
  EigenOptions o;
  EigenResult r = lowest_eigenpairs(h, 7, o);
  INFO(r.message);
  REQUIRE(r.status == SolverStatus::Converged);
  // k = 7 cuts the lowest 20-fold cluster: the whole cluster comes back.
  REQUIRE(r.values.size() == 20);
  for (Eigen::Index i = 0; i < r.values.size(); ++i) {
    CHECK(std::abs(r.values[i] - exact[i]) <= 10 * r.residual_tolerance);
    CHECK(r.residuals[i] <= r.residual_tolerance);
  }
  CHECK(r.next_value == Approx(exact[20]).epsilon(1e-9));
  CHECK(r.inertia_count == 20);
  // Orthonormal vectors.
  CHECK((r.vectors.adjoint() * r.vectors - Eigen::MatrixXcd::Identity(20, 20)).cwiseAbs().maxCoeff() < 1e-10);
}

TEST_CASE("a run that misses partners is caught by Sylvester and completed by a deflated restart", "[eigensolver]") {
  // 20-fold eigenvalues and a block of 8: now and then the first run returns only 16 of the
  // lowest 20 (it depends on the matrix). Over fixed seeds, some runs must take the restart path,
  // and every run must end with the whole cluster, certified, on the full matrix (seeds 0, 2, 5-8
  // and 11 restart) and as one sector spanning everything in the sector solver.
  int restarted = 0, sector_restarted = 0;
  for (unsigned seed = 0; seed < 12; ++seed) {
    std::mt19937_64 g(seed);
    Eigen::VectorXd exact;
    SparseHermitian h = planted(200, 10, exact, g);
    Sector all;
    all.basis.resize(h.rows(), h.cols());
    all.basis.setIdentity();
    all.eigenvalue = 1.0;
    SectorResult by_sector = lowest_eigenpairs_in_sectors(h, {all}, 7, EigenOptions(), 8);
    const EigenResult direct = lowest_eigenpairs(h, 7);
    for (const EigenResult* r : {&direct, static_cast<const EigenResult*>(&by_sector.result)}) {
      INFO("seed " << seed << ": " << r->message);
      REQUIRE(r->status == SolverStatus::Converged);
      REQUIRE(r->values.size() == 20);
      CHECK(r->inertia_count == 20);
      CHECK(std::abs(r->values[19] - exact[19]) <= 10 * r->residual_tolerance);
      CHECK(r->residuals.maxCoeff() <= r->residual_tolerance);
      CHECK((r->vectors.adjoint() * r->vectors - Eigen::MatrixXcd::Identity(20, 20)).cwiseAbs().maxCoeff() < 1e-10);
    }
    if (by_sector.per_sector[0].message.find("deflated restart") != std::string::npos) ++sector_restarted;
    if (direct.message.find("deflated restart") == std::string::npos) continue;
    ++restarted;
    // Without the restart the mismatch is reported, never hidden.
    EigenOptions once;
    once.attempts = 1;
    CHECK(lowest_eigenpairs(h, 7, once).status == SolverStatus::InertiaMismatch);
  }
  CHECK(restarted > 0);
  CHECK(sector_restarted > 0);
}

TEST_CASE("mixed multiplicities: lowest 30 of a planted spectrum agree with the dense solution", "[eigensolver]") {
  Eigen::VectorXd exact;
  SparseHermitian h = planted(170, 37, exact);  // multiplicities 4 and 5 mixed
  EigenResult r = lowest_eigenpairs(h, 30);
  INFO(r.message);
  REQUIRE(r.status == SolverStatus::Converged);
  REQUIRE(r.values.size() >= 30);
  for (Eigen::Index i = 0; i < r.values.size(); ++i) CHECK(std::abs(r.values[i] - exact[i]) <= 10 * r.residual_tolerance);
  // The returned set ends at a cluster boundary.
  CHECK(exact[r.values.size()] - exact[r.values.size() - 1] > r.cluster_tolerance);
}

TEST_CASE("bad k is refused; a too small basis reports non-convergence with its residuals", "[eigensolver]") {
  Eigen::VectorXd exact;
  SparseHermitian h = planted(200, 50, exact);
  CHECK_THROWS_AS(lowest_eigenpairs(h, 0), std::invalid_argument);
  CHECK_THROWS_WITH(lowest_eigenpairs(h, 601), Catch::Contains("k = 601"));
  EigenOptions tight;
  tight.max_basis = 12;
  tight.block_size = 4;
  EigenResult r = lowest_eigenpairs(h, 10, tight);
  CHECK(r.status == SolverStatus::NotConverged);
  CHECK(r.residuals.size() > 0);
  CHECK(r.residuals.maxCoeff() > r.residual_tolerance);
  CHECK(r.message.find("basis limit") != std::string::npos);
}

TEST_CASE("Gershgorin bounds contain the spectrum", "[eigensolver]") {
  Eigen::VectorXd exact;
  SparseHermitian h = planted(20, 5, exact);
  auto [lo, hi] = gershgorin_bounds(h);
  CHECK(lo <= exact.minCoeff());
  CHECK(hi >= exact.maxCoeff());
}

TEST_CASE("small matrices take the dense path with the same contract", "[eigensolver]") {
  Eigen::VectorXd exact;
  SparseHermitian h = planted(30, 3, exact);  // N = 90 <= dense_limit
  EigenResult r = lowest_eigenpairs(h, 5);
  CHECK(r.status == SolverStatus::Converged);
  CHECK(r.values.size() == 10);  // the 10-fold cluster is completed
  CHECK(r.message.rfind("dense", 0) == 0);
}

TEST_CASE("memory estimate grows with N and refuses the largest lattices", "[eigensolver]") {
  double small = estimated_solver_bytes(1736, 40), big = estimated_solver_bytes(6 * 1024 * 1024, 40);
  CHECK(small < 1e9);
  CHECK(big > 24e9);
  CHECK(available_memory_bytes() > 0);
}
