#pragma once
/// \file subspace.h
/// Rigorous statements about an approximate invariant subspace of a Hermitian ball matrix H,
/// spanned by the d columns of a double-precision matrix X (from any solver: nothing about how X
/// was found is trusted).
///
/// With S = X^* X, A = X^* H X and eta >= ||S - I||_2 (eta < 1/2 required), all in ball arithmetic:
///   - Y = X S^{-1/2} is orthonormal and spans the same space; its Rayleigh quotient
///     Y^* H Y = S^{-1/2} A S^{-1/2} has its eigenvalues (the Ritz values) in [c - r, c + r],
///     c = tr(A)/d, r = ||A - c S||_F / (1 - eta) (>= ||S^{-1/2} (A - c S) S^{-1/2}||_2);
///   - its residual R_Y = H Y - Y (Y^* H Y) = (H X - X S^{-1} A) S^{-1/2} has
///     ||R_Y||_2 <= rho = ||H X - X S^{-1} A||_F / sqrt(1 - eta);
///   - Kahan's theorem (Parlett, The Symmetric Eigenvalue Problem, Thm 11.5.1): H has d eigenvalues
///     (with multiplicity) within rho of the Ritz values, so in [c - r - rho, c + r + rho];
///   - the Davis-Kahan sin(Theta) theorem: if every other eigenvalue of H lies outside
///     (c - r - delta, c + r + delta), the spectral projector P of those d eigenvalues and the
///     orthogonal projector Q = X S^{-1} X^* onto span X satisfy ||P - Q||_2 = ||sin Theta||_2 <=
///     rho / delta;
///   - so for a unitary U, tr(U P) lies within ||P - Q||_* <= 2 d rho / delta of tr(U Q) =
///     tr(S^{-1} X^* U X) (P - Q has rank at most 2d).
/// Each statement holds for the exact H inside the balls.
#include <optional>
#include <vector>

#include "cubemono/ball/hermitian.h"

namespace cubemono::ball {

class Subspace {
 public:
  /// Computes S, A, S^{-1}, H X and the bounds above. \pre x.rows() == h.size(), x.cols() >= 1.
  Subspace(const HermitianBallMatrix& h, const Eigen::MatrixXcd& x);

  int dimension() const { return d_; }
  /// Whether S was invertible with ||S - I|| < 1/2 in balls; if not, nothing below holds.
  bool usable() const { return usable_; }
  /// The Ritz values lie in ritz() = [c - r, c + r].
  const Arb& ritz() const { return ritz_; }
  /// d eigenvalues of H lie in enclosure() = [c - r - rho, c + r + rho] (Kahan).
  const Arb& enclosure() const { return enclosure_; }
  /// rho, the bound on ||R_Y||_2.
  const Mag& residual() const { return rho_; }
  /// eta, the bound on ||X^* X - I||_2.
  const Mag& gram_defect() const { return eta_; }
  /// tr(S^{-1} X^* U X) for a phase permutation U (its phases from `phases`), a ball without the
  /// Davis-Kahan term.
  Acb projected_trace(const PhasePermutation& u, PhaseTable& phases) const;

 private:
  int n_, d_;
  slong prec_;
  bool usable_ = false;
  AcbVector x_;      // X, column-major
  AcbVector s_inv_;  // S^{-1}, d x d column-major
  Arb ritz_, enclosure_;
  Mag rho_, eta_;
};

/// The Davis-Kahan bound on ||P - Q||_2 for a subspace whose other eigenvalues are at distance at
/// least `delta` (a lower bound, > 0) from its Ritz interval: rho / delta (infinite if delta <= 0).
Mag sin_theta(const Subspace& s, double delta);

}  // namespace cubemono::ball
