#include "cubemono/exact/rational.h"

#include <stdexcept>

namespace cubemono {

Rational make_rational(long p, long q) {
  if (q == 0) throw std::invalid_argument("make_rational: denominator must be non-zero");
  Rational r(p, q);
  r.canonicalize();
  return r;
}

std::string to_string(const Rational& r) { return r.get_str(); }

Rational parse_rational(const std::string& text) {
  Rational r;
  // mpq_class accepts "p/q"; reject empty, spaces and zero denominators explicitly because
  // GMP's parser is lenient about some of them.
  if (text.empty() || text.find_first_of(" \t\n") != std::string::npos)
    throw std::invalid_argument("parse_rational: not a rational number: '" + text + "'");
  if (r.set_str(text, 10) != 0)
    throw std::invalid_argument("parse_rational: not a rational number: '" + text + "'");
  if (r.get_den() == 0)
    throw std::invalid_argument("parse_rational: zero denominator in '" + text + "'");
  r.canonicalize();
  return r;
}

bool is_integer(const Rational& r) { return r.get_den() == 1; }

std::string quadratic_text(const Rational& a, const Rational& b, const std::string& root) {
  if (b == 0) return to_string(a);
  const Rational abs_b = abs(b);
  const std::string sb = abs_b == 1 ? root : to_string(abs_b) + "*" + root;
  if (a == 0) return (b < 0 ? "-" : "") + sb;
  return to_string(a) + (b < 0 ? "-" : "+") + sb;
}

}  // namespace cubemono
