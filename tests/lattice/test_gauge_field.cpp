#include "cubemono/lattice/gauge_field.h"
#include "test_support.h"

using namespace cubemono;

TEST_CASE("link flux coefficients: integer formulas equal the GMP evaluation of A", "[gauge_field]") {
  for (int nd = 2; nd <= 11; ++nd) {
    CubeLattice l = cube_lattice(nd);
    std::vector<long long> c = link_flux_coefficients(l);
    std::vector<Rational> r = link_flux_coefficients_rational(l);
    REQUIRE(c.size() == r.size());
    const long scale = 4L * l.n * l.n;
    for (std::size_t e = 0; e < c.size(); ++e) {
      INFO("N_d = " << nd << ", link " << e);
      CHECK(Rational(r[e] * scale) == Rational(static_cast<long>(c[e])));
    }
  }
}

TEST_CASE("the side-face gauge matches the top and bottom gauges along the horizontal edges", "[gauge_field]") {
  // At z = 1/2, [(1/2 - z) + 1/4] = 1/4 = -y/2 at y = -1/2: the tangential components agree, so
  // evaluating a top-edge link either way gives the same phase.
  for (int nd : {3, 6}) {
    CubeLattice l = cube_lattice(nd);
    const long n = l.n;
    std::vector<Rational> r = link_flux_coefficients_rational(l);
    for (std::size_t e = 0; e < l.links.size(); ++e) {
      const auto& a = l.sites[l.links[e][0]];
      if (l.link_axis[e] != 0 || a[1] != 0 || (a[2] != n && a[2] != 0)) continue;
      Rational side = a[2] == n ? make_rational(1, 4) : make_rational(-1, 4);  // A_s at the edge, ds = dx
      CHECK(r[e] == side / n);
    }
  }
}

TEST_CASE("every plaquette carries B/(N_d-1)^2 for integer M, odd and even N_d", "[gauge_field]") {
  for (int nd : {2, 3, 4, 5, 8, 13}) {
    CubeLattice l = cube_lattice(nd);
    for (long M : {0L, 1L, 2L, 5L, 12L, 30L}) {
      GaugeField f = gauge_field(l, Rational(M));
      INFO("N_d = " << nd << ", M = " << M);
      CHECK(failing_plaquettes(f).empty());
      CHECK(flux_checks(f).holds());
    }
  }
}

TEST_CASE("non-integer M fails exactly at the seam plaquette of the cut", "[gauge_field]") {
  for (int nd : {3, 6, 9}) {
    CubeLattice l = cube_lattice(nd);
    for (Rational M : {make_rational(1, 2), make_rational(7, 5), make_rational(1, 6)}) {
      GaugeField f = gauge_field(l, M);
      std::vector<int> bad = failing_plaquettes(f);
      INFO("N_d = " << nd << ", M = " << to_string(M));
      REQUIRE(bad.size() == 1);
      CHECK(l.plaquette_face[bad[0]] == 5);                         // x = -1/2
      CHECK(plaquette_description(l, bad[0]).find("(X,Y,Z)=(0,0,") != std::string::npos);  // at the seam s = 0
      CHECK(flux_checks(f).checks()[0].fails());
    }
  }
  // M = 3/2 is a half-integer multiple: 6B = 3 pi, not in 2 pi Z, so it fails too.
  GaugeField f = gauge_field(cube_lattice(4), make_rational(3, 2));
  CHECK(failing_plaquettes(f).size() == 1);
}

TEST_CASE("Dirac quantization is derived: B in (pi/3) Z for every N_d", "[gauge_field]") {
  for (int nd = 2; nd <= 12; ++nd) {
    CubeLattice l = cube_lattice(nd);
    DiracCondition d = derive_dirac_condition(l);
    INFO("N_d = " << nd);
    // Stokes: the plaquettes tile the closed surface, each carrying B/(N_d-1)^2, so the total flux
    // is (number of plaquettes)/(N_d-1)^2 B, counted here from the lattice; the seam's winding and
    // the one constraining plaquette's defect must both equal it (the flux a closed surface leaks).
    const Rational total = Rational(static_cast<long>(l.plaquettes.size())) / Rational((nd - 1) * (nd - 1));
    CHECK(total == 6);
    CHECK(d.belt_winding == total);
    REQUIRE(d.constraints.size() == 1);
    CHECK(abs(d.constraints[0]) == total);
    // Dirac: 2 pi / (total B / pi) is the quantum, B in (2/total) pi Z = (pi/3) Z.
    CHECK(d.quantum_over_pi == Rational(2) / total);
  }
}

TEST_CASE("phase helpers", "[gauge_field]") {
  CHECK(reduce_phase(-1, 5) == 9);
  CHECK(reduce_phase(23, 5) == 3);
  CHECK(pi_multiple_text(make_rational(1, 3)) == "pi/3");
  CHECK(pi_multiple_text(make_rational(-2, 3)) == "-2pi/3");
  CHECK(pi_multiple_text(Rational(1)) == "pi");
  CHECK(pi_multiple_text(Rational(0)) == "0");
  GaugeField f = gauge_field(cube_lattice(4), Rational(3));
  CHECK(f.phase_over_pi(f.flux_per_plaquette()) == make_rational(1, 9));  // B/9 = pi/9
}
