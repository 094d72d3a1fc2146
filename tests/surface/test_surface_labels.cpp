// Labels on the surfaces: every low manifold labelled within its bound, and the lowest Landau level
// carrying D^(M/2) restricted to the surface's group (the exact branching, computed by the group
// layer's own recurrences) for M = 0..6 on each solid at l_B / h >= 3.
#include <catch2/catch.hpp>

#include <cmath>

#include "cubemono/spectrum/surface_spectrum.h"

using namespace cubemono;

namespace {

int resolving_nd(const char* surface, long M) {
  const double area = std::string(surface) == "tetrahedron" ? std::sqrt(3.0) : std::string(surface) == "octahedron" ? 2 * std::sqrt(3.0) : 5 * std::sqrt(3.0);
  const double b = 2 * M_PI * static_cast<double>(std::max(M, 1L)) / area;
  return std::max(8, static_cast<int>(std::ceil(3 * std::sqrt(b))) + 2);  // l_B / h = n / sqrt(b) >= 3
}

}  // namespace

TEST_CASE("the lowest Landau level carries D^(M/2) restricted to T/2T, O/2O, I/2I", "[surface]") {
  for (const char* surface : {"tetrahedron", "octahedron", "icosahedron"})
    for (long M = 0; M <= 6; ++M) {
      const int nd = resolving_nd(surface, M);
      INFO(surface << " M = " << M << " N_d = " << nd);
      const SurfaceSpectrum s = surface_spectrum(surface, M, nd, 6);
      REQUIRE(s.solver.status == SolverStatus::Converged);
      CHECK(s.checks.holds());
      const auto lll = level_decomposition(s.manifolds, static_cast<std::size_t>(M + 1));
      REQUIRE(lll.has_value());
      CHECK(*lll == surface_branching(surface, M));
      for (const Manifold& m : s.manifolds) {
        INFO(m.energy << ": " << m.detail);
        CHECK(m.label.has_value());
        CHECK(m.label_bound < 1e-3);
      }
    }
}

TEST_CASE("an icosahedron's spectrum at M = 5, N_d = 12: ten labelled manifolds", "[surface]") {
  const SurfaceSpectrum s = surface_spectrum("icosahedron", 5, 12, 10);
  REQUIRE(s.manifolds.size() == 10);
  CHECK(s.group == "2I");
  // j = 5/2 stays irreducible in 2I: the whole LLL is one six-fold manifold near b.
  CHECK(s.manifolds[0].degeneracy == 6);
  CHECK(s.manifolds[0].label == "I5/2");
  CHECK(s.manifolds[0].energy == Approx(s.field_strength).epsilon(0.05));
  for (const Manifold& m : s.manifolds) CHECK(m.label.has_value());
}

TEST_CASE("the surface spectrum refuses what it cannot mesh, naming it", "[surface]") {
  CHECK_THROWS_WITH(surface_spectrum("dodecahedron", 2, 8, 3), Catch::Contains("dodecahedron"));
  CHECK_THROWS_WITH(surface_spectrum("tetrahedron", -1, 8, 3), Catch::Contains("M: must be in 0..1000, got -1"));
  CHECK_THROWS_WITH(surface_spectrum("tetrahedron", 1, 1, 3), Catch::Contains("N_d = 1"));
}
