#pragma once
/// \file eigensolver.h
/// The lowest eigenpairs of a sparse complex Hermitian matrix, without ever dropping a partner of
/// a degenerate multiplet.
///
/// Method: shift-invert block Lanczos. H - sigma I, with sigma below Gershgorin's lower bound, is
/// positive definite and factored once by a sparse LDL^H (numeric/supernodal_ldlt.h, AMD ordering);
/// block Lanczos with full reorthogonalization runs on (H - sigma)^-1, whose largest eigenvalues are
/// the lowest of H. A block of b >= 8 vectors captures every multiplet of O or 2O (at most 4-fold)
/// and accidental pairs of them. Each returned pair has its explicit residual ||H v - lambda v||.
/// A cluster cut by the requested k is extended to the whole cluster, and the first eigenvalue
/// past it is converged too, so the cluster is known to end. Finally Sylvester's law of inertia
/// (the number of negative pivots of the same LDL^T, refactored in place at H - tau I, tau in the
/// gap above the last returned eigenvalue) must equal the number of eigenvalues returned: a dropped
/// partner would show there; the solver then locks the pairs found and runs again in their
/// orthogonal complement (deflation), where the missed partners are the lowest, and counts again.
/// Small matrices (N <= dense_limit) are solved densely.
#include <complex>
#include <memory>
#include <string>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

namespace cubemono {

using SparseHermitian = Eigen::SparseMatrix<std::complex<double>>;

struct EigenResult;
class ExternalEigensolver;

struct EigenOptions {
  std::size_t block_size = 8;       // Lanczos block size b
  double tolerance = 1e-12;         // residual target, relative to the Gershgorin norm bound
  double cluster_tolerance = 1e-10; // eigenvalues closer than this (relative to the bound) are one cluster
  std::size_t max_basis = 0;        // 0: automatic (see lowest_eigenpairs)
  std::size_t dense_limit = 100;    // N at or below this: dense solver
  unsigned seed = 20261212;         // start block; fixed so that runs are reproducible
  int attempts = 3;                 // Sylvester checks before giving up: the first, then deflated restarts
  unsigned threads = 0;             // sectors solved at once (0: one per core); results do not depend on it
  // Null: cubemono's own shift-invert Lanczos. Else the sparse solves go to this solver (the SLEPc
  // backend, numeric/slepc_backend.h), one sector at a time, and are not counted by Sylvester's law.
  std::shared_ptr<const ExternalEigensolver> external;
};

/// InertiaUndecided: the Sylvester count matches, but the LDL^T backward error bound is not below
/// the distance from the shift to the spectrum, so the count is not proven exact.
enum class SolverStatus { Converged, NotConverged, InertiaMismatch, InertiaUndecided };
/// The status as the reports and messages name it.
inline std::string solver_status_name(SolverStatus s) {
  switch (s) {
    case SolverStatus::Converged: return "converged";
    case SolverStatus::NotConverged: return "not converged";
    case SolverStatus::InertiaMismatch: return "Sylvester count mismatch";
    case SolverStatus::InertiaUndecided: return "Sylvester count undecided (backward error above the clearance)";
  }
  return "?";
}

struct EigenResult {
  Eigen::VectorXd values;           // ascending; k or more (a cut cluster is completed)
  Eigen::MatrixXcd vectors;         // orthonormal columns
  Eigen::VectorXd residuals;        // ||H v - lambda v|| per pair
  double next_value = 0;            // the first eigenvalue after the returned ones (converged), or +inf
  double norm_bound = 0;            // Gershgorin bound on ||H||
  double residual_tolerance = 0;    // absolute residual target
  double cluster_tolerance = 0;     // absolute cluster width
  double shift = 0;                 // sigma
  long inertia_count = -1;          // eigenvalues below tau by Sylvester's law (dense: exact count; -1: not run)
  double inertia_shift = 0;         // tau (NaN for a dense solve)
  double inertia_backward_error = 0;  // bound on ||E||_2 of the LDL^T of H - tau (0 for a dense solve)
  double inertia_clearance = 0;     // distance from tau to the spectrum, by the computed pairs and residuals
  std::size_t iterations = 0;       // block iterations of the last attempt
  std::size_t block_size = 0;       // block size of the last attempt
  SolverStatus status = SolverStatus::NotConverged;
  std::string detail;              // what happened, for reports
};

/// A matrix handed to an external eigensolver, ready for its lowest pairs.
class ExternalShiftInvert {
 public:
  virtual ~ExternalShiftInvert() = default;
  /// At least the k lowest eigenpairs (a cluster that k cuts completed, `next_value` the first after
  /// them, converged), with the explicit residuals ||H v - lambda v|| of the vectors returned;
  /// `r` carries the bounds, tolerances and shift to fill in. Non-convergence is a status.
  virtual EigenResult lowest(std::size_t k, EigenResult r) = 0;
  /// Sylvester's count: the eigenvalues below tau, or -1 where the solver cannot count. A count
  /// has no backward-error bound here (unlike the native LDL^T's): it rests on the external
  /// factorization being backward stable, which is the usual case, not a proven one.
  virtual long count_below(double /*tau*/) { return -1; }
};

/// An eigensolver outside cubemono for the sparse solves (EigenOptions::external). Where it can
/// count (count_below), Sylvester's law is checked as for the native solver, and a count above
/// the pairs found makes it ask for more; the count has no backward-error bound. Where it
/// cannot, the pairs are reported converged but uncounted (inertia_count -1), so an eigenvalue
/// the external solver missed is not detected (a missed partner of a multiplet leaves the traces
/// of its manifold no character, and its label unresolved). Calls may be collective (MPI): the sectors are then solved one
/// after another, in the same order on every process.
class ExternalEigensolver {
 public:
  virtual ~ExternalEigensolver() = default;
  /// h prepared at the shift `shift` (below its spectrum).
  virtual std::unique_ptr<ExternalShiftInvert> prepare(const SparseHermitian& h, double shift) const = 0;
  /// The solver and its set-up, for the reports (e.g. "SLEPc Krylov-Schur, MUMPS LU, 2 MPI ranks").
  virtual std::string name() const = 0;
  /// How its counts are made, for the reports.
  virtual std::string count_name() const { return "the external factorization"; }
};

/// Gershgorin's interval [lower, upper] containing the spectrum of a Hermitian matrix.
std::pair<double, double> gershgorin_bounds(const SparseHermitian& h);
/// max(|lower|, |upper|) of gershgorin_bounds: a bound on ||H||_2.
double gershgorin_norm(const SparseHermitian& h);

/// At least the k lowest eigenpairs of h. Throws std::invalid_argument if k is 0 or exceeds the
/// dimension. Non-convergence is a status, not an exception: the residuals reached are returned.
EigenResult lowest_eigenpairs(const SparseHermitian& h, std::size_t k, const EigenOptions& options = {});

}  // namespace cubemono
