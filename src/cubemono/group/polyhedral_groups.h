#pragma once
/// \file polyhedral_groups.h
/// The tetrahedral and icosahedral rotation groups T (order 12) and I (60) and their binary covers
/// 2T (24) and 2I (120), built exactly from geometry as the cube's are (cube_groups.h): the binary
/// group as the closure in SU(2) of two quaternion lifts, the rotation group as its image under
/// q -> R(q) in SO(3). Components lie in Q(sqrt5) = Q(phi), phi = (1 + sqrt5)/2, held in
/// Q(zeta_5) (exact/cyclotomic.h), which contains it; 2T's components are rational.
///
///   2T = < q3, qi >: q3 = (1 + i + j + k)/2 (2 pi/3 about (1,1,1), a vertex axis of the
///        tetrahedron with vertices (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1)), qi = i (pi about x,
///        through the midpoints of two opposite edges). Its elements are the 24 Hurwitz units
///        +-1, +-i, +-j, +-k, (+-1 +-i +-j +-k)/2.
///   2I = < q3, q5 >: q5 = (phi + i + j/phi)/2 (2 pi/5 about (phi, 1, 0), through two opposite
///        vertices of the icosahedron with vertices the cyclic permutations of (+-phi, +-1, 0);
///        q3's axis (1,1,1) passes through the centres of two of its faces). Its elements are the
///        120 icosians: the 24 Hurwitz units and the 96 even permutations of
///        (0, +-1, +-phi, +-1/phi)/2.
///
/// Class names, read off element properties as for 2O (the SU(2) trace 2w of q = w + v and the
/// rotation R(q); a barred class holds the lifts with w < 0):
///   2T: E, Ebar, 6C2 (w = 0: the lifts of the three pi-rotations about the coordinate axes);
///       w = +-1/2 splits by the axis: R(q) is 2 pi/3 about a vertex (C3) or about a face centre,
///       which is 4 pi/3 about the opposite vertex (C3^2): 4C3, 4C3^2 (w = 1/2), 4C3bar,
///       4C3^2bar (w = -1/2).
///   T:  E, 3C2 (tr R = -1), 4C3, 4C3^2 (tr R = 0, by the same axis rule).
///   2I: by the trace alone: E (w = 1), Ebar (-1), 12C5 (phi/2), 12C5bar (-phi/2), 12C5^2
///       (1/(2 phi)), 12C5^2bar (-1/(2 phi)), 20C3 (1/2), 20C3bar (-1/2), 30C2 (0).
///   I:  by tr R = 1 + 2 cos(theta): E (3), 12C5 (phi), 12C5^2 (-1/phi), 20C3 (0), 15C2 (-1).
/// The element lists (hurwitz_units, icosians) are the literature's, written out independently of
/// the closure: tests/group/test_polyhedral_groups.cpp checks that the closure is exactly them.
#include <string>
#include <vector>

#include "cubemono/exact/cyclotomic.h"
#include "cubemono/exact/matrix.h"
#include "cubemono/exact/quaternion.h"
#include "cubemono/group/finite_group.h"

namespace cubemono {

/// Q(zeta_5): the field of the icosian components (phi = 1 + zeta_5 + zeta_5^-1).
using GoldenField = Cyclotomic<5>;
using GoldenQuat = Quaternion<GoldenField>;
using GoldenRotation = Matrix<GoldenField>;

/// A polyhedral group with what the character theory needs, classes in the order named above.
struct PolyhedralGroup {
  std::string name;                        // "T", "2T", "I" or "2I"
  FiniteGroup table;                       // Cayley table; element 0 is the identity
  std::vector<GoldenQuat> lifts;           // binary: the element; rotation group: one of its two lifts
  std::vector<GoldenRotation> rotations;   // R(element) in SO(3)
  std::vector<std::vector<int>> classes;   // conjugacy classes, ordered as class_names
  std::vector<std::string> class_names;
  std::vector<int> class_of;               // class index of each element
};

/// (1 + i + j + k)/2: 2 pi/3 about (1, 1, 1).
GoldenQuat golden_generator_q3();
/// (phi + i + j/phi)/2: 2 pi/5 about (phi, 1, 0).
GoldenQuat generator_q5();

/// The rotation v -> q v q^* of a unit quaternion, as a 3x3 matrix over the field.
GoldenRotation golden_rotation_matrix(const GoldenQuat& q);

PolyhedralGroup binary_tetrahedral_group();
PolyhedralGroup tetrahedral_group();
PolyhedralGroup binary_icosahedral_group();
PolyhedralGroup icosahedral_group();

/// The cached group of that name: "T", "2T", "I" or "2I" (built once).
/// 	hrows std::invalid_argument for any other name, quoting it.
const PolyhedralGroup& polyhedral_group_named(const std::string& name);

/// The class names above, from one element.
std::string class_name_2T(const GoldenQuat& q);
std::string class_name_T(const GoldenRotation& r);
std::string class_name_2I(const GoldenQuat& q);
std::string class_name_I(const GoldenRotation& r);

/// A value of the lifts' field known to be rational (2T's components and traces, the characters of
/// 2O and 2I on the Hurwitz units); std::logic_error naming it otherwise.
Rational rational_value(const GoldenField& x);
/// x in Q(zeta_N): embedded (zeta_5 -> zeta_N^(N/5)) when 5 | N, else rational_value(x).
template <int N>
Cyclotomic<N> in_field(const GoldenField& x) {
  if constexpr (N % 5 == 0) return embed<N, 5>(x);
  else return Cyclotomic<N>(rational_value(x));
}

/// The 24 Hurwitz units, listed.
std::vector<GoldenQuat> hurwitz_units();
/// The 120 icosians, listed.
std::vector<GoldenQuat> icosians();

}  // namespace cubemono
