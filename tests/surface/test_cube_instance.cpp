// The cube as one instance of the surface layer. Its SurfaceMesh, tree/co-tree field and
// gauge-modified operators are built by the code every Platonic solid uses, and checked against
// the paper's own path (cube_lattice.h, the Wu-Yang field, gauge_rotations), which shares none of
// that code: the same sites, links and oriented plaquettes; the same flux through every
// plaquette; the same site permutation for each of the 48 elements and the same gauge-invariant
// phase at every site an element fixes (which is where the free constants of the two
// constructions are decided, each by its own continuum rule); the same spectrum at every M; and
// Table III of the paper (tests/reference) reproduced by surface_spectrum("cube", ...) with the
// generic operators and sectors.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <Eigen/Eigenvalues>

#include "cubemono/lattice/gauge_field.h"
#include "cubemono/lattice/gauge_rotation.h"
#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/output/format.h"
#include "cubemono/spectrum/surface_spectrum.h"
#include "cubemono/surface/surface_hamiltonian.h"
#include "cubemono/surface/surface_lattice_checks.h"
#include "cubemono/surface/surface_rotation.h"
#include "test_support.h"

using namespace cubemono;

namespace {

// site_of[i]: the paper's lattice site at the generic site i's position (both on the unit-edge cube
// centred at 0), found by rounding the coordinates to the grid and checking they were on it.
std::vector<int> site_map(const SurfaceMesh& m, const CubeLattice& l) {
  std::vector<int> out(m.site_count());
  for (std::size_t i = 0; i < m.site_count(); ++i) {
    const auto p = m.position(static_cast<int>(i));
    int X[3];
    for (int k = 0; k < 3; ++k) {
      const double x = (p[static_cast<std::size_t>(k)] + 0.5) * l.n;
      X[k] = static_cast<int>(std::lround(x));
      REQUIRE(std::abs(x - X[k]) < 1e-9);  // double positions of exact grid points, error ~1e-15
    }
    out[i] = l.site_index(X[0], X[1], X[2]);
    REQUIRE(out[i] >= 0);
  }
  return out;
}

// A polygon read from its smallest corner, keeping the orientation.
std::vector<int> from_smallest(std::vector<int> p) {
  std::rotate(p.begin(), std::min_element(p.begin(), p.end()), p.end());
  return p;
}

}  // namespace

TEST_CASE("the cube's surface mesh is the paper's lattice: sites, links, oriented plaquettes", "[surface]") {
  const auto solid = cached_platonic_solid("cube");
  for (int nd : {2, 3, 6, 7}) {
    INFO("N_d = " << nd);
    const SurfaceMesh m = surface_mesh(solid, nd);
    for (const Check& c : mesh_checks(m).checks()) {
      INFO(c.name << ": " << c.detail);
      CHECK(c.holds());
    }
    const CubeLattice l = cube_lattice(nd);
    REQUIRE(m.site_count() == l.site_count());
    CHECK(surface_mesh_site_count(*solid, nd) == cube_site_count(nd));
    const std::vector<int> map = site_map(m, l);
    CHECK(std::set<int>(map.begin(), map.end()).size() == l.site_count());  // a bijection
    std::set<std::array<int, 2>> links, paper_links(l.links.begin(), l.links.end());
    for (const auto& e : m.links) {
      const int a = map[static_cast<std::size_t>(e[0])], b = map[static_cast<std::size_t>(e[1])];
      links.insert({std::min(a, b), std::max(a, b)});
    }
    CHECK(links == paper_links);
    std::set<std::vector<int>> plaquettes, paper_plaquettes;
    for (const auto& p : m.plaquettes)
      plaquettes.insert(from_smallest({map[static_cast<std::size_t>(p[0])], map[static_cast<std::size_t>(p[1])],
                                       map[static_cast<std::size_t>(p[2])], map[static_cast<std::size_t>(p[3])]}));
    for (const auto& p : l.plaquettes) paper_plaquettes.insert(from_smallest({p[0], p[1], p[2], p[3]}));
    CHECK(plaquettes == paper_plaquettes);  // the same squares, both counterclockwise from outside
  }
}

