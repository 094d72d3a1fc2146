// Meshes of the solids (the cube's is checked against the paper's lattice in test_cube_instance): Euler, counts, neighbour counts, orientation and the group
// on sites, checked for several N_d; positions on the solid; a corrupted mesh caught.
#include <catch2/catch.hpp>

#include <cmath>

#include "cubemono/surface/surface_mesh.h"

using namespace cubemono;

TEST_CASE("surface meshes pass their structural checks for N_d = 2..7", "[surface]") {
  for (const char* name : {"tetrahedron", "cube", "octahedron", "icosahedron"}) {
    const auto solid = cached_platonic_solid(name);
    for (int nd = 2; nd <= 7; ++nd) {
      INFO(name << " N_d = " << nd);
      const SurfaceMesh m = surface_mesh(solid, nd);
      CHECK(m.site_count() == surface_mesh_site_count(*solid, nd));
      for (const Check& c : mesh_checks(m).checks()) {
        INFO(c.name << ": " << c.detail);
        CHECK(c.holds());
      }
    }
  }
}

TEST_CASE("mesh sites lie on the unit-edge solid, spaced 1/n along links", "[surface]") {
  const auto solid = cached_platonic_solid("icosahedron");
  const SurfaceMesh m = surface_mesh(solid, 6);
  for (const auto& l : m.links) {
    const auto a = m.position(l[0]), b = m.position(l[1]);
    const double d = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    CHECK(d == Approx(1.0 / m.n).epsilon(1e-12));  // every small triangle is equilateral with side h
  }
  // The circumradius of the unit-edge icosahedron, sin(2 pi / 5), at the 12 vertex sites.
  for (int v = 0; v < 12; ++v) {
    const auto p = m.position(m.vertex_site(v));
    CHECK(std::hypot(p[0], p[1], p[2]) == Approx(std::sin(2 * M_PI / 5)).epsilon(1e-12));
  }
}

TEST_CASE("the mesh checks catch a misidentified site and a broken permutation", "[surface]") {
  SurfaceMesh m = surface_mesh(cached_platonic_solid("octahedron"), 5);
  std::swap(m.site_permutations[7][3], m.site_permutations[7][4]);
  CHECK_FALSE(mesh_checks(m).holds());
  m = surface_mesh(cached_platonic_solid("tetrahedron"), 5);
  m.plaquettes[2][0] = m.plaquettes[40][1];
  CHECK_FALSE(mesh_checks(m).holds());
}

TEST_CASE("surface_mesh refuses out-of-range N_d, naming it", "[surface]") {
  CHECK_THROWS_WITH(surface_mesh(cached_platonic_solid("tetrahedron"), 1), Catch::Contains("N_d = 1"));
  CHECK_THROWS_WITH(surface_mesh(cached_platonic_solid("tetrahedron"), kMaxSurfaceNd + 1), Catch::Contains(std::to_string(kMaxSurfaceNd + 1)));
}
