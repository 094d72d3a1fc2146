#include "cubemono/spectrum/cross_check.h"

// MPFR through MpfrReal (mpfr_real.h): fixed precision in bits per number, so no process-wide
// state, and every inner-loop update one mpfr_fma.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include <Eigen/SparseLU>

#include "cubemono/group/character_table.h"
#include "cubemono/group/polyhedral_characters.h"
#include "cubemono/surface/surface_gauge_field.h"
#include "cubemono/surface/surface_group.h"
#include "cubemono/surface/surface_hamiltonian.h"
#include "cubemono/surface/surface_rotation.h"
#include "cubemono/numeric/parallel_for.h"
#include "cubemono/spectrum/mpfr_real.h"

namespace cubemono {

namespace {

using Real = MpfrReal;

// Complex numbers, vectors and the Hamiltonian hold real and imaginary parts as separate MPFR
// arrays: a complex product is then four mpfr_fma in place, where a complex type (mpc) would
// allocate a temporary for each (measured with Boost's mpc_complex: 8.5 s against 3.9 s on the
// M = 4, N_d = 18 cross-check).
struct CNumber {
  Real re, im;
  explicit CNumber(mpfr_prec_t bits) : re(bits), im(bits) {}
};
struct CVec {
  std::vector<Real> re, im;
  CVec(std::size_t n, mpfr_prec_t bits) : re(n, Real(bits)), im(n, Real(bits)) {}
  std::size_t size() const { return re.size(); }
};

// The Hamiltonian in compressed rows: H_ii = scale deg(i) (unless Hofstadter), H_ij = -scale z_ij
// with z_ij = exp(-i pi theta_ij / D) a unit phase. The phases are kept unscaled and typed: a third
// of the links carry 1, -1, i or -i exactly, and those cost one addition per part instead of four
// multiply-adds; the integer factors enter without rounding.
enum class PhaseKind : unsigned char { One, MinusOne, I, MinusI, General };
struct HpMatrix {
  long scale = 1;
  bool diagonal = true;
  std::vector<int> offset, column;  // compressed rows
  std::vector<long> degree;         // per row
  // Empty for the cube and the square meshes. On a triangle mesh H = -scale (S Z S - I),
  // S = diag(1/sqrt(t_i)) with t_i the small triangles at site i (the symmetric cotangent form):
  // these are the s_i, and degree is 1.
  std::vector<Real> site_scale;
  std::vector<PhaseKind> kind;      // per entry
  std::vector<int> general;         // per entry: its index into re/im if General
  std::vector<Real> re, im;         // the General phases
};

// exp(i pi k / D) at `bits`, cached by k (a lattice has few distinct phases).
class PhaseTable {
 public:
  PhaseTable(long long D, mpfr_prec_t bits) : D_(D), bits_(bits), pi_(bits) { mpfr_const_pi(pi_.get(), MPFR_RNDN); }
  const CNumber& operator()(long long k) {
    k = reduce(k);
    auto it = cache_.find(k);
    if (it != cache_.end()) return it->second;
    Real angle = pi_;
    angle *= static_cast<long>(k);
    angle /= static_cast<long>(D_);
    CNumber z(bits_);
    mpfr_sin_cos(z.im.get(), z.re.get(), angle.get(), MPFR_RNDN);
    return cache_.emplace(k, std::move(z)).first->second;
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
  mpfr_prec_t bits_;
  Real pi_;
  std::map<long long, CNumber> cache_;
};

PhaseKind phase_kind(long long k, long long D) {
  k %= 2 * D;
  if (k < 0) k += 2 * D;
  return k == 0 ? PhaseKind::One : k == D ? PhaseKind::MinusOne : 2 * k == D ? PhaseKind::I
         : 2 * k == 3 * D ? PhaseKind::MinusI : PhaseKind::General;
}

// One entry of row i: column j with z_ij = exp(i pi k / D), typed (General phases tabulated).
void append_entry(HpMatrix& h, int j, long long k, long long D, PhaseTable& phase) {
  h.column.push_back(j);
  h.kind.push_back(phase_kind(k, D));
  h.general.push_back(-1);
  if (h.kind.back() == PhaseKind::General) {
    const CNumber& z = phase(k);
    h.general.back() = static_cast<int>(h.re.size());
    h.re.push_back(z.re);
    h.im.push_back(z.im);
  }
}

HpMatrix hp_hamiltonian(const GaugeField& f, HamiltonianKind kind, PhaseTable& phase) {
  const CubeLattice& l = *f.lattice;
  const HamiltonianRule rule = hamiltonian_rule(l, kind);
  const LinkIndex links(l);
  HpMatrix h;
  h.scale = rule.scale;
  h.diagonal = rule.diagonal;
  h.offset.push_back(0);
  for (int i = 0; i < static_cast<int>(links.site_count()); ++i) {
    h.degree.push_back(static_cast<long>(links.neighbours(i).size()));
    for (const auto& [j, signed_link] : links.neighbours(i)) {
      // z_ij = exp(-i pi theta_ij / D), theta read along i -> j.
      const long long k = -theta_along(f, signed_link);
      append_entry(h, j, k, f.D, phase);
    }
    h.offset.push_back(static_cast<int>(h.column.size()));
  }
  return h;
}

// The surface's symmetric Laplacian (surface_hamiltonian.h): scale c, degree t_i / a_i,
// s_i = 1/sqrt(a_i) (none on squares, where every a_i = 1: the cube's form), and
// z_ij = exp(-i pi theta_ij / D) with theta read along i -> j.
HpMatrix hp_surface_hamiltonian(const SurfaceGaugeField& f, PhaseTable& phase) {
  const SurfaceMesh& m = *f.mesh;
  const mpfr_prec_t bits = static_cast<mpfr_prec_t>(phase(0).re.bits());
  HpMatrix h;
  h.scale = stencil_scale(m);
  h.diagonal = true;
  h.offset.push_back(0);
  const auto adjacency = m.neighbours();
  bool weighted = false;  // some a_i != 1
  for (std::size_t i = 0; i < m.site_count(); ++i) weighted = weighted || area_weight(m, i) != 1;
  for (std::size_t i = 0; i < m.site_count(); ++i) {
    h.degree.push_back(m.plaquettes_at[i] / area_weight(m, i));
    if (weighted) {
      Real s(bits);
      mpfr_set_ui(s.get(), static_cast<unsigned long>(area_weight(m, i)), MPFR_RNDN);
      mpfr_rec_sqrt(s.get(), s.get(), MPFR_RNDN);
      h.site_scale.push_back(std::move(s));
    }
    for (const auto& [j, link] : adjacency[i]) {
      (void)link;
      const long long k = -oriented_surface_theta(f, static_cast<int>(i), j);
      append_entry(h, j, k, f.D, phase);
    }
    h.offset.push_back(static_cast<int>(h.column.size()));
  }
  return h;
}

// y = H x, as y_i = -scale (sum_j z_ij x_j - deg(i) x_i), or on a surface
// y_i = -scale (s_i sum_j z_ij s_j x_j - x_i).
void multiply(const HpMatrix& h, const CVec& x_in, CVec& y) {
  Real t(x_in.re.empty() ? MPFR_PREC_MIN : x_in.re[0].bits());
  CVec scaled(h.site_scale.empty() ? 0 : x_in.size(), t.bits());
  if (!h.site_scale.empty())
    for (std::size_t j = 0; j < x_in.size(); ++j) {
      mpfr_mul(scaled.re[j].get(), x_in.re[j].get(), h.site_scale[j].get(), MPFR_RNDN);
      mpfr_mul(scaled.im[j].get(), x_in.im[j].get(), h.site_scale[j].get(), MPFR_RNDN);
    }
  const CVec& x = h.site_scale.empty() ? x_in : scaled;
  for (std::size_t i = 0; i + 1 < h.offset.size(); ++i) {
    Real& yr = y.re[i];
    Real& yi = y.im[i];
    mpfr_set_zero(yr.get(), 1);
    mpfr_set_zero(yi.get(), 1);
    for (int e = h.offset[i]; e < h.offset[i + 1]; ++e) {
      const auto j = static_cast<std::size_t>(h.column[e]);
      switch (h.kind[static_cast<std::size_t>(e)]) {
        case PhaseKind::One:
          yr += x.re[j];
          yi += x.im[j];
          break;
        case PhaseKind::MinusOne:
          yr -= x.re[j];
          yi -= x.im[j];
          break;
        case PhaseKind::I:  // i (c + id) = -d + ic
          yr -= x.im[j];
          yi += x.re[j];
          break;
        case PhaseKind::MinusI:
          yr += x.im[j];
          yi -= x.re[j];
          break;
        case PhaseKind::General: {
          const auto g = static_cast<std::size_t>(h.general[static_cast<std::size_t>(e)]);
          // (a + ib)(c + id) = (ac - bd) + i(ad + bc)
          yr.add_product(h.re[g], x.re[j]);
          yr.subtract_product(h.im[g], x.im[j]);
          yi.add_product(h.re[g], x.im[j]);
          yi.add_product(h.im[g], x.re[j]);
        }
      }
    }
    if (!h.site_scale.empty()) {
      mpfr_mul(yr.get(), yr.get(), h.site_scale[i].get(), MPFR_RNDN);
      mpfr_mul(yi.get(), yi.get(), h.site_scale[i].get(), MPFR_RNDN);
    }
    if (h.diagonal) {
      t = x_in.re[i];
      t *= h.degree[i];
      yr -= t;
      t = x_in.im[i];
      t *= h.degree[i];
      yi -= t;
    }
    yr *= -h.scale;
    yi *= -h.scale;
  }
}

// <a, b> = sum conj(a_i) b_i.
CNumber inner(const CVec& a, const CVec& b) {
  CNumber z(a.re[0].bits());
  for (std::size_t i = 0; i < a.size(); ++i) {
    z.re.add_product(a.re[i], b.re[i]);
    z.re.add_product(a.im[i], b.im[i]);
    z.im.add_product(a.re[i], b.im[i]);
    z.im.subtract_product(a.im[i], b.re[i]);
  }
  return z;
}

Real norm(const CVec& a) {
  Real s(a.re[0].bits());
  for (std::size_t i = 0; i < a.size(); ++i) {
    s.add_product(a.re[i], a.re[i]);
    s.add_product(a.im[i], a.im[i]);
  }
  return square_root(s);
}

// b -= c a.
void subtract_multiple(CVec& b, const CVec& a, const CNumber& c) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    b.re[i].subtract_product(c.re, a.re[i]);
    b.re[i].add_product(c.im, a.im[i]);
    b.im[i].subtract_product(c.re, a.im[i]);
    b.im[i].subtract_product(c.im, a.re[i]);
  }
}

// Modified Gram-Schmidt, one pass: its loss of orthogonality is about cond(X) times the rounding
// unit, and every basis here is orthonormal to double precision or close to it (cond(X) ~ 1).
// False if a column vanishes.
bool orthonormalize(std::vector<CVec>& x) {
  for (std::size_t j = 0; j < x.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) subtract_multiple(x[j], x[i], inner(x[i], x[j]));
    const Real nrm = norm(x[j]);
    if (nrm.is_zero()) return false;
    for (std::size_t i = 0; i < x[j].size(); ++i) {
      mpfr_div(x[j].re[i].get(), x[j].re[i].get(), nrm.get(), MPFR_RNDN);
      mpfr_div(x[j].im[i].get(), x[j].im[i].get(), nrm.get(), MPFR_RNDN);
    }
  }
  return true;
}

