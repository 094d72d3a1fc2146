// The surfaces' figure studies, each against a value computed another way: the vertex regions'
// sizes from the cone's rings, the cube's fan from the Hofstadter butterfly path of the paper's
// landau_levels figure, the lowest level's count from the continuum's M + 1, and the gallery's
// rotation eigenvalues from the group law (a rotation by 2 pi/k lifted to SU(2) has k-th power -1,
// acting as (-1)^M).
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <numeric>

#include "cubemono/lattice/gauge_field.h"
#include "cubemono/lattice/hamiltonian.h"
#include <Eigen/Eigenvalues>
#include "cubemono/analysis/butterfly.h"
#include "cubemono/analysis/corner_states.h"
#include "cubemono/analysis/figure_studies.h"
#include "cubemono/lattice/gauge_rotation.h"
#include "cubemono/surface/surface_hamiltonian.h"
#include "cubemono/analysis/surface_figure_studies.h"
#include "cubemono/surface/surface_rotation.h"

using namespace cubemono;

TEST_CASE("vertex regions hold the cone's rings: 1 + k + 2k + ... sites about each of V vertices") {
  struct Solid {
    const char* name;
    std::size_t vertices;
    int valence;
  };
  for (const Solid s : {Solid{"tetrahedron", 4, 3}, Solid{"octahedron", 6, 4}, Solid{"icosahedron", 12, 5}}) {
    const SurfaceMesh m = surface_mesh(cached_platonic_solid(s.name), 9);  // n = 8: balls of radius <= 3 are disjoint
    for (int r = 0; r <= 3; ++r) {
      const std::size_t ball = 1 + static_cast<std::size_t>(s.valence * r * (r + 1) / 2);  // ring j holds k j sites
      INFO(s.name << " radius " << r);
      CHECK(vertex_region(m, r).size() == s.vertices * ball);
    }
  }
}

TEST_CASE("region weights: 1 for a state on the region, the share for an even spread") {
  Eigen::MatrixXcd v = Eigen::MatrixXcd::Zero(10, 2);
  v(3, 0) = std::complex<double>(0.6, 0.8);
  v.col(1).setConstant(1 / std::sqrt(10.0));
  const auto w = region_weights(v, {1, 3, 5, 7});
  CHECK(w[0] == Approx(1.0).epsilon(1e-15));
  CHECK(w[1] == Approx(0.4).epsilon(1e-14));
}

TEST_CASE("the cube's fan is the paper's landau_levels data in units of 2 pi / 6") {
  // Two code paths: the dense solve of the continuum operator here, the Onsite butterfly scaled by
  // (N_d - 1)^2 there. Tolerance 1e-9 relative to ||H|| <= 8 (N_d-1)^2: both are backward stable.
  const int nd = 6;
  const LandauFan fan = landau_fan("cube", nd, 4);
  const auto counts = landau_level_counts(nd, 4);
  REQUIRE(fan.columns.size() == counts.size());
  CHECK(fan.area == Approx(6.0).epsilon(1e-15));
  CHECK(fan.vertices == 8);
  CHECK(fan.valence == 3);
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const FanColumn& c = fan.columns[k];
    REQUIRE(c.energies.size() == counts[k].energies.size());
    for (std::size_t i = 0; i < c.energies.size(); ++i)
      CHECK(std::abs(c.energies[i] * M_PI / 3 - counts[k].energies[i]) < 1e-9 * 8 * 25);
    CHECK(c.lll_states == counts[k].lll_states);
    CHECK(c.in_gap == counts[k].between_n1_n2);
    for (double w : c.vertex_weight) CHECK((w >= 0 && w <= 1 + 1e-12));
  }
}

TEST_CASE("each surface's fan: the constant state at M = 0, and M + 1 states in the lowest level") {
  for (const char* s : {"tetrahedron", "octahedron", "icosahedron"}) {
    INFO(s);
    const int nd = std::string(s) == "tetrahedron" ? 13 : std::string(s) == "octahedron" ? 9 : 7;
    const LandauFan fan = landau_fan(s, nd, 4);
    CHECK(fan.sites == surface_mesh_site_count(*cached_platonic_solid(s), nd));
    CHECK(std::abs(fan.columns[0].energies[0]) < 1e-9);
    for (const FanColumn& c : fan.columns) {
      INFO("M = " << c.M);
      CHECK(c.lll_states == c.M + 1);  // the continuum's lowest level on a sphere-like surface
      // The weights of all states add up to the region's size (the eigenvectors are a unitary basis).
      const double total = std::accumulate(c.vertex_weight.begin(), c.vertex_weight.end(), 0.0);
      CHECK(total == Approx(fan.even_share * static_cast<double>(fan.sites)).epsilon(1e-10));
    }
  }
}

