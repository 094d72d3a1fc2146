#include "cubemono/spectrum/cross_check.h"

#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <cstdio>
#include <stdexcept>

#include <Eigen/SparseLU>

#include "cubemono/group/character_table.h"
#include "cubemono/numeric/parallel_for.h"

namespace cubemono {

namespace {

// An MPFR number of a fixed precision (all numbers of one computation share it).
class Real {
 public:
  explicit Real(mpfr_prec_t bits) {
    mpfr_init2(v_, bits);
    mpfr_set_zero(v_, 1);
  }
  Real(const Real& o) {
    mpfr_init2(v_, mpfr_get_prec(o.v_));
    mpfr_set(v_, o.v_, MPFR_RNDN);
  }
  Real(Real&& o) noexcept {
    mpfr_init2(v_, MPFR_PREC_MIN);
    mpfr_swap(v_, o.v_);
  }
  Real& operator=(const Real& o) {
    mpfr_set(v_, o.v_, MPFR_RNDN);
    return *this;
  }
  Real& operator=(Real&& o) noexcept {
    mpfr_swap(v_, o.v_);
    return *this;
  }
  ~Real() { mpfr_clear(v_); }
  mpfr_ptr p() { return v_; }
  mpfr_srcptr p() const { return v_; }
  double d() const { return mpfr_get_d(v_, MPFR_RNDN); }

 private:
  mpfr_t v_;
};

constexpr mpfr_rnd_t kRound = MPFR_RNDN;

// Complex vectors and matrices as separate real and imaginary parts.
struct CVec {
  std::vector<Real> re, im;
  CVec(std::size_t n, mpfr_prec_t bits) : re(n, Real(bits)), im(n, Real(bits)) {}
  std::size_t size() const { return re.size(); }
};

// The Hamiltonian in compressed rows with MPFR entries from the exact phases.
struct HpMatrix {
  std::vector<int> offset, column;
  std::vector<Real> re, im;
};

// exp(i pi k / D) in MPFR, cached by k (a lattice has few distinct phases).
class PhaseTable {
 public:
  PhaseTable(long long D, mpfr_prec_t bits) : D_(D), bits_(bits), pi_(bits) { mpfr_const_pi(pi_.p(), kRound); }
  const std::pair<Real, Real>& operator()(long long k) {
    k %= 2 * D_;
    if (k < 0) k += 2 * D_;
    auto it = cache_.find(k);
    if (it != cache_.end()) return it->second;
    Real angle(bits_), c(bits_), s(bits_);
    mpfr_mul_si(angle.p(), pi_.p(), static_cast<long>(k), kRound);
    mpfr_div_si(angle.p(), angle.p(), static_cast<long>(D_), kRound);
    mpfr_sin_cos(s.p(), c.p(), angle.p(), kRound);
    return cache_.emplace(k, std::make_pair(std::move(c), std::move(s))).first->second;
  }
  // A phase filled in before (the table is shared read-only by the threads after that).
  const std::pair<Real, Real>& at(long long k) const {
    k %= 2 * D_;
    if (k < 0) k += 2 * D_;
    auto it = cache_.find(k);
    if (it == cache_.end()) throw std::logic_error("cross-check: a phase was not tabulated");
    return it->second;
  }