// x -= z with z ~ (H - sigma)^-1 r in double precision, from the LU of H - sigma: r is scaled to
// unit norm before it is rounded (so nothing underflows) and z scaled back in MPFR.
void correct(const Eigen::SparseLU<SparseComplex>& lu, const CVec& r, CVec& x) {
  const std::size_t n = r.size();
  const Real rn = norm(r);
  if (rn.is_zero()) return;
  const mpfr_prec_t bits = rn.bits();
  Real inverse(bits), t(bits);
  mpfr_ui_div(inverse.get(), 1, rn.get(), MPFR_RNDN);
  Eigen::VectorXcd rd(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i)
    rd[static_cast<Eigen::Index>(i)] = {product(r.re[i], inverse).to_double(), product(r.im[i], inverse).to_double()};
  const Eigen::VectorXcd z = lu.solve(rd);
  for (std::size_t i = 0; i < n; ++i) {
    t = z[static_cast<Eigen::Index>(i)].real();
    x.re[i].subtract_product(t, rn);
    t = z[static_cast<Eigen::Index>(i)].imag();
    x.im[i].subtract_product(t, rn);
  }
}

// One class representative's action: (U x)_{R(i)} = exp(i pi phase[R(i)] / D) x_i.
struct HpClassAction {
  const std::vector<int>* image;
  const std::vector<long long>* phase;
};

