#pragma once
/// \file lattice_checks.h
/// The exact checks of `cubemono lattice-check`, gathered for one lattice and monopole number.
#include <functional>
#include <vector>

#include "cubemono/core/verdict.h"
#include "cubemono/exact/rational.h"
#include "cubemono/lattice/gauge_rotation.h"

namespace cubemono {

/// Everything lattice-check verifies for (N_d, M), one check each: the lattice structure, the
/// plaquette fluxes, Hermiticity and total flux, and (for integer M) the gauge-modified rotations.
/// For non-integer M the rotations are inconclusive (not applicable) (the flux checks fail and name
/// the plaquettes).
CheckList lattice_checks(const Rational& M, int nd);

/// One N_d of `cubemono lattice-sweep`: the M whose checks do not all hold, and the wall time.
struct SweepRow {
  int nd = 0;
  std::vector<long> failing;
  double seconds = 0;
};
/// lattice_checks for every N_d in ndmin..ndmax and every M in 0..Mmax; `done` is called with each
/// row as it is finished (the sweep is long: the command prints as it goes).
/// \pre 2 <= ndmin <= ndmax, Mmax >= 0 (std::invalid_argument otherwise).
std::vector<SweepRow> lattice_sweep(int ndmin, int ndmax, long Mmax, const std::function<void(const SweepRow&)>& done = {});
/// The same sweep with any (N_d, M) -> CheckList (a surface's surface_lattice_checks).
std::vector<SweepRow> checks_sweep(int ndmin, int ndmax, long Mmax, const std::function<CheckList(int, const Rational&)>& checks,
                                   const std::function<void(const SweepRow&)>& done = {});
/// Holds when no row has a failing M (an empty sweep is inconclusive, as an empty CheckList is).
Verdict sweep_verdict(const std::vector<SweepRow>& rows);

}  // namespace cubemono