 private:
  long long D_;
  mpfr_prec_t bits_;
  Real pi_;
  std::map<long long, std::pair<Real, Real>> cache_;
};

HpMatrix hp_hamiltonian(const GaugeField& f, HamiltonianKind kind, PhaseTable& phase, mpfr_prec_t bits) {
  const CubeLattice& l = *f.lattice;
  const HamiltonianRule rule = hamiltonian_rule(l, kind);
  const long scale = rule.scale;
  const LinkIndex links(l);
  // Rows: the diagonal (unless Hofstadter), then the neighbours.
  HpMatrix h;
  h.offset.push_back(0);
  for (int i = 0; i < static_cast<int>(links.site_count()); ++i) {
    if (rule.diagonal) {
      h.column.push_back(i);
      h.re.emplace_back(bits);
      h.im.emplace_back(bits);
      mpfr_set_si(h.re.back().p(), scale * static_cast<long>(links.neighbours(i).size()), kRound);
    }
    for (const auto& [j, signed_link] : links.neighbours(i)) {
      // H_ij = -scale exp(-i pi theta_ij / D), theta read along i -> j.
      const auto& [c, s] = phase(-theta_along(f, signed_link));
      h.column.push_back(j);
      h.re.emplace_back(bits);
      h.im.emplace_back(bits);
      mpfr_mul_si(h.re.back().p(), c.p(), -scale, kRound);
      mpfr_mul_si(h.im.back().p(), s.p(), -scale, kRound);
    }
    h.offset.push_back(static_cast<int>(h.column.size()));
  }
  return h;
}

// y = (H - sigma) x.
void multiply(const HpMatrix& h, const Real& sigma, const CVec& x, CVec& y, Real& t) {
  for (std::size_t i = 0; i + 1 < h.offset.size(); ++i) {
    mpfr_mul(y.re[i].p(), sigma.p(), x.re[i].p(), kRound);
    mpfr_neg(y.re[i].p(), y.re[i].p(), kRound);
    mpfr_mul(y.im[i].p(), sigma.p(), x.im[i].p(), kRound);
    mpfr_neg(y.im[i].p(), y.im[i].p(), kRound);
    for (int e = h.offset[i]; e < h.offset[i + 1]; ++e) {
      const int j = h.column[e];
      // (a + ib)(c + id) = (ac - bd) + i(ad + bc)
      mpfr_fma(y.re[i].p(), h.re[e].p(), x.re[j].p(), y.re[i].p(), kRound);
      mpfr_mul(t.p(), h.im[e].p(), x.im[j].p(), kRound);
      mpfr_sub(y.re[i].p(), y.re[i].p(), t.p(), kRound);
      mpfr_fma(y.im[i].p(), h.re[e].p(), x.im[j].p(), y.im[i].p(), kRound);
      mpfr_fma(y.im[i].p(), h.im[e].p(), x.re[j].p(), y.im[i].p(), kRound);
    }
  }
}

// <a, b> = sum conj(a_i) b_i.
void inner(const CVec& a, const CVec& b, Real& re, Real& im, Real& t) {
  mpfr_set_zero(re.p(), 1);
  mpfr_set_zero(im.p(), 1);
  for (std::size_t i = 0; i < a.size(); ++i) {
    mpfr_fma(re.p(), a.re[i].p(), b.re[i].p(), re.p(), kRound);
    mpfr_fma(re.p(), a.im[i].p(), b.im[i].p(), re.p(), kRound);
    mpfr_fma(im.p(), a.re[i].p(), b.im[i].p(), im.p(), kRound);
    mpfr_mul(t.p(), a.im[i].p(), b.re[i].p(), kRound);
    mpfr_sub(im.p(), im.p(), t.p(), kRound);
  }
}

void norm(const CVec& a, Real& out) {
  mpfr_set_zero(out.p(), 1);
  for (std::size_t i = 0; i < a.size(); ++i) {
    mpfr_fma(out.p(), a.re[i].p(), a.re[i].p(), out.p(), kRound);
    mpfr_fma(out.p(), a.im[i].p(), a.im[i].p(), out.p(), kRound);
  }
  mpfr_sqrt(out.p(), out.p(), kRound);
}

// b -= (cr + i ci) a.
void subtract_multiple(CVec& b, const CVec& a, const Real& cr, const Real& ci, Real& t) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    mpfr_mul(t.p(), cr.p(), a.re[i].p(), kRound);
    mpfr_sub(b.re[i].p(), b.re[i].p(), t.p(), kRound);
    mpfr_mul(t.p(), ci.p(), a.im[i].p(), kRound);
    mpfr_add(b.re[i].p(), b.re[i].p(), t.p(), kRound);
    mpfr_mul(t.p(), cr.p(), a.im[i].p(), kRound);
    mpfr_sub(b.im[i].p(), b.im[i].p(), t.p(), kRound);
    mpfr_mul(t.p(), ci.p(), a.re[i].p(), kRound);
    mpfr_sub(b.im[i].p(), b.im[i].p(), t.p(), kRound);
  }
}

