#pragma once
// Comparison of two renderings of floating-point results by meaning, as numdiff and deal.II's
// golden-file tests compare: the committed file was written on another machine, whose processor,
// compiler and vector units summed in another order, so its last digits are not this machine's.
//
// Each line is split into fields at `separator` (none: the line is one field). A Text field must be
// equal character by character. In a Number field every number is taken out and what is left
// between the numbers must be equal; in a Mixed field only numbers with a decimal point or an
// exponent are taken out, so that integers (labels such as T_2, degeneracies, M) stay exact.
// LaTeX's "(a \pm b)\times 10^{k}" and "d\times 10^{k}" are read as the numbers a 10^k, b 10^k and
// d 10^k. Two numbers x, y agree when
//   |x - y| <= abs + rel max(|x|, |y|) + max(unit(x), unit(y)) + abs_factor * (the largest number
//              in field abs_from of either line),
// unit being the place value of the last printed digit (unless the rule says last_digit = false): two roundings of nearly equal values
// differ by one unit when they straddle a rounding boundary, the one change that printing only
// supported digits cannot rule out. The last term serves a value whose bound is printed beside it.
#include <string>
#include <vector>

namespace cubemono::test {

enum class FieldKind { Text, Number, Mixed };

struct FieldRule {
  FieldKind kind = FieldKind::Text;
  double abs = 0;
  double rel = 0;
  int abs_from = -1;       // a field whose largest number, times abs_factor, is added to abs
  double abs_factor = 0;
  bool last_digit = true;  // allow one unit of the last digit (not for values on a grid, such as a
                           // bound rounded up to 1, 2 or 5 times a power of ten: one digit is all)
};

struct NumdiffRules {
  char separator = 0;                 // 0: the whole line is one field
  std::vector<FieldRule> fields;      // by field index; fields beyond use `other`
  FieldRule other;
};

/// The differences between `expected` and `actual` that the rules do not allow, one line each
/// ("line 3, field 5: 4.1e-11 vs 9e-11"); empty when they agree.
std::vector<std::string> numdiff(const std::string& expected, const std::string& actual, const NumdiffRules& rules);

}  // namespace cubemono::test