// The cube's characters, (a + b sqrt2) |C| rounded once at `bits` (real: O and 2O have real tables).
std::vector<std::vector<CNumber>> weighted_characters(const CharacterTable& table, mpfr_prec_t bits) {
  Real sqrt2(bits);
  mpfr_sqrt_ui(sqrt2.get(), 2, MPFR_RNDN);
  std::vector<std::vector<CNumber>> out;
  for (const auto& row : table.irr) {
    std::vector<CNumber> w;
    for (std::size_t c = 0; c < row.size(); ++c) {
      CNumber z(bits);
      z.re = from_rational(row[c].rational_part(), bits);
      z.re.add_product(from_rational(row[c].sqrt2_part(), bits), sqrt2);
      z.re *= static_cast<long>(table.class_sizes[c]);
      w.push_back(std::move(z));
    }
    out.push_back(std::move(w));
  }
  return out;
}

// A polyhedral table's characters in Q(zeta_N), conjugated and weighted: conj(chi) |C| =
// sum_k c_k exp(-2 pi i k / N) |C| at `bits` (T's characters are complex).
template <int N>
std::vector<std::vector<CNumber>> weighted_characters(const PolyhedralCharacterTable<N>& table, mpfr_prec_t bits) {
  Real pi(bits);
  mpfr_const_pi(pi.get(), MPFR_RNDN);
  std::vector<std::vector<CNumber>> out;
  for (const auto& row : table.irr) {
    std::vector<CNumber> w;
    for (std::size_t c = 0; c < row.size(); ++c) {
      CNumber z(bits);
      const std::vector<Rational> coefficients = row[c].coefficients();
      for (std::size_t k = 0; k < coefficients.size(); ++k) {
        if (coefficients[k] == 0) continue;
        Real angle = pi, cosine(bits), sine(bits);
        angle *= static_cast<long>(2 * k);
        angle /= static_cast<long>(N);
        mpfr_sin_cos(sine.get(), cosine.get(), angle.get(), MPFR_RNDN);
        const Real q = from_rational(coefficients[k], bits);
        z.re.add_product(q, cosine);
        z.im.subtract_product(q, sine);
      }
      z.re *= static_cast<long>(table.class_sizes[c]);
      z.im *= static_cast<long>(table.class_sizes[c]);
      w.push_back(std::move(z));
    }
    out.push_back(std::move(w));
  }
  return out;
}

