// The MPFR cross-check on the surfaces: an independent path to every label (the Hamiltonian built
// again in MPFR from the exact phases and the triangle counts, the characters from the exact tables
// of 2T, 2O and 2I), compared with the double-precision labels; the complex characters of T must
// tell 1E from 2E (a missing conjugation swaps them), and a wrong double label must be caught.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "cubemono/spectrum/cross_check.h"
#include "cubemono/spectrum/surface_spectrum.h"

using namespace cubemono;

TEST_CASE("the MPFR cross-check agrees with every surface label, to a bound below 1e-20") {
  for (const char* surface : {"tetrahedron", "octahedron", "icosahedron"}) {
    for (long M : {2L, 3L}) {
      INFO(surface << " M = " << M);
      const SurfaceSpectrum s = surface_spectrum(surface, M, 7, 4, {}, true);
      REQUIRE(s.solver.status == SolverStatus::Converged);
      CrossCheckOptions o;
      o.bits = 128;
      const auto cc = cross_check_surface_labels(s, o);
      REQUIRE(cc.size() == s.manifolds.size());
      for (std::size_t k = 0; k < cc.size(); ++k) {
        INFO("manifold " << k + 1 << ": " << label_text(s.manifolds[k].label) << " against " << label_text(cc[k].label));
        CHECK(cc[k].agreement == Verdict::Holds);
        CHECK(cc[k].bound < 1e-20);
        // The energy from the MPFR Hamiltonian against the double one: 1e-9 relative, far above
        // the double solve's error and far below what a wrong MPFR operator would give.
        CHECK(std::abs(std::stod(cc[k].energy) - s.manifolds[k].energy) < 1e-9 * std::max(1.0, s.manifolds[k].energy));
      }
    }
  }
}

TEST_CASE("the cross-check tells the tetrahedron's complex pair 1E and 2E apart") {
  const SurfaceSpectrum s = surface_spectrum("tetrahedron", 2, 9, 4, {}, true);
  REQUIRE(s.manifolds.size() >= 4);
  REQUIRE(s.manifolds[1].label == std::optional<std::string>("1E"));
  REQUIRE(s.manifolds[3].label == std::optional<std::string>("2E"));
  const auto cc = cross_check_surface_labels(s);
  CHECK(cc[1].label == std::optional<std::string>("1E"));
  CHECK(cc[3].label == std::optional<std::string>("2E"));
}

TEST_CASE("a wrong double-precision label is caught by the surface cross-check") {
  SurfaceSpectrum s = surface_spectrum("icosahedron", 3, 6, 2, {}, true);
  REQUIRE(s.manifolds.size() >= 2);
  s.manifolds[0].label = "E7/2";
  const auto cc = cross_check_surface_labels(s);
  CHECK(cc[0].agreement == Verdict::Fails);
  CHECK(cc[1].agreement == Verdict::Holds);
  CheckedSurfaceSpectrum c{s, cc, 256};
  c.spectrum.solver.vectors = Eigen::MatrixXcd();
  CHECK_FALSE(c.outcome().holds());
}

TEST_CASE("the surface cross-check refuses a spectrum without vectors") {
  const SurfaceSpectrum s = surface_spectrum("octahedron", 1, 5, 2);
  CHECK_THROWS_AS(cross_check_surface_labels(s), std::invalid_argument);
}
