#pragma once
/// \file cyclotomic8.h
/// Cyc8: an element x + i*y of the cyclotomic field Q(zeta8) = Q(i, sqrt2), with x, y in
/// Q(sqrt2). The SU(2) matrices of the 2O quaternions and every explicit irrep matrix of O and
/// 2O live here. The pair (x, y) is unique, so == is exact equality.
#include <string>

#include "cubemono/exact/qsqrt2.h"

namespace cubemono {

class Cyc8 {
 public:
  Cyc8() = default;
  Cyc8(long x) : m_re(x) {}                             // NOLINT: integers embed implicitly
  Cyc8(QSqrt2 re, QSqrt2 im = QSqrt2()) : m_re(std::move(re)), m_im(std::move(im)) {}  // NOLINT

  static Cyc8 i() { return Cyc8(QSqrt2(), QSqrt2(1)); }

  const QSqrt2& real() const { return m_re; }
  const QSqrt2& imag() const { return m_im; }

  Cyc8& operator+=(const Cyc8& o);
  Cyc8& operator-=(const Cyc8& o);
  Cyc8& operator*=(const Cyc8& o);
  Cyc8& operator/=(const Cyc8& o);  ///< throws std::domain_error on division by zero

  /// Complex conjugate x - i*y.
  Cyc8 conj() const { return Cyc8(m_re, -m_im); }
  /// |z|^2 = x^2 + y^2, an element of Q(sqrt2).
  QSqrt2 abs2() const { return m_re * m_re + m_im * m_im; }
  bool is_zero() const { return m_re.is_zero() && m_im.is_zero(); }
  bool is_real() const { return m_im.is_zero(); }

 private:
  QSqrt2 m_re;  // real part
  QSqrt2 m_im;  // imaginary part
};

Cyc8 operator+(Cyc8 x, const Cyc8& y);
Cyc8 operator-(Cyc8 x, const Cyc8& y);
Cyc8 operator*(Cyc8 x, const Cyc8& y);
Cyc8 operator/(Cyc8 x, const Cyc8& y);
Cyc8 operator-(const Cyc8& x);
bool operator==(const Cyc8& x, const Cyc8& y);
bool operator!=(const Cyc8& x, const Cyc8& y);

/// Exact text: the real part alone when real, else "re|im" with both parts as in
/// to_string(QSqrt2), e.g. "1/2*sqrt2|-1/2*sqrt2".
std::string to_string(const Cyc8& z);
/// Parses the format written by to_string. Throws std::invalid_argument naming the text.
Cyc8 parse_cyc8(const std::string& text);

}  // namespace cubemono
