// Shift-invert block Lanczos with full reorthogonalization, and the dense path for small N.
#include "cubemono/numeric/eigensolver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>

#include <Eigen/OrderingMethods>

#include "cubemono/numeric/shift_invert.h"

namespace cubemono {
namespace detail {

using Complex = std::complex<double>;

std::size_t automatic_basis(std::size_t n, std::size_t k, std::size_t b) {
  // Room for slow convergence next to an accidental near-degeneracy (the basis grows on demand,
  // so the limit costs nothing when it is not reached).
  return std::min(n, std::max<std::size_t>({100 * b, 10 * (k + b), 400}));
}

// Number of leading (lowest) entries to return: k, extended over a cluster that k cuts.
std::size_t extend_cluster(const Eigen::VectorXd& values, std::size_t k, double width) {
  std::size_t kk = k;
  while (kk < static_cast<std::size_t>(values.size()) && values[kk] - values[kk - 1] <= width) ++kk;
  return kk;
}

std::string scientific(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", x);
  return text;
}

namespace {

EigenResult dense_solve(const SparseHermitian& h, std::size_t k, EigenResult r) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es{Eigen::MatrixXcd(h)};
  if (es.info() != Eigen::Success) {
    r.status = SolverStatus::NotConverged;
    r.detail = "dense eigensolver failed";
    return r;
  }
  std::size_t kk = extend_cluster(es.eigenvalues(), k, r.cluster_tolerance);
  r.values = es.eigenvalues().head(kk);
  r.vectors = es.eigenvectors().leftCols(kk);
  r.next_value = kk < static_cast<std::size_t>(h.rows()) ? es.eigenvalues()[kk] : std::numeric_limits<double>::infinity();
  r.residuals.resize(kk);
  for (std::size_t i = 0; i < kk; ++i) r.residuals[i] = (h * r.vectors.col(i) - r.values[i] * r.vectors.col(i)).norm();
  r.status = SolverStatus::Converged;
  r.inertia_count = static_cast<long>(kk);  // the full spectrum is known: the count below the gap is exact
  r.detail = "dense (N <= " + std::to_string(h.rows()) + ")";
  return r;
}

// Removes from w its components along the orthonormal columns of `locked` (twice: classical
// Gram-Schmidt needs the second pass for working-precision orthogonality).
void deflate(const Eigen::MatrixXcd& locked, Eigen::MatrixXcd& w) {
  if (locked.cols() == 0) return;
  for (int pass = 0; pass < 2; ++pass) w.noalias() -= locked * (locked.adjoint() * w);
}

// Orthonormalizes the columns of w against v.leftCols(m) and each other (classical Gram-Schmidt,
// twice). Returns the coefficients: w_in = v h + w_out r. A column that vanishes (the Krylov space
// became invariant) is replaced by a random one orthogonal to everything, with a zero row in r.
void orthonormalize(const Eigen::MatrixXcd& v, std::size_t m, Eigen::MatrixXcd& w, Eigen::MatrixXcd& h,
                    Eigen::MatrixXcd& r, std::mt19937_64& rng, const Eigen::MatrixXcd& locked) {
  const std::size_t b = static_cast<std::size_t>(w.cols());
  h = Eigen::MatrixXcd::Zero(m, b);
  r = Eigen::MatrixXcd::Zero(b, b);
  if (m > 0) {
    // Classical Gram-Schmidt with a second pass only where the first lost more than half the norm
    // (the Daniel-Gragg-Kaufman-Stewart criterion): the second pass restores orthogonality to
    // working precision whenever cancellation was severe, and costs nothing when it was not.
    Eigen::VectorXd before = w.colwise().norm();
    Eigen::MatrixXcd c = v.leftCols(m).adjoint() * w;
    w.noalias() -= v.leftCols(m) * c;
    h += c;
    Eigen::VectorXd after = w.colwise().norm();
    if ((after.array() < 0.5 * before.array()).any()) {
      c = v.leftCols(m).adjoint() * w;
      w.noalias() -= v.leftCols(m) * c;
      h += c;
    }
  }
  std::normal_distribution<double> gauss;
  for (std::size_t j = 0; j < b; ++j) {
    double original = w.col(j).norm();
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t i = 0; i < j; ++i) {
        Complex c = w.col(i).dot(w.col(j));
        w.col(j) -= c * w.col(i);
        if (pass == 0 || std::abs(c) > 0) r(i, j) += c;
      }
    double norm = w.col(j).norm();
    if (norm > 1e-10 * std::max(original, 1e-300) && norm > 0) {
      r(j, j) = norm;
      w.col(j) /= norm;
      continue;
    }
    // Breakdown: continue the space with a fresh random direction.
    for (int tries = 0; tries < 3; ++tries) {
      Eigen::VectorXcd x(w.rows());
      for (Eigen::Index t = 0; t < x.size(); ++t) x[t] = Complex(gauss(rng), gauss(rng));
      for (int pass = 0; pass < 2; ++pass) {
        if (locked.cols() > 0) x -= locked * (locked.adjoint() * x);
        if (m > 0) x -= v.leftCols(m) * (v.leftCols(m).adjoint() * x);
        for (std::size_t i = 0; i < j; ++i) x -= w.col(i).dot(x) * w.col(i);
      }
      if (x.norm() > 1e-8) {
        w.col(j) = x / x.norm();
        break;
      }
    }
    for (std::size_t i = 0; i <= j; ++i) r(i, j) = 0;
  }
}

// The eigenvector of the symmetric tridiagonal T (diagonal d, off-diagonal e) for its eigenvalue
// theta, by two steps of inverse iteration with a pivoted tridiagonal LU (LAPACK's dgttrf/dgttrs
// scheme): O(m) instead of the O(m^3) of accumulating every eigenvector in the QL iteration.
Eigen::VectorXd tridiagonal_eigenvector(const Eigen::VectorXd& d, const Eigen::VectorXd& e, double theta, double scale) {
  const Eigen::Index m = d.size();
  Eigen::VectorXd dd = d.array() - theta, dl = e, du = e, du2 = Eigen::VectorXd::Zero(std::max<Eigen::Index>(m - 2, 1));
  std::vector<bool> swapped(m, false);
  const double tiny = 1e-300 + 1e-16 * scale;
  for (Eigen::Index i = 0; i + 1 < m; ++i) {
    if (std::abs(dd[i]) >= std::abs(dl[i])) {
      if (dd[i] == 0) dd[i] = tiny;
      double f = dl[i] / dd[i];
      dl[i] = f;
      dd[i + 1] -= f * du[i];
      if (i + 2 < m) du2[i] = 0;
    } else {
      double f = dd[i] / dl[i];
      dd[i] = dl[i];
      dl[i] = f;
      double tmp = du[i];
      du[i] = dd[i + 1];
      dd[i + 1] = tmp - f * dd[i + 1];
      if (i + 2 < m) {
        du2[i] = du[i + 1];
        du[i + 1] = -f * du[i + 1];
      }
      swapped[i] = true;
    }
  }
  if (dd[m - 1] == 0) dd[m - 1] = tiny;
  Eigen::VectorXd x = Eigen::VectorXd::Ones(m);
  for (int step = 0; step < 2; ++step) {
    for (Eigen::Index i = 0; i + 1 < m; ++i) {  // L^-1 with the row interchanges
      if (swapped[i]) std::swap(x[i], x[i + 1]);
      x[i + 1] -= dl[i] * x[i];
    }
    x[m - 1] /= dd[m - 1];
    if (m > 1) x[m - 2] = (x[m - 2] - du[m - 2] * x[m - 1]) / dd[m - 2];
    for (Eigen::Index i = m - 3; i >= 0; --i) x[i] = (x[i] - du[i] * x[i + 1] - du2[i] * x[i + 2]) / dd[i];
    x.normalize();
  }
  return x;
}

// `locked`: orthonormal eigenvectors already known (an earlier run's converged pairs); the run
// works in their orthogonal complement (deflation), so it finds the pairs they do not contain.
EigenResult lanczos_lowest(const ShiftInvert& p, std::size_t k, const EigenOptions& opt, std::size_t b, unsigned seed,
                           const Eigen::MatrixXcd& locked) {
  const SparseHermitian& h = p.ordered;  // the run works in the factor's (AMD) order
  const Factor& factor = *p.factor;
  const std::size_t n = static_cast<std::size_t>(h.rows()) - static_cast<std::size_t>(locked.cols());
  const std::size_t rows = static_cast<std::size_t>(h.rows());
  const std::size_t mcap = opt.max_basis ? std::min(n, opt.max_basis) : automatic_basis(n, k, b);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss;
  std::size_t ghosts = 0;  // Ritz vectors dropped as copies of others (below)
  // The basis grows by doubling up to mcap: most runs need far less than the limit, and touching
  // memory that is never used costs page faults.
  std::size_t capacity = std::min(mcap, std::max<std::size_t>(4 * b, 2 * (k + b) + 8));
  Eigen::MatrixXcd v(rows, capacity);
  Eigen::MatrixXcd t = Eigen::MatrixXcd::Zero(capacity, capacity);
  auto ensure_room = [&](std::size_t columns) {
    if (columns <= capacity) return;
    std::size_t grown = std::min(mcap, std::max(columns, 2 * capacity));
    v.conservativeResize(Eigen::NoChange, grown);
    t.conservativeResize(grown, grown);
    t.rightCols(grown - capacity).setZero();
    t.bottomRows(grown - capacity).setZero();
    capacity = grown;
  };
  Eigen::MatrixXcd w(rows, b);
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < b; ++j) w(i, j) = Complex(gauss(rng), gauss(rng));
  Eigen::MatrixXcd coeff, rblock;
  deflate(locked, w);
  orthonormalize(v, 0, w, coeff, rblock, rng, locked);
  v.leftCols(b) = w;
  std::size_t m = b;
  EigenResult r = p.base;
  r.block_size = b;
  // The Lanczos relation A V = V T + Q_next R E^T gives every Ritz pair's A-residual for free:
  // ||A y - mu y|| = ||R s_last||. Since H y - lambda y = -(1/mu)(H - sigma)(A y - mu y), the
  // relative A-residual bounds the H-residual by ||H - sigma||; explicit residuals are computed
  // only when that estimate says the wanted pairs are close, and decide acceptance.
  double gate = 1e4 * opt.tolerance;
  int skip = 0;
  double last_worst = 0;   // largest estimate at the previous Rayleigh-Ritz step
  std::size_t last_it = 0; // and its iteration
  for (std::size_t it = 1;; ++it) {
    r.iterations = it;
    w = v.middleCols(m - b, b);
    factor.solve_in_place(w);
    deflate(locked, w);
    orthonormalize(v, m, w, coeff, rblock, rng, locked);
    t.block(0, m - b, m, b) = coeff;
    // Rayleigh-Ritz. With one vector per block, T is real symmetric tridiagonal (alpha_j real,
    // beta_j = ||w|| >= 0; the reorthogonalization corrections are at rounding level and left
    // out), solved in real arithmetic; with larger blocks, the full Hermitian projection.
    // Skip Rayleigh-Ritz while it cannot succeed: before there are k + 1 Ritz values, and for a
    // few iterations after one whose estimates were still far from the gate (they fall roughly
    // geometrically, by 10-100 per iteration here); the skip only delays the check.
    if ((m < std::min(k, n) + 1 || skip > 0) && m + b <= mcap) {
      if (skip > 0) --skip;
      ensure_room(m + b);
      t.block(m, m - b, b, b) = rblock;
      t.block(m - b, m, b, b) = rblock.adjoint();
      v.middleCols(m, b) = w;
      m += b;
      continue;  // fewer Ritz values than the wanted pairs plus one: nothing can have converged
    }
    Eigen::VectorXd mu(m), lambda(m), estimate = Eigen::VectorXd::Constant(m, std::numeric_limits<double>::infinity());
    Eigen::MatrixXcd ritz;  // eigenvectors of T for the checked pairs, largest mu first
    Eigen::VectorXd diag, sub;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> full;
    if (b == 1) {
      diag.resize(m);
      sub.resize(m - 1);
      for (std::size_t j = 0; j < m; ++j) diag[j] = t(j, j).real();
      for (std::size_t j = 0; j + 1 < m; ++j) sub[j] = t(j + 1, j).real();
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es;
      es.computeFromTridiagonal(diag, sub, Eigen::EigenvaluesOnly);
      for (std::size_t i = 0; i < m; ++i) mu[i] = es.eigenvalues()[m - 1 - i];
    } else {
      Eigen::MatrixXcd tm = t.topLeftCorner(m, m);
      tm = (tm + tm.adjoint()).eval() * 0.5;
      full.compute(tm);
      for (std::size_t i = 0; i < m; ++i) mu[i] = full.eigenvalues()[m - 1 - i];
    }
    // Largest mu first: the lowest lambda = sigma + 1/mu.
    for (std::size_t i = 0; i < m; ++i) lambda[i] = mu[i] > 0 ? r.shift + 1.0 / mu[i] : std::numeric_limits<double>::infinity();
    std::size_t kk = extend_cluster(lambda, std::min(k, m), r.cluster_tolerance);
    bool enough = kk + 1 <= m || kk == n;
    std::size_t check = std::min(m, kk + 1);
    if (b == 1) {
      // Eigenvectors only for the checked pairs, by inverse iteration on T, kept orthonormal
      // among themselves in case two Ritz values are close.
      double scale = std::max(std::abs(mu[0]), std::abs(mu[m - 1]));
      Eigen::MatrixXd s_real(m, check);
      for (std::size_t i = 0; i < check; ++i) {
        Eigen::VectorXd x = tridiagonal_eigenvector(diag, sub, mu[i], scale);
        for (std::size_t j = 0; j < i; ++j) x -= s_real.col(j).dot(x) * s_real.col(j);
        s_real.col(i) = x.normalized();
      }
      ritz = s_real.cast<Complex>();
    } else {
      ritz = full.eigenvectors().rowwise().reverse().leftCols(check);
    }
    for (std::size_t i = 0; i < check; ++i)
      if (mu[i] > 0) estimate[i] = (rblock * ritz.col(i).tail(b)).norm() / mu[i];
    bool gate_open = enough && (estimate.head(check).array() <= gate).all();
    // Predict from the observed rate how many iterations the estimates still need to reach the
    // gate, and skip most of them (the check itself decides; this only saves Rayleigh-Ritz work).
    double worst = estimate.head(check).maxCoeff();
    skip = 0;
    if (last_worst > 0 && worst < last_worst && worst > gate && std::isfinite(worst)) {
      double rate = std::pow(worst / last_worst, 1.0 / static_cast<double>(it - last_it));
      double remaining = std::log(gate / worst) / std::log(rate);
      skip = static_cast<int>(std::min(8.0, std::floor(0.6 * remaining)));
    } else if (worst > 1e8 * gate) {
      skip = 2;
    }
    last_worst = worst;
    last_it = it;
    bool last_chance = m + b > mcap;
    if (gate_open || last_chance) {
      Eigen::MatrixXcd y(rows, check);
      Eigen::VectorXd res(check);
      for (std::size_t i = 0; i < check; ++i) {
        y.col(i) = v.leftCols(m) * ritz.col(i);
        y.col(i).normalize();
        res[i] = (h * y.col(i) - lambda[i] * y.col(i)).norm();
      }
      // The wanted pairs need the full residual target. The one after them only has to show that
      // the cluster ends: its eigenvalue error is at most its residual (Hermitian), so a residual
      // below a tenth of the cluster width settles the boundary.
      bool accepted = enough;
      for (std::size_t i = 0; i < check; ++i)
        accepted = accepted && res[i] <= (i < kk ? r.residual_tolerance : std::max(r.residual_tolerance, 0.1 * r.cluster_tolerance));
      if (accepted || last_chance) {
        std::size_t keep = std::min(kk, check);
        const double next = keep < m ? lambda[keep] : std::numeric_limits<double>::infinity();
        const std::size_t found = keep;
        keep = drop_ghost_copies(h, lambda, y, res, keep, std::max(r.cluster_tolerance, r.residual_tolerance), r.residual_tolerance);
        ghosts += found - keep;
        r.values = lambda.head(keep);
        r.vectors = y.leftCols(keep);
        r.residuals = res.head(keep);
        r.next_value = next;
        if (!accepted) {
          r.status = SolverStatus::NotConverged;
          r.detail = "basis limit " + std::to_string(mcap) + " reached after " + std::to_string(it) +
                      " block iterations; largest residual " + scientific(res.maxCoeff()) + " > " +
                      scientific(r.residual_tolerance);
          return r;
        }
        r.status = SolverStatus::Converged;
        break;
      }
      gate *= 1e-2;  // the estimate was optimistic: look again later
    }
    ensure_room(m + b);
    t.block(m, m - b, b, b) = rblock;
    t.block(m - b, m, b, b) = rblock.adjoint();
    v.middleCols(m, b) = w;
    m += b;
  }
  r.detail = "shift-invert block Lanczos, block " + std::to_string(b) + ", " + std::to_string(r.iterations) + " iterations";
  if (ghosts > 0) r.detail += "; " + std::to_string(ghosts) + " ghost cop" + (ghosts == 1 ? "y" : "ies") + " of a found vector dropped";
  return r;
}

}  // namespace

