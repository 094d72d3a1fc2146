#pragma once
/// \file qsqrt2.h
/// QSqrt2: an element a + b*sqrt2 of the real quadratic field Q(sqrt2), with a, b exact
/// rationals. This is the field of the quaternion lifts of the cube rotations and of every
/// character of O and 2O. The representation (a, b) is unique, so == is exact equality;
/// comparison and sign are exact too (no floating point).
#include <string>

#include "cubemono/exact/rational.h"

namespace cubemono {

class QSqrt2 {
 public:
  QSqrt2() = default;
  QSqrt2(long a) : m_a(a) {}                      // NOLINT: integers embed implicitly
  QSqrt2(Rational a, Rational b = 0) : m_a(std::move(a)), m_b(std::move(b)) {}  // NOLINT

  static QSqrt2 sqrt2() { return QSqrt2(Rational(0), Rational(1)); }

  const Rational& rational_part() const { return m_a; }  ///< a
  const Rational& sqrt2_part() const { return m_b; }     ///< b

  QSqrt2& operator+=(const QSqrt2& o);
  QSqrt2& operator-=(const QSqrt2& o);
  QSqrt2& operator*=(const QSqrt2& o);
  QSqrt2& operator/=(const QSqrt2& o);  ///< throws std::domain_error on division by zero

  /// The Galois conjugate a - b*sqrt2.
  QSqrt2 galois_conjugate() const { return QSqrt2(m_a, -m_b); }
  /// The field norm a^2 - 2 b^2 (a rational).
  Rational norm() const { return m_a * m_a - 2 * m_b * m_b; }

  bool is_zero() const { return m_a == 0 && m_b == 0; }
  bool is_rational() const { return m_b == 0; }
  /// -1, 0 or +1: the sign of the real number a + b*sqrt2, decided exactly.
  int sign() const;

  double to_double() const;

 private:
  Rational m_a;  // rational part
  Rational m_b;  // coefficient of sqrt2
};

QSqrt2 operator+(QSqrt2 x, const QSqrt2& y);
QSqrt2 operator-(QSqrt2 x, const QSqrt2& y);
QSqrt2 operator*(QSqrt2 x, const QSqrt2& y);
QSqrt2 operator/(QSqrt2 x, const QSqrt2& y);
QSqrt2 operator-(const QSqrt2& x);
bool operator==(const QSqrt2& x, const QSqrt2& y);
bool operator!=(const QSqrt2& x, const QSqrt2& y);
bool operator<(const QSqrt2& x, const QSqrt2& y);

/// Exact text such as "0", "-1", "1/2", "sqrt2", "-sqrt2", "1+sqrt2", "1/2-3/2*sqrt2".
std::string to_string(const QSqrt2& x);
/// Parses the format written by to_string. Throws std::invalid_argument naming the text.
QSqrt2 parse_qsqrt2(const std::string& text);

}  // namespace cubemono
