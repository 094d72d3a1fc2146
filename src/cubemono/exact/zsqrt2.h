#pragma once
/// \file zsqrt2.h
/// ZSqrt2: an algebraic integer a + b*sqrt2 of Z[sqrt2], a and b GMP integers. The characters of
/// O and 2O and the SU(2) characters chi_j on them are algebraic integers of Q(sqrt2) (sums of
/// roots of unity), so the inner loops of the branching (recurrences, projections, weight sums)
/// run here: no denominators, no gcds, and the fused add_product allocates nothing once the
/// operands have their size. Conversion to and from QSqrt2 is exact; from_qsqrt2 refuses a
/// non-integral value.
#include <gmpxx.h>

#include <stdexcept>
#include <string>

#include "cubemono/exact/qsqrt2.h"

namespace cubemono {

struct ZSqrt2 {
  mpz_class a, b;  // a + b sqrt2

  bool operator==(const ZSqrt2& o) const { return a == o.a && b == o.b; }
  bool operator!=(const ZSqrt2& o) const { return !(*this == o); }
};

/// x as an element of Z[sqrt2]; std::logic_error naming `what` if a coordinate is not an integer.
inline ZSqrt2 from_qsqrt2(const QSqrt2& x, const std::string& what) {
  if (x.rational_part().get_den() != 1 || x.sqrt2_part().get_den() != 1)
    throw std::logic_error(what + " = " + to_string(x) + " is not an algebraic integer of Z[sqrt2]");
  return {x.rational_part().get_num(), x.sqrt2_part().get_num()};
}

inline QSqrt2 to_qsqrt2(const ZSqrt2& x) { return QSqrt2(Rational(x.a), Rational(x.b)); }

/// acc += x * y, with `scratch` for the product 2 x.b y.b (kept by the caller so that it is
/// allocated once).
inline void add_product(ZSqrt2& acc, const ZSqrt2& x, const ZSqrt2& y, mpz_class& scratch) {
  mpz_addmul(acc.a.get_mpz_t(), x.a.get_mpz_t(), y.a.get_mpz_t());
  mpz_mul(scratch.get_mpz_t(), x.b.get_mpz_t(), y.b.get_mpz_t());
  mpz_addmul_ui(acc.a.get_mpz_t(), scratch.get_mpz_t(), 2);
  mpz_addmul(acc.b.get_mpz_t(), x.a.get_mpz_t(), y.b.get_mpz_t());
  mpz_addmul(acc.b.get_mpz_t(), x.b.get_mpz_t(), y.a.get_mpz_t());
}

/// acc += n * x for an integer n.
inline void add_multiple(ZSqrt2& acc, long n, const ZSqrt2& x) {
  if (n >= 0) {
    mpz_addmul_ui(acc.a.get_mpz_t(), x.a.get_mpz_t(), static_cast<unsigned long>(n));
    mpz_addmul_ui(acc.b.get_mpz_t(), x.b.get_mpz_t(), static_cast<unsigned long>(n));
  } else {
    mpz_submul_ui(acc.a.get_mpz_t(), x.a.get_mpz_t(), static_cast<unsigned long>(-n));
    mpz_submul_ui(acc.b.get_mpz_t(), x.b.get_mpz_t(), static_cast<unsigned long>(-n));
  }
}

/// The three-term recurrence step of Chebyshev polynomials at w, in place: with (prev, cur) =
/// (P_{n-1}, P_n) and two_w = 2w, leaves (P_n, P_{n+1}), P_{n+1} = 2w P_n - P_{n-1}.
inline void chebyshev_step(ZSqrt2& prev, ZSqrt2& cur, const ZSqrt2& two_w, mpz_class& scratch) {
  mpz_neg(prev.a.get_mpz_t(), prev.a.get_mpz_t());
  mpz_neg(prev.b.get_mpz_t(), prev.b.get_mpz_t());
  add_product(prev, two_w, cur, scratch);
  std::swap(prev, cur);
}

}  // namespace cubemono
