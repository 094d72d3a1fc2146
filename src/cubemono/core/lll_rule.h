#pragma once
/// \file lll_rule.h
/// The physics resolution rule of verify-branching, shared by the generator of the lowest-Landau-
/// level proofs and by their independent checker (both must hold a lattice to the same rule).
///
/// A lattice resolves the magnetic length l_B = 1/sqrt(B) (face side 1, B = pi M / 3) when
/// l_B / h >= kMinLengthRatio, h = 1/(N_d - 1) the lattice spacing: N_d - 1 >= kMinLengthRatio
/// sqrt(B), i.e. (N_d - 1)^2 >= 9 pi M / 3 = 3 pi M for the ratio 3. The rule's N_d for M is the
/// smallest such N_d, and at least kMinRuleNd (so that even small M sample each face with more than
/// a handful of points). At M = 30 that is N_d = 18 ((N_d - 1)^2 = 289 >= 90 pi = 282.7).
///
/// The lowest M + 1 states count as the lowest Landau level only if, with B_ref = B (and B_ref =
/// pi/3, the value of M = 1, for M = 0, whose level is the constant state at 0): their mean lies
/// within kMeanTolerance B_ref of B, their width is below kWidthTolerance B_ref, and the gap above
/// them is at least kMinGapOverB B_ref (the continuum cyclotron gap is 2B).
#include <algorithm>
#include <cmath>

namespace cubemono {

constexpr int kMinLengthRatio = 3;
constexpr int kMinRuleNd = 8;
constexpr double kMeanTolerance = 0.05;
constexpr double kWidthTolerance = 0.05;
constexpr double kMinGapOverB = 1.0;

/// How a certificate writes what the proof found, so that another prover, with other approximate
/// vectors and so other (equally valid) balls, confirms it (certify/check_lowest_landau_level.cpp):
/// an energy interval's endpoints rounded outward to kCertificateDigits significant digits and
/// then moved one more unit of that digit outward (digits of the larger |endpoint|, or of 1 when
/// both are below 1, so that an interval about 0 is not held to rounding noise); the mean likewise; the gap rounded down and the
/// width up to kCertificateBoundDigits digits, one unit further; a label radius multiplied by
/// kRadiusPad (at most kRadiusCap) and rounded up. The checker accepts a stored claim when its own proof implies it
/// and the claim is no looser than that allowance (two units of the digit; kRadiusSlack times its
/// own radius), so that an edited number is refused unless it is still a true and tight claim.
constexpr int kCertificateDigits = 9;
constexpr int kCertificateBoundDigits = 6;
constexpr double kRadiusPad = 1000;
constexpr double kRadiusCap = 0.45;
constexpr double kRadiusSlack = 1000000;

/// One unit of the `digits`-th significant digit of x, or of 1 when |x| < 1: the unit in which the
/// writing rule above rounds and the checker's tolerance is counted.
inline double certificate_unit(double x, int digits) {
  return std::pow(10.0, std::floor(std::log10(std::max(std::abs(x), 1.0))) - (digits - 1));
}

/// The rule's N_d for monopole M >= 0: the smallest N_d >= kMinRuleNd with
/// (N_d - 1)^2 >= kMinLengthRatio^2 pi M / 3. (The comparison is in double precision: an integer
/// and the irrational 3 pi M are never within its rounding of each other for the M this is used
/// for; generator and checker call this one function, so they agree in any case.)
inline int rule_nd(long M) {
  const double needed = kMinLengthRatio * kMinLengthRatio * M_PI * static_cast<double>(M) / 3.0;
  int nd = kMinRuleNd;
  while (static_cast<double>(nd - 1) * (nd - 1) < needed) ++nd;
  return nd;
}

/// l_B / h = (N_d - 1) / sqrt(B) for M > 0 (infinite for M = 0).
inline double length_ratio(long M, int nd) {
  return M == 0 ? INFINITY : (nd - 1) / std::sqrt(M_PI * static_cast<double>(M) / 3.0);
}

/// The reference field of the rule's tolerances: B = pi M / 3, or pi/3 for M = 0.
inline double reference_field(long M) { return M_PI * static_cast<double>(M == 0 ? 1 : M) / 3.0; }

}  // namespace cubemono
