// Dense Hermitian eigenvalues (dense_eigenvalues.h): Householder tridiagonalization and the
// rational QL algorithm.
#include "cubemono/numeric/dense_eigenvalues.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace cubemono {

namespace {

// TQLRAT (Reinsch; EISPACK's translation of the Algol procedure): d the diagonal, e2[i] the square
// of the entry between rows i and i+1 (e2[n-1] unused). On success d holds the eigenvalues
// ascending.
bool rational_ql(Eigen::VectorXd& d, Eigen::VectorXd& e2) {
  const Eigen::Index n = d.size();
  if (n <= 1) return true;
  const double eps = std::numeric_limits<double>::epsilon();
  e2[n - 1] = 0;
  double f = 0, t = 0, b = 0, c = 0;
  for (Eigen::Index l = 0; l < n; ++l) {
    int sweeps = 0;
    const double h0 = std::abs(d[l]) + std::sqrt(e2[l]);
    if (t < h0) {
      t = h0;
      b = eps * t;
      c = b * b;
    }
    Eigen::Index m = l;
    while (e2[m] > c) ++m;  // e2[n-1] = 0 stops it
    if (m != l) {
      while (true) {
        if (sweeps++ == 30) return false;
        // The shift: the eigenvalue of the leading 2 x 2 closer to d[l].
        const Eigen::Index l1 = l + 1;
        double s = std::sqrt(e2[l]);
        double g = d[l];
        double p = (d[l1] - g) / (2.0 * s);
        // hypot(p, 1) without libm's hypot (slow for its overflow guard): p^2 overflows only
        // past 1e154, where hypot(p, 1) = |p| to the last bit.
        const double r = std::abs(p) < 1e150 ? std::sqrt(p * p + 1.0) : std::abs(p);
        d[l] = s / (p + std::copysign(r, p));
        double h = g - d[l];
        for (Eigen::Index i = l1; i < n; ++i) d[i] -= h;
        f += h;
        // The rational QL sweep from m up to l.
        g = d[m];
        if (g == 0) g = b;
        h = g;
        s = 0;
        for (Eigen::Index i = m - 1; i >= l; --i) {
          p = g * h;
          const double rr = p + e2[i];
          e2[i + 1] = s * rr;
          s = e2[i] / rr;
          d[i + 1] = h + s * (h + d[i]);
          g = d[i] - e2[i] / g;
          if (g == 0) g = b;
          h = g * p / rr;
        }
        e2[l] = s * g;
        d[l] = h;
        if (h == 0 || std::abs(e2[l]) <= std::abs(c / h)) break;  // converged (guarding against underflow)
        e2[l] = h * e2[l];
        if (e2[l] == 0) break;
      }
    }
    // Insert the converged value d[l] + f among the ones before it, which are ascending.
    const double p = d[l] + f;
    Eigen::Index i = l;
    for (; i > 0 && p < d[i - 1]; --i) d[i] = d[i - 1];
    d[i] = p;
  }
  return true;
}

}  // namespace

Eigen::VectorXd hermitian_eigenvalues(const Eigen::MatrixXcd& a) {
  if (a.rows() != a.cols()) throw std::invalid_argument("hermitian_eigenvalues: the matrix is not square");
  if (a.rows() == 0) return Eigen::VectorXd();
  const Eigen::Tridiagonalization<Eigen::MatrixXcd> tri(a);
  Eigen::VectorXd d = tri.diagonal();
  Eigen::VectorXd e2 = Eigen::VectorXd::Zero(a.rows());
  e2.head(a.rows() - 1) = tri.subDiagonal().cwiseAbs2();
  if (rational_ql(d, e2)) return d;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(a, Eigen::EigenvaluesOnly);
  if (es.info() != Eigen::Success) throw std::runtime_error("hermitian_eigenvalues: the dense solve did not converge");
  return es.eigenvalues();
}

}  // namespace cubemono
