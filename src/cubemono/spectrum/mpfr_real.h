#pragma once
/// \file mpfr_real.h
/// MpfrReal: an owning mpfr_t whose precision is fixed in bits when it is made, for the
/// high-precision cross-check. Each number carries its own precision, so computations at
/// different precisions can run on different threads at once, and 128 or 256 bits mean two or
/// four 64-bit limbs exactly (Boost 1.74's mpfr_float sets one process-wide precision in decimal
/// digits, so it could only give 257 bits, five limbs, for 256).
///
/// Every operation rounds to nearest (MPFR_RNDN) into the precision of its destination; the
/// updates the inner loops need (a += b c, a -= b c) are one mpfr_fma each, rounded once.
#include <mpfr.h>

#include <gmpxx.h>

#include <string>
#include <utility>

namespace cubemono {

class MpfrReal {
 public:
  explicit MpfrReal(mpfr_prec_t bits) {
    mpfr_init2(v_, bits);
    mpfr_set_zero(v_, 1);
  }
  ~MpfrReal() { mpfr_clear(v_); }
  MpfrReal(const MpfrReal& o) : MpfrReal(mpfr_get_prec(o.v_)) { mpfr_set(v_, o.v_, MPFR_RNDN); }
  MpfrReal(MpfrReal&& o) noexcept : MpfrReal(mpfr_get_prec(o.v_)) { mpfr_swap(v_, o.v_); }
  /// Assignment keeps this number's precision (the value is rounded into it).
  MpfrReal& operator=(const MpfrReal& o) {
    mpfr_set(v_, o.v_, MPFR_RNDN);
    return *this;
  }
  MpfrReal& operator=(MpfrReal&& o) noexcept {
    if (mpfr_get_prec(v_) == mpfr_get_prec(o.v_)) mpfr_swap(v_, o.v_);
    else mpfr_set(v_, o.v_, MPFR_RNDN);
    return *this;
  }
  MpfrReal& operator=(double x) {
    mpfr_set_d(v_, x, MPFR_RNDN);
    return *this;
  }

  mpfr_ptr get() { return v_; }
  mpfr_srcptr get() const { return v_; }
  mpfr_prec_t bits() const { return mpfr_get_prec(v_); }
  double to_double() const { return mpfr_get_d(v_, MPFR_RNDN); }
  bool is_zero() const { return mpfr_zero_p(v_) != 0; }

  MpfrReal& operator+=(const MpfrReal& b) {
    mpfr_add(v_, v_, b.v_, MPFR_RNDN);
    return *this;
  }
  MpfrReal& operator-=(const MpfrReal& b) {
    mpfr_sub(v_, v_, b.v_, MPFR_RNDN);
    return *this;
  }
  MpfrReal& operator*=(long k) {
    mpfr_mul_si(v_, v_, k, MPFR_RNDN);
    return *this;
  }
  MpfrReal& operator/=(long k) {
    mpfr_div_si(v_, v_, k, MPFR_RNDN);
    return *this;
  }
  /// this += b c, rounded once.
  void add_product(const MpfrReal& b, const MpfrReal& c) { mpfr_fma(v_, b.v_, c.v_, v_, MPFR_RNDN); }
  /// this -= b c, rounded once (-(b c - this); negation is exact).
  void subtract_product(const MpfrReal& b, const MpfrReal& c) {
    mpfr_fms(v_, b.v_, c.v_, v_, MPFR_RNDN);
    mpfr_neg(v_, v_, MPFR_RNDN);
  }

 private:
  mpfr_t v_;
};

/// a b, sqrt(a), hypot(a, b): rounded into a's precision.
inline MpfrReal product(const MpfrReal& a, const MpfrReal& b) {
  MpfrReal out(a.bits());
  mpfr_mul(out.get(), a.get(), b.get(), MPFR_RNDN);
  return out;
}
inline MpfrReal square_root(const MpfrReal& a) {
  MpfrReal out(a.bits());
  mpfr_sqrt(out.get(), a.get(), MPFR_RNDN);
  return out;
}
inline MpfrReal hypotenuse(const MpfrReal& a, const MpfrReal& b) {
  MpfrReal out(a.bits());
  mpfr_hypot(out.get(), a.get(), b.get(), MPFR_RNDN);
  return out;
}
/// The exact rational q rounded to `bits`.
inline MpfrReal from_rational(const mpq_class& q, mpfr_prec_t bits) {
  MpfrReal out(bits);
  mpfr_set_q(out.get(), q.get_mpq_t(), MPFR_RNDN);
  return out;
}
/// x to `digits` significant decimal digits (MPFR's %Rg).
inline std::string significant(const MpfrReal& x, int digits) {
  char* text = nullptr;
  mpfr_asprintf(&text, "%.*Rg", digits, x.get());
  std::string out = text ? text : "";
  mpfr_free_str(text);
  return out;
}

}  // namespace cubemono
