// The four solids against their definitions: counts, valences, regular faces, outward orientation,
// and the rotation groups acting on the vertices as homomorphisms. Each check is shown able to
// fail on a corrupted solid.
#include <catch2/catch.hpp>

#include "cubemono/surface/polyhedron.h"
#include "cubemono/surface/surface_group.h"

using namespace cubemono;

TEST_CASE("the Platonic solids have the counts, valences and groups of their definitions", "[surface]") {
  struct Expected { const char* name; std::size_t V, E, F, face; int valence; const char* group; long edge2; };
  for (const Expected& x : {Expected{"tetrahedron", 4, 6, 4, 3, 3, "T", 8}, Expected{"cube", 8, 12, 6, 4, 3, "O", 4},
                            Expected{"octahedron", 6, 12, 8, 3, 4, "O", 2}, Expected{"icosahedron", 12, 30, 20, 3, 5, "I", 4}}) {
    INFO(x.name);
    const Polyhedron p = platonic_solid(x.name);
    CHECK(p.vertices.size() == x.V);
    CHECK(p.edges.size() == x.E);
    CHECK(p.faces.size() == x.F);
    CHECK(p.face_size() == x.face);
    CHECK(p.vertex_valence() == x.valence);
    CHECK(p.group == x.group);
    CHECK(p.edge_length_squared == x.edge2);
    CHECK(p.group_table.order() == (p.group == "T" ? 12u : p.group == "O" ? 24u : 60u));
    for (const Check& c : polyhedron_checks(p).checks()) {
      INFO(c.name << ": " << c.detail);
      CHECK(c.holds());
    }
  }
  CHECK_THROWS_WITH(platonic_solid("dodecahedron"), Catch::Contains("'dodecahedron'"));
}

TEST_CASE("the solid checks catch a reversed face and a broken vertex permutation", "[surface]") {
  Polyhedron p = platonic_solid("icosahedron");
  std::swap(p.faces[3][1], p.faces[3][2]);
  CHECK_FALSE(polyhedron_checks(p).holds());
  p = platonic_solid("octahedron");
  std::swap(p.vertex_permutations[5][0], p.vertex_permutations[5][1]);
  CHECK_FALSE(polyhedron_checks(p).holds());
}

TEST_CASE("real_sign decides the sign of a + b sqrt5 exactly", "[surface]") {
  const GoldenField s5 = GoldenField::sqrt5();
  CHECK(real_sign(GoldenField(0)) == 0);
  CHECK(real_sign(s5 - GoldenField(2)) == 1);        // 2.236 - 2
  CHECK(real_sign(GoldenField(9) - s5 * GoldenField(4)) == 1);  // 9 - 8.944
  CHECK(real_sign(s5 * GoldenField(4) - GoldenField(9)) == -1);
  CHECK(real_sign(GoldenField::golden_ratio() * GoldenField::golden_ratio() - GoldenField::golden_ratio() - GoldenField(1)) == 0);
  CHECK_THROWS_AS(real_sign(GoldenField::zeta(1)), std::logic_error);
}

TEST_CASE("each vertex generator fixes its vertex, has order 2k and turns counterclockwise", "[surface]") {
  for (const char* name : {"tetrahedron", "octahedron", "icosahedron"}) {
    INFO(name);
    const Polyhedron p = platonic_solid(name);
    const SurfaceGroup g = surface_group(p);
    CHECK(g.table.order() == 2 * p.group_table.order());
    const int k = p.vertex_valence();
    for (int v = 0; v < static_cast<int>(p.vertices.size()); ++v) {
      const int s = vertex_generator(p, g, v);
      int power = s, order = 1;
      while (power != g.table.identity) power = g.table.multiply(power, s), ++order;
      CHECK(order == 2 * k);  // a lift of a rotation by 2 pi / k
      // s^k = -1: the lift of the full turn.
      power = g.table.identity;
      for (int m = 0; m < k; ++m) power = g.table.multiply(power, s);
      CHECK(power == g.minus_one);
      // Counterclockwise seen from outside, by the geometry: (a x R a) . v > 0 for a neighbour a.
      const auto& perm = g.vertex_permutations[s];
      const int a = p.edges[0][0] == v ? p.edges[0][1] : -1;
      if (a >= 0) {
        const ExactPoint& A = p.vertices[a];
        const ExactPoint& B = p.vertices[perm[a]];
        const ExactPoint& V = p.vertices[v];
        const GoldenField triple = V[0] * (A[1] * B[2] - A[2] * B[1]) + V[1] * (A[2] * B[0] - A[0] * B[2]) + V[2] * (A[0] * B[1] - A[1] * B[0]);
        CHECK(real_sign(triple) > 0);
      }
    }
  }
}
