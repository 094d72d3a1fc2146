#pragma once
/// \file surface_group.h
/// SurfaceGroup: the binary cover 2G of a solid's rotation group G (2T, 2O or 2I), as the
/// operators and labels of a surface need it: the Cayley table, each element's action on the
/// solid's vertices (that of its rotation R(q)), the sign of its scalar part w (which of the two
/// lifts it is), the central element -1, and the classes with their names. Built from the exact
/// groups (polyhedral_groups.h for 2T and 2I, cube_groups.h for 2O) without copying their
/// element lists, so that labels on a surface use the same classes as branching --group.
#include <string>
#include <vector>

#include "cubemono/group/finite_group.h"
#include "cubemono/surface/polyhedron.h"

namespace cubemono {

struct SurfaceGroup {
  std::string name;                                   // "2T", "2O" or "2I"
  FiniteGroup table;                                  // element 0 the identity
  std::vector<std::vector<int>> vertex_permutations;  // [g][v]
  std::vector<int> scalar_sign;                       // sign of w, -1, 0 or 1
  int minus_one = -1;                                 // the element -1
  std::vector<std::vector<int>> classes;
  std::vector<std::string> class_names;
  std::vector<int> class_of;
};

/// 2G of the solid's rotation group G.
SurfaceGroup surface_group(const Polyhedron& solid);

/// The lift with w > 0 of the counterclockwise rotation by 2 pi / k about the solid's vertex v
/// (k its valence): the element that fixes v and maps a to b for a face (..., b, v, a, ...) taken
/// counterclockwise from outside (a the next vertex after v, b the one before it). Its rotation angle about the outward axis through v is
/// exactly alpha = 2 pi / k, with q = cos(alpha/2) + sin(alpha/2) v/|v|.
int vertex_generator(const Polyhedron& solid, const SurfaceGroup& g, int v);

/// The lift with w > 0 of the counterclockwise rotation by 2 pi / s about the centre of face f (s
/// its size): the element that maps each vertex of the face to the next one counterclockwise.
int face_generator(const Polyhedron& solid, const SurfaceGroup& g, int f);

}  // namespace cubemono
