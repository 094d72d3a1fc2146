#pragma once
/// \file dense_eigenvalues.h
/// Every eigenvalue of a dense complex Hermitian matrix, ascending, without its eigenvectors: the
/// whole spectra of the butterfly and the tori, thousands of small matrices a run.
///
/// The maths. Householder reduction to a real symmetric tridiagonal T = Q^H A Q (Eigen's
/// Tridiagonalization), then the eigenvalues of T by the rational QL algorithm with implicit
/// Wilkinson shifts (Reinsch's TQLRAT, EISPACK; the method of LAPACK's dsterf): it works on the
/// squares of the off-diagonal entries, so a sweep has no square roots, where Eigen's QR (built to
/// accumulate eigenvectors) forms a Givens rotation by hypot at every step, a third of a butterfly
/// run. Both are backward stable: each eigenvalue is within a small multiple of eps ||A|| of A's.
/// An off-diagonal square below (eps t)^2, t the largest |d_i| + |e_i| met, counts as zero.
/// Should the QL not converge in 30 sweeps for one eigenvalue (it does not happen on these
/// matrices), Eigen's solver is used instead.
#include <Eigen/Dense>

namespace cubemono {

/// The eigenvalues of the Hermitian matrix a (its lower triangle is read), ascending.
Eigen::VectorXd hermitian_eigenvalues(const Eigen::MatrixXcd& a);

}  // namespace cubemono
