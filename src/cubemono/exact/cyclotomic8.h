#pragma once
/// \file cyclotomic8.h
/// Cyc8: an element x + i*y of the cyclotomic field Q(zeta8) = Q(i, sqrt2), with x, y in
/// Q(sqrt2). The SU(2) matrices of the 2O quaternions and every explicit irrep matrix of O and
/// 2O live here.
///
/// A thin view of Cyclotomic<8> (exact/cyclotomic.h), the one cyclotomic field type: the value is
/// stored in the power basis c0 + c1 zeta + c2 zeta^2 + c3 zeta^3, zeta = (1 + i)/sqrt2, and read
/// in the cube's coordinates x + i y through
///   x = c0 + (c1 - c3)/2 sqrt2,  y = c2 + (c1 + c3)/2 sqrt2
/// (zeta^2 = i, zeta^3 = (-1 + i)/sqrt2; conversely sqrt2 = zeta - zeta^3). The power-basis
/// coordinates are unique, so == is exact equality, as it was for the pair (x, y).
#include <string>

#include "cubemono/exact/cyclotomic.h"
#include "cubemono/exact/qsqrt2.h"

namespace cubemono {

class Cyc8 {
 public:
  Cyc8() = default;
  Cyc8(long x) : m_z(x) {}                                // NOLINT: integers embed implicitly
  Cyc8(const QSqrt2& re, const QSqrt2& im = QSqrt2());   // NOLINT: Q(sqrt2) embeds implicitly
  /// The view of an element of Cyclotomic<8>.
  explicit Cyc8(Cyclotomic<8> z) : m_z(std::move(z)) {}

  static Cyc8 i() { return Cyc8(Cyclotomic<8>::i()); }

  /// x and y of x + i y.
  QSqrt2 real() const;
  QSqrt2 imag() const;
  /// The same number in Cyclotomic<8>.
  const Cyclotomic<8>& cyclotomic() const { return m_z; }

  Cyc8& operator+=(const Cyc8& o) {
    m_z += o.m_z;
    return *this;
  }
  Cyc8& operator-=(const Cyc8& o) {
    m_z -= o.m_z;
    return *this;
  }
  Cyc8& operator*=(const Cyc8& o) {
    m_z *= o.m_z;
    return *this;
  }
  Cyc8& operator/=(const Cyc8& o);  ///< throws std::domain_error on division by zero

  /// Complex conjugate x - i*y.
  Cyc8 conj() const { return Cyc8(m_z.conj()); }
  /// |z|^2 = x^2 + y^2, an element of Q(sqrt2).
  QSqrt2 abs2() const { return Cyc8(m_z * m_z.conj()).real(); }
  bool is_zero() const { return m_z.is_zero(); }
  bool is_real() const { return m_z == m_z.conj(); }

  friend bool operator==(const Cyc8& x, const Cyc8& y) { return x.m_z == y.m_z; }
  friend bool operator!=(const Cyc8& x, const Cyc8& y) { return !(x == y); }

 private:
  Cyclotomic<8> m_z;
};

Cyc8 operator+(Cyc8 x, const Cyc8& y);
Cyc8 operator-(Cyc8 x, const Cyc8& y);
Cyc8 operator*(Cyc8 x, const Cyc8& y);
Cyc8 operator/(Cyc8 x, const Cyc8& y);
Cyc8 operator-(const Cyc8& x);

/// Exact text: the real part alone when real, else "re|im" with both parts as in
/// to_string(QSqrt2), e.g. "1/2*sqrt2|-1/2*sqrt2".
std::string to_string(const Cyc8& z);
/// Parses the format written by to_string. Throws std::invalid_argument naming the text.
Cyc8 parse_cyc8(const std::string& text);

}  // namespace cubemono
