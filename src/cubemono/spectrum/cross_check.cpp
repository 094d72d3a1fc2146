#include "cubemono/spectrum/cross_check.h"

// Boost.Multiprecision's mpfr_float (Debian libboost-dev) with its Eigen traits for the small dense
// matrices; the one raw MPFR call left is mpfr_asprintf, for the %Rg format of the energies.
#include <boost/multiprecision/eigen.hpp>
#include <boost/multiprecision/gmp.hpp>
#include <boost/multiprecision/mpfr.hpp>
#include <boost/math/constants/constants.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>

#include <Eigen/SparseLU>

#include "cubemono/group/character_table.h"
#include "cubemono/numeric/parallel_for.h"

namespace cubemono {

namespace {

namespace mp = boost::multiprecision;
using Real = mp::mpfr_float;
using RealMatrix = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;

// Boost's default precision is one process-wide value in Boost 1.74 (not per thread): it is set
// once, before any number of the computation exists and before the worker threads start, and
// restored afterwards. Every number of one computation then has the same precision, so no Boost
// function changes the default on the fly (it does so only for arguments of another precision).
class PrecisionScope {
 public:
  explicit PrecisionScope(int bits) : digits_(Real::default_precision()) {
    // Boost 1.74 sets precision in decimal digits: the fewest digits that give at least `bits` bits.
    unsigned digits = 1;
    while (static_cast<int>(mp::detail::digits10_2_2(digits)) < bits) ++digits;
    Real::default_precision(digits);
  }
  ~PrecisionScope() { Real::default_precision(digits_); }
  PrecisionScope(const PrecisionScope&) = delete;
  PrecisionScope& operator=(const PrecisionScope&) = delete;

 private:
  unsigned digits_;
};

// Held by every cross-check for its whole run, so that no other one changes the default precision
// under it.
std::mutex& precision_mutex() {
  static std::mutex m;
  return m;
}

// The precision a number of this computation actually has, in bits.
int precision_bits() { return static_cast<int>(mpfr_get_prec(Real(0).backend().data())); }

Real to_real(const mpq_class& q) { return Real(mp::mpq_rational(q.get_mpq_t())); }

// Complex numbers, vectors and the Hamiltonian hold real and imaginary parts as separate mpfr_float
// arrays. Measured against Eigen matrices of mpc_complex (the other way Boost offers): those ran the
// M = 4, N_d = 18 cross-check in 8.5 s against 3.9 s, because every complex product goes through
// mpc_mul and a heap temporary, where `y += a * b` on mpfr_float is one mpfr_fma in place (Boost's
// expression templates), which the loops below are written in.
struct CNumber {
  Real re, im;
};
struct CVec {
  std::vector<Real> re, im;
  explicit CVec(std::size_t n) : re(n), im(n) {}
  std::size_t size() const { return re.size(); }
};

// The Hamiltonian in compressed rows with entries from the exact phases.
struct HpMatrix {
  std::vector<int> offset, column;
  std::vector<Real> re, im;
};

// exp(i pi k / D), cached by k (a lattice has few distinct phases).
class PhaseTable {
 public:
  explicit PhaseTable(long long D) : D_(D), pi_(boost::math::constants::pi<Real>()) {}
  const CNumber& operator()(long long k) {
    k = reduce(k);
    auto it = cache_.find(k);
    if (it != cache_.end()) return it->second;
    const Real angle = pi_ * static_cast<long>(k) / static_cast<long>(D_);
    return cache_.emplace(k, CNumber{cos(angle), sin(angle)}).first->second;
  }
  // A phase filled in before (the table is shared read-only by the threads after that).
  const CNumber& at(long long k) const {
    auto it = cache_.find(reduce(k));
    if (it == cache_.end()) throw std::logic_error("cross-check: a phase was not tabulated");
    return it->second;
  }