// What all manifolds of one Hamiltonian share, built once: H in high precision and in double, its
// norm bound, one operator per class with every phase it uses, and the table's characters.
struct HpProblem {
  int bits;
  PhaseTable phase;
  HpMatrix h;
  SparseComplex hd;
  double hnorm;
  std::size_t sites = 0;
  long M = 0;
  const LabelTable* table = nullptr;
  std::vector<HpClassAction> classes;                 // per class of the table
  std::vector<std::vector<CNumber>> characters;       // per irrep, per class: conj(chi) |C|
  HpProblem(const GaugeField& f, HamiltonianKind kind, const std::vector<GaugeRotation>& ops, const CrossCheckOptions& options)
      : bits(checked_bits(options)), phase(f.D, bits), h(hp_hamiltonian(f, kind, phase)), hd(build_hamiltonian(f, kind)),
        hnorm(std::max(gershgorin_norm(hd), 1.0)), sites(f.lattice->sites.size()), M(f.M.get_num().get_si()),
        table(&cube_label_table(M)) {
    for (int e : class_operator_indices(group_for_monopole(M))) classes.push_back({&ops.at(e).image, &ops.at(e).phase});
    characters = weighted_characters(cached_character_table(group_for_monopole(M)), bits);
    tabulate_class_phases();
  }
  HpProblem(const SurfaceGaugeField& f, const std::vector<SurfaceRotation>& ops, const SurfaceGroup& g, const std::string& family,
            const CrossCheckOptions& options)
      : bits(checked_bits(options)), phase(f.D, bits), h(hp_surface_hamiltonian(f, phase)), hd(build_surface_hamiltonian(f)),
        hnorm(std::max(gershgorin_norm(hd), 1.0)), sites(f.mesh->site_count()), M(f.M.get_num().get_si()),
        table(&surface_label_table(f.mesh->solid->name, M)) {
    for (int e : surface_class_representatives(f.mesh->solid->name, g, M)) classes.push_back({&ops.at(static_cast<std::size_t>(e)).image, &ops.at(static_cast<std::size_t>(e)).phase});
    if (family == "O") characters = weighted_characters(cached_character_table(group_for_monopole(M)), bits);
    else if (family == "T") characters = weighted_characters(cached_binary_tetrahedral_table(), bits);
    else characters = weighted_characters(cached_binary_icosahedral_table(), bits);
    tabulate_class_phases();
  }
  void tabulate_class_phases() {
    for (const HpClassAction& a : classes)
      for (long long k : *a.phase) phase(k);
  }
  static int checked_bits(const CrossCheckOptions& options) {
    if (options.bits < kMinCrossCheckBits || options.bits > kMaxCrossCheckBits)
      throw std::invalid_argument("cross-check: precision " + std::to_string(options.bits) + " bits is outside 64..4096");
    return options.bits;
  }
};

