// A multiplet spanned from one vector by words in the symmetry generators.
#include "cubemono/numeric/multiplet_span.h"

#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace cubemono {

namespace {

// The eigenvectors of the candidates' Gram matrix above `relative` of its largest eigenvalue,
// as orthonormal vectors of the full space, and the largest eigenvalue left out (0 if none).
Eigen::MatrixXcd dominant_span(const Eigen::MatrixXcd& candidates, double relative, double* largest_dropped) {
  const Eigen::MatrixXcd gram = candidates.adjoint() * candidates;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> eig(gram);
  if (eig.info() != Eigen::Success) throw std::logic_error("multiplet_span: the Gram matrix's eigensolver failed");
  const Eigen::Index c = gram.rows();
  const double top = eig.eigenvalues()[c - 1];
  Eigen::Index keep = 0;
  while (keep < c && eig.eigenvalues()[c - 1 - keep] > relative * top) ++keep;
  *largest_dropped = keep < c ? eig.eigenvalues()[c - 1 - keep] / top : 0.0;
  Eigen::MatrixXcd q(candidates.rows(), keep);
  for (Eigen::Index j = 0; j < keep; ++j)
    q.col(j) = candidates * eig.eigenvectors().col(c - 1 - j) / std::sqrt(eig.eigenvalues()[c - 1 - j]);
  return q;
}

Eigen::MatrixXcd with_images(const Eigen::MatrixXcd& q, const std::vector<Eigen::SparseMatrix<std::complex<double>>>& generators) {
  Eigen::MatrixXcd c(q.rows(), q.cols() * static_cast<Eigen::Index>(1 + generators.size()));
  c.leftCols(q.cols()) = q;
  for (std::size_t a = 0; a < generators.size(); ++a)
    c.middleCols(q.cols() * static_cast<Eigen::Index>(1 + a), q.cols()) = generators[a] * q;
  return c;
}

}  // namespace

Eigen::MatrixXcd multiplet_span(const Eigen::VectorXcd& v, const std::vector<Eigen::SparseMatrix<std::complex<double>>>& generators,
                                int d) {
  if (d < 1) throw std::invalid_argument("multiplet_span: d = " + std::to_string(d) + " must be at least 1");
  const double norm = v.norm();
  if (!(norm > 0)) throw std::invalid_argument("multiplet_span: the vector is zero or not finite");
  Eigen::MatrixXcd q = v / norm;
  double dropped = 0;
  for (int step = 0; step < 8 && q.cols() < d; ++step) q = dominant_span(with_images(q, generators), 1e-8, &dropped);
  if (q.cols() != d)
    throw std::logic_error("multiplet_span: the words in the generators span " + std::to_string(q.cols()) + " directions, not " +
                           std::to_string(d));
  // Invariance: the images of the span add no direction beyond rounding.
  const Eigen::MatrixXcd closed = dominant_span(with_images(q, generators), 1e-12, &dropped);
  if (closed.cols() != d)
    throw std::logic_error("multiplet_span: the span of " + std::to_string(d) + " directions is not invariant under the generators");
  return q;
}

}  // namespace cubemono
