// The surfaces' ball-arithmetic proof: the ball Hamiltonian against the double one (two code
// paths for the same operator), every lowest Landau level M = 0..6 proved on each solid with the
// branching's content, and a proof that must fail (a basis that is not the lowest states).
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "cubemono/analysis/lowest_landau_level.h"
#include "cubemono/analysis/surface_landau_level.h"
#include "cubemono/ball/level_proof.h"
#include "cubemono/group/branching.h"
#include "cubemono/spectrum/surface_spectrum.h"
#include "cubemono/surface/surface_ball_operators.h"
#include "cubemono/surface/surface_group.h"
#include "cubemono/surface/surface_hamiltonian.h"

using namespace cubemono;

TEST_CASE("the surface's ball Hamiltonian is the double one, entry by entry", "[surface]") {
  for (const char* surface : {"tetrahedron", "octahedron", "icosahedron"}) {
    INFO(surface);
    const auto mesh = std::make_shared<const SurfaceMesh>(surface_mesh(cached_platonic_solid(surface), 5));
    const SurfaceGaugeField f = surface_gauge_field(mesh, make_rational(3));
    ball::PhaseTable phases(f.D, ball::kProofPrecision);
    const ball::HermitianBallMatrix hb = surface_ball_hamiltonian(f, phases);
    const Eigen::MatrixXcd hd(build_surface_hamiltonian(f));
    REQUIRE(hb.size() == hd.rows());
    // 1e-13 of ||H|| <= 8 n^2: the double entries' rounding, far below any wrong sign, weight or phase.
    const double tolerance = 1e-13 * 8 * 16;
    std::size_t entries = 0;
    for (int i = 0; i < hb.size(); ++i) {
      for (std::size_t k = 0; k < hb.columns(i).size(); ++k) {
        const int j = hb.columns(i)[k];
        const acb_srcptr z = hb.values(i)[k].get();
        const std::complex<double> mid(arf_get_d(arb_midref(acb_realref(z)), ARF_RND_NEAR), arf_get_d(arb_midref(acb_imagref(z)), ARF_RND_NEAR));
        CHECK(std::abs(mid - hd(i, j)) < tolerance);
        CHECK(mag_cmp_2exp_si(arb_radref(acb_realref(z)), -100) < 0);
        ++entries;
      }
    }
    CHECK(entries == mesh->site_count() + 2 * mesh->links.size());
  }
}

TEST_CASE("every lowest Landau level M = 0..6 is proved in ball arithmetic on each surface", "[surface]") {
  for (const char* surface : {"tetrahedron", "octahedron", "icosahedron"}) {
    const auto levels = verify_surface_landau_levels(surface, 6);
    REQUIRE(levels.size() == 7);
    for (const SurfaceLevelCheck& c : levels) {
      INFO(surface << " M = " << c.M << ": " << c.detail);
      CHECK(c.verdict == Verdict::Holds);
      CHECK(c.separated);
      CHECK(c.below_shift == c.M + 1);
      CHECK(c.proved_content == c.expected);
      CHECK(c.content == c.expected);  // the double-precision certificate agrees
      CHECK(c.proved_radius < 1e-6);
      CHECK(c.proved_mean_lower <= c.mean + 1e-9);
      CHECK(c.proved_mean_upper >= c.mean - 1e-9);
    }
  }
}

TEST_CASE("a basis that is not the lowest states is not proved a level", "[surface]") {
  // The octahedron at M = 2, N_d = 8: the lowest level is T1 (3 states). States 2..4 (skipping the
  // lowest) below a shift under state 5: Sylvester counts 4 eigenvalues there, not 3.
  const SurfaceSpectrum s = surface_spectrum("octahedron", 2, 8, 3, {}, true);
  REQUIRE(s.solver.values.size() >= 5);
  const auto mesh = std::make_shared<const SurfaceMesh>(surface_mesh(cached_platonic_solid("octahedron"), 8));
  const SurfaceGaugeField f = surface_gauge_field(mesh, make_rational(2));
  const SurfaceGroup g = surface_group(*mesh->solid);
  const auto ops = surface_rotations(f, g);
  ball::ClassData classes = class_table_data(2);
  for (int e : class_operator_indices(group_for_monopole(2))) classes.operators.push_back(surface_ball_operator(ops.at(static_cast<std::size_t>(e))));
  ball::PhaseTable phases(f.D, ball::kProofPrecision);
  const ball::HermitianBallMatrix h = surface_ball_hamiltonian(f, phases);
  const double top = s.solver.values[3], next = s.solver.values[4];
  const ball::Arb tau = ball::parse_decimal(ball::decimal_down(next - 1e-3 * (next - top), 12));
  const ball::LevelProof wrong = ball::prove_level(h, {s.solver.vectors.middleCols(1, 3)}, tau, classes, 2, phases);
  CHECK_FALSE(wrong.separated);
  // The right basis at the right shift is proved, T1.
  const double top3 = s.solver.values[2], next3 = s.solver.values[3];
  const ball::Arb tau3 = ball::parse_decimal(ball::decimal_down(next3 - 1e-3 * (next3 - top3), 12));
  const ball::LevelProof right = ball::prove_level(h, {s.solver.vectors.leftCols(3)}, tau3, classes, 2, phases);
  CHECK(right.separated);
  CHECK(right.labelled);
  CHECK(right.content == branching(2).multiplicity);
}
