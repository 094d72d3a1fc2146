#include "cubemono/ball/arb.h"

#include <arf.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace cubemono::ball {

double lower_bound(const Arb& x) {
  arf_t t;
  arf_init(t);
  arb_get_lbound_arf(t, x.get(), 53);
  const double d = arf_get_d(t, ARF_RND_FLOOR);
  arf_clear(t);
  return d;
}

double upper_bound(const Arb& x) {
  arf_t t;
  arf_init(t);
  arb_get_ubound_arf(t, x.get(), 53);
  const double d = arf_get_d(t, ARF_RND_CEIL);
  arf_clear(t);
  return d;
}

Arb interval(double lo, double hi, slong prec) {
  Arb a, b, out;
  arb_set_d(a.get(), lo);
  arb_set_d(b.get(), hi);
  arb_union(out.get(), a.get(), b.get(), prec);
  return out;
}

namespace {

// x printed with `digits` significant digits, then moved by one unit of the last digit (in the
// direction `up`) while the printed number is on the wrong side of x.
std::string decimal_toward(double x, int digits, bool up) {
  if (!std::isfinite(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*e", digits - 1, x);
  for (int step = 0; step < 4; ++step) {
    const double back = std::strtod(buf, nullptr);
    if (up ? back >= x : back <= x) return buf;
    // One unit of the last printed digit, away from x.
    const char* e = std::strchr(buf, 'e');
    const int exponent = std::atoi(e + 1);
    const double unit = std::pow(10.0, exponent - (digits - 1));
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, up ? back + unit : back - unit);
  }
  throw std::logic_error("decimal rounding did not converge for " + std::to_string(x));
}

}  // namespace

std::string decimal_down(double x, int digits) { return decimal_toward(x, digits, false); }
std::string decimal_up(double x, int digits) { return decimal_toward(x, digits, true); }

Arb parse_decimal(const std::string& text, slong prec) {
  Arb out;
  // Arb's parser accepts "[m +/- r]" too; a plain decimal is what proofs store.
  const bool plain = !text.empty() && text.find_first_not_of("+-0123456789.eE") == std::string::npos;
  if (!plain || arb_set_str(out.get(), text.c_str(), prec) != 0)
    throw std::invalid_argument("'" + text + "' is not a decimal number");
  return out;
}

std::string interval_text(const Arb& x, int digits) {
  return "[" + decimal_down(lower_bound(x), digits) + ", " + decimal_up(upper_bound(x), digits) + "]";
}

}  // namespace cubemono::ball
