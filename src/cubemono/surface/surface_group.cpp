#include "cubemono/surface/surface_group.h"

#include <algorithm>
#include <stdexcept>

#include "cubemono/group/cube_groups.h"
#include "cubemono/group/polyhedral_groups.h"

namespace cubemono {

SurfaceGroup surface_group(const Polyhedron& solid) {
  SurfaceGroup g;
  g.name = "2" + solid.group;
  auto finish = [&](const FiniteGroup& table, const auto& classes, const auto& names, const auto& class_of) {
    g.table = table;
    g.classes = classes;
    g.class_names = names;
    g.class_of = class_of;
  };
  if (solid.group == "O") {
    const CubeGroup& two_o = cached_binary_octahedral();
    finish(two_o.table, two_o.classes, two_o.class_names, two_o.class_of);
    for (std::size_t e = 0; e < two_o.lifts.size(); ++e) {
      g.vertex_permutations.push_back(vertex_permutation(solid, golden_rotation(two_o.rotations[e])));
      g.scalar_sign.push_back(two_o.lifts[e].w.sign());
    }
  } else {
    const PolyhedralGroup& binary = polyhedral_group_named(g.name);
    finish(binary.table, binary.classes, binary.class_names, binary.class_of);
    for (std::size_t e = 0; e < binary.lifts.size(); ++e) {
      g.vertex_permutations.push_back(vertex_permutation(solid, binary.rotations[e]));
      g.scalar_sign.push_back(real_sign(binary.lifts[e].w));
    }
  }
  // -1: the other element acting trivially on the vertices.
  for (int e = 0; e < static_cast<int>(g.table.order()); ++e)
    if (e != g.table.identity && g.vertex_permutations[e] == g.vertex_permutations[g.table.identity]) g.minus_one = e;
  if (g.minus_one < 0) throw std::logic_error("surface_group: no element -1 in " + g.name);
  return g;
}

int vertex_generator(const Polyhedron& solid, const SurfaceGroup& g, int v) {
  for (const auto& face : solid.faces) {
    auto at = std::find(face.begin(), face.end(), v);
    if (at == face.end()) continue;
    const std::size_t k = static_cast<std::size_t>(at - face.begin());
    const int a = face[(k + 1) % face.size()], b = face[(k + face.size() - 1) % face.size()];
    for (int e = 0; e < static_cast<int>(g.table.order()); ++e)
      if (g.vertex_permutations[e][v] == v && g.vertex_permutations[e][a] == b && g.scalar_sign[e] > 0) return e;
    break;
  }
  throw std::logic_error("vertex_generator: no rotation about vertex " + std::to_string(v) + " of the " + solid.name);
}

int face_generator(const Polyhedron& solid, const SurfaceGroup& g, int f) {
  const auto& face = solid.faces.at(static_cast<std::size_t>(f));
  for (int e = 0; e < static_cast<int>(g.table.order()); ++e) {
    if (g.scalar_sign[e] <= 0) continue;
    bool cycles = true;
    for (std::size_t k = 0; k < face.size() && cycles; ++k)
      cycles = g.vertex_permutations[e][face[k]] == face[(k + 1) % face.size()];
    if (cycles) return e;
  }
  throw std::logic_error("face_generator: no rotation about face " + std::to_string(f) + " of the " + solid.name);
}

}  // namespace cubemono
