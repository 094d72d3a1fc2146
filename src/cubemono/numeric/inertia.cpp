// Sylvester's law of inertia, and the deflated restarts that complete a count the Lanczos run
// fell short of.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "cubemono/numeric/shift_invert.h"

namespace cubemono::detail {

// Sylvester's law of inertia: eigenvalues of h below tau = negative pivots of LDL^T(h - tau I).
long inertia_below(const SparseHermitian& h, double tau) {
  SparseHermitian shifted = h;
  for (int i = 0; i < shifted.rows(); ++i) shifted.coeffRef(i, i) -= tau;
  Eigen::SimplicialLDLT<SparseHermitian, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt(shifted);
  if (ldlt.info() != Eigen::Success) return -1;
  long negative = 0;
  for (int i = 0; i < ldlt.vectorD().size(); ++i) negative += ldlt.vectorD()[i].real() < 0 ? 1 : 0;
  return negative;
}

namespace {

// Sylvester's law of inertia in the gap after the returned pairs; marks a mismatch.
void certify_inertia(const SparseHermitian& h, EigenResult& r) {
  const std::size_t kk = static_cast<std::size_t>(r.values.size());
  if (kk < static_cast<std::size_t>(h.rows()) && std::isfinite(r.next_value)) {
    double tau = 0.5 * (r.values[kk - 1] + r.next_value);
    r.inertia_count = inertia_below(h, tau);
  } else {
    r.inertia_count = static_cast<long>(kk);
  }
  r.message += "; Sylvester count " + std::to_string(r.inertia_count) + " below the gap";
  if (r.inertia_count != static_cast<long>(kk)) r.status = SolverStatus::InertiaMismatch;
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
    r.message += "; the cluster at the end continues past the values found";
  }
  return r;
}

}  // namespace

// Sylvester's count for r and, while it exceeds the pairs found, deflated restarts: the pairs found
// are converged eigenpairs, so they are locked and Lanczos runs again in their orthogonal
// complement, where the missed partners are now the lowest (a fresh start with a wider block would
// have to find every partner at once again). `restarts` (optional) receives how many were needed.
EigenResult certify_with_restarts(const ShiftInvert& p, EigenResult r, std::size_t k, const EigenOptions& opt,
                                  std::size_t b, unsigned seed, int* restarts) {
  const SparseHermitian& h = *p.h;
  certify_inertia(h, r);
  int done = 0;
  for (int attempt = 1; attempt < std::max(1, opt.attempts) && r.status == SolverStatus::InertiaMismatch; ++attempt) {
    const EigenResult known = r;
    if (known.values.size() >= h.rows()) break;
    EigenResult fresh = solve_prepared(p, k, opt, b, seed + 7919u * static_cast<unsigned>(attempt), known.vectors);
    if (fresh.status != SolverStatus::Converged) return fresh;
    r = merge_deflated(known, fresh, k);
    ++done;
    if (r.status == SolverStatus::InertiaMismatch) continue;
    r.message = "shift-invert block Lanczos, block " + std::to_string(b) + ", " + std::to_string(done) +
                " deflated restart(s) after a Sylvester count above the pairs found";
    certify_inertia(h, r);
  }
  if (restarts) *restarts = done;
  if (r.status == SolverStatus::InertiaMismatch)
    r.message += "; Sylvester count still disagrees after " + std::to_string(opt.attempts) + " attempts";
  return r;
}

}  // namespace cubemono::detail
