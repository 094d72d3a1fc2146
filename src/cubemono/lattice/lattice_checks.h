#pragma once
/// \file lattice_checks.h
/// The exact checks of `cubemono lattice-check`, gathered for one lattice and monopole number.
#include "cubemono/core/verdict.h"
#include "cubemono/exact/rational.h"
#include "cubemono/lattice/gauge_rotation.h"

namespace cubemono {

/// Everything lattice-check verifies for (N_d, M), one check each: the lattice structure, the
/// plaquette fluxes, Hermiticity and total flux, and (for integer M) the gauge-modified rotations.
/// For non-integer M the rotations are inconclusive (not applicable) (the flux checks fail and name
/// the plaquettes).
CheckList lattice_checks(int nd, const Rational& M);

}  // namespace cubemono
