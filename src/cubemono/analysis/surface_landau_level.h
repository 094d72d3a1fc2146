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
/// The certificate. The eigenpairs come from the double-precision solver with its Sylvester
/// count, each label from the Davis-Kahan bound of labels.h on the exact operators' traces: a
/// check resting on floating-point assumptions (the content, label_bound, level_bound fields).
///
/// The proof. The level is then proved in ball arithmetic as the cube's is (ball/level_proof.h,
/// Arb): H's exact entries as balls (surface/surface_ball_operators.h), the level's M + 1 solver
/// vectors as one basis (its enclosure by Kahan), Sylvester's count on a ball LDL^H at a shift
/// just below the next eigenvalue (exactly M + 1 eigenvalues below it), and the level's content as
/// balls of n_Gamma (Davis-Kahan on the exact class operators, the exact characters of 2T, 2O, 2I
/// as balls, conjugated for T's complex ones); the level criteria decided on balls with
/// b = 8 pi M / (F sqrt3). Nothing of the double-precision solve is trusted: it only supplies the
/// basis and the shift. The double-precision certificate above is kept beside it.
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
  std::vector<long> content;           // summed multiplicities, certified (empty if a label is undecided)
  // The proof in ball arithmetic:
  std::string shift;                   // tau, a decimal (exactly M + 1 eigenvalues below it, if proved)
  long below_shift = -1;               // Sylvester's count there (-1: not decided)
  bool separated = false;              // proved: the level is the lowest M + 1 eigenvalues, nothing else below tau
  double proved_mean_lower = 0, proved_mean_upper = 0;  // the level's mean lies inside
  double proved_width_upper = 0;       // >= its width
  double proved_gap_lower = 0;         // <= the gap above it
  double proved_radius = 0;            // the largest radius of its n_Gamma balls
  std::vector<long> proved_content;    // proved n_Gamma (empty: not proved)
  std::string criteria;                // the level criteria on balls, with the numbers
  std::vector<long> expected;          // surface_branching(surface, M)
  std::string group;                   // "T", "2T", ...
  std::vector<std::string> irrep_names;
  Verdict verdict = Verdict::Inconclusive;  // Holds: proved a Landau level with the branching's content;
                                           // Fails: proved content differs; Inconclusive otherwise
  std::string detail;                  // why not Holds
};

/// One check per M = 0..Mmax (Mmax <= 60), `progress(done, total)` after each.
std::vector<SurfaceLevelCheck> verify_surface_landau_levels(const std::string& surface, long Mmax,
                                                            const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace cubemono
