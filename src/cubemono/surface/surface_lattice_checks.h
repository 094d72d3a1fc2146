#pragma once
/// \file surface_lattice_checks.h
/// What `lattice-check --surface S` verifies, exactly, for one (N_d, M) on a triangle-faced solid:
/// the mesh (mesh_checks: counts, Euler, valences, orientation, the group as site permutations),
/// the field (surface_flux_checks: every small triangle's phase, the tree at zero, the total flux;
/// a non-integer M fails at the root plaquette, the derived Dirac condition) and, for integer M,
/// the gauge-modified rotations of 2G (surface_rotation_checks: commutation link by link, group
/// law, U(-1) = (-1)^M, the vertex rule).
#include <string>

#include "cubemono/core/verdict.h"
#include "cubemono/exact/rational.h"

namespace cubemono {

/// \throws std::invalid_argument for a surface that is not triangle-faced or N_d outside 2..kMaxSurfaceNd.
CheckList surface_lattice_checks(const std::string& surface, const Rational& M, int nd);

}  // namespace cubemono
