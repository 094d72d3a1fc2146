#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "cubemono/numeric/memory_estimate.h"
#include "cubemono/numeric/sector_solver.h"
#include "cubemono/numeric/shift_invert.h"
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
  INFO(r.detail);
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
      INFO("seed " << seed << ": " << r->detail);
      REQUIRE(r->status == SolverStatus::Converged);
      REQUIRE(r->values.size() == 20);
      CHECK(r->inertia_count == 20);
      CHECK(std::abs(r->values[19] - exact[19]) <= 10 * r->residual_tolerance);
      CHECK(r->residuals.maxCoeff() <= r->residual_tolerance);
      CHECK((r->vectors.adjoint() * r->vectors - Eigen::MatrixXcd::Identity(20, 20)).cwiseAbs().maxCoeff() < 1e-10);
    }
    if (by_sector.per_sector[0].detail.find("deflated restart") != std::string::npos) ++sector_restarted;
    if (direct.detail.find("deflated restart") == std::string::npos) continue;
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
  INFO(r.detail);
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
  CHECK(r.detail.find("basis limit") != std::string::npos);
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
  CHECK(r.detail.rfind("dense", 0) == 0);
}

TEST_CASE("memory estimate grows with N and refuses the largest lattices", "[eigensolver]") {
  double small = estimated_solver_bytes(1736, 40), big = estimated_solver_bytes(6 * 1024 * 1024, 40);
  CHECK(small < 1e9);
  CHECK(big > 24e9);
  CHECK(available_memory_bytes() > 0);
}

TEST_CASE("the cgroup limit is the process's own group's and its ancestors', v2 and v1", "[eigensolver]") {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / ("cubemono_cgroup_" + std::to_string(::getpid()));
  fs::remove_all(root);
  auto put = [&](const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text << "\n";
  };
  // v2: the process's group allows 5 GB (1 used), its parent 3 GB (2.5 used): 0.5 GB left.
  put(root / "user.slice/job/memory.max", "5000000000");
  put(root / "user.slice/job/memory.current", "1000000000");
  put(root / "user.slice/memory.max", "3000000000");
  put(root / "user.slice/memory.current", "2500000000");
  CHECK(cgroup_memory_headroom("0::/user.slice/job\n", root.string()) == 5e8);
  // "max" everywhere: no limit.
  put(root / "free/memory.max", "max");
  CHECK(cgroup_memory_headroom("0::/free\n", root.string()) == -1);
  // A path the mount does not hold (a cgroup namespace) is read as the mount's root.
  put(root / "memory.max", "7000000000");
  put(root / "memory.current", "0");
  CHECK(cgroup_memory_headroom("0::/elsewhere\n", root.string()) == 7e9);
  // v1: the memory controller's hierarchy; 2^63-ish means no limit.
  put(root / "memory/docker/abc/memory.limit_in_bytes", "600000000");
  put(root / "memory/docker/abc/memory.usage_in_bytes", "100000000");
  put(root / "memory/docker/memory.limit_in_bytes", "9223372036854771712");
  CHECK(cgroup_memory_headroom("12:cpu,cpuacct:/docker/abc\n11:memory:/docker/abc\n", root.string()) == 5e8);
  CHECK(cgroup_memory_headroom("", root.string()) == -1);
  fs::remove_all(root);
}