std::size_t drop_ghost_copies(const SparseHermitian& h, Eigen::VectorXd& values, Eigen::MatrixXcd& vectors, Eigen::VectorXd& residuals,
                              std::size_t count, double window, double residual_tolerance) {
  std::vector<Eigen::Index> kept;
  for (std::size_t i = 0; i < count; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    Eigen::VectorXcd x = vectors.col(ii);
    bool mixed = false;
    for (Eigen::Index j : kept)
      if (std::abs(values[ii] - values[j]) <= window) {
        x -= vectors.col(j).dot(x) * vectors.col(j);
        mixed = true;
      }
    if (mixed) {
      const double remainder = x.norm();
      if (remainder < 0.5) continue;  // a ghost, or too much of one
      if (remainder < 1 - 1e-12) {
        const Eigen::VectorXcd z = x / remainder;
        const double rz = (h * z - values[ii] * z).norm();
        if (rz > residual_tolerance) continue;
        vectors.col(ii) = z;
        residuals[ii] = rz;
      }
    }
    kept.push_back(ii);
  }
  for (std::size_t c = 0; c < kept.size(); ++c) {
    const auto cc = static_cast<Eigen::Index>(c);
    values[cc] = values[kept[c]];
    vectors.col(cc) = vectors.col(kept[c]);
    residuals[cc] = residuals[kept[c]];
  }
  return kept.size();
}

