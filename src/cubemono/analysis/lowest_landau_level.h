#pragma once
/// \file lowest_landau_level.h
/// The numerical half of verify-branching: the lowest Landau level of the lattice Hamiltonian,
/// labelled in double precision, each label confirmed by the high-precision cross-check, and its
/// irrep content compared with the exact branching of D^(M/2).
///
/// The lowest Landau level at N_d is the set of the lowest M + 1 eigenvalues. It is *separated*
/// when
///   (a) the (M+1)-th eigenvalue closes a manifold (no multiplet is cut by the count), and
///   (b) the certified gap above it, gap - r_top - r_next (the raw distance of the two computed
///       neighbours less their residuals, each a bound on its eigenvalue's error by Weyl's
///       inequality for Hermitian H), exceeds the level's width (top minus bottom eigenvalue):
///       the M + 1 states form a level of their own, not a cut through a band.
/// The lattice size is the smallest N_d on the ladder 3, 4, ..., kLadderNdMax at which the level
/// is separated and every manifold in it has a double-precision label (or the N_d given).
///
/// A label is *certified* when the cross-check reproduces it with a bound below 1/2 (see
/// cross_check.h). The verdict is Holds when every label is certified and the summed
/// multiplicities equal branching(M) irrep by irrep, Fails when they are certified and differ,
/// and Inconclusive when the level is not separated or a label is not certified.
#include <complex>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cubemono/core/verdict.h"
#include "cubemono/lattice/hamiltonian.h"

namespace cubemono {

/// The last N_d the rule tries: beyond it the level is reported unseparated.
constexpr int kLadderNdMax = 40;
/// The first N_d the rule tries: the smallest cube with an interior point on every face.
constexpr int kLadderNdMin = 3;

struct LllOptions {
  std::optional<int> nd;                       // a fixed N_d; empty: the smallest on the ladder
  int bits = 128;                              // precision of the cross-check
  HamiltonianKind kind = HamiltonianKind::Continuum;
};

struct LllManifold {
  double energy = 0;                           // mean eigenvalue (double)
  std::size_t degeneracy = 0;
  std::optional<std::string> label;            // double-precision label
  double bound = 0;                            // its bound
  bool cross_checked = false;                  // whether the cross-check ran (only for a separated level)
  std::optional<std::string> hp_label;         // the cross-check's label
  double hp_bound = 0;                         // its bound
  std::vector<long> multiplicity;              // per irrep, when certified (empty otherwise)
  std::vector<double> eigenvalues, residuals;  // the double-precision pairs of the manifold
  std::vector<std::complex<double>> traces;    // per class of the character table
  double gap_below = 0, gap_above = 0;         // raw distances to the computed neighbours
  std::string hp_energy;                       // the cross-check's mean eigenvalue (30 digits)
  bool certified() const { return !multiplicity.empty(); }
};

struct LllVerification {
  long M = 0;
  int nd = 0;                                  // the N_d used (0: none on the ladder worked)
  std::vector<int> tried;                      // N_d values tried by the rule, in order
  std::vector<LllManifold> manifolds;          // the level, ascending
  double width = 0;                            // top minus bottom eigenvalue of the level
  double certified_gap = 0;                    // gap above it less both neighbours' residuals
  std::vector<long> content;                   // summed certified multiplicities (empty if any is not)
  std::vector<long> expected;                  // branching(M).multiplicity
  Verdict verdict = Verdict::Inconclusive;
  std::string note;                            // why not Holds, if not
  double residual_tolerance = 0;               // the solver's residual target (each neighbour's error)
  double sylvester_shift = 0;                  // tau of the solver's Sylvester count
  long sylvester_count = -1;                   // eigenvalues below tau
  double sylvester_backward_error = 0, sylvester_clearance = 0;
  double solve_seconds = 0;                    // wall time of the double-precision solves (every N_d tried)
  double cross_check_seconds = 0;              // wall time of the cross-check

  /// 1/2 minus the largest bound (double or high precision) of the level's labels: how far the
  /// least sure label is from the 1/2 at which it could no longer be decided. NaN if no label.
  double margin() const;
};

/// Verifies the lowest Landau level of monopole M against the branching rule.
/// \param M the monopole number (0 <= M <= kMaxMonopole; in practice the solve limits it).
/// \param options a fixed N_d or the ladder rule, the cross-check precision, the Hamiltonian.
/// \returns the level, its labels and bounds, and the verdict; never throws for a level that is
///          merely not separated (that is an Inconclusive verdict with a note).
/// \pre M >= 0 and a fixed N_d in 2..kMaxNd (std::invalid_argument otherwise).
LllVerification verify_lowest_landau_level(long M, const LllOptions& options = {});

/// Holds if every level Holds; Fails if any Fails; Inconclusive otherwise (none is an empty Holds).
Verdict combined_verdict(const std::vector<LllVerification>& levels);

/// verify_lowest_landau_level for M = 0..Mmax: the double-precision solves run concurrently, one M
/// per core, then the cross-checks one M after the other (each spread over the cores).
/// `progress(done, total)` is called after each M is complete, never concurrently.
std::vector<LllVerification> verify_lowest_landau_levels(long Mmax, const LllOptions& options = {},
                                                         const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace cubemono
