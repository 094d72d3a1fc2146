#pragma once
/// \file polyhedral_representation.h
/// Explicit irreducible matrix representations of 2T and 2I (and through them of T and I), one
/// matrix per group element, exactly: over Q(zeta_12) for 2T (it holds i and zeta_3, so the SU(2)
/// matrices and the characters) and over Q(zeta_20) for 2I (i and zeta_5, so sqrt5).
///
/// Every irrep Gamma occurs exactly once in some D^(n/2) = Sym^n of the SU(2) representation
/// q = w + xi + yj + zk -> [[w + xi, y + zi], [-y + zi, w - xi]] (polyhedral_branching gives the
/// smallest such n of Gamma's parity: A in D^0, E1/2 in D^(1/2), ...; 1E and 2E in D^2, T2 and G of
/// I in D^3, E7/2 in D^(7/2)). Gamma is the image of the isotypic projector
///   P = (d/|G|) sum_g conj(chi_Gamma(g)) rho(g)
/// on Sym^n, restricted: rho(g) B = B rho_Gamma(g) for a basis B of the image, read on d rows of B
/// where it is invertible. Floating point appears nowhere.
#include <string>
#include <vector>

#include "cubemono/core/verdict.h"
#include "cubemono/exact/cyclotomic.h"
#include "cubemono/exact/matrix.h"
#include "cubemono/group/polyhedral_characters.h"

namespace cubemono {

template <int N>
struct PolyhedralRepresentation {
  std::string name;                           // the irrep's name in its table
  long n = 0;                                 // built from Sym^n of the SU(2) representation
  std::vector<Matrix<Cyclotomic<N>>> images;  // images[g], g indexed as the binary group's table
  std::size_t dimension() const { return images.empty() ? 0 : images.front().rows(); }
};

/// One explicit representation per irrep of 2T, in its table's order (the first four are T's).
std::vector<PolyhedralRepresentation<12>> binary_tetrahedral_irreps();
/// One explicit representation per irrep of 2I, in its table's order (the first five are I's).
std::vector<PolyhedralRepresentation<20>> binary_icosahedral_irreps();

/// rho(g) rho(h) = rho(gh) for all pairs of elements of the binary group (its Cayley table).
Check check_polyhedral_homomorphism(const PolyhedralGroup& g, const PolyhedralRepresentation<12>& rho);
Check check_polyhedral_homomorphism(const PolyhedralGroup& g, const PolyhedralRepresentation<20>& rho);
/// rho(g s) = rho(g) rho(s) for every element g and both generators s (golden_generator_q3 and
/// qi = i for 2T, q3 and generator_q5 for 2I): the same conclusion, since every h is a word
/// s_1...s_k in the generators and rho(g s_1...s_k) = rho(g s_1...s_{k-1}) rho(s_k) gives
/// rho(gh) = rho(g) rho(h) by induction on k; 2|G| products instead of |G|^2 (for 2I, 240 instead
/// of 14400; the all-pairs check of all nine irreps of 2I takes 4.4 s on one core).
Check check_polyhedral_homomorphism_by_generators(const PolyhedralGroup& g, const PolyhedralRepresentation<12>& rho);
Check check_polyhedral_homomorphism_by_generators(const PolyhedralGroup& g, const PolyhedralRepresentation<20>& rho);
/// tr rho(g) = chi_Gamma(class of g) for every element, the character embedded in Q(zeta_N).
Check check_polyhedral_character(const PolyhedralGroup& g, const PolyhedralCharacterTable<3>& t, std::size_t irrep,
                                 const PolyhedralRepresentation<12>& rho);
Check check_polyhedral_character(const PolyhedralGroup& g, const PolyhedralCharacterTable<5>& t, std::size_t irrep,
                                 const PolyhedralRepresentation<20>& rho);

}  // namespace cubemono
