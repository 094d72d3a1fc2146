#include "cubemono/ball/inertia.h"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <complex>
#include <type_traits>
#include <limits>
#include <stdexcept>

namespace cubemono::ball {

namespace {

// position[old] = the step at which site `old` is eliminated: Eigen's approximate minimum degree
// order of the pattern of H (any permutation gives a valid count; this one keeps the fill small).
std::vector<int> elimination_positions(const HermitianBallMatrix& h) {
  const int n = h.size();
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < n; ++i)
    for (int j : h.columns(i)) entries.emplace_back(i, j, 1.0);
  Eigen::SparseMatrix<double> pattern(n, n);
  pattern.setFromTriplets(entries.begin(), entries.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm;
  Eigen::AMDOrdering<int> amd;
  amd(pattern, perm);
  std::vector<int> position(perm.indices().data(), perm.indices().data() + n);
  std::vector<bool> seen(static_cast<std::size_t>(n), false);
  for (int p : position) {
    if (p < 0 || p >= n || seen[static_cast<std::size_t>(p)]) throw std::logic_error("eigenvalues_below: the ordering is not a permutation");
    seen[static_cast<std::size_t>(p)] = true;
  }
  return position;
}

}  // namespace

InertiaCount eigenvalues_below(const HermitianBallMatrix& h, const Arb& tau) {
  const int n = h.size();
  const std::vector<int> position = elimination_positions(h);
  using Complex = std::complex<double>;
  auto mid = [](acb_srcptr z) {
    return Complex(arf_get_d(arb_midref(acb_realref(z)), ARF_RND_NEAR), arf_get_d(arb_midref(acb_imagref(z)), ARF_RND_NEAR));
  };
  const double tau_mid = arf_get_d(arb_midref(tau.get()), ARF_RND_NEAR);

  // The double-precision factorization of the midpoints, already permuted (natural ordering).
  std::vector<Eigen::Triplet<Complex>> entries;
  for (int i = 0; i < n; ++i)
    for (std::size_t e = 0; e < h.columns(i).size(); ++e) {
      const int r = position[static_cast<std::size_t>(i)], c = position[static_cast<std::size_t>(h.columns(i)[e])];
      entries.emplace_back(r, c, mid(h.values(i)[e].get()) - (r == c ? tau_mid : 0.0));
    }
  Eigen::SparseMatrix<Complex> a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<Complex>, Eigen::Lower, Eigen::NaturalOrdering<int>> ldlt(a);
  InertiaCount out;
  if (ldlt.info() != Eigen::Success) return out;
  const auto& l = ldlt.matrixL().nestedExpression();  // strictly lower part, column-major
  std::vector<double> d(static_cast<std::size_t>(n));
  long negative = 0;
  double smallest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    d[static_cast<std::size_t>(k)] = ldlt.vectorD()[k].real();  // D is taken as this real number
    if (!std::isfinite(d[static_cast<std::size_t>(k)]) || d[static_cast<std::size_t>(k)] == 0) return out;
    negative += d[static_cast<std::size_t>(k)] < 0 ? 1 : 0;
    smallest = std::min(smallest, std::abs(d[static_cast<std::size_t>(k)]));
  }

