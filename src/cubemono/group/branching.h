#pragma once
/// \file branching.h
/// Branching of the SU(2) multiplet D^(j), j = M/2 (the lowest Landau level of the monopole
/// problem), into irreps of O (M even) or 2O (M odd), exactly:
///   chi_j(q) = U_2j(w) for q = w + ... in SU(2) (Chebyshev polynomial of the second kind, since
///   w = cos(theta/2) and chi_j = sin((2j+1) theta/2) / sin(theta/2)), and
///   n_Gamma = (1/|G|) sum_C |C| chi_Gamma(C^-1) chi_j(C).
/// A multiplicity that is not a non-negative integer, a spinorial irrep at even M (or a
/// non-spinorial one at odd M), or a dimension sum other than M + 1 is an internal error
/// (std::logic_error), never rounded.
///
/// Periodicity law (stated in periodicity_law_statement(), proved by periodicity_proof("O") and
/// checked directly by check_periodicity()):
/// n_Gamma(M + 24) = n_Gamma(M) + dim Gamma for every irrep that can occur at M.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cubemono/exact/zsqrt2.h"
#include "cubemono/group/character_table.h"
#include "cubemono/group/polyhedral_verification.h"

#include "cubemono/core/verdict.h"

namespace cubemono {

/// Largest M accepted by the branching commands (memory and time grow linearly in M).
constexpr long kMaxMonopole = 100000;

struct Branching {
  long M = 0;                          // monopole number, j = M/2
  std::string group;                   // "O" or "2O"
  std::vector<long> multiplicity;      // per irrep, in the group's character-table order
};

/// U_n(w) by the three-term recurrence U_{n+1} = 2w U_n - U_{n-1}.
QSqrt2 chebyshev_u(long n, const QSqrt2& w);
/// chi_j on each class of g (twice_j = 2j = M), through U_2j of the lift's scalar part.
ClassFunction su2_character(const CubeGroup& g, long twice_j);
/// chi_j computed a second, independent way: the sum of the weights e^{i m theta},
/// m = -j..j, written as cosines T_2|m|(w) of the half angle (Chebyshev of the first kind).
ClassFunction su2_character_by_weights(const CubeGroup& g, long twice_j);

/// The weight sum of su2_character_by_weights for 2j = p, p + 2, p + 4, ... (p = 0 or 1), one
/// multiplet after the other in O(1) per class: D^(j+1) has the weights of D^(j) and the pair
/// m = +-(j+1), so S_{2j+2} = S_{2j} + 2 T_{2j+2}(w), with T_n(w) = cos(n theta/2) by its own
/// recurrence T_{n+1} = 2w T_n - T_{n-1} (first kind, independent of the U_n recurrence).
class WeightSum {
 public:
  /// Starts at 2j = parity (S_0 = 1, S_1 = 2 T_1 = 2w) on the classes of g.
  WeightSum(const CubeGroup& g, int parity);
  long twice_j() const { return twice_j_; }
  /// S_{2j} on each class.
  ClassFunction value() const;
  const std::vector<ZSqrt2>& integral_value() const { return sum_; }
  /// Moves to 2j + 2.
  void advance();

 private:
  long twice_j_;
  mpz_class scratch_;
  std::vector<ZSqrt2> two_w_, v_prev_, v_cur_, sum_;  // per class: 2w, 2 T_{2j-1}, 2 T_{2j}, S_{2j}
};

/// The decomposition of the j = M/2 multiplet D^(M/2) of SU(2) into irreps of O (M even) or 2O
/// (M odd): n_Gamma = (1/|G|) sum_C |C| chi_Gamma(C) chi_j(C), all exact in Q(sqrt2).
/// \param M the monopole number, 0 <= M <= kMaxMonopole.
/// \returns the group's name and one multiplicity per irrep in character-table order; the
///          dimensions weighted by them add up to M + 1.
/// \pre 0 <= M <= kMaxMonopole (std::invalid_argument otherwise).
/// Example: examples/branching.cpp.
Branching branching(long M);
/// branching(M) for M = 0..Mmax, sharing one Chebyshev recurrence per class: O(Mmax) work.
std::vector<Branching> branching_table(long Mmax);

/// The j-character of the multiplet for M = 0..Mmax in one pass: calls fn(M, table, chi_j) with
/// the character table of the group for M and chi_j on its classes.
void for_each_su2_character(long Mmax, const std::function<void(long, const CharacterTable&, const ClassFunction&)>& fn);

/// sum_Gamma n_Gamma chi_Gamma: the character the decomposition claims.
ClassFunction reconstructed_character(const CharacterTable& t, const Branching& b);

/// One verified row of verify-branching.
struct BranchingCheck {
  Branching row;                 // the decomposition
  Check dimension;               // sum n_Gamma dim Gamma = M + 1
  Check characters;              // sum n chi_Gamma == chi_j on every class, exactly
  Check weights;                 // chi_j by U_2j == chi_j by the weight sum (WeightSum), every M
  /// Fails if any of the row's checks fails.
  Verdict verdict() const;
};

struct BranchingVerification {
  std::vector<BranchingCheck> rows;     // M = 0..Mmax
  long periodicity_checked_up_to = -1;  // law checked for M = 0..this (-1: Mmax < 24)
  std::optional<Check> periodicity;     // the law on the checked range (absent when Mmax < 24)
  PeriodicityProof proof;               // the law for every M (polyhedral_verification.h)
  /// Holds when every row and the periodicity law (where checked) hold.
  Verdict verdict() const;
};

/// The exact half of verify-branching: every row with its checks, and the periodicity law on
/// the range the rows allow.
BranchingVerification verify_branching(long Mmax);

/// Human-readable decomposition, e.g. "G2 + H", "A1 + E + 2T2" (irreps in table order).
std::string decomposition_text(const Branching& b);
/// The decomposition with a chosen separator and rendering of irrep names (for LaTeX, say).
std::string decomposition_text(const Branching& b, const std::string& separator,
                               const std::function<std::string(const std::string&)>& name);
/// "5/2" or "3": j = M/2 as an exact string.
std::string spin_text(long M);
/// Sum of n_Gamma dim Gamma.
long dimension(const Branching& b);

/// The periodicity law as one sentence with its proof sketch.
std::string periodicity_law_statement();
/// Checks n_Gamma(M+24) = n_Gamma(M) + dim Gamma for all M in 0..Mmax on a precomputed table
/// of length >= Mmax + 25 and returns "" or the first M where it fails.
Check check_periodicity(const std::vector<Branching>& table, long Mmax);

}  // namespace cubemono
