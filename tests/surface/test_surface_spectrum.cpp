// The surface Laplacian against physics computed another way: the tetrahedron at M = 0 against its
// closed forms (the mesh spectrum exactly, the continuum at order h^2 over the lowest 20 levels with
// their multiplicities), the constant state at 0 and the Weyl law on every solid, and the lowest
// Landau level at E = b with M + 1 states.
#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/Dense>

#include "cubemono/numeric/eigensolver.h"
#include "cubemono/surface/surface_hamiltonian.h"
#include "cubemono/surface/tetrahedron_spectrum.h"

using namespace cubemono;

namespace {

SparseComplex hamiltonian(const char* name, int nd, long M) {
  const auto m = std::make_shared<const SurfaceMesh>(surface_mesh(cached_platonic_solid(name), nd));
  return build_surface_hamiltonian(surface_gauge_field(m, make_rational(M)));
}

Eigen::VectorXd all_eigenvalues(const SparseComplex& h) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(Eigen::MatrixXcd(h), Eigen::EigenvaluesOnly).eigenvalues();
}

// Levels: runs of eigenvalues closer than tol, as (mean, count).
std::vector<std::pair<double, int>> levels(const Eigen::VectorXd& v, double tol) {
  std::vector<std::pair<double, int>> out;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!out.empty() && v[i] - v[i - 1] < tol) {
      auto& [mean, count] = out.back();
      mean = (mean * count + v[i]) / (count + 1);
      ++count;
    } else {
      out.push_back({v[i], 1});
    }
  }
  return out;
}

}  // namespace

TEST_CASE("the tetrahedron's M = 0 mesh spectrum is the folded torus's, exactly", "[surface]") {
  for (int n : {3, 6, 9}) {
    INFO("n = " << n);
    const Eigen::VectorXd computed = all_eigenvalues(hamiltonian("tetrahedron", n + 1, 0));
    const std::vector<double> closed = tetrahedron_mesh_eigenvalues(n);
    REQUIRE(static_cast<std::size_t>(computed.size()) == closed.size());
    // Tolerance 1e-10 of ||H|| <= 8 n^2: a dense Hermitian solve is backward stable to ~1e-15.
    for (std::size_t i = 0; i < closed.size(); ++i) CHECK(std::abs(computed[static_cast<Eigen::Index>(i)] - closed[i]) < 1e-10 * 8 * n * n);
  }
}

TEST_CASE("the tetrahedron's M = 0 levels converge to the closed form at order h^2, lowest 20 levels", "[surface]") {
  const auto continuum = tetrahedron_continuum_levels(20);
  CHECK(continuum.back().norm == 48);
  int states = 0;
  for (const auto& l : continuum) states += l.multiplicity;
  CHECK(states == 85);
  std::vector<std::vector<std::pair<double, int>>> at;
  for (int n : {24, 48}) {
    const SparseComplex h = hamiltonian("tetrahedron", n + 1, 0);
    const EigenResult r = lowest_eigenpairs(h, static_cast<std::size_t>(states));
    REQUIRE(r.status == SolverStatus::Converged);
    // Levels separated by > 1 (the smallest continuum gap is 4 pi^2/3 = 13); a level's partners
    // agree to the solver's cluster tolerance.
    at.push_back(levels(r.values.head(states), 1.0));
    REQUIRE(at.back().size() == continuum.size());
  }
  for (std::size_t k = 0; k < continuum.size(); ++k) {
    INFO("level " << k << ": norm " << continuum[k].norm);
    CHECK(at[0][k].second == continuum[k].multiplicity);
    CHECK(at[1][k].second == continuum[k].multiplicity);
    if (k == 0) {
      CHECK(std::abs(at[1][0].first) < 1e-8);  // the constant state
      continue;
    }
    const double e24 = continuum[k].energy - at[0][k].first, e48 = continuum[k].energy - at[1][k].first;
    CHECK(e24 > 0);  // the six-point stencil underestimates: 1 - cos x < x^2 / 2
    const double order = std::log2(e24 / e48);
    CHECK(order == Approx(2.0).margin(0.05));
  }
}

TEST_CASE("every solid at M = 0: one zero mode and the Weyl law", "[surface]") {
  for (const char* name : {"tetrahedron", "octahedron", "icosahedron"}) {
    INFO(name);
    const int nd = 19;
    const SparseComplex h = hamiltonian(name, nd, 0);
    const double area = surface_area(*cached_platonic_solid(name));
    const double E = 100;  // kh = 10/18: the mesh lowers these eigenvalues by about 2.5 %
    const std::size_t expected = static_cast<std::size_t>(area * E / (4 * M_PI));
    const EigenResult r = lowest_eigenpairs(h, expected + 40);
    REQUIRE(r.status == SolverStatus::Converged);
    CHECK(std::abs(r.values[0]) < 1e-8);
    CHECK(r.values[1] > 1);
    long count = 0;
    for (Eigen::Index i = 0; i < r.values.size(); ++i) count += r.values[i] < E;
    // Weyl: N(E) = A E / 4 pi + O(sqrt E); 15% at N ~ 14..70 (the cone points and the mesh's
    // order-h^2 lowering of the eigenvalues both move it by a few states).
    CHECK(std::abs(count - area * E / (4 * M_PI)) < 0.15 * area * E / (4 * M_PI) + 3);
  }
}

TEST_CASE("the lowest Landau level sits at E = b with M + 1 states on every solid", "[surface]") {
  for (const char* name : {"tetrahedron", "octahedron", "icosahedron"})
    for (long M : {1L, 2L, 4L}) {
      INFO(name << " M = " << M);
      const double b = 2 * M_PI * M / surface_area(*cached_platonic_solid(name));
      // l_B / h >= 3: n >= 3 sqrt(b).
      const int nd = static_cast<int>(std::ceil(3 * std::sqrt(b))) + 8;
      const SparseComplex h = hamiltonian(name, nd, M);
      const EigenResult r = lowest_eigenpairs(h, static_cast<std::size_t>(M + 2));
      REQUIRE(r.status == SolverStatus::Converged);
      for (long k = 0; k <= M; ++k) CHECK(r.values[k] == Approx(b).epsilon(0.25));
      CHECK(r.values[M + 1] > 2 * b);  // the next Landau level is at 3 b in the continuum
    }
}
