#pragma once
/// \file cyclotomic.h
/// Cyclotomic<N>: an element of the cyclotomic field Q(zeta_N), zeta_N = exp(2 pi i / N), with
/// exact rational coordinates in the power basis 1, zeta, ..., zeta^(phi(N) - 1). The field is
/// Q[x] / Phi_N(x), Phi_N the N-th cyclotomic polynomial (monic, integer, degree phi(N), computed
/// once per N by dividing x^N - 1 by Phi_d for every proper divisor d of N), so the coordinates
/// are unique and == is exact equality. N is a template parameter so that Matrix<Cyclotomic<N>>
/// and every exact algorithm over a field work unchanged.
///
/// What the polyhedral groups need (issue 25): Q(zeta_12) holds Q(i) and Q(zeta_3) (2T),
/// Q(zeta_8) = Q(i, sqrt2) (2O; Cyc8 of cyclotomic8.h is the same field in another basis),
/// Q(zeta_20) holds Q(zeta_5), Q(i) and sqrt5 (2I). Named elements: zeta(k), i() (4 | N),
/// sqrt2() (8 | N), sqrt3() (12 | N), sqrt5() (5 | N), golden_ratio() (5 | N).
///
/// Division solves x * y = 1 by exact elimination on the phi(N) x phi(N) rational matrix of
/// multiplication by y (the field has no zero divisors, so the system is regular for y != 0).
#include <complex>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "cubemono/exact/rational.h"

namespace cubemono {

namespace cyclotomic_detail {
/// The coefficients of Phi_n, constant term first (integers as Rationals); cached per n.
const std::vector<Rational>& cyclotomic_polynomial(int n);
/// Euler's phi(n).
int euler_phi(int n);
/// r := r mod Phi_n, for a coefficient vector of any length (resized to phi(n)).
void reduce(std::vector<Rational>& r, int n);
/// The coordinates of x^{-1} (x != 0, length phi(n)). Throws std::domain_error for x = 0.
std::vector<Rational> inverse(const std::vector<Rational>& x, int n);
/// "a + b*z^k ..." with the generator written `name` ("zeta20").
std::string to_text(const std::vector<Rational>& c, const std::string& name);
}  // namespace cyclotomic_detail

template <int N>
class Cyclotomic {
  static_assert(N >= 1, "Q(zeta_N) needs N >= 1");

 public:
  Cyclotomic() : m_c(degree()) {}
  Cyclotomic(long a) : Cyclotomic(Rational(a)) {}  // NOLINT: integers embed implicitly
  Cyclotomic(const Rational& a) : m_c(degree()) { m_c[0] = a; }  // NOLINT: rationals embed implicitly

  /// phi(N), the field's degree over Q.
  static std::size_t degree() {
    static const std::size_t d = static_cast<std::size_t>(cyclotomic_detail::euler_phi(N));
    return d;
  }
  /// zeta_N^k for any integer k.
  static Cyclotomic zeta(long k = 1) {
    const long e = ((k % N) + N) % N;
    std::vector<Rational> c(static_cast<std::size_t>(e) + 1);
    c[static_cast<std::size_t>(e)] = 1;
    return from_power_coefficients(std::move(c));
  }
  /// sum_k c[k] zeta^k for a coefficient vector of any length (reduced mod Phi_N).
  static Cyclotomic from_power_coefficients(std::vector<Rational> c) {
    cyclotomic_detail::reduce(c, N);
    Cyclotomic out;
    out.m_c = std::move(c);
    return out;
  }
  static Cyclotomic i() {
    static_assert(N % 4 == 0, "i = zeta_N^(N/4) needs 4 | N");
    return zeta(N / 4);
  }
  static Cyclotomic sqrt2() {  // zeta_8 + zeta_8^-1 = 2 cos(pi/4)
    static_assert(N % 8 == 0, "sqrt2 = zeta_8 + zeta_8^-1 needs 8 | N");
    return zeta(N / 8) + zeta(-N / 8);
  }
  static Cyclotomic sqrt3() {  // -i (zeta_3 - zeta_3^-1) = 2 sin(2 pi / 3)
    static_assert(N % 12 == 0, "sqrt3 needs 12 | N (zeta_3 and i)");
    return -i() * (zeta(N / 3) - zeta(-N / 3));
  }
  static Cyclotomic sqrt5() {  // the Gauss sum zeta_5 - zeta_5^2 - zeta_5^3 + zeta_5^4
    static_assert(N % 5 == 0, "sqrt5 needs 5 | N");
    const long u = N / 5;
    return zeta(u) - zeta(2 * u) - zeta(3 * u) + zeta(4 * u);
  }
  static Cyclotomic golden_ratio() {  // (1 + sqrt5) / 2 = 1 + zeta_5 + zeta_5^-1
    static_assert(N % 5 == 0, "the golden ratio needs 5 | N");
    return Cyclotomic(1) + zeta(N / 5) + zeta(-N / 5);
  }

