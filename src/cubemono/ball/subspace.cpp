#include "cubemono/ball/subspace.h"

#include <acb_mat.h>

#include <stdexcept>

namespace cubemono::ball {

namespace {

// An owning acb_mat_t.
class AcbMat {
 public:
  AcbMat(slong r, slong c) { acb_mat_init(m_, r, c); }
  ~AcbMat() { acb_mat_clear(m_); }
  AcbMat(const AcbMat&) = delete;
  AcbMat& operator=(const AcbMat&) = delete;
  acb_mat_struct* get() { return m_; }
  acb_ptr operator()(slong i, slong j) { return acb_mat_entry(m_, i, j); }

 private:
  acb_mat_t m_;
};

// sum |z|^2 into `sum` (an upper bound).
void add_square(Mag& sum, acb_srcptr z) {
  Mag m;
  acb_get_mag(m.get(), z);
  mag_addmul(sum.get(), m.get(), m.get());
}

}  // namespace

Subspace::Subspace(const HermitianBallMatrix& h, const Eigen::MatrixXcd& x)
    : n_(h.size()), d_(static_cast<int>(x.cols())), prec_(h.precision()) {
  if (x.rows() != n_ || d_ < 1) throw std::invalid_argument("Subspace: the basis does not fit the matrix");
  const slong n = n_, d = d_;
  x_ = AcbVector(n * d);
  AcbVector xc(n * d);
  for (slong c = 0; c < d; ++c)
    for (slong i = 0; i < n; ++i) {
      const std::complex<double> v = x(i, c);
      acb_set_d_d(x_[c * n + i], v.real(), v.imag());
      acb_set_d_d(xc[c * n + i], v.real(), -v.imag());
    }
  AcbVector hx;
  h.multiply(x, hx);

  AcbMat s(d, d), a(d, d), s_inv(d, d), b(d, d);
  for (slong r = 0; r < d; ++r)
    for (slong c = 0; c < d; ++c) {
      acb_dot(s(r, c), nullptr, 0, xc[r * n], 1, x_[c * n], 1, n, prec_);
      acb_dot(a(r, c), nullptr, 0, xc[r * n], 1, hx[c * n], 1, n, prec_);
    }
  // eta >= ||S - I||_F >= ||S - I||_2.
  Mag sum;
  Acb t;
  for (slong r = 0; r < d; ++r)
    for (slong c = 0; c < d; ++c) {
      acb_set(t.get(), s(r, c));
      if (r == c) acb_sub_ui(t.get(), t.get(), 1, prec_);
      add_square(sum, t.get());
    }
  mag_sqrt(eta_.get(), sum.get());
  if (mag_cmp_2exp_si(eta_.get(), -1) >= 0) return;  // eta >= 1/2: X is far from orthonormal
  if (!acb_mat_inv(s_inv.get(), s.get(), prec_)) return;
  // 1 - eta from below, and the factors 1/(1 - eta) and 1/sqrt(1 - eta) from above.
  Mag one, low, inv, inv_sqrt;
  mag_one(one.get());
  mag_sub_lower(low.get(), one.get(), eta_.get());
  mag_inv(inv.get(), low.get());
  mag_rsqrt(inv_sqrt.get(), low.get());

  // c = Re tr(A) / d, a point (the midpoint), and r >= ||A - c S||_F / (1 - eta).
  Arb trace;
  for (slong k = 0; k < d; ++k) arb_add(trace.get(), trace.get(), acb_realref(a(k, k)), prec_);
  arb_div_si(trace.get(), trace.get(), d, prec_);
  Arb c;
  arb_get_mid_arb(c.get(), trace.get());
  Mag spread;
  for (slong r = 0; r < d; ++r)
    for (slong k = 0; k < d; ++k) {
      acb_mul_arb(t.get(), s(r, k), c.get(), prec_);
      acb_sub(t.get(), a(r, k), t.get(), prec_);
      add_square(spread, t.get());
    }
  Mag radius;
  mag_sqrt(radius.get(), spread.get());
  mag_mul(radius.get(), radius.get(), inv.get());

  // rho >= ||H X - X S^{-1} A||_F / sqrt(1 - eta).
  acb_mat_mul(b.get(), s_inv.get(), a.get(), prec_);
  Mag residual;
  AcbVector b_col(d);  // column col of S^{-1} A, contiguous for acb_dot
  for (slong col = 0; col < d; ++col) {
    for (slong k = 0; k < d; ++k) acb_set(b_col[k], b(k, col));
    for (slong i = 0; i < n; ++i) {
      // (H X - X B)(i, col) = hx(i, col) - sum_k X(i, k) B(k, col): row i of X is x_[i + k n].
      acb_dot(t.get(), hx[col * n + i], 1, x_[i], n, b_col[0], 1, d, prec_);
      add_square(residual, t.get());
    }
  }
  mag_sqrt(rho_.get(), residual.get());
  mag_mul(rho_.get(), rho_.get(), inv_sqrt.get());

  arb_set(ritz_.get(), c.get());
  mag_set(arb_radref(ritz_.get()), radius.get());
  arb_set(enclosure_.get(), c.get());
  mag_add(arb_radref(enclosure_.get()), radius.get(), rho_.get());
  s_inv_ = AcbVector(d * d);
  for (slong r = 0; r < d; ++r)
    for (slong k = 0; k < d; ++k) acb_set(s_inv_[k * d + r], s_inv(r, k));
  usable_ = true;
}

Acb Subspace::projected_trace(const PhasePermutation& u, PhaseTable& phases) const {
  if (!usable_) throw std::logic_error("Subspace: projected_trace on an unusable subspace");
  if (static_cast<int>(u.image.size()) != n_) throw std::invalid_argument("Subspace: the operator does not fit the matrix");
  const slong n = n_, d = d_;
  // T = X^* U X: T(a, b) = sum_i conj(X(R(i), a)) exp(i pi chi(R(i))) X(i, b). It is taken as
  // conj(T(a, b)) = sum_i X(i, a) conj((U X)(i, b)), so that each entry is one acb_dot (one
  // rounding per sum, several times faster than a multiply-add per term) without a conjugated
  // copy of X.
  AcbVector ux(n * d);
  for (slong i = 0; i < n; ++i) {
    const int r = u.image[static_cast<std::size_t>(i)];
    const Acb& z = phases(u.phase[static_cast<std::size_t>(r)]);
    for (slong b = 0; b < d; ++b) {
      acb_mul(ux[b * n + r], z.get(), x_[b * n + i], prec_);
      acb_conj(ux[b * n + r], ux[b * n + r]);
    }
  }
  Acb trace, t;
  for (slong a = 0; a < d; ++a)
    for (slong b = 0; b < d; ++b) {
      // T(a, b), then tr(S^{-1} T) = sum_{a, b} S^{-1}(b, a) T(a, b).
      acb_dot(t.get(), nullptr, 0, x_[a * n], 1, ux[b * n], 1, n, prec_);
      acb_conj(t.get(), t.get());
      acb_addmul(trace.get(), s_inv_[a * d + b], t.get(), prec_);
    }
  return trace;
}

Mag sin_theta(const Subspace& s, double delta) {
  Mag out;
  if (!(delta > 0)) {
    mag_inf(out.get());
    return out;
  }
  Mag lower;
  mag_set_d_lower(lower.get(), delta);
  mag_div(out.get(), s.residual().get(), lower.get());
  return out;
}

}  // namespace cubemono::ball
