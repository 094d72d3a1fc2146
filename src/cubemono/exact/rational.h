#pragma once
/// \file rational.h
/// Exact rationals: GMP's mpq_class, always kept in canonical form (lowest terms, positive
/// denominator). Every constructor here canonicalizes, so equality is plain `==` on the value.
#include <gmpxx.h>
#include <string>

namespace cubemono {

using Rational = mpq_class;

/// The rational p/q in canonical form. \pre q != 0 (throws std::invalid_argument).
Rational make_rational(long p, long q = 1);

/// Exact decimal text: "3", "-1/2".
std::string to_string(const Rational& r);

/// Parses "p" or "p/q" (decimal integers). Throws std::invalid_argument naming the text.
Rational parse_rational(const std::string& text);

/// Whether r is an integer.
bool is_integer(const Rational& r);
/// a + b*root in the exact text format of the quadratic fields ("-3/4+1/2*sqrt2", "sqrt5", "-sqrt2"):
/// a alone when b = 0, a term "root" for |b| = 1.
std::string quadratic_text(const Rational& a, const Rational& b, const std::string& root);

}  // namespace cubemono