// Modified Gram-Schmidt, twice. False if a column vanishes.
bool orthonormalize(std::vector<CVec>& x, mpfr_prec_t bits) {
  Real cr(bits), ci(bits), t(bits), nrm(bits);
  for (std::size_t j = 0; j < x.size(); ++j) {
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t i = 0; i < j; ++i) {
        inner(x[i], x[j], cr, ci, t);
        subtract_multiple(x[j], x[i], cr, ci, t);
      }
    norm(x[j], nrm);
    if (mpfr_zero_p(nrm.p())) return false;
    for (std::size_t i = 0; i < x[j].size(); ++i) {
      mpfr_div(x[j].re[i].p(), x[j].re[i].p(), nrm.p(), kRound);
      mpfr_div(x[j].im[i].p(), x[j].im[i].p(), nrm.p(), kRound);
    }
  }
  return true;
}

// Solves (H - sigma) x = b to relative residual 2^-target_bits: the double LU gives a correction
// from the residual, which is formed in MPFR. False if the residual stops falling.
bool solve(const HpMatrix& h, const Real& sigma, const Eigen::SparseLU<SparseComplex>& lu, const CVec& b, CVec& x,
           int target_bits, mpfr_prec_t bits) {
  const std::size_t n = b.size();
  CVec r = b, ax(n, bits);
  for (std::size_t i = 0; i < n; ++i) {
    mpfr_set_zero(x.re[i].p(), 1);
    mpfr_set_zero(x.im[i].p(), 1);
  }
  Real bn(bits), rn(bits), t(bits);
  norm(b, bn);
  if (mpfr_zero_p(bn.p())) return true;
  double previous = std::numeric_limits<double>::infinity();
  Eigen::VectorXcd rd(n);
  for (int step = 0; step < 200; ++step) {
    norm(r, rn);
    mpfr_div(t.p(), rn.p(), bn.p(), kRound);
    const double relative = t.d();
    if (relative == 0 || std::log2(relative) <= -target_bits) return true;
    // No longer contracting: the rounding floor of the residual (about kappa 2^-bits) is reached.
    if (relative > 0.5 * previous) return std::log2(relative) <= 48 - static_cast<int>(bits);
    previous = relative;
    // Scale the residual to unit norm before rounding it to double, so that nothing underflows.
    for (std::size_t i = 0; i < n; ++i) {
      mpfr_div(t.p(), r.re[i].p(), rn.p(), kRound);
      const double re = t.d();
      mpfr_div(t.p(), r.im[i].p(), rn.p(), kRound);
      rd[static_cast<Eigen::Index>(i)] = {re, t.d()};
    }
    const Eigen::VectorXcd y = lu.solve(rd);
    for (std::size_t i = 0; i < n; ++i) {
      mpfr_set_d(t.p(), y[static_cast<Eigen::Index>(i)].real(), kRound);
      mpfr_fma(x.re[i].p(), t.p(), rn.p(), x.re[i].p(), kRound);
      mpfr_set_d(t.p(), y[static_cast<Eigen::Index>(i)].imag(), kRound);
      mpfr_fma(x.im[i].p(), t.p(), rn.p(), x.im[i].p(), kRound);
    }
    multiply(h, sigma, x, ax, t);
    for (std::size_t i = 0; i < n; ++i) {
      mpfr_sub(r.re[i].p(), b.re[i].p(), ax.re[i].p(), kRound);
      mpfr_sub(r.im[i].p(), b.im[i].p(), ax.im[i].p(), kRound);
    }
  }
  return false;
}

// What all manifolds of one Hamiltonian share, built once: H in MPFR and in double, its norm bound,
// and every phase that H and the class operators use.
struct HpProblem {
  mpfr_prec_t bits;
  PhaseTable phase;
  HpMatrix h;
  SparseComplex hd;
  double hnorm;
  std::vector<int> class_operators;  // indices into ops, per class of the group of M
  HpProblem(const GaugeField& f, HamiltonianKind kind, const CrossCheckOptions& options)
      : bits(checked_bits(options)), phase(f.D, bits), h(hp_hamiltonian(f, kind, phase, bits)), hd(build_hamiltonian(f, kind)),
        hnorm(std::max(gershgorin_norm(hd), 1.0)), class_operators(class_operator_indices(group_for_monopole(f.M.get_num().get_si()))) {}
  void tabulate_class_phases(const std::vector<GaugeRotation>& ops) {
    for (int e : class_operators)
      for (long long k : ops.at(e).phase) phase(k);
  }
  static mpfr_prec_t checked_bits(const CrossCheckOptions& options) {
    if (options.bits < 64 || options.bits > 4096)
      throw std::invalid_argument("cross-check: precision " + std::to_string(options.bits) + " bits is outside 64..4096");
    return options.bits;
  }
};

