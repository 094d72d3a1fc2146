#pragma once
/// \file inertia.h
/// How many eigenvalues of a Hermitian ball matrix lie below a shift, proved by Sylvester's law of
/// inertia on a floating-point LDL^H whose error is bounded afterwards in ball arithmetic.
///
/// With P a permutation (Eigen's approximate minimum degree ordering, trusted for nothing),
/// L unit lower triangular and D real diagonal computed in double precision (Eigen's simplicial
/// LDL^T of the midpoints of P (H - tau) P^T), both taken as exact numbers from then on:
///   - L D L^H is congruent to D (L is invertible), so it has exactly neg(D) negative eigenvalues;
///   - E = P (H - tau) P^T - L D L^H is bounded entry by entry over the fill pattern of L: L D L^H
///     in double precision with the a-priori error bound of a dot product (which holds for IEEE 754
///     arithmetic rounding to nearest, the one assumption about the processor), H and tau from their
///     balls; e >= ||E||_2 is the largest absolute row sum (E is Hermitian);
///   - Weyl's inequality: the eigenvalues of H - tau lie within e of those of L D L^H, so
///     #{lambda(H) < tau - e} <= neg(D) <= #{lambda(H) < tau + e} for every H and tau in the balls.
/// A caller that knows neg(D) eigenvalues below tau - e (from enclosures) then knows that no other
/// eigenvalue lies below tau - e. The factorization is the a-posteriori form of the backward-error
/// argument: cheaper than an interval LDL^H, whose radii grow with the elimination depth until a
/// pivot ball holds 0 (measured: from M = 4 on at N_d = 8..18), and than the same residual in
/// complex balls (5-8 s per level at N_d = 18, against well under a second), and as rigorous:
/// the residual, not the factorization, is what is bounded.
#include <optional>

#include "cubemono/ball/hermitian.h"

namespace cubemono::ball {

struct InertiaCount {
  std::optional<long> below;   // neg(D); empty: the factorization broke down (a zero or non-finite pivot)
  double error = 0;            // e >= ||P (H - tau) P^T - L D L^H||_2 (rounded up)
  double smallest_pivot = 0;   // the smallest |D_k|, for reports
};

/// neg(D) and e as above for the real ball tau. \pre H finished (std::logic_error otherwise).
InertiaCount eigenvalues_below(const HermitianBallMatrix& h, const Arb& tau);

}  // namespace cubemono::ball
