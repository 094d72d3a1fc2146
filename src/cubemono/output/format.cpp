#include "cubemono/output/format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cubemono {

namespace {

// "nan", "inf" or "-inf": how every formatter spells a value that is not finite.
std::string non_finite_text(double x) { return std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf"; }

}  // namespace

std::string fixed(double x, int decimals) {
  if (!std::isfinite(x)) return non_finite_text(x);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  std::string s = buf;
  // "-0.000": every digit zero, so the sign is the rounding of a value below half a unit.
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string signed_fixed(double x, int decimals) {
  std::string s = fixed(x, decimals);
  // The sign from the text: a value that rounds to zero has lost its minus sign there.
  return s[0] == '-' ? s : "+" + s;
}

double decade_ceiling(double bound) {
  if (!(bound > 0) || !std::isfinite(bound)) return bound;
  double p = std::pow(10.0, std::floor(std::log10(bound)) + 1);
  // log10 may round across an integer; the loops make p the smallest power of ten above bound.
  while (p <= bound) p *= 10;
  while (p / 10 > bound) p /= 10;
  return p;
}

namespace {

// bound_ceiling as digit 10^exponent, the digit 1, 2 or 5.
std::pair<int, int> bound_grid(double bound) {
  const double decade = decade_ceiling(bound) / 10;  // 10^e <= bound < 10^(e+1)
  const int exponent = static_cast<int>(std::lround(std::log10(decade)));
  // (1 - 1e-15): decade is 10^e to an ulp or two; bound_ceiling restores >= exactly.
  for (int digit : {1, 2, 5})
    if (digit * decade >= bound * (1 - 1e-15)) return {digit, exponent};
  return {1, exponent + 1};
}

}  // namespace

double bound_ceiling(double bound) {
  if (!(bound > 0) || !std::isfinite(bound)) return bound;
  const auto [digit, exponent] = bound_grid(bound);
  // Computed as digit * 10^exponent and then moved up by an ulp where the product rounded below.
  double b = digit * std::pow(10.0, exponent);
  while (b < bound) b = std::nextafter(b, INFINITY);
  return b;
}

std::string bound_text(double bound) {
  char buf[32];
  if (!(bound > 0) || !std::isfinite(bound)) {
    std::snprintf(buf, sizeof buf, "%g", bound);
    return buf;
  }
  const auto [digit, exponent] = bound_grid(bound);
  std::snprintf(buf, sizeof buf, "%de%+03d", digit, exponent);
  return buf;
}

double supported_unit(double bound) { return decade_ceiling(10 * bound); }

std::string format_to_bound(double value, double bound) {
  char buf[64];
  if (!std::isfinite(value)) return non_finite_text(value);
  if (!(bound > 0) || !std::isfinite(bound)) {
    std::snprintf(buf, sizeof buf, "%.6e", value);
    return buf;
  }
  const int unit_exponent = static_cast<int>(std::lround(std::log10(supported_unit(bound))));
  const double unit = std::pow(10.0, unit_exponent);
  const double rounded = std::round(value / unit) * unit;
  if (rounded == 0) return "0";
  const int exponent = static_cast<int>(std::floor(std::log10(std::abs(rounded))));
  std::snprintf(buf, sizeof buf, "%.*e", std::max(0, exponent - unit_exponent), rounded);
  return buf;
}

std::string significant(double value, int digits, double bound) {
  char buf[64];
  if (!std::isfinite(value)) return non_finite_text(value);
  std::snprintf(buf, sizeof buf, "%.*e", std::max(0, digits - 1), value);
  if (!(bound > 0) || !std::isfinite(bound) || value == 0) return buf;
  // The place value of the last of `digits` significant digits, against the bound's decade.
  const double last = std::pow(10.0, std::floor(std::log10(std::abs(value))) - (digits - 1));
  return last >= supported_unit(bound) ? std::string(buf) : format_to_bound(value, bound);
}

std::string format_with_error(double value, double error, bool latex) {
  const char* pm = latex ? "\\pm" : "+-";
  char buf[96];
  if (!std::isfinite(value)) return non_finite_text(value);
  if (!(error > 0) || !std::isfinite(error)) {
    std::snprintf(buf, sizeof buf, "%.10g", value);
    return buf;
  }
  const int k = static_cast<int>(std::floor(std::log10(error)));
  if (k >= -3 || std::abs(value) >= 1e-3) {
    const int decimals = std::max(0, 1 - k);
    return fixed(value, decimals) + " " + pm + " " + fixed(error, decimals);
  }
  // In units of 10^k: the error has two significant digits, the value the same last digit.
  const double unit = std::pow(10.0, k);
  const std::string v = fixed(value / unit, 1), e = fixed(error / unit, 1);
  if (latex) std::snprintf(buf, sizeof buf, "(%s %s %s)\\times 10^{%d}", v.c_str(), pm, e.c_str(), k);
  else std::snprintf(buf, sizeof buf, "(%s %s %s)e%+03d", v.c_str(), pm, e.c_str(), k);
  return buf;
}

std::string general(double x, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

}  // namespace cubemono
