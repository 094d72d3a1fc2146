#include "cubemono/numeric/extrapolation.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include <Eigen/Dense>

namespace cubemono {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Local orders outside this range are not orders a finite-difference scheme shows.
constexpr double kOrderMin = 0.1, kOrderMax = 8.0;
// A family whose RMS exceeds the best one's by more than this factor is excluded by the data
// (exact polynomial data: the log family's RMS is 1e9 times larger).
constexpr double kModelRmsFactor = 30.0;
// ... and only on a fit with more degrees of freedom than this.
constexpr int kMinDegreesToExclude = 3;

// The k-th basis function (k = 0, 1, ...) of a family, beyond the constant.
using Family = std::function<double(double h, int k)>;

struct Fit {
  double v0 = kNaN, se = kNaN, rms = kNaN;
};

// Least squares v ~ c_0 + sum_{k < terms} c_{k+1} b_k(h) over points [first, n). Columns are scaled
// to unit size at the coarsest point used, so that h^2 and h^5 are equally well conditioned.
Fit least_squares(const std::vector<double>& h, const std::vector<double>& v, std::size_t first, const Family& b, int terms) {
  const Eigen::Index n = static_cast<Eigen::Index>(h.size() - first);
  Eigen::MatrixXd A(n, terms + 1);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    A(i, 0) = 1;
    for (int k = 0; k < terms; ++k) A(i, k + 1) = b(h[first + i], k) / std::abs(b(h[first], k));
    y(i) = v[first + i];
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd c = svd.solve(y);
  Fit f;
  f.v0 = c(0);
  const Eigen::Index dof = n - (terms + 1);
  const double rss = (A * c - y).squaredNorm();
  f.rms = dof > 0 ? std::sqrt(rss / static_cast<double>(dof)) : 0.0;
  // Var(c_0) = rms^2 (A^T A)^{-1}_{00} = rms^2 sum_j (V_{0j} / s_j)^2.
  double var = 0;
  for (Eigen::Index j = 0; j < svd.singularValues().size(); ++j) {
    const double s = svd.singularValues()(j);
    if (s > 0) var += std::pow(svd.matrixV()(0, j) / s, 2);
  }
  f.se = f.rms * std::sqrt(var);
  return f;
}

double local_order(double h0, double h1, double h2, double v0, double v1, double v2) {
  const double d1 = v0 - v1, d2 = v1 - v2;
  if (d2 == 0 || !std::isfinite(d1 / d2)) return kNaN;
  const double target = d1 / d2;
  auto g = [&](double p) {
    return (std::pow(h0, p) - std::pow(h1, p)) / (std::pow(h1, p) - std::pow(h2, p)) - target;
  };
  double lo = kOrderMin, hi = kOrderMax, glo = g(lo);
  if (glo * g(hi) > 0) return kNaN;
  for (int it = 0; it < 200 && hi - lo > 1e-12; ++it) {
    const double mid = 0.5 * (lo + hi), gm = g(mid);
    if ((gm < 0) == (glo < 0)) { lo = mid; glo = gm; }
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

std::string power_name(double p) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "h^%.3g", p);
  return buf;
}

struct FamilySpec {
  Family basis;
  std::function<std::string(int k)> term_name;
};

}  // namespace

std::vector<double> local_orders(const std::vector<double>& h, const std::vector<double>& v) {
  std::vector<double> out;
  for (std::size_t i = 0; i + 2 < h.size(); ++i) out.push_back(local_order(h[i], h[i + 1], h[i + 2], v[i], v[i + 1], v[i + 2]));
  return out;
}

namespace {

void check_mesh(const std::vector<double>& h, const std::vector<double>& v) {
  if (h.size() != v.size()) throw std::invalid_argument("extrapolate_to_zero: h and v differ in length");
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (!(h[i] > 0 && h[i] < 1)) throw std::invalid_argument("extrapolate_to_zero: h = " + std::to_string(h[i]) + " outside (0, 1)");
    if (i > 0 && !(h[i] < h[i - 1])) throw std::invalid_argument("extrapolate_to_zero: h not strictly decreasing");
  }
}

}  // namespace

