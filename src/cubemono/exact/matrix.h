#pragma once
/// \file matrix.h
/// Matrix<F>: a small dense matrix over an exact field F (Rational, QSqrt2, Cyc8), with the
/// exact linear algebra the group theory needs: products, Kronecker products, traces,
/// reduced row echelon form, null spaces, column-space bases and characteristic polynomials.
/// Everything is Gaussian elimination with exact pivots (any non-zero entry is a valid pivot),
/// so results are exact and independent of pivot order.
#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

namespace cubemono {

template <class F>
class Matrix {
 public:
  Matrix() = default;
  Matrix(std::size_t rows, std::size_t cols) : m_rows(rows), m_cols(cols), m_data(rows * cols, F(0)) {}

  static Matrix identity(std::size_t n) {
    Matrix m(n, n);
    for (std::size_t i = 0; i < n; ++i) m(i, i) = F(1);
    return m;
  }

  std::size_t rows() const { return m_rows; }
  std::size_t cols() const { return m_cols; }
  F& operator()(std::size_t r, std::size_t c) { return m_data[r * m_cols + c]; }
  const F& operator()(std::size_t r, std::size_t c) const { return m_data[r * m_cols + c]; }

  Matrix operator*(const Matrix& o) const {
    if (m_cols != o.m_rows) throw std::invalid_argument("Matrix::operator*: inner dimensions differ");
    Matrix out(m_rows, o.m_cols);
    for (std::size_t i = 0; i < m_rows; ++i)
      for (std::size_t k = 0; k < m_cols; ++k) {
        const F& a = (*this)(i, k);
        if (a == F(0)) continue;  // the irrep matrices are sparse; skipping zeros halves the work
        for (std::size_t j = 0; j < o.m_cols; ++j) out(i, j) += a * o(k, j);
      }
    return out;
  }
  Matrix operator+(const Matrix& o) const { return combine(o, [](F& a, const F& b) { a += b; }); }
  Matrix operator-(const Matrix& o) const { return combine(o, [](F& a, const F& b) { a -= b; }); }
  Matrix scaled(const F& s) const {
    Matrix out = *this;
    for (F& v : out.m_data) v *= s;
    return out;
  }
  bool operator==(const Matrix& o) const {
    return m_rows == o.m_rows && m_cols == o.m_cols && m_data == o.m_data;
  }
  bool operator!=(const Matrix& o) const { return !(*this == o); }

  F trace() const {
    F t(0);
    for (std::size_t i = 0; i < std::min(m_rows, m_cols); ++i) t += (*this)(i, i);
    return t;
  }

 private:
  template <class Op>
  Matrix combine(const Matrix& o, Op op) const {
    if (m_rows != o.m_rows || m_cols != o.m_cols)
      throw std::invalid_argument("Matrix: shapes differ in elementwise operation");
    Matrix out = *this;
    for (std::size_t i = 0; i < m_data.size(); ++i) op(out.m_data[i], o.m_data[i]);
    return out;
  }

