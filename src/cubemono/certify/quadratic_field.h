#pragma once
/// \file quadratic_field.h
/// Internal to the certificate checker: the quadratic fields Q(sqrt D) of the polyhedral
/// certificates, D = -3 (T, 2T: Q(sqrt -3) = Q(zeta_3)) and D = 5 (I, 2I, and the icosians'
/// components), as pairs a + b sqrt D of GMP rationals. The generator works in the power basis of
/// Q(zeta_N) (exact/cyclotomic.h); this is the checker's own arithmetic, written apart from it so
/// that a fault of one cannot hide in the other:
///   (a + b r)(c + d r) = (ac + D bd) + (ad + bc) r,  1/(a + b r) = (a - b r)/(a^2 - D b^2),
/// with complex conjugation b -> -b for D < 0 and the Galois map sqrt D -> -sqrt D (b -> -b) for
/// either sign. The text form is the generator's: "a+b*sqrt5", "a+b*i*sqrt3" (i*sqrt3 = sqrt -3).
#include <stdexcept>
#include <string>

#include "cubemono/exact/rational.h"

namespace cubemono::checker {

template <long D>
struct Quadratic {
  Rational a, b;  // a + b sqrt D

  Quadratic() = default;
  Quadratic(long n) : a(n), b(0) {}  // NOLINT: integers embed
  Quadratic(Rational x, Rational y = 0) : a(std::move(x)), b(std::move(y)) {}  // NOLINT: rationals embed

  Quadratic operator+(const Quadratic& o) const { return {a + o.a, b + o.b}; }
  Quadratic operator-(const Quadratic& o) const { return {a - o.a, b - o.b}; }
  Quadratic operator-() const { return {-a, -b}; }
  Quadratic operator*(const Quadratic& o) const { return {a * o.a + Rational(D) * b * o.b, a * o.b + b * o.a}; }
  Quadratic operator/(const Quadratic& o) const {
    const Rational n = o.a * o.a - Rational(D) * o.b * o.b;
    if (n == 0) throw std::domain_error("division by zero in Q(sqrt D)");
    return *this * Quadratic(o.a / n, -o.b / n);
  }
  Quadratic& operator+=(const Quadratic& o) { return *this = *this + o; }
  Quadratic& operator-=(const Quadratic& o) { return *this = *this - o; }
  bool operator==(const Quadratic& o) const { return a == o.a && b == o.b; }
  bool operator!=(const Quadratic& o) const { return !(*this == o); }

  /// sqrt D -> -sqrt D.
  Quadratic galois() const { return {a, -b}; }
  /// The complex conjugate: the Galois map for D < 0, the identity for D > 0.
  Quadratic conj() const { return D < 0 ? galois() : *this; }
  bool is_rational() const { return b == 0; }
  /// An algebraic integer of Q(sqrt D), D = -3 or 5 (both = 1 mod 4): a = m/2, b = n/2 with
  /// integers m = n (mod 2).
  bool is_algebraic_integer() const {
    const Rational ta = 2 * a, tb = 2 * b;
    if (ta.get_den() != 1 || tb.get_den() != 1) return false;
    return mpz_class(ta.get_num() - tb.get_num()) % 2 == 0;
  }
  /// The root as written: "sqrt5" or "i*sqrt3".
  static std::string root() { return D < 0 ? "i*sqrt" + std::to_string(-D) : "sqrt" + std::to_string(D); }
};

/// Parses "a", "b*root", "root", "-root", "a+b*root", "a-root" with a, b in the p/q form.
/// \throws std::invalid_argument naming the text.
template <long D>
Quadratic<D> parse_quadratic(const std::string& text) {
  const std::string root = Quadratic<D>::root();
  const auto bad = [&] { return std::invalid_argument("'" + text + "' is not a value a+b*" + root); };
  if (text.empty()) throw bad();
  if (text.size() < root.size() || text.compare(text.size() - root.size(), root.size(), root) != 0) {
    if (text.find("sqrt") != std::string::npos) throw bad();
    return Quadratic<D>(parse_rational(text));
  }
  std::string rest = text.substr(0, text.size() - root.size());
  if (!rest.empty() && rest.back() == '*') {
    rest.pop_back();
    if (rest.empty() || rest.back() == '+' || rest.back() == '-') throw bad();
  }
  // The split between a and b is the last sign that is not the first character.
  std::size_t split = std::string::npos;
  for (std::size_t k = rest.size(); k-- > 1;)
    if (rest[k] == '+' || rest[k] == '-') {
      split = k;
      break;
    }
  const std::string a_text = split == std::string::npos ? "" : rest.substr(0, split);
  std::string b_text = split == std::string::npos ? rest : rest.substr(split);
  if (!b_text.empty() && b_text[0] == '+') b_text = b_text.substr(1);
  Rational b;
  if (b_text.empty()) b = 1;
  else if (b_text == "-") b = -1;
  else b = parse_rational(b_text);
  if (b == 0) throw bad();
  return Quadratic<D>(a_text.empty() ? Rational(0) : parse_rational(a_text), b);
}

}  // namespace cubemono::checker
