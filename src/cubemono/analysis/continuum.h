#pragma once
/// \file continuum.h
/// The continuum limit of the lattice spectrum: the lowest manifolds of monopole M at a ladder of
/// lattice sizes N_d, matched across N_d, each energy extrapolated to h = 1/(N_d - 1) -> 0 with an
/// error bar (numeric/extrapolation.h), and the same for the splittings inside the lowest Landau
/// level and for its mean energy minus B = pi M / 3 (on a Platonic surface, options.surface: its
/// triangle mesh, surface_spectrum.h, and b = 2 pi M / area).
///
/// Matching. A level is a manifold of the finest N_d, named by its label and which occurrence of
/// that label it is in ascending energy ("the second T1"); at every other N_d the manifold with the
/// same label and occurrence is the same level. More manifolds than asked for are solved, so that a
/// level that moves past another between N_d is still found. A level missing at some N_d (merged,
/// unlabelled, or beyond the manifolds solved) is fitted on the N_d where it is found.
///
/// Lowest Landau level: at each N_d, the lowest manifolds whose degeneracies add up to exactly
/// M + 1. A splitting is the energy difference of two consecutive LLL manifolds of the finest N_d,
/// followed through the ladder. Verdict:
///   "split"      some splitting's continuum value exceeds kSplitSigma error bars, on a fit with at
///                least kMinSplitDegrees degrees of freedom (else "undecided");
///   "degenerate" the LLL is one irrep (degenerate by symmetry), or every splitting's continuum
///                value is within kDegenerateSigma error bars of 0 and each error bar is below
///                kResolvedFraction of that splitting at the finest N_d (the data shows it shrinking);
///   "undecided"  otherwise (a fit that failed, or error bars too wide to tell).
/// Everything rests on the extrapolation's error estimate, which is not a rigorous bound.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cubemono/analysis/shards.h"
#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/spectrum/spectrum.h"
#include "cubemono/numeric/extrapolation.h"