std::string significant(const Real& x, int digits) {
  char* text = nullptr;
  mpfr_asprintf(&text, "%.*Rg", digits, x.p());
  std::string out = text ? text : "";
  mpfr_free_str(text);
  return out;
}

}  // namespace

namespace {

CrossCheck refine_and_label(const HpProblem& p, const GaugeField& f, const std::vector<GaugeRotation>& ops,
                            const Eigen::MatrixXcd& w, double energy, double gap, double neighbour_error,
                            const std::string& double_label, const CrossCheckOptions& options) {
  const mpfr_prec_t bits = p.bits;
  const std::size_t n = f.lattice->sites.size(), d = static_cast<std::size_t>(w.cols());
  if (static_cast<std::size_t>(w.rows()) != n || d == 0)
    throw std::invalid_argument("cross-check: the manifold basis does not match the lattice");
  CrossCheck out;
  const PhaseTable& phase = p.phase;
  const HpMatrix& h = p.h;
  const SparseComplex& hd = p.hd;
  const double hnorm = p.hnorm;

  // The shift: just below the manifold, so that its part of the spectrum dominates by gap/delta.
  if (!std::isfinite(gap)) gap = hnorm;  // a manifold that is the whole spectrum
  const double delta = std::max(1e-3 * gap, 1e-9 * hnorm);
  Real sigma(bits), zero(bits), t(bits);
  mpfr_set_d(sigma.p(), energy - delta, kRound);
  SparseComplex shifted = hd;
  for (Eigen::Index i = 0; i < shifted.rows(); ++i) shifted.coeffRef(i, i) -= energy - delta;
  shifted.makeCompressed();
  Eigen::SparseLU<SparseComplex> lu;
  lu.compute(shifted);
  if (lu.info() != Eigen::Success) {
    out.label = "unresolved";
    out.note = "the LU factorization of H - sigma failed";
    return out;
  }

  std::vector<CVec> x(d, CVec(n, bits));
  for (std::size_t c = 0; c < d; ++c)
    for (std::size_t i = 0; i < n; ++i) {
      mpfr_set_d(x[c].re[i].p(), w(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c)).real(), kRound);
      mpfr_set_d(x[c].im[i].p(), w(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c)).imag(), kRound);
    }
  // Targets a little above the rounding floor of 2^-bits (sums of N terms, condition numbers).
  const int target_bits = static_cast<int>(bits) - 32;
  std::vector<CVec> hx(d, CVec(n, bits));
  std::vector<std::vector<std::pair<Real, Real>>> g(d, std::vector<std::pair<Real, Real>>(d, {Real(bits), Real(bits)}));
  Real res(bits), mean(bits), spread(bits), a(bits), b(bits);
  auto rayleigh_ritz = [&] {
    // HX, G = X^* H X and ||HX - XG||_F.
    for (std::size_t c = 0; c < d; ++c) multiply(h, zero, x[c], hx[c], t);
    for (std::size_t r = 0; r < d; ++r)
      for (std::size_t c = 0; c < d; ++c) inner(x[r], hx[c], g[r][c].first, g[r][c].second, t);
    mpfr_set_zero(res.p(), 1);
    for (std::size_t c = 0; c < d; ++c) {
      CVec rc = hx[c];
      for (std::size_t r = 0; r < d; ++r) subtract_multiple(rc, x[r], g[r][c].first, g[r][c].second, t);
      norm(rc, a);
      mpfr_fma(res.p(), a.p(), a.p(), res.p(), kRound);
    }
    mpfr_sqrt(res.p(), res.p(), kRound);
  };
  if (!orthonormalize(x, bits)) {
    out.label = "unresolved";
    out.note = "the double-precision basis is not of full rank";
    return out;
  }
  rayleigh_ritz();
  double previous = res.d();
  for (int it = 1; it <= options.max_iterations; ++it) {
    if (res.d() == 0 || std::log2(res.d() / hnorm) <= -target_bits) break;
    std::vector<CVec> y(d, CVec(n, bits));
    bool solved = true;
    for (std::size_t c = 0; c < d && solved; ++c) solved = solve(h, sigma, lu, x[c], y[c], target_bits, bits);
    if (!solved) {
      out.note = "the mixed-precision solve stopped contracting (H - sigma too ill-conditioned)";
      break;
    }
    x = std::move(y);
    if (!orthonormalize(x, bits)) {
      out.note = "the iterated basis lost rank";
      break;
    }
    rayleigh_ritz();
    out.iterations = it;
    if (res.d() > 0.9 * previous) {
      out.note = "the residual stopped falling";
      break;
    }
    previous = res.d();
  }
  out.residual = res.d();

  // Mean and spread of the Ritz values: eigenvalues of G lie within ||G - mean I||_F of the mean.
  mpfr_set_zero(mean.p(), 1);
  for (std::size_t c = 0; c < d; ++c) mpfr_add(mean.p(), mean.p(), g[c][c].first.p(), kRound);
  mpfr_div_ui(mean.p(), mean.p(), static_cast<unsigned long>(d), kRound);
  mpfr_set_zero(spread.p(), 1);
  for (std::size_t r = 0; r < d; ++r)
    for (std::size_t c = 0; c < d; ++c) {
      mpfr_set(a.p(), g[r][c].first.p(), kRound);
      if (r == c) mpfr_sub(a.p(), a.p(), mean.p(), kRound);
      mpfr_fma(spread.p(), a.p(), a.p(), spread.p(), kRound);
      mpfr_fma(spread.p(), g[r][c].second.p(), g[r][c].second.p(), spread.p(), kRound);
    }
  mpfr_sqrt(spread.p(), spread.p(), kRound);
  out.energy = significant(mean, 30);
  out.spread = spread.d();

  // Characters of one operator per class, in MPFR.
  const long M = f.M.get_num().get_si();
  const CubeGroup& grp = group_for_monopole(M);
  const CharacterTable& table = cached_character_table(grp);
  std::vector<std::pair<Real, Real>> traces;
  for (int e : p.class_operators) {
    const GaugeRotation& u = ops.at(e);
    Real tr(bits), ti(bits);
    for (std::size_t c = 0; c < d; ++c)
      for (std::size_t i = 0; i < n; ++i) {
        // conj(x_{R(i)}) exp(i pi chi(R(i))) x_i
        const int r = u.image[i];
        const auto& [pc, ps] = phase.at(u.phase[r]);
        mpfr_mul(a.p(), pc.p(), x[c].re[i].p(), kRound);  // (pc + i ps)(xr + i xi)
        mpfr_mul(t.p(), ps.p(), x[c].im[i].p(), kRound);
        mpfr_sub(a.p(), a.p(), t.p(), kRound);
        mpfr_mul(b.p(), pc.p(), x[c].im[i].p(), kRound);
        mpfr_fma(b.p(), ps.p(), x[c].re[i].p(), b.p(), kRound);
        // conj(yr + i yi)(a + i b) = (yr a + yi b) + i (yr b - yi a)
        mpfr_fma(tr.p(), x[c].re[r].p(), a.p(), tr.p(), kRound);
        mpfr_fma(tr.p(), x[c].im[r].p(), b.p(), tr.p(), kRound);
        mpfr_fma(ti.p(), x[c].re[r].p(), b.p(), ti.p(), kRound);
        mpfr_mul(t.p(), x[c].im[r].p(), a.p(), kRound);
        mpfr_sub(ti.p(), ti.p(), t.p(), kRound);
      }
    traces.push_back({std::move(tr), std::move(ti)});
  }

  // The bound (see the header).
  const double separation = gap - neighbour_error - out.spread - std::abs(mean.d() - energy);
  const double dd = static_cast<double>(d);
  const double rounding = dd * static_cast<double>(n) * std::ldexp(1.0, 40 - static_cast<int>(bits));
  out.bound = separation > 0 ? 2.0 * dd * out.residual / separation + rounding : std::numeric_limits<double>::infinity();
  std::vector<long> nearest;
  std::vector<double> distance;
  Real sum_re(bits), sum_im(bits), chi(bits), sqrt2(bits), rounded(bits);
  mpfr_sqrt_ui(sqrt2.p(), 2, kRound);
  for (std::size_t irrep = 0; irrep < table.irr.size(); ++irrep) {
    mpfr_set_zero(sum_re.p(), 1);
    mpfr_set_zero(sum_im.p(), 1);
    for (std::size_t c = 0; c < traces.size(); ++c) {
      // chi = (a + b sqrt2) |C|, exact rationals rounded once to this precision.
      mpfr_set_q(chi.p(), table.irr[irrep][c].sqrt2_part().get_mpq_t(), kRound);
      mpfr_mul(chi.p(), chi.p(), sqrt2.p(), kRound);
      mpfr_set_q(t.p(), table.irr[irrep][c].rational_part().get_mpq_t(), kRound);
      mpfr_add(chi.p(), chi.p(), t.p(), kRound);
      mpfr_mul_si(chi.p(), chi.p(), table.class_sizes[c], kRound);
      mpfr_fma(sum_re.p(), chi.p(), traces[c].first.p(), sum_re.p(), kRound);
      mpfr_fma(sum_im.p(), chi.p(), traces[c].second.p(), sum_im.p(), kRound);
    }
    mpfr_div_si(sum_re.p(), sum_re.p(), table.order, kRound);
    mpfr_div_si(sum_im.p(), sum_im.p(), table.order, kRound);
    mpfr_round(rounded.p(), sum_re.p());
    nearest.push_back(mpfr_get_si(rounded.p(), kRound));
    mpfr_sub(a.p(), sum_re.p(), rounded.p(), kRound);
    mpfr_hypot(a.p(), a.p(), sum_im.p(), kRound);
    distance.push_back(a.d());
    out.integer_distance = std::max(out.integer_distance, a.d());
  }
  // The rounding of these sums is inside the allowance already.
  LabelDecision decision = decide_label(M, nearest, distance, out.bound, 0.0, d);
  out.label = decision.label;
  out.multiplicity = decision.multiplicity;
  if (!decision.note.empty()) out.note = out.note.empty() ? decision.note : out.note + "; " + decision.note;
  out.agrees = out.label == double_label;
  return out;
}

}  // namespace

