#pragma once
/// \file polyhedral_characters.h
/// The irreducible characters of T, 2T, I and 2I (polyhedral_groups.h), derived by Burnside's
/// algorithm exactly as for the cube groups (character_table.h), over the character field, a
/// quadratic field inside Q(zeta_N): Q(sqrt -3) = Q(zeta_3) for T and 2T, Q(sqrt5) in Q(zeta_5)
/// for I and 2I. Never typed in.
///
/// The eigenvalues of the class matrices are algebraic integers of the character field, so of the
/// form (a + b sqrt D)/2 with integers a, b. They are proposed from the floating-point roots of
/// the square-free part of the characteristic polynomial (a root and its Galois conjugate, the
/// other root or the complex conjugate, give a and b) and then decided exactly: a proposal is kept
/// only if it is a root in the field, and the common eigenspaces it gives must account for every
/// dimension (std::logic_error otherwise). Floating point only proposes; nothing it says is kept
/// unchecked.
#include <functional>
#include <string>
#include <vector>

#include "cubemono/core/verdict.h"
#include "cubemono/exact/cyclotomic.h"
#include "cubemono/group/polyhedral_groups.h"

namespace cubemono {

/// One value per class of the group, in its class order.
template <int N>
using PolyhedralClassFunction = std::vector<Cyclotomic<N>>;

/// The characters of T or 2T over Q(zeta_3), in no particular order.
std::vector<PolyhedralClassFunction<3>> tetrahedral_characters(const PolyhedralGroup& g);
/// The characters of I or 2I over Q(zeta_5), in no particular order.
std::vector<PolyhedralClassFunction<5>> icosahedral_characters(const PolyhedralGroup& g);

/// A named, ordered character table of T, 2T, I or 2I. Irreps are named by the characters that
/// define them (README, "Conventions"):
///   T:  A (trivial), 1E (the one-dimensional character with value zeta_3 on 4C3), 2E (its complex
///       conjugate, zeta_3^2 there), T (tr R);
///   2T: those four (non-spinorial), then E1/2 (2w, the j = 1/2 character), 1F3/2 = E1/2 x 1E,
///       2F3/2 = E1/2 x 2E;
///   I:  A, T1 (tr R), T2 (T1 under sqrt5 -> -sqrt5), G (the four-dimensional), H (the five-dimensional);
///   2I: those five, then E1/2 (2w), E7/2 (E1/2 under sqrt5 -> -sqrt5), G3/2 (the spinorial
///       four-dimensional), I5/2 (the spinorial six-dimensional).
/// Each name must match exactly one derived character and all must be named (std::logic_error).
template <int N>
struct PolyhedralCharacterTable {
  std::string group;
  std::vector<std::string> class_names;
  std::vector<long> class_sizes;
  std::vector<int> class_orders;                // order of the elements of each class
  std::vector<std::string> irrep_names;
  std::vector<PolyhedralClassFunction<N>> irr;  // irr[i][c]
};
PolyhedralCharacterTable<3> tetrahedral_character_table(const PolyhedralGroup& g);
PolyhedralCharacterTable<5> icosahedral_character_table(const PolyhedralGroup& g);
/// The tables of 2T and 2I (their first irreps are those of T and I), derived once.
const PolyhedralCharacterTable<3>& cached_binary_tetrahedral_table();
const PolyhedralCharacterTable<5>& cached_binary_icosahedral_table();

/// Both orthogonality relations, #irreps = #classes, sum d^2 = |G|, every value an algebraic
/// integer (integral coordinates in Z[zeta_N]): one check each, exactly.
CheckList polyhedral_consistency_checks(const PolyhedralCharacterTable<3>& t);
CheckList polyhedral_consistency_checks(const PolyhedralCharacterTable<5>& t);

/// The multiplicities of the irreps of `binary`'s table (2T or 2I) in D^(M/2) restricted to the
/// group: n = (1/|G|) sum_C |C| chi_j(C) conj(chi(C)), with chi_j on a class of half-angle cosine
/// w the Chebyshev polynomial of the second kind U_M(w) = sum_{m=-j..j} e^{i m theta} (U_0 = 1,
/// U_1 = 2w, U_{n+1} = 2w U_n - U_{n-1}), computed exactly in the field. For even M only
/// non-spinorial irreps occur: those of T or I.
/// \returns one multiplicity per irrep of the table, in its order.
/// \throws std::logic_error if a multiplicity is not a non-negative integer (never, for a valid table).
std::vector<long> polyhedral_branching(const PolyhedralGroup& binary, const PolyhedralCharacterTable<3>& table, long M);
std::vector<long> polyhedral_branching(const PolyhedralGroup& binary, const PolyhedralCharacterTable<5>& table, long M);

/// What `cubemono branching --group T|I` prints: D^(M/2) into T (M even) or 2T (M odd), or I / 2I.
struct PolyhedralBranching {
  long M = 0;
  std::string group;                      // "T", "2T", "I" or "2I"
  std::vector<std::string> irrep_names;   // of the binary group's table
  std::vector<long> multiplicity;         // per irrep
};
/// \param family "T" or "I" (std::invalid_argument otherwise); M >= 0.
PolyhedralBranching polyhedral_branching_row(const std::string& family, long M);
/// "T2 + 2 G": names in table order, a multiplicity above one before the name with a space (O's
/// rows write "3T1", but T's names 1E, 2E, 1F3/2 begin with a digit).
std::string decomposition_text(const PolyhedralBranching& b);
/// The same with a chosen separator and rendering of the names (LaTeX, say): "2" + sep + name.
std::string decomposition_text(const PolyhedralBranching& b, const std::string& separator, const std::string& times,
                               const std::function<std::string(const std::string&)>& name);

/// A character value as text: a+b*i*sqrt3 in Q(sqrt -3) = Q(zeta_3), a+b*sqrt5 for a real value
/// of Q(zeta_5) (the power basis otherwise), as the tables and certificates write them.
std::string polyhedral_value_text(const Cyclotomic<3>& x);
std::string polyhedral_value_text(const Cyclotomic<5>& x);

/// The integer roots-of-polynomial step on its own: the roots of p (coefficients c_0..c_n over Q)
/// in the ring of integers of Q(sqrt D), sqrt_d its square root in Q(zeta_N); each root once.
template <int N>
std::vector<Cyclotomic<N>> quadratic_integer_roots(const std::vector<Rational>& p, long D, const Cyclotomic<N>& sqrt_d);

}  // namespace cubemono
