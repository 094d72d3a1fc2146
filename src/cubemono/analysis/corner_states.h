#pragma once
/// \file corner_states.h
/// The corner-localized states of Sec. VI: the eight corners of the cube (the sites with three
/// links instead of four) bind eight states in a gap of the Hofstadter spectrum.
///
/// Prediction, exact: a state localized at the corners transforms like the corner sites
/// themselves, so the eight states carry the representation of O (or 2O) on span{e_c}: the
/// gauge-modified rotations permute the corners with phases, and its character is
///   chi(g) = sum over the corners c fixed by g of exp(i pi chi_g(c)),
/// the trace of U_g on the corner sites (Frobenius: the representation induced from a corner's
/// stabilizer, the threefold rotations about the diagonal through it, with the character given by
/// the gauge phase at that corner). Only E, -1 and the threefold rotations fix corners; the phases
/// are read exactly from the operators and must be sixth roots of unity whose sum is an integer
/// (checked exactly, with GMP rationals), and the multiplicities are exact non-negative integers.
/// For example A1+A2+T1+T2 when the phase is 1 (M = 24), E+T1+T2 when it is a primitive cube root
/// of unity (M = 26), G1+G2+H for M = 23 and 25, 2H for M = 27. The representations induced with
/// one unit of winding about the corner's diagonal (l = 1, 2) are computed as well, to name groups
/// that are not l = 0; every group found in the Hofstadter spectra tried (N_d = 16, M = 23..40)
/// carried l = 0. Together the three are the regular representation (its spinorial half for odd M).
///
/// Identification, numerical: a manifold's corner weight is the mean over its states of the
/// probability within graph distance `radius` of a corner. A manifold is corner-localized when
/// that weight is at least `enrichment` times the share of sites in that region (what a state
/// spread evenly would have). Consecutive corner-localized manifolds form a group (the corner
/// states of one gap). The lowest group must hold eight states carrying exactly the l = 0
/// prediction; each group is also matched against l = 1, 2. Otherwise the report says so (no guess).
#include <optional>
#include <string>
#include <vector>


#include "cubemono/core/verdict.h"
#include "cubemono/spectrum/spectrum.h"

namespace cubemono {

/// The representation induced from a corner's stabilizer, with angular momentum l about the
/// outward diagonal through the corner (l = 0: states shaped like the corner sites themselves;
/// l = 1, 2: one unit of winding, e^{+-2 pi i/3} per threefold turn).
struct CornerInduced {
  int l = 0;
  std::vector<long> character;       // per class of the group of M (exact integers)
  std::vector<long> multiplicity;    // per irrep
  std::string label;                 // e.g. "A1+A2+T1+T2"
};

struct CornerPrediction {
  std::vector<int> corners;          // the eight sites of coordination 3
  std::vector<CornerInduced> induced;  // l = 0, 1, 2; induced[0] is the prediction for the lowest
};

/// \pre ops as from gauge_rotations(f). Throws std::logic_error if a corner phase is not a sixth
/// root of unity or the character does not decompose (neither can happen for a valid field).
CornerPrediction corner_prediction(const GaugeField& f, const std::vector<GaugeRotation>& ops);

/// The sites within graph distance `radius` of a corner (a site with three links), ascending.
std::vector<int> corner_region(const CubeLattice& l, int radius);
/// The radius the corner analysis uses by default: max(1, round((N_d - 1) / 5)).
int default_corner_radius(int nd);

struct CornerOptions {
  int radius = 0;            // graph distance from a corner; 0: max(1, round((N_d - 1) / 5))
  double enrichment = 2.0;   // weight over the even share that marks a manifold corner-localized
};

/// A run of consecutive corner-localized manifolds (one group of corner states in one gap).
struct CornerGroup {
  std::vector<std::size_t> manifolds;   // indices into the spectrum's manifolds
  std::size_t states = 0;
  std::vector<long> multiplicity;       // per irrep, summed (empty if a manifold is unresolved)
  std::optional<std::string> label;     // empty if a manifold is undecided
  int matches_l = -1;                   // the l whose induced representation it carries, or -1
};

struct CornerReport {
  CornerPrediction prediction;
  int radius = 0;
  double even_share = 0;                // fraction of sites within the radius
  std::vector<double> weight;           // per manifold of the spectrum
  std::vector<bool> localized;          // per manifold
  std::vector<CornerGroup> groups;      // lowest first
  Verdict verdict = Verdict::Inconclusive;  // Holds: the lowest group is eight states carrying
                                         // induced[0]; Fails: it is not; Inconclusive: a label is undecided
  std::string detail;                     // why not, if not
};

/// \pre s from lowest_manifolds with keep_vectors = true, for f's N_d and M (std::invalid_argument
/// otherwise).
CornerReport corner_states(const SpectrumResult& s, const GaugeField& f, const std::vector<GaugeRotation>& ops,
                           const CornerOptions& options = {});

/// What `cubemono corners` computes: the lowest `count` manifolds of (N_d, M) for `kind`, and, if
/// the solver converged, their corner analysis on the field and operators of (N_d, M).
struct CornerStudy {
  SpectrumResult spectrum;
  std::optional<CornerReport> report;  // empty if the solver did not converge
};
CornerStudy corner_study(long M, int nd, std::size_t count, HamiltonianKind kind, const CornerOptions& options = {});


}  // namespace cubemono