TEST_CASE("the LDL^T backward error bound covers the actual backward error of the inertia count", "[eigensolver]") {
  // A planted indefinite matrix, shifted into the middle of its spectrum and factored by the
  // solver's own LDL^T (refactored in place at each shift), rebuilt densely here: the bound must
  // cover || L D L^* - P (H - tau) P^T ||_2, computed directly, and the count must equal the
  // eigenvalues below tau.
  Eigen::VectorXd values;
  const SparseHermitian h = planted(30, 5, values);
  // Shifts in gaps of the spectrum (its eigenvalues are six-fold), and above all of it.
  std::vector<double> shifts{values.maxCoeff() + 1.0};
  for (Eigen::Index i = 10; i + 1 < values.size() && shifts.size() < 3; i += 20) {
    while (i + 1 < values.size() && values[i + 1] - values[i] < 1e-3) ++i;
    if (i + 1 < values.size()) shifts.push_back(0.5 * (values[i] + values[i + 1]));
  }
  REQUIRE(shifts.size() == 3);
  // The solver's own factor, prepared (factored at sigma) and then refactored in place at each tau.
  EigenOptions sparse;
  sparse.dense_limit = 0;
  detail::ShiftInvert p;
  detail::prepare(p, h, sparse, 1e-12, 1e-10);
  REQUIRE(!p.failed);
  for (double tau : shifts) {
    const detail::InertiaCount c = detail::inertia_below(p, tau);
    long below = 0;
    for (Eigen::Index i = 0; i < values.size(); ++i) below += values[i] < tau ? 1 : 0;
    CHECK(c.negative == below);
    SparseHermitian shifted = h;
    for (int i = 0; i < shifted.rows(); ++i) shifted.coeffRef(i, i) -= tau;
    const detail::Factor& ldlt = *p.factor;
    const Eigen::MatrixXcd l(ldlt.unit_lower());
    const Eigen::MatrixXcd rebuilt = l * ldlt.d().asDiagonal() * l.adjoint();
    // The factor's order: AMD (p.order), then the factor's own postorder of the elimination tree.
    const Eigen::MatrixXcd permuted =
        ldlt.postorder() * (p.order * Eigen::MatrixXcd(shifted) * p.order.transpose()) * ldlt.postorder().transpose();
    const double actual = Eigen::JacobiSVD<Eigen::MatrixXcd>(rebuilt - permuted).singularValues()(0);
    INFO("tau = " << tau << ": actual " << actual << ", bound " << c.backward_error);
    CHECK(actual <= c.backward_error);
    CHECK(c.backward_error < 1e-9 * (1 + std::abs(tau)));  // and it is not vacuous
  }
  // Back at sigma the factor solves H - sigma again (the Lanczos solves after a count).
  REQUIRE(detail::factor_at(p, p.base.shift));
  const Eigen::VectorXcd x = Eigen::VectorXcd::LinSpaced(h.rows(), 1.0, 2.0);
  SparseHermitian shifted = h;
  for (int i = 0; i < shifted.rows(); ++i) shifted.coeffRef(i, i) -= p.base.shift;
  // (the factor is of P (H - sigma) P^T)
  Eigen::MatrixXcd solved = p.order * x;
  p.factor->solve_in_place(solved);
  const Eigen::VectorXcd y = p.order.transpose() * solved;
  CHECK((shifted * y - x).norm() <= 1e-10 * x.norm());  // H - sigma has condition ~ ||H||
}

