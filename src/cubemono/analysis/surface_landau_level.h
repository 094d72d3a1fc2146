#pragma once
/// \file surface_landau_level.h
/// verify-branching's lattice half on the Platonic surfaces: for each M, on the mesh of the
/// resolution rule, the lowest M + 1 states form a separated Landau level whose irrep content is
/// D^(M/2) restricted to T/2T, O/2O or I/2I.
///
/// The rule is the cube's (core/lll_rule.h) with the surface's field strength b = 2 pi M / area
/// (unit edge): the smallest N_d >= kMinRuleNd with l_B / h = (N_d - 1) / sqrt(b) >= 3. The level
/// criteria are the cube's too: mean within 5 % of b, width below 5 % of b, gap above at least b
/// (b_ref = 2 pi / area, the value of M = 1, for M = 0).
///
/// The content is decided on the level's whole subspace (its traces are the sum of its manifolds'),
/// whose Davis-Kahan gap is the gap above the level: manifolds inside it may be too close to label
/// one by one (vertex states split by tunnelling, 1e-6 apart on the icosahedron at M = 30) while
/// the level's content is still decided with a bound of order 1e-10.
///
/// What this is and is not. The eigenpairs come from the double-precision solver with its
/// Sylvester count (numeric/eigensolver.h: the count is exact when the LDL^T backward-error bound
/// is below the clearance, which the solver reports), and each label from the Davis-Kahan bound of
/// labels.h on the exact operators' traces. The bounds use computed residuals in double precision,
/// so this is a *certified* check resting on floating-point assumptions, not the cube's proof in
/// ball arithmetic (lowest_landau_level.h), which the surfaces do not have yet.
#include <functional>
#include <string>
#include <vector>

#include "cubemono/core/verdict.h"

namespace cubemono {

/// The rule's N_d for M on the surface.
int surface_rule_nd(const std::string& surface, long M);

struct SurfaceLevelCheck {
  long M = 0;
  int nd = 0;
  double field_strength = 0;           // b
  double length_ratio = 0;             // l_B / h (infinite for M = 0)
  std::size_t manifolds = 0;           // how many manifolds the level holds
  std::vector<std::string> labels;     // theirs, ascending
  double mean = 0, width = 0, gap_above = 0;
  double label_bound = 0;              // the largest of the level's manifolds' label bounds
  double level_bound = 0;              // the bound on the whole level's multiplicities (what content rests on)
  long sylvester_count = -1;           // the solver's inertia count
  std::vector<long> content;           // summed multiplicities (empty if a label is undecided)
  std::vector<long> expected;          // surface_branching(surface, M)
  std::string group;                   // "T", "2T", ...
  std::vector<std::string> irrep_names;
  Verdict verdict = Verdict::Inconclusive;
  std::string detail;                  // why not Holds
};

/// One check per M = 0..Mmax (Mmax <= 60), `progress(done, total)` after each.
std::vector<SurfaceLevelCheck> verify_surface_landau_levels(const std::string& surface, long Mmax,
                                                            const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace cubemono