TEST_CASE("the cube's generic field and operators agree with the paper's Wu-Yang construction", "[surface]") {
  const auto solid = cached_platonic_solid("cube");
  for (int nd : {5, 6}) {  // n even: face centres are sites (the C4 axes fix them); n odd: they are not
    const auto mesh = std::make_shared<const SurfaceMesh>(surface_mesh(solid, nd));
    const auto lattice = std::make_shared<const CubeLattice>(cube_lattice(nd));
    const std::vector<int> map = site_map(*mesh, *lattice);
    const SurfaceGroup g = surface_group(*solid);
    for (long M : {0L, 1L, 2L, 3L, 4L, 5L}) {
      INFO("N_d = " << nd << ", M = " << M);
      const SurfaceGaugeField f = surface_gauge_field(mesh, make_rational(M));
      const GaugeField paper = gauge_field(lattice, make_rational(M));
      // Both fields pass their own checks, and their plaquette flux is one number: 2 pi M / 6 n^2.
      for (const Check& c : surface_lattice_checks("cube", make_rational(M), nd).checks()) {
        INFO(c.name << ": " << c.detail);
        CHECK(c.holds());
      }
      CHECK(failing_plaquettes(paper).empty());
      CHECK(failing_surface_plaquettes(f).empty());
      const long n = nd - 1;
      CHECK(make_rational(static_cast<long>(f.flux_per_plaquette()), static_cast<long>(f.D)) == make_rational(M, 3 * n * n));  // M < 6 n^2: no reduction

      const std::vector<SurfaceRotation> ops = surface_rotations(f, g);
      const std::vector<GaugeRotation> paper_ops = gauge_rotations(paper);
      REQUIRE(ops.size() == paper_ops.size());
      long fixed_sites = 0;
      for (std::size_t e = 0; e < ops.size(); ++e) {
        INFO("element " << e << " (" << paper_ops[e].class_name << ")");
        bool same_permutation = true, same_fixed_phase = true;
        for (std::size_t i = 0; i < mesh->site_count(); ++i) {
          const int r = ops[e].image[i];
          if (map[static_cast<std::size_t>(r)] != paper_ops[e].image[static_cast<std::size_t>(map[i])]) same_permutation = false;
          if (r != static_cast<int>(i)) continue;
          // chi at a fixed site is gauge invariant: the two constructions must give the same value mod 2.
          ++fixed_sites;
          const Rational a = make_rational(static_cast<long>(ops[e].phase[i]), static_cast<long>(f.D));
          const Rational b = make_rational(static_cast<long>(paper_ops[e].phase[static_cast<std::size_t>(map[i])]), static_cast<long>(paper.D));
          const Rational d = (a - b) / 2;
          if (!is_integer(d)) same_fixed_phase = false;
        }
        CHECK(same_permutation);
        CHECK(same_fixed_phase);
      }
      CHECK(fixed_sites > 0);
    }
  }
}

TEST_CASE("the cube's generic Hamiltonian has the paper's spectrum at every M", "[surface]") {
  const auto mesh = std::make_shared<const SurfaceMesh>(surface_mesh(cached_platonic_solid("cube"), 7));
  for (long M = 0; M <= 6; ++M) {
    INFO("M = " << M);
    const Eigen::MatrixXcd a(build_surface_hamiltonian(surface_gauge_field(mesh, make_rational(M))));
    const Eigen::MatrixXcd b(build_hamiltonian(gauge_field(make_rational(M), 7)));
    // The same operator up to the diagonal unitary of the gauge change: equal diagonals exactly,
    // equal moduli off it, and equal spectra (rounding of two Hermitian eigensolvers on a 218 x 218
    // matrix of norm ~ 8 n^2 = 288: far below 1e-9 relative).
    const Eigen::VectorXd ea = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(a).eigenvalues();
    const Eigen::VectorXd eb = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(b).eigenvalues();
    CHECK((ea - eb).cwiseAbs().maxCoeff() < 1e-9 * eb.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("Table III from the generic surface path: surface_spectrum on the cube at N_d = 18", "[surface]") {
  auto rows = test::reference_rows("table3_spectrum.txt");
  REQUIRE(rows.size() == 100);
  std::map<long, SurfaceSpectrum> columns;
  for (long M = 0; M <= 9; ++M) {
    columns[M] = surface_spectrum("cube", M, 18, 10);
    REQUIRE(columns[M].solver.status == SolverStatus::Converged);
    REQUIRE(columns[M].manifolds.size() >= 10);
    for (const Check& c : columns[M].checks.checks()) {
      INFO(c.name << ": " << c.detail);
      CHECK(c.holds());
    }
  }
  for (const auto& row : rows) {
    const long M = std::stol(row[0]);
    const Manifold& m = columns[M].manifolds[std::stoul(row[1]) - 1];
    // As the reports print it: M = 0's constant state, zero to rounding, is "0.000" either sign.
    const std::string energy = fixed(m.energy, 3);
    INFO("M = " << M << ", manifold " << row[1] << ": " << energy << " " << m.label.value_or("-") << " (" << m.degeneracy << ")");
    CHECK(energy == row[2]);
    CHECK(m.label == row[3]);
    CHECK(std::to_string(m.degeneracy) == row[4]);
  }
}
