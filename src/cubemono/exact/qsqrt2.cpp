#include "cubemono/exact/qsqrt2.h"

#include <cmath>
#include <stdexcept>

namespace cubemono {

QSqrt2 QSqrt2::from_cyclotomic(const Cyclotomic<8>& z) {
  const std::vector<Rational> c = z.coefficients();
  if (c[2] != 0 || c[3] != -c[1]) throw std::invalid_argument("QSqrt2: " + to_string(z) + " is not real");
  QSqrt2 out;
  out.m_z = z;
  return out;
}

QSqrt2& QSqrt2::operator+=(const QSqrt2& o) {
  m_z += o.m_z;
  return *this;
}

QSqrt2& QSqrt2::operator-=(const QSqrt2& o) {
  m_z -= o.m_z;
  return *this;
}

QSqrt2& QSqrt2::operator*=(const QSqrt2& o) {
  m_z *= o.m_z;  // the real subfield is closed under the product
  return *this;
}

QSqrt2& QSqrt2::operator/=(const QSqrt2& o) {
  const Rational n = o.norm();
  // The norm of a non-zero element is non-zero because sqrt2 is irrational.
  if (n == 0) throw std::domain_error("QSqrt2: division by zero");
  m_z *= o.galois_conjugate().m_z;
  m_z *= Cyclotomic<8>(Rational(1 / n));
  return *this;
}

int QSqrt2::sign() const {
  const Rational a = rational_part(), b = sqrt2_part();
  int sa = sgn(a), sb = sgn(b);
  if (sa == 0) return sb;
  if (sb == 0 || sa == sb) return sa;
  // Opposite signs: |a| versus |b|*sqrt2, compared through the squares a^2 and 2b^2.
  int c = cmp(a * a, 2 * b * b);
  return c > 0 ? sa : (c < 0 ? sb : 0);
}

double QSqrt2::to_double() const { return rational_part().get_d() + sqrt2_part().get_d() * std::sqrt(2.0); }

QSqrt2 operator+(QSqrt2 x, const QSqrt2& y) { return x += y; }
QSqrt2 operator-(QSqrt2 x, const QSqrt2& y) { return x -= y; }
QSqrt2 operator*(QSqrt2 x, const QSqrt2& y) { return x *= y; }
QSqrt2 operator/(QSqrt2 x, const QSqrt2& y) { return x /= y; }
QSqrt2 operator-(const QSqrt2& x) { return QSqrt2::from_cyclotomic(-x.cyclotomic()); }
bool operator==(const QSqrt2& x, const QSqrt2& y) { return x.cyclotomic() == y.cyclotomic(); }
bool operator!=(const QSqrt2& x, const QSqrt2& y) { return !(x == y); }
bool operator<(const QSqrt2& x, const QSqrt2& y) { return (x - y).sign() < 0; }

std::string to_string(const QSqrt2& x) {
  return quadratic_text(x.rational_part(), x.sqrt2_part(), "sqrt2");
}

QSqrt2 parse_qsqrt2(const std::string& text) {
  auto fail = [&]() -> QSqrt2 {
    throw std::invalid_argument("parse_qsqrt2: not an element of Q(sqrt2): '" + text + "'");
  };
  if (text.empty()) return fail();
  const std::string tag = "sqrt2";
  std::size_t pos = text.find(tag);
  if (pos == std::string::npos) return QSqrt2(parse_rational(text));
  if (pos + tag.size() != text.size()) return fail();
  // Split "a(+|-)coef*sqrt2" at the sign that starts the sqrt2 term (not a leading sign).
  std::string head = text.substr(0, pos);
  std::size_t split = head.find_last_of("+-");
  std::string a_text, b_text;
  if (split == std::string::npos || split == 0) {
    b_text = head;
  } else {
    a_text = head.substr(0, split);
    b_text = head.substr(split);
  }
  Rational b;
  if (b_text.empty() || b_text == "+") {
    b = 1;
  } else if (b_text == "-") {
    b = -1;
  } else {
    if (b_text.back() != '*') return fail();
    b_text.pop_back();
    if (!b_text.empty() && b_text[0] == '+') b_text.erase(0, 1);
    b = parse_rational(b_text);
  }
  Rational a = a_text.empty() ? Rational(0) : parse_rational(a_text);
  return QSqrt2(a, b);
}

}  // namespace cubemono
