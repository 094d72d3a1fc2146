#include "cubemono/exact/cyclotomic8.h"

#include <stdexcept>

namespace cubemono {

Cyc8& Cyc8::operator+=(const Cyc8& o) {
  m_re += o.m_re;
  m_im += o.m_im;
  return *this;
}

Cyc8& Cyc8::operator-=(const Cyc8& o) {
  m_re -= o.m_re;
  m_im -= o.m_im;
  return *this;
}

Cyc8& Cyc8::operator*=(const Cyc8& o) {
  QSqrt2 re = m_re * o.m_re - m_im * o.m_im;
  QSqrt2 im = m_re * o.m_im + m_im * o.m_re;
  m_re = std::move(re);
  m_im = std::move(im);
  return *this;
}

Cyc8& Cyc8::operator/=(const Cyc8& o) {
  QSqrt2 n = o.abs2();
  if (n.is_zero()) throw std::domain_error("Cyc8: division by zero");
  *this *= o.conj();
  m_re /= n;
  m_im /= n;
  return *this;
}

Cyc8 operator+(Cyc8 x, const Cyc8& y) { return x += y; }
Cyc8 operator-(Cyc8 x, const Cyc8& y) { return x -= y; }
Cyc8 operator*(Cyc8 x, const Cyc8& y) { return x *= y; }
Cyc8 operator/(Cyc8 x, const Cyc8& y) { return x /= y; }
Cyc8 operator-(const Cyc8& x) { return Cyc8(-x.real(), -x.imag()); }
bool operator==(const Cyc8& x, const Cyc8& y) { return x.real() == y.real() && x.imag() == y.imag(); }
bool operator!=(const Cyc8& x, const Cyc8& y) { return !(x == y); }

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
