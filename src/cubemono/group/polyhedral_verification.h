#pragma once
/// \file polyhedral_verification.h
/// verify-branching for the tetrahedral and icosahedral families: the decomposition of the SU(2)
/// multiplet D^(M/2) into irreps of T or I (M even) and 2T or 2I (M odd), every row checked
/// exactly as for O (branching.h), and the periodicity law proved for every M, not only checked.
///
/// Periodicity law. Let P = |G| for the rotation group G (12 for T, 24 for O, 60 for I). For every
/// M >= 0 and every irrep Gamma allowed at M (non-spinorial for even M, spinorial for odd M),
///   n_Gamma(M + P) = n_Gamma(M) + dim Gamma,   i.e. a period of P/2 in j (6, 12, 30).
/// Proof (each step is an exact check of periodicity_proof()):
///   1. chi_{M/2}(C) = U_M(w_C), w_C the scalar part of a lift of C, and U obeys the second-order
///      recurrence U_{n+1} = 2w U_n - U_{n-1}; so U_P(w) = U_0(w) and U_{P+1}(w) = U_1(w) give
///      U_{n+P}(w) = U_n(w) for all n. This is checked on every class other than E (w = 1) and
///      Ebar (w = -1), where instead U_n(1) = n + 1 and U_n(-1) = (-1)^n (n + 1).
///   2. Hence chi_{(M+P)/2} - chi_{M/2} = P delta_E + (-1)^M P delta_Ebar, and this class function
///      equals sum_Gamma (dim Gamma) chi_Gamma over the irreps allowed at M's parity (checked on
///      every class for both parities: the regular representation of G, or the spinorial half
///      of that of the binary group).
///   3. By orthonormality of the irreducible characters the multiplicity of Gamma in that sum is
///      dim Gamma for an allowed Gamma and 0 otherwise, which is the law.
/// Steps 1 and 2 are finitely many exact identities in the character field; step 3 is the first
/// orthogonality relation, itself checked by polyhedral_consistency_checks().
#include <optional>
#include <string>
#include <vector>

#include "cubemono/core/verdict.h"
#include "cubemono/group/polyhedral_characters.h"

namespace cubemono {

/// The proof of the periodicity law for one family ("T", "O" or "I").
struct PeriodicityProof {
  std::string family;
  long period = 0;   // P = |G| in M
  Check lemma;       // step 1: U_P = U_0 and U_{P+1} = U_1 on every class but E and Ebar, w = +-1 there
  Check increment;   // step 2: sum of dim chi over the allowed irreps = P delta_E + (-1)^M P delta_Ebar
  Check orthonormal; // step 3's premise: the characters are orthonormal
  Verdict verdict() const;
};

/// The proof for "T", "O" or "I" (std::invalid_argument otherwise), from the derived tables of 2T,
/// 2O or 2I (the same three steps for O, over Q(sqrt2)).
PeriodicityProof periodicity_proof(const std::string& family);
/// The law and its proof as one paragraph, with the family's P and allowed irreps.
std::string periodicity_statement(const std::string& family);
/// P for "T", "O" or "I": 12, 24, 60 (std::invalid_argument otherwise).
long periodicity_period(const std::string& family);

/// One verified row: the decomposition and its checks.
struct PolyhedralBranchingCheck {
  PolyhedralBranching row;
  long dimension_sum = 0;  // sum n_Gamma dim Gamma
  Check dimension;   // sum n_Gamma dim Gamma = M + 1
  Check characters;  // sum n_Gamma chi_Gamma = chi_j on every class, exactly
  Check weights;     // chi_j by U_M(w) = chi_j by the weight sum sum_m e^{i m theta}, exactly
  Verdict verdict() const;
};

struct PolyhedralVerification {
  std::string family;                         // "T" or "I"
  std::vector<PolyhedralBranchingCheck> rows; // M = 0..Mmax
  PeriodicityProof proof;                     // the law, for every M
  long periodicity_checked_up_to = -1;        // and directly on M = 0..this (-1: Mmax < P)
  std::optional<Check> periodicity;           // the direct check, absent when Mmax < P
  Verdict verdict() const;
};

/// Every row for M = 0..Mmax (0 <= Mmax <= kMaxMonopole, std::invalid_argument otherwise) in one
/// pass of both recurrences, the proof of the law, and the law directly on the rows.
/// \param family "T" or "I" (std::invalid_argument otherwise).
PolyhedralVerification verify_polyhedral_branching(const std::string& family, long Mmax);

}  // namespace cubemono
