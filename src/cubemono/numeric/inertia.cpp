// Sylvester's law of inertia, and the deflated restarts that complete a count the Lanczos run
// fell short of.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "cubemono/numeric/shift_invert.h"

namespace cubemono::detail {

InertiaCount inertia_below(ShiftInvert& p, double tau) {
  InertiaCount out;
  if (!factor_at(p, tau)) return out;
  const Factor& ldlt = *p.factor;
  out.negative = ldlt.negative_pivots();
  const double scale = ldlt.magnitude_row_max();
  // Every entry of L D L^H is one inner product of at most r = max_row_count terms (a zero term
  // adds no rounding), so gamma_c with c = 4(r + 1) bounds it; r replaces the dimension N of the
  // dense bound.
  const double c = 4.0 * static_cast<double>(ldlt.max_row_count() + 1), u = std::ldexp(1.0, -53);
  // The magnitudes above round too; (1 + 4 c u) covers them with room: each is a sum of at most
  // r terms of rounded products.
  out.backward_error = c * u / (1 - c * u) * scale * (1 + 4 * c * u);
  return out;
}

namespace {

// Sylvester's law of inertia at tau; marks a mismatch or a count that the backward error leaves
// undecided.
void certify_inertia(ShiftInvert& p, EigenResult& r, double tau) {
  const SparseHermitian& h = *p.h;
  const std::size_t kk = static_cast<std::size_t>(r.values.size());
  if (kk == static_cast<std::size_t>(h.rows()) || !std::isfinite(r.next_value)) {
    r.inertia_count = static_cast<long>(kk);  // the whole spectrum is known
    r.inertia_shift = std::nan("");
    r.detail += "; every eigenvalue found, no count needed";
    return;
  }
  if (std::isnan(tau)) tau = 0.5 * (r.values[kk - 1] + r.next_value);
  std::size_t below = 0;
  double clearance = r.next_value - r.residual_tolerance - tau;  // to the first eigenvalue above
  for (std::size_t i = 0; i < kk; ++i) {
    if (r.values[i] < tau) ++below;
    clearance = std::min(clearance, std::abs(r.values[i] - tau) - r.residuals[i]);
  }
  const InertiaCount count = inertia_below(p, tau);
  r.inertia_count = count.negative;
  r.inertia_shift = tau;
  r.inertia_backward_error = count.backward_error;
  r.inertia_clearance = clearance;
  r.detail += "; Sylvester count " + std::to_string(count.negative) + " below tau = " + scientific(tau);
  if (count.negative != static_cast<long>(below)) {
    r.status = SolverStatus::InertiaMismatch;
  } else if (!(count.backward_error < clearance)) {
    r.status = SolverStatus::InertiaUndecided;
    r.detail += "; the LDL^T backward error bound " + scientific(count.backward_error) +
                 " is not below the distance " + scientific(clearance) + " from tau to the spectrum";
  }
}

// The pairs of `known` and `fresh` (found in the complement of known's vectors) together: the
// lowest k, a cut cluster completed, and the first value after them.
EigenResult merge_deflated(const EigenResult& known, const EigenResult& fresh, std::size_t k) {
  const Eigen::Index a = known.values.size(), c = a + fresh.values.size();
  std::vector<Eigen::Index> order(c);
  for (Eigen::Index i = 0; i < c; ++i) order[i] = i;
  auto value = [&](Eigen::Index i) { return i < a ? known.values[i] : fresh.values[i - a]; };
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index x, Eigen::Index y) { return value(x) < value(y); });
  Eigen::VectorXd sorted(c);
  for (Eigen::Index i = 0; i < c; ++i) sorted[i] = value(order[i]);
  const std::size_t kk = extend_cluster(sorted, std::min<std::size_t>(k, c), fresh.cluster_tolerance);
  EigenResult r = fresh;
  r.values.resize(kk);
  r.residuals.resize(kk);
  r.vectors.resize(known.vectors.rows(), kk);
  for (std::size_t i = 0; i < kk; ++i) {
    const Eigen::Index j = order[i];
    r.values[i] = value(j);
    r.residuals[i] = j < a ? known.residuals[j] : fresh.residuals[j - a];
    r.vectors.col(i) = j < a ? known.vectors.col(j) : fresh.vectors.col(j - a);
  }
  r.next_value = std::min(fresh.next_value, kk < static_cast<std::size_t>(c) ? sorted[kk] : std::numeric_limits<double>::infinity());
  if (r.next_value - r.values[kk - 1] <= r.cluster_tolerance) {
    // The fresh run's next value continues the last cluster: its end is not known yet.
    r.status = SolverStatus::InertiaMismatch;
    r.detail += "; the cluster at the end continues past the values found";
  }
  return r;
}

