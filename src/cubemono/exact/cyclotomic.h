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
/// Storage and arithmetic are FLINT's fmpq_poly (integer coefficients over one common
/// denominator, canonical, so == is exact equality): products are fmpq_poly_mul followed by the
/// remainder mod Phi_N, inverses come from the extended Euclid algorithm (s x + t Phi_N = 1). Chosen
/// by measurement (bench/bench_number_field.cpp, the 6x6 products of 2I's I5/2 over Q(zeta_20)):
/// this is 12 times faster than a vector of GMP rationals (this type's first storage, itself 32
/// times slower than fmpq_poly used directly), and level with Antic's nf_elem and Calcium's ca_t,
/// which Debian also ships; FLINT is already a dependency (Arb is built on it), Antic and Calcium
/// would be new ones for no gain, and Calcium's headers are not valid C++.
#include <complex>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <flint/fmpq_poly.h>

#include "cubemono/exact/rational.h"

namespace cubemono {

namespace cyclotomic_detail {
/// The coefficients of Phi_n, constant term first (integers as Rationals); cached per n.
const std::vector<Rational>& cyclotomic_polynomial(int n);
/// Phi_n as an fmpq_poly, cached per n (never cleared; shared read-only between threads).
const fmpq_poly_struct* cyclotomic_modulus(int n);
/// Euler's phi(n).
int euler_phi(int n);
/// "a + b*z^k ..." with the generator written `name` ("zeta20").
std::string to_text(const std::vector<Rational>& c, const std::string& name);
}  // namespace cyclotomic_detail

template <int N>
class Cyclotomic {
  static_assert(N >= 1, "Q(zeta_N) needs N >= 1");

 public:
  Cyclotomic() { fmpq_poly_init(m_p); }
  Cyclotomic(long a) {  // NOLINT: integers embed implicitly
    fmpq_poly_init(m_p);
    fmpq_poly_set_si(m_p, a);
  }
  Cyclotomic(const Rational& a) {  // NOLINT: rationals embed implicitly
    fmpq_poly_init(m_p);
    fmpq_poly_set_mpq(m_p, a.get_mpq_t());
  }
  Cyclotomic(const Cyclotomic& o) {
    fmpq_poly_init(m_p);
    fmpq_poly_set(m_p, o.m_p);
  }
  Cyclotomic(Cyclotomic&& o) noexcept {
    fmpq_poly_init(m_p);
    fmpq_poly_swap(m_p, o.m_p);
  }
  Cyclotomic& operator=(const Cyclotomic& o) {
    if (this != &o) fmpq_poly_set(m_p, o.m_p);
    return *this;
  }
  Cyclotomic& operator=(Cyclotomic&& o) noexcept {
    fmpq_poly_swap(m_p, o.m_p);
    return *this;
  }
  ~Cyclotomic() { fmpq_poly_clear(m_p); }