namespace cubemono {

constexpr double kSplitSigma = 3.0;
/// A split needs a fit with at least this many degrees of freedom (points minus unknowns); a
/// shorter ladder that shows one is "undecided".
constexpr int kMinSplitDegrees = 4;
constexpr double kDegenerateSigma = 2.0;
constexpr double kResolvedFraction = 0.2;

/// The default ladder: N_d - 1 = 16, 20, 24, 32, 40, 48, 64, 80 (eight points, h from 1/16 to
/// 1/80; the finest solve takes about a second).
std::vector<int> default_continuum_ladder();

struct ContinuumOptions {
  std::vector<int> ladder = default_continuum_ladder();  // N_d values, ascending
  std::size_t manifolds = 0;   // levels wanted; 0: the LLL's manifolds plus four
  HamiltonianKind kind = HamiltonianKind::Continuum;
  std::string surface = "cube";  // or "tetrahedron", "octahedron", "icosahedron" (the continuum H only, N_d <= 256)
};

struct ContinuumLevel {
  std::optional<std::string> label;    // at the finest N_d (empty: unresolved there)
  std::size_t occurrence = 1;          // 1 for the lowest manifold with this label, 2 for the next...
  std::size_t degeneracy = 0;
  std::vector<std::optional<double>> energies;  // per N_d of the ladder (empty where not found)
  std::vector<double> energy_bounds;   // per N_d: the manifold's largest residual, which bounds the
                                       // energy's distance to an exact eigenvalue (Weyl; 0 where not found)
  Extrapolation fit;
  long landau_n = -1;                  // nearest continuum Landau level n (M > 0), -1 for M = 0
  double landau_offset = 0;            // continuum - (2n+1) B
};

struct LllSplitting {
  std::string lower, upper;            // the two manifolds' names ("T2", "E", "2nd T1")
  std::vector<std::optional<double>> values;   // upper - lower per N_d
  std::vector<double> bounds;                  // per N_d: the two residual bounds added
  Extrapolation fit;
};

/// What the continuum limit says of the lowest Landau level (the rules at the top of this file). Not a
/// Verdict: a conclusion, named so in the reports ("conclusion: degenerate"), beside the verdicts.
enum class ContinuumConclusion { Split, Degenerate, Undecided };
/// "split", "degenerate", "undecided": as the reports and the JSON spell it.
const char* continuum_conclusion_name(ContinuumConclusion v);

struct ContinuumLll {
  std::size_t manifolds = 0;           // at the finest N_d
  std::vector<LllSplitting> splittings;
  std::vector<std::optional<double>> mean_minus_B;   // per N_d
  std::vector<double> mean_bounds;                   // per N_d: the largest residual of its manifolds
  Extrapolation mean_fit;
  ContinuumConclusion conclusion = ContinuumConclusion::Undecided;
  std::string detail;                  // why that conclusion
};

struct ContinuumStudy {
  long M = 0;
  std::string surface = "cube";
  std::string group;                   // the labels' group ("O", "2O", "T", ...)
  double field_strength = 0;           // B = pi M / 3 on the cube, b = 2 pi M / area on a unit-edge solid
  HamiltonianKind kind = HamiltonianKind::Continuum;
  std::vector<int> ladder;
  std::vector<double> h;               // 1/(N_d - 1)
  std::vector<ContinuumLevel> levels;
  ContinuumLll lll;
  double seconds = 0;                  // wall time of the solves
};

/// Whether a study decided everything it was asked: every level extrapolated and the lowest
/// Landau level's conclusion reached (split or degenerate). `continuum` exits 1 otherwise.
bool is_decided(const ContinuumStudy& s);

/// A ladder written "17,21,25": strictly ascending N_d in 3..kMaxNd, at least
/// kMinExtrapolationPoints of them, each a plain decimal integer.
/// \throws std::invalid_argument naming the bad item or the rule broken.
std::vector<int> parse_nd_ladder(const std::string& list);

/// The continuum study of monopole M.
/// \param M the monopole number (0 <= M <= 1000).
/// \param options the ladder, how many levels, the Hamiltonian.
/// \param progress called after each N_d with (done, total).
/// \returns levels and LLL, each with its extrapolation; a solver that does not converge at some
///          N_d ends the study there: no levels, the LLL undecided, its detail naming that N_d.
/// \pre M in range; the ladder strictly ascending, each N_d in 3..kMaxNd, and the largest fitting
///      in memory (std::invalid_argument otherwise).
ContinuumStudy continuum_limit(long M, const ContinuumOptions& options = {},
                               const std::function<void(std::size_t, std::size_t)>& progress = {});
/// The studies of each M in turn (what `continuum --Mmax` runs); progress(M, done, total).
std::vector<ContinuumStudy> continuum_limits(const std::vector<long>& Ms, const ContinuumOptions& options = {},
                                             const std::function<void(long, std::size_t, std::size_t)>& progress = {});
/// Whether every study is decided (is_decided).
bool all_decided(const std::vector<ContinuumStudy>& studies);

/// The study split at its solves, for a study sharded over tasks (analysis/shards.h):
/// continuum_limit is check_continuum_request, then continuum_point at each N_d of the ladder,
/// then continuum_study of those points; a shard computes points, the merge step the study.
struct ContinuumPoint {
  long M = 0;
  int nd = 0;
  SpectrumResult spectrum;     // the lowest manifolds at N_d (no vectors)
  double field_strength = 0;   // a surface's b = 2 pi M / area (0 on the cube, whose B is pi M / 3)
  double seconds = 0;          // wall time of the solve
};
/// continuum_limit's checks alone (std::invalid_argument).
void check_continuum_request(long M, const ContinuumOptions& options);
/// The solve of the study of M at one N_d (after check_continuum_request).
ContinuumPoint continuum_point(long M, int nd, const ContinuumOptions& options);
/// The study of M from its points, in the order of options.ladder: ended (undecided) at the
/// first point whose solver did not converge, as continuum_limit is. study.seconds adds the
/// points' times. 	hrows std::invalid_argument if the points are not those of the ladder.
ContinuumStudy continuum_study(long M, const ContinuumOptions& options, const std::vector<ContinuumPoint>& points);
/// Task `shard`'s (M, N_d) points of the studies of Ms (each M checked first): the points dealt
/// out by their cost, about N_d^2.6 (a solve grows like sites^1.3, sites ~ 6 N_d^2), by
/// balanced_shard_items; in the order of Ms, then of the ladder.
std::vector<std::pair<long, int>> continuum_shard_points(const std::vector<long>& Ms, const ContinuumOptions& options, Shard shard);

/// The index of the finest N_d where a per-N_d series has a value (empty: nowhere).
std::optional<std::size_t> finest_index(const std::vector<std::optional<double>>& values);
/// The last value of a per-N_d series that exists (the finest N_d where the quantity was found).
std::optional<double> finest_value(const std::vector<std::optional<double>>& values);

/// The name of a level for people: its label, prefixed by its occurrence when above 1 ("2nd T1").
std::string level_name(const std::optional<std::string>& label, std::size_t occurrence);

}  // namespace cubemono
