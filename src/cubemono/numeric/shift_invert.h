#pragma once
/// \file shift_invert.h
/// Internal to the eigensolver (not installed, not for other modules): a Hermitian matrix prepared
/// for shift-invert Lanczos, the Lanczos run on it, and Sylvester's certification with deflated
/// restarts. lanczos.cpp, inertia.cpp and sector_solver.cpp share these.
#include <memory>
#include <string>

#include <Eigen/SparseCholesky>

#include "cubemono/numeric/eigensolver.h"

namespace cubemono::detail {

using Cholesky = Eigen::SimplicialLLT<SparseHermitian, Eigen::Lower, Eigen::AMDOrdering<int>>;

// A Hermitian matrix prepared for shift-invert: tolerances, shift and the Cholesky factor of
// H - sigma I (or nothing, when it is small enough to be solved densely).
struct ShiftInvert {
  const SparseHermitian* h = nullptr;
  EigenResult base;                  // bounds, tolerances, shift
  std::unique_ptr<Cholesky> llt;     // null for the dense path
  bool failed = false;
};

/// The Lanczos basis limit when EigenOptions::max_basis is 0.
std::size_t automatic_basis(std::size_t n, std::size_t k, std::size_t b);
/// Number of leading (lowest) entries to return: k, extended over a cluster that k cuts.
std::size_t extend_cluster(const Eigen::VectorXd& values, std::size_t k, double width);
/// "%.3e" of x, for solver messages.
std::string scientific(double x);

/// Bounds, tolerances, shift sigma = lower - 1 and the Cholesky factor of H - sigma (none when
/// N <= dense_limit); p.failed if the factorization fails.
void prepare(ShiftInvert& p, const SparseHermitian& h, const EigenOptions& opt, double residual_tolerance,
             double cluster_tolerance);
/// At least k lowest pairs of the prepared matrix in the orthogonal complement of `locked`:
/// dense when p has no factor, else block Lanczos with block b from a start block seeded by seed.
EigenResult solve_prepared(const ShiftInvert& p, std::size_t k, const EigenOptions& opt, std::size_t b, unsigned seed,
                           const Eigen::MatrixXcd& locked = Eigen::MatrixXcd());

/// Sylvester's law of inertia: the eigenvalues of h below tau, as the negative pivots of an LDL^T
/// factorization of h - tau I (-1 if it fails).
long inertia_below(const SparseHermitian& h, double tau);
/// Sylvester's count for r and, while it exceeds the pairs found, deflated restarts (inertia.cpp).
/// `restarts` (optional) receives how many were needed.
EigenResult certify_with_restarts(const ShiftInvert& p, EigenResult r, std::size_t k, const EigenOptions& opt,
                                  std::size_t b, unsigned seed, int* restarts);

}  // namespace cubemono::detail
