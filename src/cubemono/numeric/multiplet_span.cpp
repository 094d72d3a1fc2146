// A multiplet spanned from one vector by words in the symmetry generators.
#include "cubemono/numeric/multiplet_span.h"

#include <stdexcept>
#include <string>

namespace cubemono {

Eigen::MatrixXcd multiplet_span(const Eigen::VectorXcd& v, const std::vector<Eigen::SparseMatrix<std::complex<double>, Eigen::RowMajor>>& generators,
                                int d) {
  using Complex = std::complex<double>;
  if (d < 1) throw std::invalid_argument("multiplet_span: d = " + std::to_string(d) + " must be at least 1");
  const double norm = v.norm();
  if (!(norm > 0)) throw std::invalid_argument("multiplet_span: the vector is zero or not finite");
  const Eigen::Index n = v.size();
  Eigen::MatrixXcd q(n, d);
  q.col(0) = v / norm;
  Eigen::Index found = 1;
  Eigen::VectorXcd w(n), x(d);
  // Breadth first over words: each basis vector q_i times each generator W, in order. W q_i
  // minus its projection on the span so far (twice, for orthogonality to rounding) is a new
  // direction when more than 1e-4 of it is left (squared norm 1e-8: no direction is amplified by
  // more than 10^4); otherwise W q_i lies in the span, and must to rounding, 1e-12 of its squared
  // norm, or the span of v's images is not a d-dimensional invariant subspace. The pairs with a new
  // direction lie in the span by construction, so when every q_i has been taken times every
  // generator, the span is invariant: the multiplet of the row vector v (Schur). Since v lies
  // exactly in the row (the sector basis is exact), what leaves the multiplet is rounding.
  for (Eigen::Index i = 0; i < found; ++i)
    for (const Eigen::SparseMatrix<Complex, Eigen::RowMajor>& g : generators) {
      w.noalias() = g * q.col(i);  // row-major: each entry gathered from its row, written in order
      const double before = w.squaredNorm();
      for (int pass = 0; pass < 2; ++pass) {
        x.head(found).noalias() = q.leftCols(found).adjoint() * w;
        w.noalias() -= q.leftCols(found) * x.head(found);
      }
      const double left = w.squaredNorm();
      if (left <= 1e-12 * before) continue;
      if (found == d)
        throw std::logic_error("multiplet_span: the words in the generators span more than " + std::to_string(d) + " directions");
      if (left <= 1e-8 * before)
        throw std::logic_error("multiplet_span: the span of " + std::to_string(found) + " directions is not invariant under the generators");
      q.col(found++) = w / std::sqrt(left);
    }
  if (found != d)
    throw std::logic_error("multiplet_span: the words in the generators span " + std::to_string(found) + " directions, not " +
                           std::to_string(d));
  return q;
}

}  // namespace cubemono