  /// phi(N), the field's degree over Q.
  static std::size_t degree() {
    static const std::size_t d = static_cast<std::size_t>(cyclotomic_detail::euler_phi(N));
    return d;
  }
  /// zeta_N^k for any integer k.
  static Cyclotomic zeta(long k = 1) {
    const long e = ((k % N) + N) % N;
    Cyclotomic out;
    fmpq_poly_set_coeff_si(out.m_p, e, 1);
    out.reduce();
    return out;
  }
  /// sum_k c[k] zeta^k for a coefficient vector of any length (reduced mod Phi_N).
  static Cyclotomic from_power_coefficients(const std::vector<Rational>& c) {
    Cyclotomic out;
    for (std::size_t k = 0; k < c.size(); ++k)
      if (c[k] != 0) fmpq_poly_set_coeff_mpq(out.m_p, static_cast<slong>(k), c[k].get_mpq_t());
    out.reduce();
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
  std::vector<Rational> coefficients() const {
    std::vector<Rational> c(degree());
    const slong length = fmpq_poly_length(m_p);
    for (slong k = 0; k < length; ++k) fmpq_poly_get_coeff_mpq(c[static_cast<std::size_t>(k)].get_mpq_t(), m_p, k);
    return c;
  }
  /// The coordinate of zeta^0 (the value itself when is_rational()).
  Rational rational_part() const { return coefficient(0); }
  /// The coordinate of zeta^k, 0 <= k < phi(N).
  Rational coefficient(std::size_t k) const {
    Rational r;
    fmpq_poly_get_coeff_mpq(r.get_mpq_t(), m_p, static_cast<slong>(k));
    return r;
  }

  Cyclotomic& operator+=(const Cyclotomic& o) {
    fmpq_poly_add(m_p, m_p, o.m_p);
    return *this;
  }
  Cyclotomic& operator-=(const Cyclotomic& o) {
    fmpq_poly_sub(m_p, m_p, o.m_p);
    return *this;
  }
  Cyclotomic& operator*=(const Cyclotomic& o) {
    fmpq_poly_mul(m_p, m_p, o.m_p);
    reduce();
    return *this;
  }
  /// Throws std::domain_error on division by zero.
  Cyclotomic& operator/=(const Cyclotomic& o) { return *this *= o.inverse(); }
  Cyclotomic inverse() const {
    if (is_zero()) throw std::domain_error("Cyclotomic: division by zero");
    Cyclotomic out;
    fmpq_poly_t g, t;
    fmpq_poly_init(g);
    fmpq_poly_init(t);
    // s x + t Phi_N = g = 1 (Phi_N is irreducible and x != 0 has lower degree), so s = 1/x.
    fmpq_poly_xgcd(g, out.m_p, t, m_p, cyclotomic_detail::cyclotomic_modulus(N));
    const bool unit = fmpq_poly_is_one(g);
    fmpq_poly_clear(g);
    fmpq_poly_clear(t);
    if (!unit) throw std::logic_error("Cyclotomic: gcd with Phi_N is not 1");
    out.reduce();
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
    const std::vector<Rational> m = coefficients();
    std::vector<Rational> c(static_cast<std::size_t>(N));
    for (std::size_t k = 0; k < m.size(); ++k) c[(static_cast<std::size_t>(u) * k) % static_cast<std::size_t>(N)] += m[k];
    return from_power_coefficients(c);
  }
  bool is_zero() const { return fmpq_poly_is_zero(m_p) != 0; }
  bool is_rational() const { return fmpq_poly_length(m_p) <= 1; }
  /// The value in C at zeta = exp(2 pi i / N), in double precision (for cross-checks and display).
  std::complex<double> to_complex() const {
    std::complex<double> z = 0;
    const std::vector<Rational> m = coefficients();
    for (std::size_t k = 0; k < m.size(); ++k)
      z += m[k].get_d() * std::polar(1.0, 2 * 3.14159265358979323846 * static_cast<double>(k) / N);
    return z;
  }

  friend bool operator==(const Cyclotomic& x, const Cyclotomic& y) { return fmpq_poly_equal(x.m_p, y.m_p) != 0; }
  friend bool operator!=(const Cyclotomic& x, const Cyclotomic& y) { return !(x == y); }
  friend Cyclotomic operator+(Cyclotomic x, const Cyclotomic& y) { return x += y; }
  friend Cyclotomic operator-(Cyclotomic x, const Cyclotomic& y) { return x -= y; }
  friend Cyclotomic operator*(Cyclotomic x, const Cyclotomic& y) { return x *= y; }
  friend Cyclotomic operator/(Cyclotomic x, const Cyclotomic& y) { return x /= y; }
  friend Cyclotomic operator-(Cyclotomic x) {
    fmpq_poly_neg(x.m_p, x.m_p);
    return x;
  }

 private:
  // Keeps the degree below phi(N): the remainder mod Phi_N, only when there is one to take.
  void reduce() {
    if (fmpq_poly_length(m_p) > static_cast<slong>(degree())) fmpq_poly_rem(m_p, m_p, cyclotomic_detail::cyclotomic_modulus(N));
  }

  fmpq_poly_t m_p;  // the representative of degree < phi(N) in Q[x] / Phi_N
};

/// x of Q(zeta_M) in Q(zeta_N), M | N: zeta_M -> zeta_N^(N/M).
template <int N, int M>
Cyclotomic<N> embed(const Cyclotomic<M>& x) {
  static_assert(N % M == 0, "Q(zeta_M) lies in Q(zeta_N) only for M | N");
  const std::vector<Rational> from = x.coefficients();
  std::vector<Rational> c(static_cast<std::size_t>(N));
  for (std::size_t k = 0; k < from.size(); ++k) c[k * (N / M)] = from[k];
  return Cyclotomic<N>::from_power_coefficients(std::move(c));
}

/// Exact text in the power basis, e.g. "1/2 + 3*zeta20^2 - zeta20^5"; "0" for zero.
template <int N>
std::string to_string(const Cyclotomic<N>& x) {
  return cyclotomic_detail::to_text(x.coefficients(), "zeta" + std::to_string(N));
}

}  // namespace cubemono
