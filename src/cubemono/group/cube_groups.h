#pragma once
/// \file cube_groups.h
/// The rotation groups of the cube, built exactly from geometry: the binary octahedral group 2O
/// as the closure in SU(2) of the quaternion lifts q4 = (1+k)/sqrt2 (pi/2 about z) and
/// q3 = (1+i+j+k)/2 (2pi/3 about (1,1,1)); the octahedral group O as its image under the
/// covering map q -> R(q) in SO(3), as exact rational 3x3 matrices.
///
/// Class naming follows Tables I and II of the paper, read off element properties: in 2O the
/// SU(2) trace 2w of q = w + xi + yj + zk gives E (2), Ebar (-2), 8C3 (+1), 8C3bar (-1),
/// 6C4 (+sqrt2), 6C4bar (-sqrt2); trace 0 splits into 6C2 (vector part along a coordinate axis:
/// lifts of face pi-rotations) and 12C2p (along a face diagonal: lifts of edge pi-rotations).
/// In O, tr R = 3, 0, 1 name E, 8C3, 6C4; tr R = -1 splits into 3C2 (axis through face centres)
/// and 6C2p (axis through edge midpoints).
#include <string>
#include <vector>

#include "cubemono/exact/matrix.h"
#include "cubemono/exact/qsqrt2.h"
#include "cubemono/exact/quaternion.h"
#include "cubemono/group/finite_group.h"

#include "cubemono/core/verdict.h"

namespace cubemono {

using Quat = Quaternion<QSqrt2>;
using RotationMatrix = Matrix<Rational>;

/// A cube rotation group with everything the character theory needs, classes in the paper's order.
struct CubeGroup {
  std::string name;                         // "O" or "2O"
  FiniteGroup table;                        // Cayley table; element 0 is the identity
  std::vector<Quat> lifts;                  // 2O: the element; O: one of its two SU(2) preimages
  std::vector<RotationMatrix> rotations;    // R(element) in SO(3)
  std::vector<std::vector<int>> classes;    // conjugacy classes, ordered as in Tables I/II
  std::vector<std::string> class_names;     // JSON keys: E, Ebar, 8C3, 8C3bar, 6C4, 6C4bar, 6C2, 12C2p / E, 8C3, 6C4, 3C2, 6C2p
  std::vector<int> class_of;                // class index of each element
};

/// The generator q4 = (1+k)/sqrt2: rotation by pi/2 about the z axis.
Quat generator_q4();
/// The generator q3 = (1+i+j+k)/2: rotation by 2pi/3 about (1,1,1).
Quat generator_q3();

/// The rotation v -> q v q^* of a unit quaternion as a 3x3 matrix. Throws std::domain_error if
/// an entry is irrational (it never is for elements of 2O).
RotationMatrix rotation_matrix(const Quat& q);

/// 2O: 48 unit quaternions. Throws std::logic_error if the classes do not match the naming rule.
CubeGroup binary_octahedral_group();
/// O: the 24 distinct R(q), q in 2O, with their products as matrices.
CubeGroup octahedral_group();
/// Index of the element with lift q in g (for 2O: the element q itself), or -1. Operators and
/// other per-element data built for cached_binary_octahedral() are indexed the same way.
int element_index(const CubeGroup& g, const Quat& q);

/// "2O" for odd M and "O" for even M: the group that labels the j = M/2 multiplet.
const CubeGroup& group_for_monopole(long M);
/// Cached instances (built once; the constructions are exact and deterministic).
const CubeGroup& cached_binary_octahedral();
const CubeGroup& cached_octahedral();
/// The cached group of that name: "O" or "2O".
/// \throws std::invalid_argument for any other name, quoting it.
const CubeGroup& group_named(const std::string& name);

/// The paper's class name of a 2O element, from its trace and the direction of its axis.
std::string class_name_2O(const Quat& q);
/// The paper's class name of an O element, from its trace and whether it is diagonal.
std::string class_name_O(const RotationMatrix& r);

/// Exact checks that tie the groups together: R is a homomorphism on all 48^2 pairs, its kernel
/// is {+1, -1} (the centre of 2O), and O is the image. Returns "" or the first failure.
Check check_covering_map(const CubeGroup& two_o, const CubeGroup& o);

}  // namespace cubemono