 private:
  long long reduce(long long k) const {
    k %= 2 * D_;
    return k < 0 ? k + 2 * D_ : k;
  }
  long long D_;
  Real pi_;
  std::map<long long, CNumber> cache_;
};

HpMatrix hp_hamiltonian(const GaugeField& f, HamiltonianKind kind, PhaseTable& phase) {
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
      h.re.emplace_back(scale * static_cast<long>(links.neighbours(i).size()));
      h.im.emplace_back(0);
    }
    for (const auto& [j, signed_link] : links.neighbours(i)) {
      // H_ij = -scale exp(-i pi theta_ij / D), theta read along i -> j.
      const CNumber& z = phase(-theta_along(f, signed_link));
      h.column.push_back(j);
      h.re.emplace_back(z.re * -scale);
      h.im.emplace_back(z.im * -scale);
    }
    h.offset.push_back(static_cast<int>(h.column.size()));
  }
  return h;
}

// y = (H + shift) x (shift = -sigma for H - sigma). Every update is `a += b * c` on mpfr_float,
// which Boost's expression templates turn into one mpfr_fma in place.
void multiply(const HpMatrix& h, const Real& shift, const CVec& x, CVec& y) {
  for (std::size_t i = 0; i + 1 < h.offset.size(); ++i) {
    Real& yr = y.re[i];
    Real& yi = y.im[i];
    yr = shift * x.re[i];
    yi = shift * x.im[i];
    for (int e = h.offset[i]; e < h.offset[i + 1]; ++e) {
      const auto j = static_cast<std::size_t>(h.column[e]);
      // (a + ib)(c + id) = (ac - bd) + i(ad + bc)
      yr += h.re[e] * x.re[j];
      yr -= h.im[e] * x.im[j];
      yi += h.re[e] * x.im[j];
      yi += h.im[e] * x.re[j];
    }
  }
}

// <a, b> = sum conj(a_i) b_i.
CNumber inner(const CVec& a, const CVec& b) {
  CNumber z{0, 0};
  for (std::size_t i = 0; i < a.size(); ++i) {
    z.re += a.re[i] * b.re[i];
    z.re += a.im[i] * b.im[i];
    z.im += a.re[i] * b.im[i];
    z.im -= a.im[i] * b.re[i];
  }
  return z;
}

Real norm(const CVec& a) {
  Real s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    s += a.re[i] * a.re[i];
    s += a.im[i] * a.im[i];
  }
  return sqrt(s);
}

// b -= c a.
void subtract_multiple(CVec& b, const CVec& a, const CNumber& c) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    b.re[i] -= c.re * a.re[i];
    b.re[i] += c.im * a.im[i];
    b.im[i] -= c.re * a.im[i];
    b.im[i] -= c.im * a.re[i];
  }
}

// Modified Gram-Schmidt, twice. False if a column vanishes.
bool orthonormalize(std::vector<CVec>& x) {
  for (std::size_t j = 0; j < x.size(); ++j) {
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t i = 0; i < j; ++i) subtract_multiple(x[j], x[i], inner(x[i], x[j]));
    const Real nrm = norm(x[j]);
    if (nrm == 0) return false;
    for (std::size_t i = 0; i < x[j].size(); ++i) {
      x[j].re[i] /= nrm;
      x[j].im[i] /= nrm;
    }
  }
  return true;
}