  // The lower triangle of L D L^H on L's pattern (plus the diagonal): column b holds rows[b]
  // (b first, then L's rows in increasing order) and their sums. The elimination tree puts every
  // (a, b) of one column k's pattern in column b's pattern.
  std::vector<std::vector<int>> rows(static_cast<std::size_t>(n));
  std::vector<std::vector<Complex>> lvals(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    rows[static_cast<std::size_t>(k)].push_back(k);
    lvals[static_cast<std::size_t>(k)].push_back(1.0);
    for (typename std::decay_t<decltype(l)>::InnerIterator it(l, k); it; ++it) {
      if (it.row() <= k) continue;
      rows[static_cast<std::size_t>(k)].push_back(static_cast<int>(it.row()));
      lvals[static_cast<std::size_t>(k)].push_back(it.value());
    }
  }
  // The products in double precision with their a-priori error (u = 2^-53, IEEE round to
  // nearest): each term L(a,k) D_k conj(L(b,k)) is within 4u of its modulus product, a sum of K
  // terms within (K - 1)u of the sum of their moduli (Higham, Accuracy and Stability, 3.1), so
  // |fl(S_ab) - S_ab| <= (2K + 10) u T_ab with T_ab = sum |L(a,k)| |D_k| |L(b,k)|, doubled for the
  // rounding of T itself and of the complex parts.
  std::vector<std::vector<Complex>> sums(static_cast<std::size_t>(n));
  std::vector<std::vector<double>> moduli(static_cast<std::size_t>(n));
  std::vector<std::vector<int>> terms(static_cast<std::size_t>(n));
  for (int b = 0; b < n; ++b) {
    const std::size_t size = rows[static_cast<std::size_t>(b)].size();
    sums[static_cast<std::size_t>(b)].assign(size, 0.0);
    moduli[static_cast<std::size_t>(b)].assign(size, 0.0);
    terms[static_cast<std::size_t>(b)].assign(size, 0);
  }
  auto slot = [&](int r, int b) -> std::size_t {
    if (r == b) return 0;
    const auto& rb = rows[static_cast<std::size_t>(b)];
    const auto it = std::lower_bound(rb.begin() + 1, rb.end(), r);
    if (it == rb.end() || *it != r) throw std::logic_error("eigenvalues_below: an entry outside the fill pattern");
    return static_cast<std::size_t>(it - rb.begin());
  };
  std::vector<double> vk_abs;  // |L(., k)|: the same doubles std::abs gives in the loop, taken once per entry, not per product
  for (int k = 0; k < n; ++k) {
    const auto& rk = rows[static_cast<std::size_t>(k)];
    const auto& vk = lvals[static_cast<std::size_t>(k)];
    const double dk = d[static_cast<std::size_t>(k)];
    vk_abs.resize(vk.size());
    for (std::size_t q = 0; q < vk.size(); ++q) vk_abs[q] = std::abs(vk[q]);
    for (std::size_t q = 0; q < rk.size(); ++q) {
      const Complex y = dk * std::conj(vk[q]);
      const double ym = std::abs(dk) * vk_abs[q];
      const int b = rk[q];
      auto& sb = sums[static_cast<std::size_t>(b)];
      auto& mb = moduli[static_cast<std::size_t>(b)];
      auto& tb = terms[static_cast<std::size_t>(b)];
      // Rows of column k below rk[q] are in column b's pattern in increasing order: walk both.
      std::size_t at = 0;
      const auto& rb = rows[static_cast<std::size_t>(b)];
      for (std::size_t p = q; p < rk.size(); ++p) {
        if (p == q) at = 0;
        else {
          while (at < rb.size() && rb[at] != rk[p]) ++at;
          if (at == rb.size()) at = slot(rk[p], b);  // throws: outside the pattern
        }
        sb[at] += vk[p] * y;
        mb[at] += vk_abs[p] * ym;
        ++tb[at];
      }
    }
  }
  // E = P (H - tau) P^T - L D L^H on the lower triangle, each |E_ab| bounded above: the computed
  // difference, its rounding, the error of S, the radii of H's and tau's balls and the rounding of
  // their midpoints to doubles.
  const double u = std::ldexp(1.0, -53);
  const double tau_rad = mag_get_d(arb_radref(tau.get())) + u * std::abs(tau_mid);
  std::vector<std::vector<double>> bound(static_cast<std::size_t>(n));
  for (int b = 0; b < n; ++b) bound[static_cast<std::size_t>(b)].assign(rows[static_cast<std::size_t>(b)].size(), -1.0);
  for (int i = 0; i < n; ++i)
    for (std::size_t e = 0; e < h.columns(i).size(); ++e) {
      const int r = position[static_cast<std::size_t>(i)], c = position[static_cast<std::size_t>(h.columns(i)[e])];
      if (r < c) continue;
      const std::size_t at = slot(r, c);
      acb_srcptr z = h.values(i)[e].get();
      const Complex hm = mid(z);
      const double z_rad = mag_get_d(arb_radref(acb_realref(z))) + mag_get_d(arb_radref(acb_imagref(z))) + 2 * u * std::abs(hm);
      const Complex diff = sums[static_cast<std::size_t>(c)][at] - (hm - (r == c ? tau_mid : 0.0));
      bound[static_cast<std::size_t>(c)][at] = std::abs(diff) * (1 + 8 * u) + z_rad + (r == c ? tau_rad + u * std::abs(tau_mid) : 0.0);
    }
  std::vector<double> row_sum(static_cast<std::size_t>(n), 0.0);
  std::size_t longest = 1;
  for (int b = 0; b < n; ++b) {
    const auto& rb = rows[static_cast<std::size_t>(b)];
    for (std::size_t q = 0; q < rb.size(); ++q) {
      const double s_err = 2 * (2.0 * terms[static_cast<std::size_t>(b)][q] + 10) * u * moduli[static_cast<std::size_t>(b)][q];
      double v = bound[static_cast<std::size_t>(b)][q];
      // An entry of L D L^H where H has none: E_ab = -S_ab.
      if (v < 0) v = std::abs(sums[static_cast<std::size_t>(b)][q]) * (1 + 8 * u);
      v += s_err;
      row_sum[static_cast<std::size_t>(rb[q])] += v;
      if (rb[q] != b) row_sum[static_cast<std::size_t>(b)] += v;
      longest = std::max(longest, rb.size());
    }
  }
  // The row sums of non-negative doubles are within (count - 1) u of exact: a generous factor.
  double e = 0;
  for (double r : row_sum) e = std::max(e, r);
  out.error = e * (1 + 4.0 * static_cast<double>(n) * u) + std::numeric_limits<double>::min();
  out.below = negative;
  out.smallest_pivot = smallest;
  return out;
}

}  // namespace cubemono::ball
