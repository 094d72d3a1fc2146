#pragma once
/// \file decimal.h
/// The one rule for an integer typed by a user (an option, a list item, a torus side): plain
/// decimal digits, an optional leading '-' where negatives are meaningful, nothing else (no '+',
/// no blanks, no "0x", no exponent), so that every reader refuses the same texts.
#include <cstddef>
#include <string>

namespace cubemono {

/// Whether `s` is one or more decimal digits (after one '-' if `signed_ok`), at most max_digits of
/// them (so that a conversion cannot overflow before its range is checked).
inline bool is_plain_decimal(const std::string& s, bool signed_ok = false, std::size_t max_digits = 18) {
  const std::size_t k = (signed_ok && !s.empty() && s[0] == '-') ? 1 : 0;
  if (k == s.size() || s.size() - k > max_digits) return false;
  for (std::size_t i = k; i < s.size(); ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}

}  // namespace cubemono