  std::size_t m_rows = 0;  // number of rows
  std::size_t m_cols = 0;  // number of columns
  std::vector<F> m_data;   // row-major entries
};

/// The Kronecker (tensor) product a (x) b, index (i*rows(b)+k, j*cols(b)+l).
template <class F>
Matrix<F> kronecker(const Matrix<F>& a, const Matrix<F>& b) {
  Matrix<F> out(a.rows() * b.rows(), a.cols() * b.cols());
  for (std::size_t i = 0; i < a.rows(); ++i)
    for (std::size_t j = 0; j < a.cols(); ++j) {
      if (a(i, j) == F(0)) continue;
      for (std::size_t k = 0; k < b.rows(); ++k)
        for (std::size_t l = 0; l < b.cols(); ++l) out(i * b.rows() + k, j * b.cols() + l) = a(i, j) * b(k, l);
    }
  return out;
}

/// Reduced row echelon form in place; returns the pivot columns in order.
template <class F>
std::vector<std::size_t> row_reduce(Matrix<F>& m) {
  std::vector<std::size_t> pivots;
  std::size_t r = 0;
  for (std::size_t c = 0; c < m.cols() && r < m.rows(); ++c) {
    std::size_t p = r;
    while (p < m.rows() && m(p, c) == F(0)) ++p;
    if (p == m.rows()) continue;
    for (std::size_t j = 0; j < m.cols(); ++j) std::swap(m(p, j), m(r, j));
    F inv = F(1) / m(r, c);
    for (std::size_t j = 0; j < m.cols(); ++j) m(r, j) *= inv;
    for (std::size_t i = 0; i < m.rows(); ++i) {
      if (i == r || m(i, c) == F(0)) continue;
      F f = m(i, c);
      for (std::size_t j = 0; j < m.cols(); ++j) m(i, j) -= f * m(r, j);
    }
    pivots.push_back(c);
    ++r;
  }
  return pivots;
}

template <class F>
std::size_t rank(Matrix<F> m) {
  return row_reduce(m).size();
}

/// A basis of the null space {v : m v = 0}, as the columns of the returned matrix.
template <class F>
Matrix<F> null_space(Matrix<F> m) {
  std::vector<std::size_t> pivots = row_reduce(m);
  std::vector<bool> is_pivot(m.cols(), false);
  for (std::size_t c : pivots) is_pivot[c] = true;
  Matrix<F> basis(m.cols(), m.cols() - pivots.size());
  std::size_t k = 0;
  for (std::size_t free = 0; free < m.cols(); ++free) {
    if (is_pivot[free]) continue;
    basis(free, k) = F(1);
    for (std::size_t r = 0; r < pivots.size(); ++r) basis(pivots[r], k) = -m(r, free);
    ++k;
  }
  return basis;
}

/// The columns of m that are pivot columns of its echelon form: a basis of its column space.
template <class F>
Matrix<F> column_space_basis(const Matrix<F>& m) {
  Matrix<F> reduced = m;
  std::vector<std::size_t> pivots = row_reduce(reduced);
  Matrix<F> basis(m.rows(), pivots.size());
  for (std::size_t k = 0; k < pivots.size(); ++k)
    for (std::size_t r = 0; r < m.rows(); ++r) basis(r, k) = m(r, pivots[k]);
  return basis;
}

/// The inverse of a square matrix. Throws std::domain_error if it is singular.
template <class F>
Matrix<F> inverse(const Matrix<F>& m) {
  const std::size_t n = m.rows();
  if (m.cols() != n) throw std::invalid_argument("inverse: matrix is not square");
  Matrix<F> aug(n, 2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) aug(i, j) = m(i, j);
    aug(i, n + i) = F(1);
  }
  std::vector<std::size_t> pivots = row_reduce(aug);
  if (pivots.size() < n || pivots[n - 1] != n - 1) throw std::domain_error("inverse: matrix is singular");
  Matrix<F> out(n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) out(i, j) = aug(i, n + j);
  return out;
}

/// The rows of m listed in `which`, in that order.
template <class F>
Matrix<F> select_rows(const Matrix<F>& m, const std::vector<std::size_t>& which) {
  Matrix<F> out(which.size(), m.cols());
  for (std::size_t r = 0; r < which.size(); ++r)
    for (std::size_t c = 0; c < m.cols(); ++c) out(r, c) = m(which[r], c);
  return out;
}

/// Coefficients c_0..c_n of det(x I - m) = sum c_k x^k (c_n = 1), by Faddeev-LeVerrier,
/// which needs only products and division by integers, so it is exact over any field of
/// characteristic zero.
template <class F>
std::vector<F> characteristic_polynomial(const Matrix<F>& m) {
  const std::size_t n = m.rows();
  if (m.cols() != n) throw std::invalid_argument("characteristic_polynomial: matrix is not square");
  std::vector<F> c(n + 1, F(0));
  c[n] = F(1);
  Matrix<F> mk = Matrix<F>::identity(n);  // M_k in the recursion
  for (std::size_t k = 1; k <= n; ++k) {
    Matrix<F> am = m * mk;
    c[n - k] = -am.trace() / F(static_cast<long>(k));
    mk = am;
    for (std::size_t i = 0; i < n; ++i) mk(i, i) += c[n - k];
  }
  return c;
}

}  // namespace cubemono
