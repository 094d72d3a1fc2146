#pragma once
// The strict validators every option of the command line is declared with: each refuses what is
// not exactly the syntax it names and says so with the bad value (exit 2 through cli/run.h).
#include <CLI/CLI.hpp>

#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "cubemono/core/decimal.h"
#include "cubemono/lattice/cube_lattice.h"

namespace cubemono::cli {

/// A strict decimal integer: an optional '-' and digits only (no blanks, no '+', no exponent),
/// within [lo, hi]; the message names the bad value.
inline CLI::Validator integer_in(long lo, long hi) {
  const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& s) -> std::string {
        // Any number of digits: one too large for a long is out of range (ERANGE), not "not an integer".
        if (!is_plain_decimal(s, true, std::string::npos)) return "must be an integer, got '" + s + "'";
        errno = 0;
        const long v = std::strtol(s.c_str(), nullptr, 10);
        if (errno == ERANGE || v < lo || v > hi) return range_message(lo, hi, s);
        return "";
      },
      range);
}

/// An integer "p" or a fraction "p/q" (q >= 1, at most max_den) with lo <= p/q <= hi.
inline CLI::Validator rational_in(long lo, long hi, long max_den) {
  const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, max_den, range](std::string& s) -> std::string {
        const std::size_t slash = s.find('/');
        const std::string num = s.substr(0, slash), den = slash == std::string::npos ? "1" : s.substr(slash + 1);
        if (!is_plain_decimal(num, true, 9) || !is_plain_decimal(den, false, 9) || std::stol(den) == 0)
          return "must be an integer or a fraction p/q, got '" + s + "'";
        const long p = std::stol(num), q = std::stol(den);
        if (q > max_den) return "denominator must be at most " + std::to_string(max_den) + ", got '" + s + "'";
        if (p < lo * q || p > hi * q) return "must be in " + range + ", got " + s;
        return "";
      },
      "p or p/q, " + range);
}

/// A finite number above zero (strtod syntax, the whole word; no blanks around it, the rule of
/// the integer options too: ' 1e-3' is refused as ' 4' is).
inline CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(s.c_str(), &end);
        const bool blank = !s.empty() && (std::isspace(static_cast<unsigned char>(s.front())) != 0);
        if (s.empty() || blank || *end != '\0' || errno == ERANGE || !(v > 0) || v == HUGE_VAL)
          return "must be a positive number, got '" + s + "'";
        return "";
      },
      "NUMBER > 0");
}

/// A path, list or name: anything but the empty string (an empty --vectors or --tables once
/// exited 0 having written nothing, and an empty --only or --Nd meant the default).
inline CLI::Validator non_empty() {
  return CLI::Validator([](std::string& s) -> std::string { return s.empty() ? "must not be empty" : ""; }, "");
}

/// One of the listed words.
inline CLI::Validator one_of(const std::vector<std::string>& allowed) {
  std::string list;
  for (const std::string& x : allowed) list += (list.empty() ? "" : "|") + x;
  return CLI::Validator(
      [allowed, list](std::string& s) -> std::string {
        for (const std::string& x : allowed)
          if (x == s) return "";
        return "must be one of " + list + ", got '" + s + "'";
      },
      list);
}

}  // namespace cubemono::cli