  /// The coordinates in the power basis (length phi(N)).
  const std::vector<Rational>& coefficients() const { return m_c; }

  Cyclotomic& operator+=(const Cyclotomic& o) {
    for (std::size_t k = 0; k < m_c.size(); ++k) m_c[k] += o.m_c[k];
    return *this;
  }
  Cyclotomic& operator-=(const Cyclotomic& o) {
    for (std::size_t k = 0; k < m_c.size(); ++k) m_c[k] -= o.m_c[k];
    return *this;
  }
  Cyclotomic& operator*=(const Cyclotomic& o) {
    std::vector<Rational> p(2 * m_c.size() - 1);
    for (std::size_t a = 0; a < m_c.size(); ++a) {
      if (m_c[a] == 0) continue;
      for (std::size_t b = 0; b < o.m_c.size(); ++b)
        if (o.m_c[b] != 0) p[a + b] += m_c[a] * o.m_c[b];
    }
    cyclotomic_detail::reduce(p, N);
    m_c = std::move(p);
    return *this;
  }
  /// Throws std::domain_error on division by zero.
  Cyclotomic& operator/=(const Cyclotomic& o) { return *this *= o.inverse(); }
  Cyclotomic inverse() const {
    Cyclotomic out;
    out.m_c = cyclotomic_detail::inverse(m_c, N);
    return out;
  }

  /// The complex conjugate, zeta -> zeta^-1 (a field automorphism).
  Cyclotomic conj() const { return galois(-1); }
  /// The Galois automorphism zeta -> zeta^t, t coprime to N (std::invalid_argument otherwise):
  /// for N = 5, galois(2) maps sqrt5 to -sqrt5 and phi to 1 - phi.
  Cyclotomic galois(long t) const {
    const long u = ((t % N) + N) % N;
    long a = u, b = N;
    while (b != 0) {
      const long r = a % b;
      a = b;
      b = r;
    }
    if (a != 1 && N > 1) throw std::invalid_argument("Cyclotomic::galois: t = " + std::to_string(t) + " is not coprime to N = " + std::to_string(N));
    std::vector<Rational> c(static_cast<std::size_t>(N));
    for (std::size_t k = 0; k < m_c.size(); ++k) c[(static_cast<std::size_t>(u) * k) % static_cast<std::size_t>(N)] += m_c[k];
    return from_power_coefficients(std::move(c));
  }
  bool is_zero() const {
    for (const Rational& c : m_c)
      if (c != 0) return false;
    return true;
  }
  bool is_rational() const {
    for (std::size_t k = 1; k < m_c.size(); ++k)
      if (m_c[k] != 0) return false;
    return true;
  }
  /// The value in C at zeta = exp(2 pi i / N), in double precision (for cross-checks and display).
  std::complex<double> to_complex() const {
    std::complex<double> z = 0;
    for (std::size_t k = 0; k < m_c.size(); ++k)
      z += m_c[k].get_d() * std::polar(1.0, 2 * 3.14159265358979323846 * static_cast<double>(k) / N);
    return z;
  }

  friend bool operator==(const Cyclotomic& x, const Cyclotomic& y) { return x.m_c == y.m_c; }
  friend bool operator!=(const Cyclotomic& x, const Cyclotomic& y) { return !(x == y); }
  friend Cyclotomic operator+(Cyclotomic x, const Cyclotomic& y) { return x += y; }
  friend Cyclotomic operator-(Cyclotomic x, const Cyclotomic& y) { return x -= y; }
  friend Cyclotomic operator*(Cyclotomic x, const Cyclotomic& y) { return x *= y; }
  friend Cyclotomic operator/(Cyclotomic x, const Cyclotomic& y) { return x /= y; }
  friend Cyclotomic operator-(Cyclotomic x) {
    for (Rational& c : x.m_c) c = -c;
    return x;
  }

 private:
  std::vector<Rational> m_c;  // power-basis coordinates, length phi(N)
};

/// Exact text in the power basis, e.g. "1/2 + 3*zeta20^2 - zeta20^5"; "0" for zero.
template <int N>
std::string to_string(const Cyclotomic<N>& x) {
  return cyclotomic_detail::to_text(x.coefficients(), "zeta" + std::to_string(N));
}

}  // namespace cubemono
