#pragma once
/// \file figure_studies.h
/// The computations behind the figures (output/figure_data.h renders them; tools/plot_figures.py
/// draws): each returns typed results, and nothing here formats. Figures whose data is a plain
/// library result (the butterflies, lowest_manifolds_for_each) call that directly.
///
///   link_variables_study     the exact link phases of a lattice, seam links and cut plaquettes
///                            marked, every plaquette's oriented phase sum reduced exactly;
///   landau_level_counts      per M, the states of the broadened lowest level (below (E_0 + E_1)/2)
///                            and between the n = 1 and n = 2 levels, E_n = (pi/3)(2n + 1) M;
///   lll_splitting_study      per M, the manifolds of the lowest level, their mean, whether their
///                            labels add up to the branching of D^(M/2), and their continuum values;
///   corner_weighted_butterfly  dense eigenpairs of the hopping matrix with each state's corner weight;
///   corner_octets            the cube's corner octets in a gap of the torus (the paper's circled states);
///   spectral_asymmetry       max |E_k + E_(N-1-k) - 2c| over a butterfly (symmetry about E = c);
///   corner_state_study       the lambda = i state of the T2 manifold of the lowest corner group;
///   gallery_study            the lowest manifold of each irrep, with its vectors.
///
/// A study whose solver did not converge, or that does not find the states it shows, throws
/// StudyNotComputed (with the reason): the figures command answers it as its --help says.
#include <array>
#include <complex>
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cubemono/analysis/butterfly.h"
#include "cubemono/analysis/continuum.h"
#include "cubemono/exact/rational.h"
#include "cubemono/lattice/gauge_field.h"
#include "cubemono/spectrum/spectrum.h"

namespace cubemono {

/// Called with a short message as the work goes (never concurrently); may be empty.
using StudyProgress = std::function<void(const std::string&)>;

/// A study that could not be computed: the solver did not converge, or the states it shows were
/// not found. Not a bug.
struct StudyNotComputed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// ---- link variables -----------------------------------------------------------------------

struct StudyLink {
  int from = 0, to = 0, axis = 0;
  Rational theta_over_pi;
  bool seam = false;  // its two sites lie in different gauge patches
};
struct StudyPlaquette {
  std::array<int, 4> sites{};
  int face = 0;
  Rational flux_over_pi;  // the oriented phase sum over pi, reduced to [0, 2)
  bool cut = false;       // a side crosses the patches' seam
};
struct LinkVariablesStudy {
  GaugeField field;
  std::vector<StudyLink> links;
  std::vector<StudyPlaquette> plaquettes;
  std::size_t seam_links = 0, cut_plaquettes = 0;
  std::size_t wrong_flux = 0;  // plaquettes whose sum is not B/(N_d - 1)^2 (0 is the exact check)
};
LinkVariablesStudy link_variables_study(long M, int nd);

// ---- Landau levels ------------------------------------------------------------------------

struct LandauLevelCount {
  long M = 0;
  std::vector<double> energies;  // the continuum spectrum (N_d - 1)^2 (D - A_U), ascending
  double e0 = 0, e1 = 0, e2 = 0;  // E_n = (pi/3)(2n + 1) M
  long lll_states = 0;            // below (E_0 + E_1)/2 (+ a rounding margin 1e-9 ||H||, for M = 0)
  long between_n1_n2 = 0;         // farther than (E_2 - E_1)/4 from both E_1 and E_2, between them
  std::vector<char> in_lll, in_gap;  // per energy: counted in lll_states, counted in between_n1_n2
};
/// M = 0..Mmax at N_d (whole spectra, dense sectors).
std::vector<LandauLevelCount> landau_level_counts(int nd, long mmax);
/// The smallest M from which between_n1_n2 is 8 for every M up to the last (the corner octet), or -1.
long eight_in_gap_from(const std::vector<LandauLevelCount>& counts);

// ---- lowest Landau level ------------------------------------------------------------------

struct ContinuumValue {
  std::optional<std::string> label;
  double value = 0, error = 0;  // the extrapolated energy and its error estimate (not a bound)
};
struct LllSplittingRow {
  long M = 0;
  double B = 0;                    // pi M / 3
  std::vector<Manifold> level;     // the lowest manifolds, up to M + 1 states
  double mean = 0;                 // their mean energy, weighted by degeneracy
  bool matches_branching = false;  // their labels add up to the branching of D^(M/2)
  std::vector<ContinuumValue> continuum;  // the manifolds' continuum values, where a fit succeeded
};
/// One row per M = 0..Mmax at N_d; the continuum values from `ladder` (empty: the default).
std::vector<LllSplittingRow> lll_splitting_study(int nd, long mmax, const std::vector<int>& ladder, const StudyProgress& progress = {});

// ---- corner states ------------------------------------------------------------------------

struct CornerWeightedColumn {
  long M = 0;
  double flux = 0;  // M / (6 (N_d - 1)^2)
  std::vector<double> energies, corner_weight;  // ascending energies of -A_U; the weight within the corner region
};
/// M = Mmin..Mmax, dense, concurrently; the corner region of default_corner_radius(N_d).
std::vector<CornerWeightedColumn> corner_weighted_butterfly(int nd, long mmin, long mmax, const StudyProgress& progress = {});
/// The fraction of sites in the default corner region (what an even spread puts there).
double even_corner_share(int nd);

struct InGapCornerState {
  long M = 0;
  double flux = 0, energy = 0, corner_weight = 0, torus_distance = 0;
};
/// The corner octets of `cube` (the paper's circled states): per M, runs of eight consecutive states
/// within `cluster` of each other (the corner representation A1+A2+T1+T2 or its twist, nearly
/// degenerate), of mean corner weight >= threshold, with no level of `torus` at the same M within
/// `cluster` of the run (a gap of the torus, which has no corners). Each octet's eight states, by M.
std::vector<InGapCornerState> corner_octets(const std::vector<CornerWeightedColumn>& cube, const std::vector<ButterflyColumn>& torus,
                                            double threshold, double cluster);

/// max over columns and k of |E_k + E_(N-1-k) - 2 centre|: 0 for a spectrum symmetric about centre.
double spectral_asymmetry(const std::vector<ButterflyColumn>& columns, double centre);

struct CornerStateStudy {
  int nd = 0;
  long M = 0;
  double energy = 0;            // of the T2 manifold
  std::complex<double> lambda;  // the C4 eigenvalue of the state shown (nearest i)
  double corner_weight = 0, even_share = 0;
  std::optional<std::string> group_label;  // of the lowest corner group
  std::vector<double> density;  // |psi|^2 per site
  GaugeField field;
};
/// The 24 lowest manifolds of -A_U at (N_d, M), their lowest corner group, its T2 manifold in the
/// C4 eigenbasis. Throws StudyNotComputed without convergence, corner group or T2 manifold.
CornerStateStudy corner_state_study(long M, int nd);

// ---- gallery ------------------------------------------------------------------------------

struct GalleryStudy {
  SpectrumResult spectrum;          // the lowest manifold of each irrep only, first of each, with vectors
  std::vector<std::string> irreps;  // their labels, in energy order
  GaugeField field;
};
GalleryStudy gallery_study(long M, int nd, std::size_t manifolds);

}  // namespace cubemono