TEST_CASE("the gallery's states are eigenvectors of the vertex rotation with lambda^k = (-1)^M") {
  for (const char* s : {"tetrahedron", "octahedron", "icosahedron"}) {
    for (long M : {1L, 2L}) {
      INFO(s << " M = " << M);
      const SurfaceGalleryStudy g = surface_gallery_study(s, M, 6, 4);
      std::size_t states = 0;
      for (const auto& m : g.manifolds) {
        REQUIRE(m.states.size() == m.manifold.degeneracy);
        std::complex<double> trace = 0;
        for (const auto& st : m.states) {
          CHECK(st.psi.norm() == Approx(1.0).epsilon(1e-12));
          CHECK(std::abs(std::abs(st.lambda) - 1) < 1e-9);
          CHECK(std::abs(std::pow(st.lambda, g.generator_valence) - std::pow(-1.0, static_cast<double>(M))) < 1e-8);
          trace += st.lambda;
        }
        // Their sum is the character of the generator's class, which the labels read from the traces.
        bool found = false;
        for (const auto& t : m.manifold.traces) found = found || std::abs(t - trace) < 1e-8;
        CHECK(found);
        states += m.states.size();
      }
      CHECK(states >= 4);
    }
  }
}

namespace {

// The states of `ms` whose energies over M (in units of 2 pi / A) lie in the counted window
// (7/2, 9/2), the lowest first, up to `limit` states: their number, mean and the manifolds' multiplicities.
struct Window {
  std::size_t states = 0;
  double mean = 0;
  std::vector<std::vector<long>> multiplicities;
};
Window in_window(const std::vector<Manifold>& ms, double unit, long M, std::size_t limit = 1000) {
  Window w;
  for (const Manifold& m : ms) {
    const double x = m.energy / unit / static_cast<double>(M);
    if (x <= 3.5 || x >= 4.5 || w.states >= limit) continue;
    w.states += m.degeneracy;
    w.mean += x * static_cast<double>(m.degeneracy);
    w.multiplicities.push_back(m.multiplicity);
  }
  if (w.states) w.mean /= static_cast<double>(w.states);
  return w;
}

// E(h) = E0 + c h^2 through two lattices: E0.
double richardson(double e1, int nd1, double e2, int nd2) {
  const double h1 = 1.0 / (nd1 - 1), h2 = 1.0 / (nd2 - 1);
  return (e2 * h1 * h1 - e1 * h2 * h2) / (h1 * h1 - h2 * h2);
}

}  // namespace

TEST_CASE("the cone prediction: nu and the first shifted level of each solid, exactly") {
  CHECK(cone_nu(*cached_platonic_solid("tetrahedron")) == make_rational(2));
  CHECK(cone_nu(*cached_platonic_solid("cube")) == make_rational(4, 3));
  CHECK(cone_nu(*cached_platonic_solid("octahedron")) == make_rational(3, 2));
  CHECK(cone_nu(*cached_platonic_solid("icosahedron")) == make_rational(6, 5));
  // m >= 0 are the plane's Landau levels; m = -1 is shifted by 2 nu.
  const Rational nu = make_rational(4, 3);
  CHECK(cone_level(nu, 1, 3) == make_rational(3));
  CHECK(cone_level(nu, 0, -1) == make_rational(11, 3));
  CHECK(cone_level(nu, 1, -2) == make_rational(3) + 4 * nu);
  const LandauFan tiny = landau_fan("octahedron", 4, 1);
  CHECK(tiny.predicted_in_gap == 6);
  CHECK(landau_fan("icosahedron", 4, 1).predicted_in_gap == 0);
}