// An external solver's count (EigenOptions::external), where it has one: the pairs below tau must
// be as many, else it is asked for that many more (it has no deflation: it finds the lowest again,
// with a larger subspace). No backward-error bound: the clearance is reported, the bound left 0.
EigenResult count_external(ShiftInvert& p, EigenResult r, std::size_t k, const EigenOptions& opt, int* restarts, double tau) {
  int done = 0;
  for (int attempt = 0;; ++attempt) {
    const std::size_t kk = static_cast<std::size_t>(r.values.size());
    if (kk == static_cast<std::size_t>(p.h->rows()) || !std::isfinite(r.next_value)) {
      r.inertia_count = static_cast<long>(kk);  // the whole spectrum is known
      r.inertia_shift = std::nan("");
      break;
    }
    const double t = std::isnan(tau) ? 0.5 * (r.values[kk - 1] + r.next_value) : tau;
    const long count = p.external->count_below(t);
    r.inertia_count = count;
    r.inertia_shift = t;
    if (count < 0) {
      r.detail += "; not counted by Sylvester's law (the external solver cannot count)";
      break;
    }
    std::size_t below = 0;
    double clearance = r.next_value - r.residual_tolerance - t;
    for (std::size_t i = 0; i < kk; ++i) {
      below += r.values[i] < t ? 1 : 0;
      clearance = std::min(clearance, std::abs(r.values[i] - t) - r.residuals[i]);
    }
    r.inertia_clearance = clearance;
    r.inertia_backward_error = 0;
    if (count == static_cast<long>(below)) {
      r.detail += "; Sylvester count " + std::to_string(count) + " below tau = " + scientific(t) + " (external factorization, no backward-error bound)";
      break;
    }
    if (attempt + 1 >= std::max(1, opt.attempts) || count < static_cast<long>(below)) {
      r.status = SolverStatus::InertiaMismatch;
      r.detail += "; the external Sylvester count " + std::to_string(count) + " below tau = " + scientific(t) + " is not the " +
                  std::to_string(below) + " pairs found";
      break;
    }
    // More below tau than found: ask for all of them and the next.
    EigenResult fresh = p.external->lowest(std::max(k, static_cast<std::size_t>(count)) + static_cast<std::size_t>(count) - below, p.base);
    ++done;
    if (fresh.status != SolverStatus::Converged) {
      r = fresh;
      break;
    }
    r = std::move(fresh);
  }
  if (restarts) *restarts = done;
  return r;
}

}  // namespace

// Sylvester's count for r and, while it exceeds the pairs found, deflated restarts: the pairs found
// are converged eigenpairs, so they are locked and Lanczos runs again in their orthogonal
// complement, where the missed partners are now the lowest (a fresh start with a wider block would
// have to find every partner at once again). `restarts` (optional) receives how many were needed.
EigenResult certify_with_restarts(ShiftInvert& p, EigenResult r, std::size_t k, const EigenOptions& opt,
                                  std::size_t b, unsigned seed, int* restarts, double tau) {
  const SparseHermitian& h = *p.h;
  if (p.external) return count_external(p, std::move(r), k, opt, restarts, tau);
  certify_inertia(p, r, tau);
  int done = 0;
  for (int attempt = 1; attempt < std::max(1, opt.attempts) && r.status == SolverStatus::InertiaMismatch; ++attempt) {
    const EigenResult known = r;
    if (known.values.size() >= h.rows()) break;
    EigenResult fresh = solve_prepared(p, k, opt, b, seed + 7919u * static_cast<unsigned>(attempt), known.vectors);
    if (fresh.status != SolverStatus::Converged) return fresh;
    r = merge_deflated(known, fresh, k);
    ++done;
    if (r.status == SolverStatus::InertiaMismatch) continue;
    r.detail = "shift-invert block Lanczos, block " + std::to_string(b) + ", " + std::to_string(done) +
                " deflated restart(s) after a Sylvester count above the pairs found";
    certify_inertia(p, r, tau);
  }
  if (restarts) *restarts = done;
  if (r.status == SolverStatus::InertiaMismatch)
    r.detail += "; Sylvester count still disagrees after " + std::to_string(opt.attempts) + " attempts";
  return r;
}

}  // namespace cubemono::detail