bool factor_at(ShiftInvert& p, double shift) {
  if (p.factor_shift == shift) return true;
  if (p.factor->supernodes() == 0 && p.ordered.rows() > 0) p.factor->analyze(p.ordered);  // first time
  const bool ok = p.factor->factorize(p.ordered, shift);
  p.factor_shift = ok ? shift : std::nan("");
  return ok;
}

void prepare(ShiftInvert& p, const SparseHermitian& h, const EigenOptions& opt, double residual_tolerance,
             double cluster_tolerance, double known_lower) {
  p.h = &h;
  auto [lower, upper] = gershgorin_bounds(h);
  if (known_lower > lower) lower = known_lower;
  p.base.norm_bound = std::max({std::abs(lower), std::abs(upper), 1.0});
  p.base.residual_tolerance = residual_tolerance;
  p.base.cluster_tolerance = cluster_tolerance;
  if (static_cast<std::size_t>(h.rows()) <= opt.dense_limit) return;
  // Close to the spectrum for fast convergence, one unit away so that H - sigma stays well conditioned.
  p.base.shift = lower - 1.0;
  if (opt.external) {
    p.external = opt.external->prepare(h, p.base.shift);
    return;
  }
  {
    Ordering inverse;
    Eigen::AMDOrdering<int>()(h, inverse);  // the fill-reducing order of H's (symmetric) pattern
    p.order = inverse.inverse();
  }
  p.ordered = h.selfadjointView<Eigen::Lower>().twistedBy(p.order);
  p.ordered.makeCompressed();
  p.factor = std::make_unique<Factor>();
  // Positive pivots: H - sigma is positive definite, as it must be below Gershgorin's bound.
  if (!factor_at(p, p.base.shift) || !(p.factor->d().minCoeff() > 0)) {
    p.failed = true;
    p.base.status = SolverStatus::NotConverged;
    p.base.detail = "LDL^T factorization of H - sigma failed or is not positive definite (sigma below Gershgorin's "
                     "bound: H is not Hermitian?)";
  }
}