// Frees the calling thread's MPFR constant caches (pi, from the phase table) when it goes out of
// scope: they would outlive the thread, or the process, unreachable (LeakSanitizer reports them).
struct MpfrCacheRelease {
  MpfrCacheRelease() = default;
  MpfrCacheRelease(const MpfrCacheRelease&) = delete;
  MpfrCacheRelease& operator=(const MpfrCacheRelease&) = delete;
  ~MpfrCacheRelease() { mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE); }
};

CrossCheck unresolved(int bits, std::string note) {
  CrossCheck out;
  out.bits = bits;
  out.detail = std::move(note);
  return out;
}

CrossCheck refine_and_label(const HpProblem& p, const Eigen::MatrixXcd& w, double energy, double gap, double neighbour_error,
                            const std::optional<std::string>& double_label, const CrossCheckOptions& options) {
  const Eigen::Index n = static_cast<Eigen::Index>(p.sites), d = w.cols();
  if (w.rows() != n || d == 0) throw std::invalid_argument("cross-check: the manifold basis does not match the lattice");
  const mpfr_prec_t bits = p.bits;
  CrossCheck out;
  out.bits = p.bits;
  const double hnorm = p.hnorm;

  // The shift: just below the manifold, so that its part of the spectrum dominates by gap/delta.
  if (!std::isfinite(gap)) gap = hnorm;  // a manifold that is the whole spectrum
  const double delta = std::max(1e-5 * gap, 1e-13 * hnorm);
  SparseComplex shifted = p.hd;
  for (Eigen::Index i = 0; i < shifted.rows(); ++i) shifted.coeffRef(i, i) -= energy - delta;
  shifted.makeCompressed();
  Eigen::SparseLU<SparseComplex> lu;
  lu.compute(shifted);
  if (lu.info() != Eigen::Success) return unresolved(p.bits, "the LU factorization of H - sigma failed");

  const std::size_t un = static_cast<std::size_t>(n), ud = static_cast<std::size_t>(d);
  std::vector<CVec> x(ud, CVec(un, bits));
  for (std::size_t c = 0; c < ud; ++c)
    for (std::size_t i = 0; i < un; ++i) {
      const std::complex<double> z = w(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c));
      x[c].re[i] = z.real();
      x[c].im[i] = z.imag();
    }
  // Targets a little above the rounding floor of 2^-bits (sums of N terms, condition numbers).
  const int target_bits = p.bits - 32;
  std::vector<CVec> hx(ud, CVec(un, bits)), rx(ud, CVec(un, bits));  // H X and R = H X - X G
  std::vector<CNumber> g(ud * ud, CNumber(bits));                    // G = X^* H X, G(r, c) = g[r ud + c]
  Real res(bits);
  auto rayleigh_ritz = [&] {
    for (std::size_t c = 0; c < ud; ++c) multiply(p.h, x[c], hx[c]);
    // G is Hermitian (H is): its upper triangle, mirrored.
    for (std::size_t r = 0; r < ud; ++r)
      for (std::size_t c = r; c < ud; ++c) {
        CNumber z = inner(x[r], hx[c]);
        if (c == r) mpfr_set_zero(z.im.get(), 1);
        g[c * ud + r].re = z.re;
        g[c * ud + r].im = z.im;
        mpfr_neg(g[c * ud + r].im.get(), g[c * ud + r].im.get(), MPFR_RNDN);
        g[r * ud + c] = std::move(z);
      }
    Real sum(bits);
    for (std::size_t c = 0; c < ud; ++c) {
      rx[c] = hx[c];
      for (std::size_t r = 0; r < ud; ++r) subtract_multiple(rx[c], x[r], g[r * ud + c]);
      const Real a = norm(rx[c]);
      sum.add_product(a, a);
    }
    res = square_root(sum);
  };
  if (!orthonormalize(x)) return unresolved(p.bits, "the double-precision basis is not of full rank");
  rayleigh_ritz();
  double previous = res.to_double();
  for (int it = 1; it <= options.max_iterations; ++it) {
    const double r = res.to_double();
    if (r == 0 || std::log2(r / hnorm) <= -target_bits) break;
    // X <- X - (H - sigma)^-1 R, which is (H - sigma)^-1 X (G - sigma): the same subspace as
    // inverse iteration, but the solve only corrects, so one double solve per column is enough
    // (its error is relative to R, and the large part of it lies along the manifold itself).
    for (std::size_t c = 0; c < ud; ++c) correct(lu, rx[c], x[c]);
    if (!orthonormalize(x)) {
      out.detail = "the iterated basis lost rank";
      break;
    }
    rayleigh_ritz();
    out.iterations = it;
    if (res.to_double() > 0.9 * previous) {
      out.detail = "the residual stopped falling";
      break;
    }
    previous = res.to_double();
  }
  out.residual = res.to_double();

  // Mean and spread of the Ritz values: eigenvalues of G lie within ||G - mean I||_F of the mean.
  Real mean(bits), spread(bits);
  for (std::size_t c = 0; c < ud; ++c) mean += g[c * ud + c].re;
  mean /= static_cast<long>(d);
  for (std::size_t r = 0; r < ud; ++r)
    for (std::size_t c = 0; c < ud; ++c) {
      Real a = g[r * ud + c].re;
      if (r == c) a -= mean;
      spread.add_product(a, a);
      spread.add_product(g[r * ud + c].im, g[r * ud + c].im);
    }
  spread = square_root(spread);
  out.energy = significant(mean, 30);
  out.spread = spread.to_double();

  // Characters of one operator per class: tr(X^* U X) with (U x)_{R(i)} = exp(i pi chi(R(i))) x_i.
  const long M = p.M;
  std::vector<CNumber> traces;
  Real a(bits), b(bits);
  for (const HpClassAction& u : p.classes) {
    CNumber tr(bits);
    for (std::size_t c = 0; c < ud; ++c)
      for (std::size_t i = 0; i < un; ++i) {
        // conj(x_{R(i)}) exp(i pi chi(R(i))) x_i
        const auto r = static_cast<std::size_t>((*u.image)[i]);
        const CNumber& z = p.phase.at((*u.phase)[r]);
        mpfr_mul(a.get(), z.re.get(), x[c].re[i].get(), MPFR_RNDN);  // (zr + i zi)(xr + i xi)
        a.subtract_product(z.im, x[c].im[i]);
        mpfr_mul(b.get(), z.re.get(), x[c].im[i].get(), MPFR_RNDN);
        b.add_product(z.im, x[c].re[i]);
        // conj(yr + i yi)(a + i b) = (yr a + yi b) + i (yr b - yi a)
        tr.re.add_product(x[c].re[r], a);
        tr.re.add_product(x[c].im[r], b);
        tr.im.add_product(x[c].re[r], b);
        tr.im.subtract_product(x[c].im[r], a);
      }
    traces.push_back(std::move(tr));
  }

  // The bound (see the header).
  const double separation = gap - neighbour_error - out.spread - std::abs(mean.to_double() - energy);
  const double dd = static_cast<double>(d);
  const double rounding = dd * static_cast<double>(n) * std::ldexp(1.0, 40 - p.bits);
  out.bound = separation > 0 ? 2.0 * dd * out.residual / separation + rounding : std::numeric_limits<double>::infinity();
  std::vector<long> nearest;
  std::vector<double> distance;
  for (const auto& row : p.characters) {
    CNumber sum(bits);
    for (std::size_t c = 0; c < traces.size(); ++c) {
      // n = sum conj(chi) |C| tr / |G|, the weighted characters exact values rounded once.
      sum.re.add_product(row[c].re, traces[c].re);
      sum.im.add_product(row[c].re, traces[c].im);
      if (!row[c].im.is_zero()) {
        sum.re.subtract_product(row[c].im, traces[c].im);
        sum.im.add_product(row[c].im, traces[c].re);
      }
    }
    sum.re /= p.table->order;
    sum.im /= p.table->order;
    Real rounded(bits);
    mpfr_round(rounded.get(), sum.re.get());
    nearest.push_back(mpfr_get_si(rounded.get(), MPFR_RNDN));
    sum.re -= rounded;
    const double dist = hypotenuse(sum.re, sum.im).to_double();
    distance.push_back(dist);
    out.integer_distance = std::max(out.integer_distance, dist);
  }
  // The rounding of these sums is inside the allowance already.
  LabelDecision decision = decide_label(*p.table, M, nearest, distance, out.bound, 0.0, static_cast<std::size_t>(d));
  out.label = decision.label;
  out.multiplicity = decision.multiplicity;
  if (!decision.detail.empty()) out.detail = out.detail.empty() ? decision.detail : out.detail + "; " + decision.detail;
  out.agreement = !out.label || !double_label ? Verdict::Inconclusive
                  : *out.label == *double_label ? Verdict::Holds : Verdict::Fails;
  return out;
}

