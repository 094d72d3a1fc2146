#pragma once
/// \file lowest_landau_level.h
/// The numerical half of verify-branching: a proof, in ball arithmetic, that the lowest M + 1
/// states of a lattice that resolves the magnetic length form a separated Landau level, with the
/// irrep content of each of its manifolds proved, compared with the exact branching of D^(M/2).
///
/// The lattice: N_d = rule_nd(M) (core/lll_rule.h: l_B/h >= 3 and N_d >= 8), or the N_d given.
/// The steps:
///   1. the double-precision sector solver finds the lowest states and their manifolds (it is
///      trusted for nothing: it only supplies approximate bases and a shift);
///   2. ball/level_proof.h proves, from H's exact entries as balls, an enclosure of each manifold's
///      eigenvalues (Kahan), that exactly M + 1 eigenvalues lie below the shift tau (Sylvester on a
///      ball LDL^H), and each manifold's n_Gamma as balls (Davis-Kahan on the exact class operators);
///   3. the level counts as the lowest Landau level only if, proved in ball arithmetic, its mean
///      is within 5 % of B, its width below 5 % of B and the gap above it at least B (B_ref = pi/3
///      for M = 0);
///   4. the MPFR cross-check relabels every manifold independently in high precision (a second
///      opinion by another method; the proof does not rest on it).
/// Verdict: Holds when steps 2 and 3 hold, the proved content equals branching(M) irrep by irrep
/// and the cross-check agrees; Fails when the proved content differs from the branching (a proved
/// counterexample); Inconclusive otherwise, with the first reason in `note`.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cubemono/ball/level_proof.h"
#include "cubemono/core/verdict.h"
#include "cubemono/lattice/hamiltonian.h"

namespace cubemono {

struct LllOptions {
  std::optional<int> nd;  // a fixed N_d (3..kMaxNd); empty: rule_nd(M)
  int bits = 128;         // precision of the MPFR cross-check (0: no cross-check)
};

/// A closed interval with endpoints rounded outward to doubles, from a ball.
struct ProvedInterval {
  double lower = 0, upper = 0;
};

struct LllManifold {
  std::size_t degeneracy = 0;
  double energy = 0;                   // the solver's mean eigenvalue (double)
  std::optional<std::string> label;    // the solver's double-precision label
  // The proof (ball arithmetic):
  ProvedInterval enclosure;            // holds exactly `degeneracy` eigenvalues
  double label_radius = 0;             // the largest radius of its n_Gamma balls (an upper bound)
  std::vector<long> multiplicity;      // proved n_Gamma per irrep (empty: not proved)
  std::optional<std::string> proved_label;
  // The MPFR cross-check:
  bool cross_checked = false;
  std::optional<std::string> cross_check_label;
  double cross_check_bound = 0;
  std::string cross_check_energy;               // its mean eigenvalue, 30 digits
  bool proved() const { return !multiplicity.empty(); }
};

struct LllVerification {
  long M = 0;
  int nd = 0;                          // the lattice used
  bool rule = true;                    // whether nd is rule_nd(M) (false: fixed by the caller)
  double length_ratio = 0;             // l_B / h (infinite for M = 0)
  double flux_per_plaquette = 0;       // B / (N_d - 1)^2 in radians
  std::vector<LllManifold> manifolds;  // the level, ascending
  // The proof:
  std::string shift;                   // tau as a decimal (the proof holds at exactly this number)
  long below_shift = -1;               // proved count below tau (-1: undecided)
  bool separated = false;              // exactly M + 1 eigenvalues below tau, all in the enclosures
  ProvedInterval mean;                 // of the level's eigenvalues
  double width_upper = 0;              // >= max - min eigenvalue of the level
  double gap_lower = 0;                // <= the next eigenvalue minus the level's largest
  bool landau = false;                 // the rule's mean, width and gap criteria hold (proved)
  std::string criteria;                // the numbers of the criteria, for reports
  std::vector<long> content;           // summed proved multiplicities (empty if any is not proved)
  std::vector<long> expected;          // branching(M).multiplicity
  Verdict verdict = Verdict::Inconclusive;
  std::string detail;                    // why not Holds, if not
  double solve_seconds = 0, proof_seconds = 0, cross_check_seconds = 0;

  /// 1/2 minus the largest proved label radius: how far the least sure label is from the 1/2 at
  /// which its integer could no longer be decided. NaN if no manifold is proved.
  double margin() const;
  /// The level's mean over B_ref (-> 1 in the continuum for M > 0), from the proved interval.
  double mean_over_b() const;
  /// The proved gap over 2B_ref (-> 1 in the continuum, the cyclotron gap).
  double gap_over_2b() const;
};

/// The character table of M's group (O or 2O) as the ball-arithmetic proof takes it, without the
/// class operators (the caller adds one per class, from its own lattice).
ball::ClassData class_table_data(long M);

/// Proves the lowest Landau level of monopole M and compares it with the branching rule.
/// \pre 0 <= M <= kMaxMonopole and a fixed N_d in 3..kMaxNd (std::invalid_argument otherwise).
/// Never throws for a level that merely fails the proof: that is an Inconclusive verdict with a note.
LllVerification verify_lowest_landau_level(long M, const LllOptions& options = {});

/// Holds if every level Holds; Fails if any Fails; Inconclusive otherwise, and for no levels at all
/// (as an empty CheckList: nothing checked is not a proof).
Verdict combined_verdict(const std::vector<LllVerification>& levels);

/// The largest M whose level the commands prove (verify-branching --numerical-Mmax,
/// make-certificates --lll-Mmax): beyond it the rule's N_d makes one proof take minutes.
constexpr long kMaxLllProofM = 200;

/// verify_lowest_landau_level for M = 0..Mmax, the M values concurrently (one per core, the
/// largest first). `progress(done, total)` is called after each M, never concurrently.
std::vector<LllVerification> verify_lowest_landau_levels(long Mmax, const LllOptions& options = {},
                                                         const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace cubemono