TEST_CASE("the cube's in-gap octet is the m = -1 cone state at 11/3 M, with the corner representation of winding 1") {
  // At M = 30 (l_B = 0.18: the eight rings of radius sqrt(8/3) l_B barely touch) on N_d = 18 and 26;
  // the window holds eight states on both, and their mean extrapolates at O(h^2) to 11/3. Tolerance
  // 2e-3: the h^4 term, 1.6e-4 measured at these sizes, and the rings' overlap.
  const long M = 30;
  const double unit = M_PI / 3;
  SpectrumOptions so;
  so.keep_vectors = false;
  Window w[2];
  const int nds[2] = {18, 26};
  for (int k = 0; k < 2; ++k) {
    const SpectrumResult s = lowest_manifolds(M, nds[k], 45, so);
    REQUIRE(s.solver.status == SolverStatus::Converged);
    w[k] = in_window(s.manifolds, unit, M);
    CHECK(w[k].states == 8);
  }
  CHECK(std::abs(richardson(w[0].mean, nds[0], w[1].mean, nds[1]) - 11.0 / 3) < 2e-3);
  // Their irreps: the representation induced from a corner's stabilizer with one unit of winding
  // (corner_states.h, exact), for even and odd M.
  for (long m : {27L, 28L, 30L}) {
    INFO("M = " << m);
    const SpectrumResult s = lowest_manifolds(m, 18, 45, so);
    REQUIRE(s.solver.status == SolverStatus::Converged);
    const Window ww = in_window(s.manifolds, unit, m);
    REQUIRE(ww.states == 8);
    std::vector<long> total(ww.multiplicities.front().size(), 0);
    for (const auto& mult : ww.multiplicities)
      for (std::size_t i = 0; i < mult.size(); ++i) total[i] += mult[i];
    const GaugeField f = gauge_field(make_rational(m), 18);
    CHECK(total == corner_prediction(f, gauge_rotations(f)).induced[1].multiplicity);
  }
}

TEST_CASE("the octahedron's six in-gap states are the m = -1 cone state at 4 M") {
  // N_d = 13 and 21, M = 30; tolerance 1e-2: the h^4 term, 7e-3 measured at these sizes (N_d = 17
  // and 33 give 3.9985).
  const long M = 30;
  const double unit = 2 * M_PI / surface_area(*cached_platonic_solid("octahedron"));
  Window w[2];
  const int nds[2] = {13, 21};
  for (int k = 0; k < 2; ++k) {
    const SurfaceSpectrum s = surface_spectrum("octahedron", M, nds[k], 60);
    REQUIRE(s.solver.status == SolverStatus::Converged);
    // The lowest six in the window (on N_d = 13 the n = 2 level's lowest states reach 4.41 M).
    w[k] = in_window(s.manifolds, unit, M, 6);
    CHECK(w[k].states == 6);
    if (k == 1) CHECK(in_window(s.manifolds, unit, M).states == 6);
  }
  CHECK(std::abs(richardson(w[0].mean, nds[0], w[1].mean, nds[1]) - 4.0) < 1e-2);
}

TEST_CASE("the corner octets: the paper's in-gap corner state at M = 24 on the N_d = 12 cube, and none on the torus's levels", "[figures]") {
  // The paper's caption: a corner state at E = -3.77 (pure hopping, N_d = 12, M = 24), which its
  // comparison with the 22 x 33 torus finds in a gap of the torus.
  const auto cube = corner_weighted_butterfly(12, 24, 24);
  const auto torus = torus_butterfly(22, 33, 0, 24);
  const double threshold = 2 * even_corner_share(12);
  const auto octets = corner_octets(cube, torus, threshold, 2e-3);
  REQUIRE(octets.size() % 8 == 0);
  REQUIRE_FALSE(octets.empty());
  bool found = false;
  for (std::size_t i = 0; i < octets.size(); i += 8) found = found || std::abs(octets[i].energy + 3.77) < 0.005;
  CHECK(found);
  for (const auto& s : octets) {
    CHECK(s.M == 24);
    CHECK(s.corner_weight > 0);
    CHECK(s.torus_distance > 2e-3);
  }
  // All eigenpairs by sectors (the corner weights' path) against the whole matrix solved densely.
  const GaugeField f = gauge_field(make_rational(24), 12);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> dense(Eigen::MatrixXcd(build_hamiltonian(f, HamiltonianKind::Hofstadter)));
  REQUIRE(static_cast<std::size_t>(dense.eigenvalues().size()) == cube.front().energies.size());
  for (std::size_t k = 0; k < cube.front().energies.size(); ++k) CHECK(std::abs(cube.front().energies[k] - dense.eigenvalues()[static_cast<Eigen::Index>(k)]) < 1e-9);
}