// Solves (H - sigma) x = b to relative residual 2^-target_bits: the double LU gives a correction
// from the residual, which is formed in high precision. False if the residual stops falling.
bool solve(const HpMatrix& h, const Real& minus_sigma, const Eigen::SparseLU<SparseComplex>& lu, const CVec& b,
           CVec& x, int target_bits, int bits) {
  const std::size_t n = b.size();
  CVec r = b, ax(n);
  for (std::size_t i = 0; i < n; ++i) x.re[i] = x.im[i] = 0;
  const Real bn = norm(b);
  if (bn == 0) return true;
  double previous = std::numeric_limits<double>::infinity();
  Eigen::VectorXcd rd(static_cast<Eigen::Index>(n));
  Real t;  // reused, so that the loops allocate nothing
  for (int step = 0; step < 200; ++step) {
    const Real rn = norm(r);
    const double relative = static_cast<double>(Real(rn / bn));
    if (relative == 0 || std::log2(relative) <= -target_bits) return true;
    // No longer contracting: the rounding floor of the residual (about kappa 2^-bits) is reached.
    if (relative > 0.5 * previous) return std::log2(relative) <= 48 - bits;
    previous = relative;
    // Scale the residual to unit norm before rounding it to double, so that nothing underflows.
    for (std::size_t i = 0; i < n; ++i) {
      t = r.re[i] / rn;
      const double re = static_cast<double>(t);
      t = r.im[i] / rn;
      rd[static_cast<Eigen::Index>(i)] = {re, static_cast<double>(t)};
    }
    const Eigen::VectorXcd y = lu.solve(rd);
    for (std::size_t i = 0; i < n; ++i) {
      t = y[static_cast<Eigen::Index>(i)].real();
      x.re[i] += t * rn;
      t = y[static_cast<Eigen::Index>(i)].imag();
      x.im[i] += t * rn;
    }
    multiply(h, minus_sigma, x, ax);
    for (std::size_t i = 0; i < n; ++i) {
      r.re[i] = b.re[i] - ax.re[i];
      r.im[i] = b.im[i] - ax.im[i];
    }
  }
  return false;
}

// What all manifolds of one Hamiltonian share, built once: H in high precision and in double, its
// norm bound, and every phase that H and the class operators use.
struct HpProblem {
  PrecisionScope precision;
  int bits;
  PhaseTable phase;
  HpMatrix h;
  SparseComplex hd;
  double hnorm;
  std::vector<int> class_operators;  // indices into ops, per class of the group of M
  HpProblem(const GaugeField& f, HamiltonianKind kind, const CrossCheckOptions& options)
      : precision(checked_bits(options)), bits(precision_bits()), phase(f.D), h(hp_hamiltonian(f, kind, phase)),
        hd(build_hamiltonian(f, kind)), hnorm(std::max(gershgorin_norm(hd), 1.0)),
        class_operators(class_operator_indices(group_for_monopole(f.M.get_num().get_si()))) {}
  void tabulate_class_phases(const std::vector<GaugeRotation>& ops) {
    for (int e : class_operators)
      for (long long k : ops.at(e).phase) phase(k);
  }
  static int checked_bits(const CrossCheckOptions& options) {
    if (options.bits < 64 || options.bits > 4096)
      throw std::invalid_argument("cross-check: precision " + std::to_string(options.bits) + " bits is outside 64..4096");
    return options.bits;
  }
};

std::string significant(const Real& x, int digits) {
  char* text = nullptr;
  mpfr_asprintf(&text, "%.*Rg", digits, x.backend().data());
  std::string out = text ? text : "";
  mpfr_free_str(text);
  return out;
}

CrossCheck unresolved(std::string note) {
  CrossCheck out;
  out.bits = precision_bits();
  out.note = std::move(note);
  return out;
}

