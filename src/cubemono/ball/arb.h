#pragma once
/// \file arb.h
/// Owning handles for Arb's ball types, so that balls can live in std::vector and be freed by
/// RAII: Arb holds an arb_t (a real ball [m +- r], m an arbitrary-precision float, r an upper
/// bound), Acb an acb_t (a complex ball, real and imaginary parts each a real ball), Mag a mag_t
/// (a fixed-precision upper bound, what Arb uses for radii and norms).
///
/// Ball arithmetic (Arb, Debian's libflint-arb-dev): every operation returns a ball that contains
/// every result of the operation applied to points of its argument balls, so a chain of operations
/// started from balls that contain the exact inputs ends in a ball that contains the exact result.
/// That is what makes a bound computed here rigorous: the floating-point error of every step is
/// inside the radius. What remains trusted is Arb itself, GMP, MPFR and the compiler.
#include <acb.h>
#include <arb.h>
#include <mag.h>

#include <string>

namespace cubemono::ball {

/// The working precision of the proofs, in bits: two limbs. The entries of H are exact up to this
/// precision and every later step loses only a few dozen bits to rounding and cancellation.
constexpr slong kProofPrecision = 128;

class Arb {
 public:
  Arb() { arb_init(v_); }
  explicit Arb(double x) : Arb() { arb_set_d(v_, x); }
  ~Arb() { arb_clear(v_); }
  Arb(const Arb& o) : Arb() { arb_set(v_, o.v_); }
  Arb& operator=(const Arb& o) {
    arb_set(v_, o.v_);
    return *this;
  }
  Arb(Arb&& o) noexcept : Arb() { arb_swap(v_, o.v_); }
  Arb& operator=(Arb&& o) noexcept {
    arb_swap(v_, o.v_);
    return *this;
  }
  arb_ptr get() { return v_; }
  arb_srcptr get() const { return v_; }

 private:
  arb_t v_;
};

class Acb {
 public:
  Acb() { acb_init(v_); }
  ~Acb() { acb_clear(v_); }
  Acb(const Acb& o) : Acb() { acb_set(v_, o.v_); }
  Acb& operator=(const Acb& o) {
    acb_set(v_, o.v_);
    return *this;
  }
  Acb(Acb&& o) noexcept : Acb() { acb_swap(v_, o.v_); }
  Acb& operator=(Acb&& o) noexcept {
    acb_swap(v_, o.v_);
    return *this;
  }
  acb_ptr get() { return v_; }
  acb_srcptr get() const { return v_; }

 private:
  acb_t v_;
};

class Mag {
 public:
  Mag() { mag_init(v_); }
  ~Mag() { mag_clear(v_); }
  Mag(const Mag& o) : Mag() { mag_set(v_, o.v_); }
  Mag& operator=(const Mag& o) {
    mag_set(v_, o.v_);
    return *this;
  }
  mag_ptr get() { return v_; }
  mag_srcptr get() const { return v_; }
  /// An upper bound as a double (rounded up; +inf if it does not fit).
  double upper() const { return mag_get_d(v_); }

 private:
  mag_t v_;
};

/// A contiguous array of n complex balls (acb_ptr for Arb's vector functions).
class AcbVector {
 public:
  AcbVector() = default;
  explicit AcbVector(slong n) : n_(n), v_(n > 0 ? _acb_vec_init(n) : nullptr) {}
  ~AcbVector() {
    if (v_) _acb_vec_clear(v_, n_);
  }
  AcbVector(const AcbVector&) = delete;
  AcbVector& operator=(const AcbVector&) = delete;
  AcbVector(AcbVector&& o) noexcept : n_(o.n_), v_(o.v_) {
    o.n_ = 0;
    o.v_ = nullptr;
  }
  AcbVector& operator=(AcbVector&& o) noexcept {
    std::swap(n_, o.n_);
    std::swap(v_, o.v_);
    return *this;
  }
  slong size() const { return n_; }
  acb_ptr data() { return v_; }
  acb_srcptr data() const { return v_; }
  acb_ptr operator[](slong i) { return v_ + i; }
  acb_srcptr operator[](slong i) const { return v_ + i; }

 private:
  slong n_ = 0;
  acb_ptr v_ = nullptr;
};

/// The lower and upper endpoints of a real ball, rounded outward to doubles.
double lower_bound(const Arb& x);
double upper_bound(const Arb& x);
/// The ball [lo, hi] (endpoints rounded outward to the precision), for lo <= hi.
Arb interval(double lo, double hi, slong prec = kProofPrecision);
/// A decimal with `digits` significant digits that is at most (rounded down) or at least (rounded
/// up) the double x: how a proof writes an endpoint that must stay an endpoint.
std::string decimal_down(double x, int digits);
std::string decimal_up(double x, int digits);
/// A ball that contains the decimal number written in `text` (Arb's parser); throws
/// std::invalid_argument naming the text if it is not a decimal number.
Arb parse_decimal(const std::string& text, slong prec = kProofPrecision);
/// "[lo, hi]" rounded outward, for messages.
std::string interval_text(const Arb& x, int digits = 12);

/// Frees the calling thread's Arb/FLINT caches (pi, log 2 and the like, which Arb keeps per
/// thread) when it goes out of scope. A worker thread that used balls holds one around its work,
/// or those caches outlive the thread unreachable (LeakSanitizer reports them); the next use on
/// the thread recomputes them.
class ThreadCacheRelease {
 public:
  ThreadCacheRelease() = default;
  ThreadCacheRelease(const ThreadCacheRelease&) = delete;
  ThreadCacheRelease& operator=(const ThreadCacheRelease&) = delete;
  ~ThreadCacheRelease() { flint_cleanup(); }
};

}  // namespace cubemono::ball
