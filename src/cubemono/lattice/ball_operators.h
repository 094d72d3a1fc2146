#pragma once
/// \file ball_operators.h
/// The generator's lattice operators as balls (ball/hermitian.h), for the proofs of
/// verify-branching: H of the exact gauge field, entry by entry by hamiltonian_rule (the diagonal
/// scale * degree, the link i -> j entry -scale exp(-i pi theta_ij / D)), and a gauge-modified
/// rotation as its phase permutation. The phases are exact rational multiples of pi, so the balls
/// hold the exact operators.
#include "cubemono/ball/hermitian.h"
#include "cubemono/lattice/hamiltonian.h"

namespace cubemono {

/// H of the field as balls at the phase table's precision. \pre phases.denominator() == f.D.
ball::HermitianBallMatrix ball_hamiltonian(const GaugeField& f, HamiltonianKind kind, ball::PhaseTable& phases);

/// The rotation u of the field as a phase permutation (the same exact numerators).
ball::PhasePermutation ball_operator(const GaugeRotation& u);

}  // namespace cubemono