std::vector<CrossCheck> refine_all(const HpProblem& p, const SpectrumResult& s, const CrossCheckOptions& options,
                                   const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<Eigen::Index> start(s.manifolds.size(), 0);
  for (std::size_t i = 1; i < s.manifolds.size(); ++i)
    start[i] = start[i - 1] + static_cast<Eigen::Index>(s.manifolds[i - 1].degeneracy);
  std::vector<CrossCheck> out(s.manifolds.size());
  // MPFR's flags and exponent range are per thread only when it is built thread-safe.
  const unsigned threads = mpfr_buildopt_tls_p() ? options.threads : 1u;
  parallel_for_with_progress(
      s.manifolds.size(), threads,
      [&](std::size_t i) {
        const MpfrCacheRelease release;  // the worker thread may end after this piece
        const Manifold& m = s.manifolds[i];
        out[i] = refine_and_label(p, s.solver.vectors.middleCols(start[i], static_cast<Eigen::Index>(m.degeneracy)), m.energy,
                                  std::min(m.gap_below, m.gap_above), s.solver.residual_tolerance, m.label, options);
      },
      progress);
  return out;
}

}  // namespace

CrossCheck cross_check_manifold(const GaugeField& f, const std::vector<GaugeRotation>& ops, HamiltonianKind kind,
                                const Eigen::MatrixXcd& w, double energy, double gap, double neighbour_error,
                                const std::optional<std::string>& double_label, const CrossCheckOptions& options) {
  const MpfrCacheRelease release;  // destroyed after p
  const HpProblem p(f, kind, ops, options);
  return refine_and_label(p, w, energy, gap, neighbour_error, double_label, options);
}