CrossCheck refine_and_label(const HpProblem& p, const GaugeField& f, const std::vector<GaugeRotation>& ops,
                            const Eigen::MatrixXcd& w, double energy, double gap, double neighbour_error,
                            const std::optional<std::string>& double_label, const CrossCheckOptions& options) {
  const Eigen::Index n = static_cast<Eigen::Index>(f.lattice->sites.size()), d = w.cols();
  if (w.rows() != n || d == 0) throw std::invalid_argument("cross-check: the manifold basis does not match the lattice");
  CrossCheck out;
  out.bits = p.bits;
  const double hnorm = p.hnorm;

  // The shift: just below the manifold, so that its part of the spectrum dominates by gap/delta.
  if (!std::isfinite(gap)) gap = hnorm;  // a manifold that is the whole spectrum
  const double delta = std::max(1e-5 * gap, 1e-13 * hnorm);
  const Real minus_sigma(delta - energy);
  SparseComplex shifted = p.hd;
  for (Eigen::Index i = 0; i < shifted.rows(); ++i) shifted.coeffRef(i, i) -= energy - delta;
  shifted.makeCompressed();
  Eigen::SparseLU<SparseComplex> lu;
  lu.compute(shifted);
  if (lu.info() != Eigen::Success) return unresolved("the LU factorization of H - sigma failed");

  const std::size_t un = static_cast<std::size_t>(n), ud = static_cast<std::size_t>(d);
  std::vector<CVec> x(ud, CVec(un));
  for (std::size_t c = 0; c < ud; ++c)
    for (std::size_t i = 0; i < un; ++i) {
      const std::complex<double> z = w(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c));
      x[c].re[i] = z.real();
      x[c].im[i] = z.imag();
    }
  // Targets a little above the rounding floor of 2^-bits (sums of N terms, condition numbers).
  const int target_bits = p.bits - 32;
  std::vector<CVec> hx(ud, CVec(un));
  RealMatrix g_re(d, d), g_im(d, d);  // G = X^* H X
  Real res;
  const Real zero = 0;
  auto rayleigh_ritz = [&] {
    // HX, G and ||HX - XG||_F.
    for (std::size_t c = 0; c < ud; ++c) multiply(p.h, zero, x[c], hx[c]);
    for (std::size_t r = 0; r < ud; ++r)
      for (std::size_t c = 0; c < ud; ++c) {
        const CNumber z = inner(x[r], hx[c]);
        g_re(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = z.re;
        g_im(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = z.im;
      }
    Real sum = 0;
    for (std::size_t c = 0; c < ud; ++c) {
      CVec rc = hx[c];
      for (std::size_t r = 0; r < ud; ++r)
        subtract_multiple(rc, x[r], {g_re(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)),
                                     g_im(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c))});
      const Real a = norm(rc);
      sum += a * a;
    }
    res = sqrt(sum);
  };
  if (!orthonormalize(x)) return unresolved("the double-precision basis is not of full rank");
  rayleigh_ritz();
  double previous = static_cast<double>(res);
  for (int it = 1; it <= options.max_iterations; ++it) {
    const double r = static_cast<double>(res);
    if (r == 0 || std::log2(r / hnorm) <= -target_bits) break;
    std::vector<CVec> y(ud, CVec(un));
    bool solved = true;
    for (std::size_t c = 0; c < ud && solved; ++c) solved = solve(p.h, minus_sigma, lu, x[c], y[c], target_bits, p.bits);
    if (!solved) {
      out.note = "the mixed-precision solve stopped contracting (H - sigma too ill-conditioned)";
      break;
    }
    x = std::move(y);
    if (!orthonormalize(x)) {
      out.note = "the iterated basis lost rank";
      break;
    }
    rayleigh_ritz();
    out.iterations = it;
    if (static_cast<double>(res) > 0.9 * previous) {
      out.note = "the residual stopped falling";
      break;
    }
    previous = static_cast<double>(res);
  }
  out.residual = static_cast<double>(res);

  // Mean and spread of the Ritz values: eigenvalues of G lie within ||G - mean I||_F of the mean.
  const Real mean = Real(g_re.trace()) / static_cast<long>(d);
  const RealMatrix centred = g_re - RealMatrix::Identity(d, d) * mean;
  const Real spread = sqrt(Real(centred.squaredNorm() + g_im.squaredNorm()));
  out.energy = significant(mean, 30);
  out.spread = static_cast<double>(spread);

  // Characters of one operator per class: tr(X^* U X) with (U x)_{R(i)} = exp(i pi chi(R(i))) x_i.
  const long M = f.M.get_num().get_si();
  const CharacterTable& table = cached_character_table(group_for_monopole(M));
  std::vector<CNumber> traces;
  Real a, b;
  for (int e : p.class_operators) {
    const GaugeRotation& u = ops.at(e);
    CNumber tr{0, 0};
    for (std::size_t c = 0; c < ud; ++c)
      for (std::size_t i = 0; i < un; ++i) {
        // conj(x_{R(i)}) exp(i pi chi(R(i))) x_i
        const auto r = static_cast<std::size_t>(u.image[i]);
        const CNumber& z = p.phase.at(u.phase[r]);
        a = z.re * x[c].re[i];  // (zr + i zi)(xr + i xi)
        a -= z.im * x[c].im[i];
        b = z.re * x[c].im[i];
        b += z.im * x[c].re[i];
        // conj(yr + i yi)(a + i b) = (yr a + yi b) + i (yr b - yi a)
        tr.re += x[c].re[r] * a;
        tr.re += x[c].im[r] * b;
        tr.im += x[c].re[r] * b;
        tr.im -= x[c].im[r] * a;
      }
    traces.push_back(std::move(tr));
  }

  // The bound (see the header).
  const double separation = gap - neighbour_error - out.spread - std::abs(static_cast<double>(mean) - energy);
  const double dd = static_cast<double>(d);
  const double rounding = dd * static_cast<double>(n) * std::ldexp(1.0, 40 - p.bits);
  out.bound = separation > 0 ? 2.0 * dd * out.residual / separation + rounding : std::numeric_limits<double>::infinity();
  std::vector<long> nearest;
  std::vector<double> distance;
  const Real sqrt2 = sqrt(Real(2));
  for (const auto& row : table.irr) {
    CNumber sum{0, 0};
    for (std::size_t c = 0; c < traces.size(); ++c) {
      // chi = (a + b sqrt2) |C|, exact rationals rounded once to this precision.
      const Real chi = (to_real(row[c].rational_part()) + to_real(row[c].sqrt2_part()) * sqrt2) * table.class_sizes[c];
      sum.re += chi * traces[c].re;
      sum.im += chi * traces[c].im;
    }
    sum.re /= table.order;
    sum.im /= table.order;
    const Real rounded = round(sum.re);
    nearest.push_back(rounded.convert_to<long>());
    const double dist = static_cast<double>(Real(hypot(Real(sum.re - rounded), sum.im)));
    distance.push_back(dist);
    out.integer_distance = std::max(out.integer_distance, dist);
  }
  // The rounding of these sums is inside the allowance already.
  LabelDecision decision = decide_label(M, nearest, distance, out.bound, 0.0, static_cast<std::size_t>(d));
  out.label = decision.label;
  out.multiplicity = decision.multiplicity;
  if (!decision.note.empty()) out.note = out.note.empty() ? decision.note : out.note + "; " + decision.note;
  out.agreement = !out.label || !double_label ? Verdict::Inconclusive
                  : *out.label == *double_label ? Verdict::Holds : Verdict::Fails;
  return out;
}

}  // namespace

CrossCheck cross_check_manifold(const GaugeField& f, const std::vector<GaugeRotation>& ops, HamiltonianKind kind,
                                const Eigen::MatrixXcd& w, double energy, double gap, double neighbour_error,
                                const std::optional<std::string>& double_label, const CrossCheckOptions& options) {
  std::lock_guard<std::mutex> lock(precision_mutex());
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
  std::lock_guard<std::mutex> lock(precision_mutex());
  HpProblem p(f, kind, options);
  p.tabulate_class_phases(ops);
  std::vector<Eigen::Index> start(s.manifolds.size(), 0);
  for (std::size_t i = 1; i < s.manifolds.size(); ++i)
    start[i] = start[i - 1] + static_cast<Eigen::Index>(s.manifolds[i - 1].degeneracy);
  std::vector<CrossCheck> out(s.manifolds.size());
  // MPFR keeps constants such as pi in caches that are per thread only when built thread-safe.
  const unsigned threads = mpfr_buildopt_tls_p() ? options.threads : 1u;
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
