#pragma once
/// \file representation.h
/// Representation: an explicit matrix representation of O or 2O over Q(zeta8), one matrix per
/// group element (indexed like the group's Cayley table). explicit_irreps() builds one for every
/// irrep of the character table: 1-dimensional ones from their characters, T1 from the exact
/// rotation matrices, G1 from the SU(2) matrices of the quaternion lifts, and every other irrep
/// as the image of the projector P = (d/|G|) sum_g chi(g)^* rho(g) on a tensor product of
/// representations already built that contains it exactly once.
#include <string>
#include <vector>

#include "cubemono/group/character_table.h"
#include "cubemono/exact/cyclotomic8.h"
#include "cubemono/exact/matrix.h"

#include "cubemono/core/verdict.h"

namespace cubemono {

using RepMatrix = Matrix<Cyc8>;

struct Representation {
  std::string name;                  // irrep name, or a description such as "T1 x T1"
  std::vector<RepMatrix> images;     // images[g] = rho(g), g indexed as in the Cayley table

  std::size_t dimension() const { return images.empty() ? 0 : images.front().rows(); }
};

/// The SU(2) matrix of q = w + xi + yj + zk: [[w + xi, y + zi], [-y + zi, w - xi]].
RepMatrix su2_matrix(const Quat& q);
/// g -> su2_matrix(lift of g). A representation of 2O (for O it is only projective).
Representation su2_representation(const CubeGroup& g);
/// g -> R(g), the 3x3 rotation representation T1.
Representation rotation_representation(const CubeGroup& g);
/// A 1-dimensional representation read off a character with values +-1.
Representation one_dimensional_representation(const CubeGroup& g, const ClassFunction& chi, const std::string& name);
/// g -> a(g) (x) b(g).
Representation tensor_product(const Representation& a, const Representation& b);
/// The character of rho as a class function; throws std::logic_error if a trace is not real or
/// not constant on a class.
ClassFunction character_of(const CubeGroup& g, const Representation& rho);
/// The subrepresentation on the image of the chi-isotypic projector. \pre chi occurs in rho
/// exactly once (checked; std::invalid_argument otherwise).
Representation isotypic_component(const CubeGroup& g, const CharacterTable& t, const Representation& rho,
                                  std::size_t irrep);
/// One explicit representation per irrep, in the table's irrep order.
std::vector<Representation> explicit_irreps(const CubeGroup& g, const CharacterTable& t);

/// Checks rho(g) rho(h) = rho(gh) exactly for all pairs. Returns "" or the first failing pair.
Check check_homomorphism(const CubeGroup& g, const Representation& rho);

/// The n-th symmetric power of a 2x2 matrix, acting on degree-n polynomials in (x, y) with
/// basis x^(n-k) y^k; the trace of Sym^n of an SU(2) matrix is the spin-n/2 character.
RepMatrix symmetric_power(const RepMatrix& u, int n);

}  // namespace cubemono
