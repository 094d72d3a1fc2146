// hermitian_eigenvalues (numeric/dense_eigenvalues.h), the rational QL, against Eigen's
// SelfAdjointEigenSolver (Givens QR: another algorithm) and against spectra known in closed form.
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include "cubemono/numeric/dense_eigenvalues.h"
#include "test_support.h"

using cubemono::hermitian_eigenvalues;

namespace {

// Two eigenvalue lists agree to within tol, entry by entry (both ascending).
double worst_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  REQUIRE(a.size() == b.size());
  return a.size() ? (a - b).cwiseAbs().maxCoeff() : 0.0;
}

}  // namespace

TEST_CASE("hermitian_eigenvalues agrees with Eigen's QR on random, degenerate and graded matrices", "[dense_eigenvalues]") {
  std::mt19937_64 g(5);
  std::normal_distribution<double> gauss;
  // Eigenvalues are backward stable: both within a few n eps ||A|| of the truth, so of each other.
  auto check = [](const Eigen::MatrixXcd& a) {
    const Eigen::VectorXd ours = hermitian_eigenvalues(a);
    const Eigen::VectorXd theirs = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(a, Eigen::EigenvaluesOnly).eigenvalues();
    const double scale = std::max(1.0, a.norm());
    INFO("n = " << a.rows());
    CHECK(worst_difference(ours, theirs) <= 64 * std::numeric_limits<double>::epsilon() * a.rows() * scale);
    for (Eigen::Index i = 1; i < ours.size(); ++i) CHECK(ours[i - 1] <= ours[i]);
  };
  for (int n : {1, 2, 3, 7, 40, 150}) {
    Eigen::MatrixXcd x(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) x(i, j) = {gauss(g), gauss(g)};
    check(x + x.adjoint());
    // Six-fold degenerate levels (an exact multiplet structure, as the rows of O have), rotated.
    Eigen::VectorXd levels(n);
    for (int i = 0; i < n; ++i) levels[i] = std::floor(i / 6.0) - 3.0;
    const Eigen::MatrixXcd q = Eigen::HouseholderQR<Eigen::MatrixXcd>(x).householderQ();
    check(q * levels.cast<std::complex<double>>().asDiagonal() * q.adjoint());
    // Graded: entries spanning 1e-8 .. 1.
    Eigen::VectorXd grade = Eigen::VectorXd::LinSpaced(n, 0.0, -8.0).unaryExpr([](double e) { return std::pow(10.0, e); });
    check(grade.asDiagonal() * (x + x.adjoint()) * grade.asDiagonal());
  }
  check(Eigen::MatrixXcd::Zero(5, 5));
  CHECK(hermitian_eigenvalues(Eigen::MatrixXcd(0, 0)).size() == 0);
}

TEST_CASE("hermitian_eigenvalues gives the closed-form spectrum of a ring with flux", "[dense_eigenvalues]") {
  // -sum of hops e^{i phi / n} around a ring of n sites: eigenvalues -2 cos((2 pi k + phi) / n).
  const int n = 37;
  const double phi = 0.7;
  Eigen::MatrixXcd h = Eigen::MatrixXcd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const std::complex<double> hop = -std::polar(1.0, phi / n);
    h((i + 1) % n, i) += hop;
    h(i, (i + 1) % n) += std::conj(hop);
  }
  Eigen::VectorXd exact(n);
  for (int k = 0; k < n; ++k) exact[k] = -2 * std::cos((2 * M_PI * k + phi) / n);
  std::sort(exact.data(), exact.data() + n);
  CHECK(worst_difference(hermitian_eigenvalues(h), exact) <= 1e-13);
  CHECK_THROWS_AS(hermitian_eigenvalues(Eigen::MatrixXcd(2, 3)), std::invalid_argument);
}
