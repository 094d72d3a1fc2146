// The supernodal LDL^H (numeric/supernodal_ldlt.h) against dense linear algebra on a magnetic
// Laplacian of a periodic grid with random link phases (a matrix of the cube's kind: five entries
// a row, complex, its elimination tree deep enough to give supernodes of many sizes): Sylvester's
// count against the dense eigenvalues, the factor rebuilt against the matrix entry by entry within
// the componentwise bound the certificate uses, the solve against the matrix, and the refusals.
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <Eigen/OrderingMethods>

#include "cubemono/numeric/supernodal_ldlt.h"
#include "test_support.h"

using cubemono::detail::SupernodalLDLT;
using Sparse = SupernodalLDLT::Sparse;
using Complex = std::complex<double>;

namespace {

// 4 - sum of the four neighbours' link phases, on an L x L torus, in AMD order (as the solver
// factors it); phases drawn uniformly.
Sparse grid_laplacian(int side, unsigned seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI);
  const int n = side * side;
  std::vector<Eigen::Triplet<Complex>> entries;
  auto at = [side](int x, int y) { return ((x + side) % side) + side * ((y + side) % side); };
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      entries.emplace_back(at(x, y), at(x, y), Complex(4.0));
      for (int to : {at(x + 1, y), at(x, y + 1)}) {
        const Complex u = std::polar(1.0, angle(g));
        entries.emplace_back(to, at(x, y), -u);
        entries.emplace_back(at(x, y), to, -std::conj(u));
      }
    }
  Sparse a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
  Eigen::AMDOrdering<int>()(a, inverse);
  Sparse ordered;
  ordered = a.selfadjointView<Eigen::Lower>().twistedBy(inverse.inverse());
  ordered.makeCompressed();
  return ordered;
}

}  // namespace

TEST_CASE("the supernodal LDL^H counts, rebuilds and solves as dense algebra does", "[eigensolver][supernodal]") {
  const Sparse a = grid_laplacian(20, 11);  // n = 400: supernodes of several columns, amalgamated, and dense checks that stay quick under the sanitizers
  const Eigen::Index n = a.rows();
  const Eigen::VectorXd spectrum = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(Eigen::MatrixXcd(a), Eigen::EigenvaluesOnly).eigenvalues();
  SupernodalLDLT f;
  f.analyze(a);
  // Amalgamation and the chains of the tree leave fewer supernodes than columns.
  CHECK(f.supernodes() < static_cast<std::size_t>(n));
  CHECK(f.supernodes() > 1);
  const auto q = f.postorder();
  // Shifts below the spectrum and in the middle of gaps (midpoints of consecutive distinct eigenvalues).
  std::vector<double> shifts{spectrum[0] - 1.0};
  for (Eigen::Index i : {Eigen::Index(5), n / 3, n / 2, n - 7})
    if (spectrum[i + 1] - spectrum[i] > 1e-6) shifts.push_back(0.5 * (spectrum[i] + spectrum[i + 1]));
  REQUIRE(shifts.size() >= 3);
  for (double tau : shifts) {
    INFO("tau = " << tau);
    REQUIRE(f.factorize(a, tau));
    long below = 0;
    for (Eigen::Index i = 0; i < n; ++i) below += spectrum[i] < tau ? 1 : 0;
    CHECK(f.negative_pivots() == below);
    // L D L^H against Q (A - tau) Q^T, entry by entry, within gamma_c |L||D||L^H| with
    // c = 4 (max_row_count + 1): the bound inertia_below rests on.
    const Eigen::MatrixXcd l(f.unit_lower());
    Eigen::MatrixXcd shifted = Eigen::MatrixXcd(a) - tau * Eigen::MatrixXcd::Identity(n, n);
    shifted = q * shifted * q.transpose();
    const Eigen::MatrixXcd error = l * f.d().asDiagonal() * l.adjoint() - shifted;
    const Eigen::MatrixXd scale = l.cwiseAbs() * f.d().cwiseAbs().asDiagonal() * l.cwiseAbs().transpose();
    const double u = std::ldexp(1.0, -53), c = 4.0 * static_cast<double>(f.max_row_count() + 1);
    CHECK((error.cwiseAbs().array() <= (c * u / (1 - c * u)) * scale.array()).all());
    CHECK(f.magnitude_row_max() == Approx(scale.rowwise().sum().maxCoeff()).epsilon(1e-12));
    // The longest row of L is no longer than the count the bound uses.
    Eigen::Index longest = 0;
    for (Eigen::Index i = 0; i < n; ++i) longest = std::max(longest, (l.row(i).array() != Complex(0)).count());
    CHECK(static_cast<std::size_t>(longest) <= f.max_row_count());
    // The solve, seven right-hand sides (passes of four, two and one), in a's order.
    Eigen::MatrixXcd b = Eigen::MatrixXcd::Random(n, 7), x = b;
    f.solve_in_place(x);
    const Eigen::MatrixXcd residual = Eigen::MatrixXcd(a) * x - tau * x - b;
    const double gap = (spectrum.array() - tau).abs().minCoeff();
    CHECK(residual.norm() <= 1e-11 * b.norm() * (8.0 / gap));  // ||A - tau|| <= 8: condition 8 / gap
  }
}

TEST_CASE("the supernodal LDL^H refuses a zero pivot and a matrix it did not analyze", "[eigensolver][supernodal]") {
  // [[0, 1], [1, 0]]: indefinite with a zero leading pivot, which LDL^H without pivoting cannot take.
  Sparse swap(2, 2);
  swap.insert(1, 0) = 1.0;
  swap.insert(0, 1) = 1.0;
  swap.makeCompressed();
  SupernodalLDLT f;
  f.analyze(swap);
  CHECK_FALSE(f.factorize(swap, 0.0));
  CHECK(f.factorize(swap, 0.5));  // pivots -0.5 and -0.5 + 1/0.5 = 1.5: eigenvalues 0.5 and -1.5
  CHECK(f.negative_pivots() == 1);
  const Sparse other = grid_laplacian(4, 1);
  CHECK_THROWS_AS(f.factorize(other, 0.0), std::invalid_argument);
  Sparse loose(3, 3);
  loose.insert(0, 0) = 1.0;  // not compressed
  CHECK_THROWS_AS(f.analyze(loose), std::invalid_argument);
}
