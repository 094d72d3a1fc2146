#pragma once
/// \file polyhedron.h
/// Polyhedron: a Platonic solid as exact combinatorics with its rotation group acting on it, the
/// bottom of the surface layer (a mesh of it is surface_mesh.h).
///
/// Vertices are exact points of Q(sqrt5)^3 (held in Q(zeta_5), the field of the icosians), in the
/// frames of the group generators (polyhedral_groups.h, cube_groups.h), so that the groups act on
/// them by their own exact rotation matrices:
///   tetrahedron  (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1)        group T, 4 faces, edge 2 sqrt2
///   cube         (+-1, +-1, +-1)                                 group O, 6 faces, edge 2
///   octahedron   (+-1, 0, 0), (0, +-1, 0), (0, 0, +-1)           group O, 8 faces, edge sqrt2
///   icosahedron  cyclic permutations of (+-phi, +-1, 0)          group I, 20 faces, edge 2
/// Faces are not typed in: they are the cycles of vertices at the edge distance (triangles: three
/// mutual neighbours; the cube: four vertices on a common face plane), each ordered
/// counterclockwise seen from outside (a . (b x c) > 0 for a triangle, decided exactly in Q(sqrt5)).
/// Every physical length downstream is in units of the edge (the solid is scaled to edge 1).
///
/// The rotation group acts on vertices by exact permutations: g maps vertex v to the vertex at
/// R(g) v. perm(g h) = perm(g) o perm(h), which polyhedron_checks verifies on all pairs.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "cubemono/core/verdict.h"
#include "cubemono/exact/matrix.h"
#include "cubemono/group/finite_group.h"
#include "cubemono/group/polyhedral_groups.h"

namespace cubemono {

using ExactPoint = std::array<GoldenField, 3>;

/// The solids cubemono meshes, in the order of their face count:
/// "tetrahedron", "cube", "octahedron", "icosahedron".
const std::vector<std::string>& surface_names();

struct Polyhedron {
  std::string name;                                 // one of surface_names()
  std::string group;                                // its rotation group: "T", "O" or "I"
  std::vector<ExactPoint> vertices;
  std::vector<std::vector<int>> faces;              // vertex indices, counterclockwise from outside
  std::vector<std::array<int, 2>> edges;            // (a, b), a < b, in lexicographic order
  Rational edge_length_squared;                     // in the coordinates above
  FiniteGroup group_table;                          // the rotation group's Cayley table
  std::vector<GoldenRotation> rotations;            // R(g), in the group's element order
  std::vector<std::vector<int>> vertex_permutations;  // [g][v] = index of R(g) v

  std::size_t face_size() const { return faces.front().size(); }
  /// Number of faces at each vertex (3, 3, 4, 5 for the four solids).
  int vertex_valence() const;
};

/// The solid of that name. \throws std::invalid_argument quoting a name not in surface_names().
Polyhedron platonic_solid(const std::string& name);
/// The same, built once per name and shared.
std::shared_ptr<const Polyhedron> cached_platonic_solid(const std::string& name);

/// The permutation [v] = index of R v of the solid's vertices. \throws std::logic_error when R
/// does not map the solid to itself.
std::vector<int> vertex_permutation(const Polyhedron& p, const GoldenRotation& r);
/// A rational rotation matrix (O's) over the golden field.
GoldenRotation golden_rotation(const Matrix<Rational>& r);

/// The exact sign (-1, 0, 1) of a real element of Q(sqrt5): x = a + b sqrt5 with rational a, b
/// read off x and its Galois conjugate. \throws std::logic_error when x is not in Q(sqrt5).
int real_sign(const GoldenField& x);

/// One line per check: V - E + F = 2, every face a regular polygon with edges of the edge length,
/// every edge in exactly two faces with opposite orientations, each R(g) a permutation of the
/// vertices, and the permutations a homomorphism (perm(gh) = perm(g) perm(h) on all pairs).
CheckList polyhedron_checks(const Polyhedron& p);

}  // namespace cubemono
