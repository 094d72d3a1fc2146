#include "cubemono/exact/cyclotomic8.h"

#include <stdexcept>

namespace cubemono {

Cyc8::Cyc8(const QSqrt2& re, const QSqrt2& im)
    : m_z(im.is_zero() ? re.cyclotomic() : re.cyclotomic() + Cyclotomic<8>::i() * im.cyclotomic()) {}

QSqrt2 Cyc8::real() const {
  const std::vector<Rational> c = m_z.coefficients();
  return QSqrt2(c[0], (c[1] - c[3]) / 2);
}

QSqrt2 Cyc8::imag() const {
  const std::vector<Rational> c = m_z.coefficients();
  return QSqrt2(c[2], (c[1] + c[3]) / 2);
}

Cyc8& Cyc8::operator/=(const Cyc8& o) {
  if (o.is_zero()) throw std::domain_error("Cyc8: division by zero");
  m_z /= o.m_z;
  return *this;
}

Cyc8 operator+(Cyc8 x, const Cyc8& y) { return x += y; }
Cyc8 operator-(Cyc8 x, const Cyc8& y) { return x -= y; }
Cyc8 operator*(Cyc8 x, const Cyc8& y) { return x *= y; }
Cyc8 operator/(Cyc8 x, const Cyc8& y) { return x /= y; }
Cyc8 operator-(const Cyc8& x) { return Cyc8(-x.cyclotomic()); }

std::string to_string(const Cyc8& z) {
  if (z.is_real()) return to_string(z.real());
  return to_string(z.real()) + "|" + to_string(z.imag());
}

Cyc8 parse_cyc8(const std::string& text) {
  std::size_t bar = text.find('|');
  if (bar == std::string::npos) return Cyc8(parse_qsqrt2(text));
  if (text.find('|', bar + 1) != std::string::npos)
    throw std::invalid_argument("parse_cyc8: not an element of Q(zeta8): '" + text + "'");
  return Cyc8(parse_qsqrt2(text.substr(0, bar)), parse_qsqrt2(text.substr(bar + 1)));
}

}  // namespace cubemono