EigenResult solve_prepared(ShiftInvert& p, std::size_t k, const EigenOptions& opt, std::size_t b, unsigned seed,
                           const Eigen::MatrixXcd& locked) {
  if (p.external) return p.external->lowest(k, p.base);  // an external solver deflates by asking for more (locked unused)
  if (!p.factor) return dense_solve(*p.h, k, p.base);
  if (!factor_at(p, p.base.shift)) {  // it held a count's shift; sigma factored once already
    EigenResult r = p.base;
    r.status = SolverStatus::NotConverged;
    r.detail = "LDL^T refactorization of H - sigma failed";
    return r;
  }
  const std::size_t room = static_cast<std::size_t>(p.h->rows() - locked.cols());
  // The run works in the factor's order: locked vectors go in permuted, the vectors found come out
  // in H's own order.
  EigenResult r = lanczos_lowest(p, std::min(k, room), opt, std::min<std::size_t>(b, room), seed,
                                 locked.cols() > 0 ? Eigen::MatrixXcd(p.order * locked) : locked);
  if (r.vectors.cols() > 0) r.vectors = p.order.transpose() * r.vectors;
  return r;
}

}  // namespace detail

using namespace detail;

double gershgorin_norm(const SparseHermitian& h) {
  auto [lower, upper] = gershgorin_bounds(h);
  return std::max(std::abs(lower), std::abs(upper));
}