CrossCheck cross_check_manifold(const GaugeField& f, const std::vector<GaugeRotation>& ops, HamiltonianKind kind,
                                const Eigen::MatrixXcd& w, double energy, double gap, double neighbour_error,
                                const std::string& double_label, const CrossCheckOptions& options) {
  HpProblem p(f, kind, options);
  p.tabulate_class_phases(ops);
  return refine_and_label(p, f, ops, w, energy, gap, neighbour_error, double_label, options);
}

std::vector<CrossCheck> cross_check_labels(const SpectrumResult& s, const GaugeField& f,
                                           const std::vector<GaugeRotation>& ops, HamiltonianKind kind,
                                           const CrossCheckOptions& options,
                                           const std::function<void(std::size_t, std::size_t)>& progress) {
  if (s.solver.vectors.cols() != s.solver.values.size() || s.solver.vectors.cols() == 0)
    throw std::invalid_argument("cross-check: the spectrum carries no eigenvectors (keep_vectors = false?)");
  HpProblem p(f, kind, options);
  p.tabulate_class_phases(ops);
  std::vector<Eigen::Index> start(s.manifolds.size(), 0);
  for (std::size_t i = 1; i < s.manifolds.size(); ++i)
    start[i] = start[i - 1] + static_cast<Eigen::Index>(s.manifolds[i - 1].degeneracy);
  std::vector<CrossCheck> out(s.manifolds.size());
  // MPFR keeps constants such as pi in caches that are per thread only when built thread-safe.
  const unsigned threads = mpfr_buildopt_tls_p() ? 0u : 1u;
  parallel_for_with_progress(
      s.manifolds.size(), threads,
      [&](std::size_t i) {
        const Manifold& m = s.manifolds[i];
        out[i] = refine_and_label(p, f, ops, s.solver.vectors.middleCols(start[i], static_cast<Eigen::Index>(m.degeneracy)),
                                  m.energy, std::min(m.gap_below, m.gap_above), s.solver.residual_tolerance, m.label,
                                  options);
        mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE);  // this thread's constants, before it ends
      },
      progress);
  return out;
}

}  // namespace cubemono
