#pragma once
/// \file restriction.h
/// The restriction chains O ⊃ T and I ⊃ T, at the level of the binary covers 2O ⊃ 2T and
/// 2I ⊃ 2T: the 24 Hurwitz units (2T) lie in both 2O and 2I, so every irreducible character of the
/// larger group restricts to a character of 2T, and
///   m_{Gamma, gamma} = (1/24) sum_{C of 2T} |C| chi_Gamma(C) conj(chi_gamma(C))
/// says how often the 2T irrep gamma occurs in Gamma. Each class of 2T is located in the larger
/// group by its representative's exact components, not by name.
#include <string>
#include <vector>

namespace cubemono {

struct Restriction {
  std::string family;                        // "O" or "I": from 2O or 2I to 2T
  std::vector<std::string> irrep_names;      // of 2O or 2I, in table order
  std::vector<std::string> sub_irrep_names;  // of 2T, in table order
  std::vector<std::vector<long>> multiplicity;  // [irrep of the larger group][irrep of 2T]
};

/// The decomposition of every irrep of 2O ("O") or 2I ("I") restricted to 2T.
/// \throws std::invalid_argument for another family; std::logic_error if a multiplicity is not a
///         non-negative integer or a Hurwitz unit is missing from the larger group (never).
Restriction restriction_to_binary_tetrahedral(const std::string& family);

/// n^T(M) through the chain: sum_Gamma n_Gamma(M) m_{Gamma, gamma}, with n_Gamma the branching of
/// D^(M/2) into 2O (branching.h) or 2I (polyhedral_characters.h); one entry per irrep of 2T.
std::vector<long> tetrahedral_branching_through(const std::string& family, long M);

}  // namespace cubemono