Extrapolation extrapolate_to_zero(const std::vector<double>& h, const std::vector<double>& v,
                                  const std::vector<double>& value_errors) {
  check_mesh(h, v);
  if (value_errors.size() != v.size()) throw std::invalid_argument("extrapolate_to_zero: v and its errors differ in length");
  double largest = 0, zero_bound = 0;
  bool zero = h.size() >= kMinExtrapolationPoints;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!(value_errors[i] >= 0)) throw std::invalid_argument("extrapolate_to_zero: an error bound is negative or NaN");
    largest = std::max(largest, value_errors[i]);
    zero = zero && std::isfinite(v[i]) && std::abs(v[i]) <= value_errors[i];
    zero_bound = std::max(zero_bound, std::abs(v[i]) + value_errors[i]);
  }
  if (!zero) return extrapolate_to_zero(h, v, largest);
  Extrapolation e;
  e.ok = e.zero_to_rounding = true;
  e.value = 0;
  e.error = zero_bound;
  e.order = e.rms = kNaN;
  e.model = "zero within its bounds at every h";
  return e;
}

Extrapolation extrapolate_to_zero(const std::vector<double>& h, const std::vector<double>& v, double value_error) {
  check_mesh(h, v);
  Extrapolation e;
  e.value = e.error = e.order = e.rms = kNaN;
  const std::size_t n = h.size();
  if (n < kMinExtrapolationPoints) {
    e.detail = std::to_string(n) + " points, at least " + std::to_string(kMinExtrapolationPoints) + " needed";
    return e;
  }
  if (!std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); })) {
    e.detail = "a value is not finite";
    return e;
  }
  e.local_orders = local_orders(h, v);
  e.order = e.local_orders.back();

  // The families of the file comment: powers, log, and (below) the observed order.
  std::vector<FamilySpec> families = {
      {[](double x, int k) { return std::pow(x, 2 + k); }, [](int k) { return power_name(2 + k); }},
      {[](double x, int k) { return k == 0 ? x * x * std::log(x) : std::pow(x, 1 + k); },
       [](int k) { return k == 0 ? std::string("h^2 log h") : power_name(1 + k); }}};
  const double p = e.order;
  if (std::isfinite(p))
    families.push_back({[p](double x, int k) { return std::pow(x, p + k); }, [p](int k) { return power_name(p + k); }});

  const int terms = static_cast<int>(std::min<std::size_t>(3, n - 2));
  std::vector<Fit> base;
  for (const FamilySpec& f : families) base.push_back(least_squares(h, v, 0, f.basis, terms));
  std::size_t best = 0;
  for (std::size_t i = 1; i < base.size(); ++i)
    if (base[i].rms < base[best].rms) best = i;
  const Fit& b = base[best];
  const FamilySpec& fam = families[best];
  e.value = b.v0;
  e.rms = b.rms;
  e.fit_error = std::isfinite(b.se) ? b.se : 0.0;
  for (int k = 0; k < terms; ++k) e.model += (k ? ", " : "") + fam.term_name(k);

  // Stability: drop the coarsest point (n - 1 points still leave the fit determined: n - 1 >= terms + 1).
  e.drop_shift = std::abs(least_squares(h, v, 1, fam.basis, terms).v0 - e.value);
  // One more term if the points allow it (terms + 2 unknowns), else one fewer.
  const int other = static_cast<int>(n) >= terms + 2 ? terms + 1 : terms - 1;
  if (other >= 1) e.order_shift = std::abs(least_squares(h, v, 0, fam.basis, other).v0 - e.value);
  // A family is excluded by the data only when the fit has the degrees of freedom to tell: with
  // kMinDegreesToExclude or fewer, a smaller RMS says little (five points and four unknowns leave
  // one residual, which any family can nearly zero), so every family's spread counts.
  e.degrees_of_freedom = static_cast<int>(n) - (terms + 1);
  const bool can_exclude = e.degrees_of_freedom > kMinDegreesToExclude;
  for (std::size_t i = 0; i < base.size(); ++i)
    if (i != best && (!can_exclude || base[i].rms <= kModelRmsFactor * b.rms))
      e.model_shift = std::max(e.model_shift, std::abs(base[i].v0 - e.value));
  e.error = value_error + e.fit_error + std::max({e.drop_shift, e.order_shift, e.model_shift});
  e.ok = std::isfinite(e.value) && std::isfinite(e.error);
  if (!e.ok) e.detail = "the fit is singular";
  return e;
}

}  // namespace cubemono