std::vector<CrossCheck> cross_check_labels(const SpectrumResult& s, const GaugeField& f,
                                           const std::vector<GaugeRotation>& ops, HamiltonianKind kind,
                                           const CrossCheckOptions& options,
                                           const std::function<void(std::size_t, std::size_t)>& progress) {
  if (s.solver.vectors.cols() != s.solver.values.size() || s.solver.vectors.cols() == 0)
    throw std::invalid_argument("cross-check: the spectrum carries no eigenvectors (keep_vectors = false?)");
  const MpfrCacheRelease release;  // destroyed after p
  const HpProblem p(f, kind, ops, options);
  return refine_all(p, s, options, progress);
}

std::vector<CrossCheck> cross_check_surface_labels(const SurfaceSpectrum& s, const CrossCheckOptions& options,
                                                   const std::function<void(std::size_t, std::size_t)>& progress) {
  if (s.solver.vectors.cols() == 0 || static_cast<std::size_t>(s.solver.vectors.rows()) != s.sites)
    throw std::invalid_argument("cross-check: the surface spectrum carries no eigenvectors (keep_vectors = false?)");
  const auto solid = cached_platonic_solid(s.surface);
  const auto mesh = std::make_shared<const SurfaceMesh>(surface_mesh(solid, s.nd));
  const SurfaceGaugeField f = surface_gauge_field(mesh, make_rational(s.M));
  const SurfaceGroup g = surface_group(*solid);
  const std::vector<SurfaceRotation> ops = surface_rotations(f, g);
  const MpfrCacheRelease release;  // destroyed after p
  const HpProblem p(f, ops, g, solid->group, options);
  return refine_all(p, as_spectrum_result(s), options, progress);
}



