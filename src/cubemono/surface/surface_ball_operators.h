#pragma once
/// \file surface_ball_operators.h
/// A triangle mesh's operators as balls (ball/hermitian.h), for the proofs of verify-branching
/// --surface: the symmetric cotangent Laplacian of surface_hamiltonian.h, H_ii = 4 n^2 and
/// H_ij = -4 n^2 exp(-i pi theta_ij / D) / sqrt(k_i k_j) (the square root enclosed by Arb), and a
/// gauge-modified rotation as its phase permutation. The phases are exact rational multiples of
/// pi and the weights exact square roots of integers, so the balls hold the exact operators.
#include "cubemono/ball/hermitian.h"
#include "cubemono/surface/surface_gauge_field.h"
#include "cubemono/surface/surface_rotation.h"

namespace cubemono {

/// H of the field as balls at the phase table's precision. \pre phases.denominator() == f.D.
ball::HermitianBallMatrix surface_ball_hamiltonian(const SurfaceGaugeField& f, ball::PhaseTable& phases);

/// The rotation u as a phase permutation (the same exact numerators).
ball::PhasePermutation surface_ball_operator(const SurfaceRotation& u);

}  // namespace cubemono
