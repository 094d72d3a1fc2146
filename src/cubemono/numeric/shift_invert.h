#pragma once
/// \file shift_invert.h
/// Internal to the eigensolver (not installed, not for other modules): a Hermitian matrix prepared
/// for shift-invert Lanczos, the Lanczos run on it, and Sylvester's certification with deflated
/// restarts. lanczos.cpp, inertia.cpp and sector_solver.cpp share these.
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "cubemono/numeric/eigensolver.h"
#include "cubemono/numeric/supernodal_ldlt.h"

namespace cubemono::detail {

// One supernodal LDL^H (unpivoted) serves both the Lanczos solves, at the shift sigma below the
// spectrum where H - sigma I is positive definite (D > 0: as stable as Cholesky), and Sylvester's
// count at a shift tau inside the spectrum: the symbolic analysis is done once and the values are
// overwritten in place (the shift is applied to the diagonal, exactly as on a shifted copy), so
// the count costs no second analysis and no memory. The matrix is permuted once by AMD, P H P^T;
// the factor postorders that order's elimination tree internally.
using Factor = SupernodalLDLT;
using Ordering = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;

// A Hermitian matrix prepared for shift-invert: tolerances, shift and the LDL^T factor of
// P (H - factor_shift I) P^T (or nothing, when it is small enough to be solved densely).
struct ShiftInvert {
  const SparseHermitian* h = nullptr;
  EigenResult base;                   // bounds, tolerances, shift sigma
  Ordering order;                     // P (AMD), for the sparse path
  SparseHermitian ordered;            // P H P^T, which the factor and the Lanczos run work on
  std::unique_ptr<Factor> factor;     // null for the dense path and an external solver
  std::unique_ptr<ExternalShiftInvert> external;  // the external solver's matrix (EigenOptions::external)
  double factor_shift = std::nan(""); // the shift the factor currently holds: sigma, or a count's tau
  bool failed = false;
  /// Solved iteratively (by the factor or an external solver), not densely.
  bool sparse() const { return factor || external; }
};

/// Makes p's factor that of P (H - shift I) P^T (refactored in place when it holds another shift);
/// false if the factorization breaks down (a zero pivot).
bool factor_at(ShiftInvert& p, double shift);

/// The Lanczos basis limit when EigenOptions::max_basis is 0.
std::size_t automatic_basis(std::size_t n, std::size_t k, std::size_t b);
/// Number of leading (lowest) entries to return: k, extended over a cluster that k cuts.
std::size_t extend_cluster(const Eigen::VectorXd& values, std::size_t k, double width);
/// "%.3e" of x, for solver messages.
std::string scientific(double x);

/// Removes ghost copies from the first `count` converged pairs (values ascending, vectors of h's
/// order), compacting them to the front; returns how many remain. A repeated eigenvalue that a
/// single vector block finds only through rounding can show up twice along one vector (the
/// basis lost orthogonality along the first copy): small residuals cannot see it, and Sylvester's
/// count would take the copy for the missing partner. A copy can only sit within a cluster of
/// equal values (two pairs with residuals r_i, r_j and values Delta apart overlap by at most
/// about (r_i + r_j)/Delta), so each vector is orthogonalized against the kept ones whose values
/// lie within `window` of its own: a remainder below 1/2 is dropped (the count then finds the
/// partner it stood for, by a deflated restart); a larger one is a valid mixture of the
/// eigenspace, kept renormalized if its residual, taken again, still meets residual_tolerance
/// (else dropped too: dropping is always safe, the restart finds what is missing).
std::size_t drop_ghost_copies(const SparseHermitian& h, Eigen::VectorXd& values, Eigen::MatrixXcd& vectors, Eigen::VectorXd& residuals,
                              std::size_t count, double window, double residual_tolerance);

/// Bounds, tolerances, shift sigma = lower - 1 and the LDL^T factor of H - sigma (none when
/// N <= dense_limit); p.failed if the factorization fails or a pivot is not positive. `lower` is
/// h's Gershgorin bound, or `known_lower` when that is higher: a sector B^* H B (B orthonormal)
/// has its spectrum inside H's, but its own Gershgorin discs can reach far below when B's columns
/// mix many sites (the irrep rows), and a shift far below the spectrum slows Lanczos down.
void prepare(ShiftInvert& p, const SparseHermitian& h, const EigenOptions& opt, double residual_tolerance,
             double cluster_tolerance, double known_lower = -std::numeric_limits<double>::infinity());
/// At least k lowest pairs of the prepared matrix in the orthogonal complement of `locked`:
/// dense when p has no factor, else block Lanczos with block b from a start block seeded by seed.
EigenResult solve_prepared(ShiftInvert& p, std::size_t k, const EigenOptions& opt, std::size_t b, unsigned seed,
                           const Eigen::MatrixXcd& locked = Eigen::MatrixXcd());

/// Sylvester's law of inertia: the negative pivots of the (unpivoted, AMD-ordered) LDL^T
/// factorization of P (h - tau I) P^T (p's factor, refactored at tau) count the eigenvalues of
/// h - tau I + E below 0, exactly (L is unit triangular; E is the backward error taken back to h's
/// order, of the same norm). The backward error obeys |E| <= gamma_c |L||D||L^*| entrywise (Higham, Accuracy
/// and Stability, Thm 10.3 for LDL^T without pivoting; c = 4(N + 1) covers complex arithmetic), so
/// ||E||_2 <= ||E||_inf <= gamma_c max_i (|L||D||L^*| 1)_i, evaluated with three triangular
/// products. When that bound is below the distance from tau to the spectrum of h, Weyl's
/// inequality makes the count exact for h itself. This rests on the IEEE model of rounding (it
/// is an a-priori bound, not interval arithmetic).
struct InertiaCount {
  long negative = -1;          // -1: the factorization failed
  double backward_error = 0;   // the bound on ||E||_2
};
InertiaCount inertia_below(ShiftInvert& p, double tau);
/// Sylvester's count for r and, while it exceeds the pairs found, deflated restarts (inertia.cpp).
/// The count is taken at tau (NaN: midway between the last pair and r.next_value) and must equal
/// the pairs found below tau, with the backward error below tau's distance to the spectrum.
/// `restarts` (optional) receives how many were needed.
EigenResult certify_with_restarts(ShiftInvert& p, EigenResult r, std::size_t k, const EigenOptions& opt,
                                  std::size_t b, unsigned seed, int* restarts, double tau = std::nan(""));

}  // namespace cubemono::detail
