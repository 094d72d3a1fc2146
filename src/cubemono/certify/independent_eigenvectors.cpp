#include "cubemono/certify/independent_eigenvectors.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace cubemono::checker {

namespace {

using Sparse = Eigen::SparseMatrix<std::complex<double>>;

Sparse double_hamiltonian(const IndependentLattice& l) {
  const double scale = static_cast<double>(l.n) * l.n;
  std::vector<Eigen::Triplet<std::complex<double>>> t;
  for (std::size_t i = 0; i < l.sites.size(); ++i)
    t.emplace_back(static_cast<int>(i), static_cast<int>(i), scale * static_cast<double>(l.neighbours[i].size()));
  for (std::size_t e = 0; e < l.links.size(); ++e) {
    const std::complex<double> h = -scale * std::polar(1.0, -M_PI * static_cast<double>(l.theta[e]) / static_cast<double>(l.D));
    t.emplace_back(l.links[e][0], l.links[e][1], h);
    t.emplace_back(l.links[e][1], l.links[e][0], std::conj(h));
  }
  Sparse h(static_cast<Eigen::Index>(l.sites.size()), static_cast<Eigen::Index>(l.sites.size()));
  h.setFromTriplets(t.begin(), t.end());
  return h;
}

Eigen::MatrixXcd orthonormal(const Eigen::MatrixXcd& y) {
  Eigen::HouseholderQR<Eigen::MatrixXcd> qr(y);
  return qr.householderQ() * Eigen::MatrixXcd::Identity(y.rows(), y.cols());
}

}  // namespace

IndependentSpectrum independent_lowest_states(const IndependentLattice& l, int wanted) {
  const Sparse h = double_hamiltonian(l);
  const Eigen::Index n = h.rows();
  if (wanted < 1 || wanted >= n) throw std::invalid_argument("independent_lowest_states: wanted states out of range");
  // 8 vectors beyond the wanted ones: they carry the next states, whose ratio to the level's sets
  // the convergence rate, and catch a multiplet cut by `wanted`.
  const Eigen::Index block = std::min<Eigen::Index>(n, wanted + 8);
  double norm = 0;
  for (Eigen::Index k = 0; k < h.outerSize(); ++k) {
    double row = 0;
    for (Sparse::InnerIterator it(h, k); it; ++it) row += std::abs(it.value());
    norm = std::max(norm, row);
  }
  const double tolerance = 1e-15 * norm;  // below the floor of double precision: iterate until the residuals stop falling
  // H is positive semi-definite (a magnetic Laplacian), so H + I is positive definite.
  Sparse shifted = h;
  for (Eigen::Index i = 0; i < n; ++i) shifted.coeffRef(i, i) += 1.0;
  Eigen::SimplicialLDLT<Sparse> ldlt(shifted);
  if (ldlt.info() != Eigen::Success) throw std::runtime_error("independent_lowest_states: the factorization of H + I failed");

  std::mt19937_64 rng(20261217);
  std::normal_distribution<double> normal;
  Eigen::MatrixXcd x(n, block);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index c = 0; c < block; ++c) x(i, c) = {normal(rng), normal(rng)};
  x = orthonormal(x);

  IndependentSpectrum out;
  Eigen::VectorXd theta, residual;
  double best = std::numeric_limits<double>::infinity();
  int stalled = 0;
  for (int it = 1; it <= 400; ++it) {
    const Eigen::MatrixXcd y = orthonormal(ldlt.solve(x));
    const Eigen::MatrixXcd hy = h * y;
    const Eigen::MatrixXcd g = y.adjoint() * hy;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> eig(0.5 * (g + g.adjoint()));
    x = y * eig.eigenvectors();
    theta = eig.eigenvalues();
    const Eigen::MatrixXcd r = hy * eig.eigenvectors() - x * theta.asDiagonal();
    residual = r.colwise().norm();
    out.iterations = it;
    const double worst = residual.head(wanted).maxCoeff();
    if (worst <= tolerance) {
      out.converged = true;
      break;
    }
    // Stop when the residuals no longer fall (the rounding floor of double precision).
    if (worst < 0.9 * best) {
      best = worst;
      stalled = 0;
    } else if (++stalled >= 5) {
      out.converged = worst <= 1e-9 * norm;
      break;
    }
  }
  // Manifolds among the lowest states, the last one completed.
  const double rounding = 100 * std::numeric_limits<double>::epsilon() * norm;
  int end = 0;
  while (end < wanted || (end < block && theta[end] - theta[end - 1] <= residual[end] + residual[end - 1] + rounding)) ++end;
  out.values = theta.head(end);
  out.residuals = residual.head(end);
  for (int k = 0; k < end;) {
    int j = k + 1;
    while (j < end && theta[j] - theta[j - 1] <= residual[j] + residual[j - 1] + rounding) ++j;
    out.manifolds.push_back(x.middleCols(k, j - k));
    out.degeneracies.push_back(j - k);
    k = j;
  }
  return out;
}

}  // namespace cubemono::checker
