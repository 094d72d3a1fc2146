#pragma once
/// \file character_table.h
/// CharacterTable: the irreducible characters of O or 2O, derived from the Cayley table by
/// Burnside's algorithm (common eigenvectors of the class-multiplication matrices, found
/// exactly over Q(sqrt2)), never typed in. Irreps are then named by their characters:
/// A1 trivial, A2 the other 1-dimensional one, E the non-spinorial 2-dimensional one,
/// T1 = tr R(g), T2 = T1 x A2, G1 = tr of the SU(2) matrix (2w), G2 = G1 x A2, H = G1 x T1 - G1
/// (the j = 3/2 character). Class functions are value lists in the table's class order (GAP's
/// convention); all values are exact elements of Q(sqrt2).
#include <string>
#include <vector>

#include "cubemono/exact/qsqrt2.h"
#include "cubemono/group/cube_groups.h"

#include "cubemono/core/verdict.h"

namespace cubemono {

using ClassFunction = std::vector<QSqrt2>;  // one value per class, in the table's class order

struct CharacterTable {
  std::string group;                      // "O" or "2O"
  long order = 0;                         // |G|
  std::vector<std::string> class_names;   // as CubeGroup::class_names
  std::vector<long> class_sizes;          // |C|
  std::vector<int> class_orders;          // order of the elements of each class
  std::vector<int> inverse_class;         // the class of g^-1 for g in each class
  std::vector<std::string> irrep_names;   // A1, A2, E, T1, T2 (then G1, G2, H for 2O)
  std::vector<ClassFunction> irr;         // irr[i][c] = chi_i on class c

  long dimension(std::size_t irrep) const { return irr[irrep][0].rational_part().get_num().get_si(); }
  /// Index of the named irrep; throws std::invalid_argument for an unknown name.
  std::size_t irrep_index(const std::string& name) const;
  /// Whether the irrep is spinorial (the central element -1 acts as -1); never for O.
  bool is_spinorial(std::size_t irrep) const;
};

/// The characters of g derived by Burnside's algorithm, in no particular order, each a class
/// function in g's class order. Throws std::logic_error if a class-matrix eigenvalue lies outside
/// Z[sqrt2] (the character field of the cube groups) or a common eigenspace is not 1-dimensional.
std::vector<ClassFunction> burnside_characters(const CubeGroup& g);

/// The named, ordered character table of g, derived (Burnside's algorithm on the class
/// multiplication coefficients), never typed in.
/// \param g cached_octahedral() or cached_binary_octahedral() (or group_for_monopole(M)).
/// \returns the classes in g's order with sizes, orders and inverses, and the irreps A1, A2, E, T1,
///          T2 (then G1, G2, H for 2O), each named by the characters that define it.
/// \pre g is one of the two cube groups; throws std::logic_error if a character leaves Z[sqrt2].
/// Example: examples/character_table.cpp.
CharacterTable character_table(const CubeGroup& g);
/// Built once per group.
const CharacterTable& cached_character_table(const CubeGroup& g);

/// The class function g -> f(g), evaluated on one element of each class.
template <class Fn>
ClassFunction class_function(const CubeGroup& g, Fn f) {
  ClassFunction v;
  for (const auto& cls : g.classes) v.push_back(f(cls.front()));
  return v;
}

/// <f1, f2> = (1/|G|) sum_C |C| f1(C) f2(C^-1); equals the usual Hermitian product because the
/// values of characters at g^-1 are the complex conjugates of those at g.
QSqrt2 scalar_product(const CharacterTable& t, const ClassFunction& f1, const ClassFunction& f2);
/// The pointwise product of two class functions (the character of a tensor product).
ClassFunction product(const ClassFunction& f1, const ClassFunction& f2);

/// Both orthogonality relations, #irreps = #classes, sum d^2 = |G|, d divides |G|, every value
/// in Z[sqrt2]. Returns one line per check ("ok ..." or "FAIL ...").
CheckList consistency_checks(const CharacterTable& t);
/// Whether every line of consistency_checks starts with "ok".
bool is_internally_consistent(const CharacterTable& t);

}  // namespace cubemono
