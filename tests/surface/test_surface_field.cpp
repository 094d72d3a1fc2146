// The tree/co-tree gauge field and the gauge-modified rotations on the triangle-faced solids:
// exact fluxes, the Dirac condition derived at the named root plaquette, the operators commuting
// with the double-precision H as matrices (an independent path from the exact link equation),
// the group law of 2G on all pairs, and a wrong constant caught.
#include <catch2/catch.hpp>

#include <complex>

#include "cubemono/surface/surface_hamiltonian.h"
#include "cubemono/surface/surface_rotation.h"

using namespace cubemono;

namespace {

std::shared_ptr<const SurfaceMesh> mesh(const char* name, int nd) {
  return std::make_shared<const SurfaceMesh>(surface_mesh(cached_platonic_solid(name), nd));
}

SparseComplex operator_of(const SurfaceGaugeField& f, const SurfaceRotation& u) {
  std::vector<Eigen::Triplet<std::complex<double>>> t;
  for (std::size_t i = 0; i < u.image.size(); ++i)
    t.emplace_back(u.image[i], static_cast<int>(i), unit_phase(u.phase[static_cast<std::size_t>(u.image[i])], f.D));
  SparseComplex m(static_cast<Eigen::Index>(u.image.size()), static_cast<Eigen::Index>(u.image.size()));
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

}  // namespace

TEST_CASE("every plaquette carries 2 pi M / P exactly for integer M", "[surface]") {
  for (const char* name : {"tetrahedron", "octahedron", "icosahedron"})
    for (int nd : {3, 6})
      for (long M : {0L, 1L, 2L, 5L, -3L}) {
        INFO(name << " N_d = " << nd << " M = " << M);
        const SurfaceGaugeField f = surface_gauge_field(mesh(name, nd), make_rational(M));
        for (const Check& c : surface_flux_checks(f).checks()) {
          INFO(c.name << ": " << c.detail);
          CHECK(c.holds());
        }
      }
}

TEST_CASE("a non-integer M fails at the root plaquette only: the Dirac condition derived", "[surface]") {
  for (const char* name : {"tetrahedron", "octahedron", "icosahedron"}) {
    const auto m = mesh(name, 5);
    const SurfaceDiracCondition d = derive_surface_dirac_condition(*m);
    CHECK(d.incidence_cancels);
    CHECK(d.quantum_over_pi == make_rational(2, static_cast<long>(m->solid->faces.size())));
    for (const Rational& M : {make_rational(1, 2), make_rational(7, 3), make_rational(-1, 5)}) {
      const SurfaceGaugeField f = surface_gauge_field(m, M);
      const std::vector<int> failing = failing_surface_plaquettes(f);
      REQUIRE(failing.size() == 1);
      CHECK(failing.front() == f.root_plaquette);
      // The root carries Phi - 2 pi M: its error is -2 pi M mod 2 pi.
      const long long error = reduce_phase(plaquette_phase(f, f.root_plaquette) - f.flux_per_plaquette(), f.D);
      CHECK(error == reduce_phase(-2 * M.get_num().get_si() * (f.D / M.get_den().get_si()), f.D));
      CHECK(error != 0);
      CHECK_FALSE(surface_flux_checks(f).holds());
      CHECK_THROWS_WITH(surface_rotations(f, surface_group(*m->solid)), Catch::Contains("not an integer"));
    }
  }
}

TEST_CASE("the gauge-modified rotations of 2T, 2O, 2I commute with H and obey the group law", "[surface]") {
  for (const char* name : {"tetrahedron", "octahedron", "icosahedron"})
    for (int nd : {4, 5})
      for (long M : {0L, 1L, 2L, 3L}) {
        INFO(name << " N_d = " << nd << " M = " << M);
        const auto m = mesh(name, nd);
        const SurfaceGroup g = surface_group(*m->solid);
        const SurfaceGaugeField f = surface_gauge_field(m, make_rational(M));
        const auto ops = surface_rotations(f, g);
        for (const Check& c : surface_rotation_checks(f, g, ops).checks()) {
          INFO(c.name << ": " << c.detail);
          CHECK(c.holds());
        }
        // All pairs, not only by the generators.
        long bad = 0;
        for (std::size_t a = 0; a < ops.size(); ++a)
          for (std::size_t b = 0; b < ops.size(); ++b) {
            const auto ab = compose_site_action(ops[a], ops[b], f.D);
            const auto& expected = ops[static_cast<std::size_t>(g.table.multiply(static_cast<int>(a), static_cast<int>(b)))];
            bad += ab.image != expected.image || ab.phase != expected.phase;
          }
        CHECK(bad == 0);
        // As double-precision matrices: ||H U - U H|| at rounding level (tolerance 1e-9 ||H||:
        // H's entries are rounded once, ~1e-16 relative, and each product row sums <= 7 terms).
        const SparseComplex h = build_surface_hamiltonian(f);
        const double scale = 8.0 * m->n * m->n;
        for (std::size_t e = 0; e < ops.size(); e += 7) {
          const SparseComplex u = operator_of(f, ops[e]);
          CHECK(SparseComplex(h * u - u * h).norm() < 1e-9 * scale);
        }
      }
}

TEST_CASE("a generator off by a one-dimensional character breaks the checks", "[surface]") {
  const auto m = mesh("tetrahedron", 4);
  const SurfaceGroup g = surface_group(*m->solid);
  const SurfaceGaugeField f = surface_gauge_field(m, make_rational(2));
  auto ops = surface_rotations(f, g);
  const int s = vertex_generator(*m->solid, g, 0);
  for (long long& p : ops[static_cast<std::size_t>(s)].phase) p = reduce_phase(p + 2 * f.D / 3, f.D);  // times omega
  CHECK_FALSE(surface_rotation_checks(f, g, ops).holds());
}