Check CheckedSpectrum::outcome() const {
  const SpectrumResult& s = spectrum;
  if (s.solver.status != SolverStatus::Converged)
    return {"the solver converged", Verdict::Fails, solver_status_name(s.solver.status) + ": " + s.solver.detail};
  for (std::size_t i = 0; i < cross_checks.size(); ++i)
    if (cross_checks[i].agreement != Verdict::Holds)
      return {"every cross-checked label agrees", Verdict::Fails,
              "manifold " + std::to_string(i + 1) + ": the cross-check gives " + label_text(cross_checks[i].label) + ", double precision " +
                  label_text(s.manifolds[i].label) + (cross_checks[i].detail.empty() ? "" : " (" + cross_checks[i].detail + ")")};
  return {"the solver converged and every cross-checked label agrees", Verdict::Holds, ""};
}

CheckedSpectrum cross_checked_spectrum(long M, int nd, std::size_t count, SpectrumOptions options, int bits,
                                       const std::function<void(std::size_t, std::size_t)>& progress) {
  if (bits > 0) options.keep_vectors = true;
  CheckedSpectrum out{lowest_manifolds(M, nd, count, options), {}, bits};
  if (bits > 0 && out.spectrum.solver.status == SolverStatus::Converged) {
    const GaugeField f = gauge_field(M, nd);
    CrossCheckOptions cc;
    cc.bits = bits;
    out.cross_checks = cross_check_labels(out.spectrum, f, gauge_rotations(f), options.kind, cc, progress);
  }
  return out;
}

Check CheckedSurfaceSpectrum::outcome() const {
  if (!spectrum.checks.holds()) return {"the surface's checks pass", Verdict::Fails, "a mesh, flux or symmetry check failed"};
  return CheckedSpectrum{as_spectrum_result(spectrum), cross_checks, bits}.outcome();
}

CheckedSurfaceSpectrum cross_checked_surface_spectrum(const std::string& surface, long M, int nd, std::size_t count, int bits,
                                                      const std::function<void(std::size_t, std::size_t)>& progress,
                                                      SolverMethod method) {
  CheckedSurfaceSpectrum out{surface_spectrum(surface, M, nd, count, {}, bits > 0, method), {}, bits};
  if (bits > 0 && out.spectrum.solver.status == SolverStatus::Converged) {
    CrossCheckOptions cc;
    cc.bits = bits;
    out.cross_checks = cross_check_surface_labels(out.spectrum, cc, progress);
  }
  out.spectrum.solver.vectors = Eigen::MatrixXcd();
  return out;
}

}  // namespace cubemono