std::pair<double, double> gershgorin_bounds(const SparseHermitian& h) {
  Eigen::VectorXd centre = Eigen::VectorXd::Zero(h.rows()), radius = Eigen::VectorXd::Zero(h.rows());
  for (int col = 0; col < h.outerSize(); ++col)
    for (SparseHermitian::InnerIterator it(h, col); it; ++it) {
      if (it.row() == it.col()) centre[it.row()] += it.value().real();
      else radius[it.row()] += std::abs(it.value());
    }
  return {(centre - radius).minCoeff(), (centre + radius).maxCoeff()};
}

EigenResult lowest_eigenpairs(const SparseHermitian& h, std::size_t k, const EigenOptions& opt) {
  const std::size_t n = static_cast<std::size_t>(h.rows());
  if (k == 0 || k > n)
    throw std::invalid_argument("lowest_eigenpairs: k = " + std::to_string(k) + " must be in 1.." + std::to_string(n) +
                                " (the matrix dimension)");
  const double norm = std::max(gershgorin_norm(h), 1.0);
  ShiftInvert p;
  prepare(p, h, opt, opt.tolerance * norm, opt.cluster_tolerance * norm);
  if (p.failed) return p.base;
  const std::size_t b = std::max<std::size_t>(opt.block_size, 1);
  EigenResult r = solve_prepared(p, k, opt, b, opt.seed);
  if (r.status != SolverStatus::Converged || !p.sparse()) return r;
  return certify_with_restarts(p, std::move(r), k, opt, b, opt.seed, nullptr);
}

}  // namespace cubemono
