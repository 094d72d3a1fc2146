#pragma once
/// \file qsqrt2.h
/// QSqrt2: an element a + b*sqrt2 of the real quadratic field Q(sqrt2), with a, b exact
/// rationals. This is the field of the quaternion lifts of the cube rotations and of every
/// character of O and 2O. The representation (a, b) is unique, so == is exact equality;
/// comparison and sign are exact too (no floating point).
///
/// A thin view of Cyclotomic<8> (exact/cyclotomic.h), the one cyclotomic field type, restricted
/// to its real subfield: a + b sqrt2 is stored as a + b zeta - b zeta^3 (sqrt2 = zeta + zeta^-1
/// = zeta - zeta^3 for zeta = zeta_8), and every operation is Cyclotomic<8>'s but the division,
/// which multiplies by the Galois conjugate a - b sqrt2 and divides by the rational norm.
#include <string>

#include "cubemono/exact/cyclotomic.h"
#include "cubemono/exact/rational.h"

namespace cubemono {

class QSqrt2 {
 public:
  QSqrt2() = default;
  QSqrt2(long a) : m_z(a) {}                      // NOLINT: integers embed implicitly
  QSqrt2(const Rational& a, const Rational& b = 0)  // NOLINT
      : m_z(b == 0 ? Cyclotomic<8>(a) : Cyclotomic<8>::from_power_coefficients({a, b, 0, -b})) {}

  static QSqrt2 sqrt2() { return QSqrt2(Rational(0), Rational(1)); }
  /// The view of a real element of Q(zeta8); throws std::invalid_argument for a non-real one.
  static QSqrt2 from_cyclotomic(const Cyclotomic<8>& z);

  Rational rational_part() const { return m_z.coefficient(0); }  ///< a
  Rational sqrt2_part() const { return m_z.coefficient(1); }     ///< b
  /// The same number in Cyclotomic<8>.
  const Cyclotomic<8>& cyclotomic() const { return m_z; }

  QSqrt2& operator+=(const QSqrt2& o);
  QSqrt2& operator-=(const QSqrt2& o);
  QSqrt2& operator*=(const QSqrt2& o);
  QSqrt2& operator/=(const QSqrt2& o);  ///< throws std::domain_error on division by zero

  /// The Galois conjugate a - b*sqrt2.
  QSqrt2 galois_conjugate() const { return QSqrt2(rational_part(), -sqrt2_part()); }
  /// The field norm a^2 - 2 b^2 (a rational).
  Rational norm() const {
    const Rational a = rational_part(), b = sqrt2_part();
    return a * a - 2 * b * b;
  }

  bool is_zero() const { return m_z.is_zero(); }
  bool is_rational() const { return m_z.is_rational(); }
  /// -1, 0 or +1: the sign of the real number a + b*sqrt2, decided exactly.
  int sign() const;

  double to_double() const;

 private:
  Cyclotomic<8> m_z;  // a + b zeta - b zeta^3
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