TEST_CASE("the sector solver counts every sector at one shift above the top it returns", "[eigensolver]") {
  // Sectors of a planted matrix: the coordinate blocks of the permutation, as separate sectors.
  // Every block distinct, so that no eigenvalue repeats inside a sector: the sector solver's premise
  // (a multiplet of O or 2O shows up once per sector), under which one Lanczos vector suffices.
  Eigen::VectorXd values;
  std::mt19937_64 g(7);
  const SparseHermitian h = planted(60, 60, values, g);
  const Eigen::Index n = h.rows();
  std::vector<Sector> sectors(2);
  // Two sectors that H leaves invariant: the planted 3x3 blocks (the connected components of H's
  // graph), alternately.
  std::vector<int> component(n, -1);
  int count = 0;
  for (Eigen::Index start = 0; start < n; ++start) {
    if (component[start] >= 0) continue;
    std::vector<Eigen::Index> stack{start};
    component[start] = count;
    while (!stack.empty()) {
      Eigen::Index i = stack.back();
      stack.pop_back();
      for (SparseHermitian::InnerIterator it(h, i); it; ++it)
        if (component[it.row()] < 0) {
          component[it.row()] = count;
          stack.push_back(it.row());
        }
    }
    ++count;
  }
  std::vector<std::vector<Eigen::Triplet<std::complex<double>>>> t(2);
  std::vector<int> columns(2, 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int s = component[i] % 2;
    t[s].emplace_back(static_cast<int>(i), columns[s]++, 1.0);
  }
  for (int s = 0; s < 2; ++s) {
    sectors[s].basis.resize(n, columns[s]);
    sectors[s].basis.setFromTriplets(t[s].begin(), t[s].end());
  }
  EigenOptions options;
  options.dense_limit = 10;  // both sectors by Lanczos and Sylvester
  const SectorResult r = lowest_eigenpairs_in_sectors(h, sectors, 20, options);
  INFO(r.result.detail);
  REQUIRE(r.result.status == SolverStatus::Converged);
  const double top = r.result.values.maxCoeff();
  CHECK(r.result.inertia_shift > top);
  CHECK(r.result.inertia_shift < r.result.next_value);
  CHECK(r.result.inertia_count == r.result.values.size());
  for (const EigenResult& s : r.per_sector) CHECK(s.inertia_shift == r.result.inertia_shift);
  CHECK(r.result.inertia_backward_error < r.result.inertia_clearance);
  for (Eigen::Index i = 0; i < r.result.values.size(); ++i) CHECK(std::abs(r.result.values[i] - values[i]) < 1e-8);
}

TEST_CASE("a ghost copy of a found vector is dropped, a valid mixture of an eigenspace kept", "[eigensolver]") {
  // H = diag(1, 1, 2, 3): e0, e1 span the eigenspace of 1.
  SparseHermitian h(4, 4);
  for (int i = 0; i < 4; ++i) h.insert(i, i) = std::complex<double>(i < 2 ? 1.0 : i);
  const double tol = 1e-10;
  const Eigen::VectorXcd e0 = Eigen::VectorXcd::Unit(4, 0), e1 = Eigen::VectorXcd::Unit(4, 1), e2 = Eigen::VectorXcd::Unit(4, 2);
  {
    // The same vector twice at value 1 (a ghost), then the pair at 2: the copy goes, 2 moves up.
    Eigen::VectorXd values(3), residuals = Eigen::VectorXd::Zero(3);
    values << 1, 1, 2;
    Eigen::MatrixXcd v(4, 3);
    v << e0, std::complex<double>(0, 1) * e0, e2;
    CHECK(detail::drop_ghost_copies(h, values, v, residuals, 3, tol, tol) == 2);
    CHECK(values[0] == 1.0);
    CHECK(values[1] == 2.0);
    CHECK((v.col(1) - e2).norm() == 0.0);
  }
  {
    // Two different unit vectors of the eigenspace, overlapping: the second is orthogonalized and
    // kept (it is still an eigenvector, residual 0), giving an orthonormal basis of the space.
    Eigen::VectorXd values(2), residuals = Eigen::VectorXd::Zero(2);
    values << 1, 1;
    Eigen::MatrixXcd v(4, 2);
    v << e0, (e0 + e1).normalized();
    CHECK(detail::drop_ghost_copies(h, values, v, residuals, 2, tol, tol) == 2);
    CHECK((v.adjoint() * v - Eigen::MatrixXcd::Identity(2, 2)).norm() < 1e-15);
    CHECK(residuals[1] < 1e-15);
  }
  {
    // Equal vectors at values further apart than the window are not compared (they cannot be
    // copies of one eigenvector with these residuals); nothing is dropped.
    Eigen::VectorXd values(2), residuals = Eigen::VectorXd::Zero(2);
    values << 1, 2;
    Eigen::MatrixXcd v(4, 2);
    v << e0, e2;
    CHECK(detail::drop_ghost_copies(h, values, v, residuals, 2, tol, tol) == 2);
  }
}
