// The surfaces' symmetry sectors: each an orthonormal eigenspace of the vertex rotation with the
// eigenvalue it claims (checked by applying the operator's sparse matrix, a different code path
// from the orbit construction), together the whole space, mirrored pairs mapped onto each other
// by W; the irrep rows, each checked with every stored operator (the rows' construction follows
// the generators orbit by orbit); and the spectrum solved by sectors or rows equal to the full
// matrix's, manifold by manifold, with the same labels.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/spectrum/surface_sectors.h"
#include "cubemono/spectrum/surface_spectrum.h"
#include "cubemono/surface/surface_hamiltonian.h"

using namespace cubemono;


TEST_CASE("the surface sectors are the vertex rotation's eigenspaces, mirrored where O and I invert it", "[surface]") {
  for (const char* surface : {"tetrahedron", "octahedron", "icosahedron"})
    for (long M : {0L, 3L, 4L, 5L}) {
      INFO(surface << " M = " << M);
      const auto solid = cached_platonic_solid(surface);
      const auto mesh = std::make_shared<const SurfaceMesh>(surface_mesh(solid, 13));
      const SurfaceGaugeField f = surface_gauge_field(mesh, make_rational(M));
      const SurfaceGroup g = surface_group(*solid);
      const std::vector<SurfaceRotation> ops = surface_rotations(f, g);
      const SurfaceSectorOperators which = surface_sector_operators(*solid, g);
      CHECK(which.order == solid->vertex_valence());
      // T's C3 is not conjugate to its inverse; O's C4 and I's C5 are.
      CHECK((which.mirror >= 0) == (std::string(surface) != "tetrahedron"));
      const std::vector<Sector> sectors = surface_symmetry_sectors(f, g, ops);
      const auto& u = ops[static_cast<std::size_t>(which.rotation)];
      const SparseComplex um = phased_permutation_matrix(u.image, u.phase, f.D);
      const SparseComplex h = build_surface_hamiltonian(f);
      const Eigen::Index n = static_cast<Eigen::Index>(mesh->site_count());
      Eigen::Index total = 0;
      for (std::size_t s = 0; s < sectors.size(); ++s) {
        const Eigen::MatrixXcd b(sectors[s].basis);
        total += b.cols();
        // lambda^k = (-1)^M.
        CHECK(std::abs(std::pow(sectors[s].eigenvalue, which.order) - (M % 2 ? -1.0 : 1.0)) < 1e-12);
        // Orthonormal, an eigenspace of U, invariant under H (the last is what the solver needs).
        CHECK((b.adjoint() * b - Eigen::MatrixXcd::Identity(b.cols(), b.cols())).norm() < 1e-12);
        CHECK((Eigen::MatrixXcd(um * b) - sectors[s].eigenvalue * b).norm() < 1e-11);
        const Eigen::MatrixXcd hb = h * b;
        CHECK((hb - b * (b.adjoint() * hb)).norm() < 1e-9 * std::max(1.0, hb.norm()));
        // About a k-th of the space (the sites on the axis aside), a half of that for W's halves.
        const double share = static_cast<double>(n) / which.order / (sectors[s].c2x_eigenvalue != 0 ? 2.0 : 1.0);
        CHECK(std::abs(static_cast<double>(b.cols()) / share - 1.0) < 0.15);
        if (sectors[s].mirror_of >= 0) {
          const Eigen::MatrixXcd src(sectors[static_cast<std::size_t>(sectors[s].mirror_of)].basis);
          const Eigen::MatrixXcd image = sectors[s].mirror * src;
          CHECK(src.cols() == b.cols());
          CHECK((image - b * (b.adjoint() * image)).norm() < 1e-11);
          CHECK(std::abs(sectors[s].eigenvalue - std::conj(sectors[static_cast<std::size_t>(sectors[s].mirror_of)].eigenvalue)) < 1e-12);
        }
      }
      CHECK(total == n);
      // Pairwise orthogonal: the sectors are different eigenspaces, or W's two halves of one.
      for (std::size_t s = 0; s < sectors.size(); ++s)
        for (std::size_t r = s + 1; r < sectors.size(); ++r)
          CHECK(Eigen::MatrixXcd(sectors[s].basis.adjoint() * sectors[r].basis).norm() < 1e-12);
    }
}

TEST_CASE("the surface irrep rows are one row of each irrep of 2G, checked with all |2G| operators", "[surface]") {
  for (const char* surface : {"tetrahedron", "octahedron", "icosahedron", "cube"})
    for (long M : {0L, 3L, 4L, 5L}) {
      INFO(surface << " M = " << M);
      const auto solid = cached_platonic_solid(surface);
      const auto mesh = std::make_shared<const SurfaceMesh>(surface_mesh(solid, 13));
      const SurfaceGaugeField f = surface_gauge_field(mesh, make_rational(M));
      const SurfaceGroup g = surface_group(*solid);
      const std::vector<SurfaceRotation> ops = surface_rotations(f, g);
      const IrrepRowGroup group = surface_irrep_row_group(*solid, g, M);
      const std::vector<Sector> sectors = surface_irrep_sectors(f, g, ops);
      const auto& u = ops[static_cast<std::size_t>(group.row_element)];
      const SparseComplex um = phased_permutation_matrix(u.image, u.phase, f.D);
      const SparseComplex h = build_surface_hamiltonian(f);
      const Eigen::Index n = static_cast<Eigen::Index>(mesh->site_count());
      const double order = static_cast<double>(g.table.order());
      // The operators' traces, tr U(g): the phases at the sites each fixes (from the stored
      // operators, not from the generators the rows are built with).
      std::vector<std::complex<double>> trace(ops.size(), 0.0);
      for (std::size_t e = 0; e < ops.size(); ++e)
        for (Eigen::Index i = 0; i < n; ++i)
          if (ops[e].image[static_cast<std::size_t>(i)] == i) trace[e] += unit_phase(ops[e].phase[static_cast<std::size_t>(i)], f.D);
      CHECK(represented_states(sectors) == static_cast<std::size_t>(n));
      double dimensions = 0;  // sum of d_Gamma over the irreps that occur
      for (const Sector& s : sectors) {
        INFO("row of " << s.irrep);
        const auto at = std::find(group.irrep_names.begin(), group.irrep_names.end(), s.irrep);
        REQUIRE(at != group.irrep_names.end());
        const std::vector<std::complex<double>>& chi = group.characters[static_cast<std::size_t>(at - group.irrep_names.begin())];
        CHECK(std::abs(chi[static_cast<std::size_t>(g.table.identity)] - static_cast<double>(s.multiplicity)) < 1e-12);
        dimensions += s.multiplicity;
        const Eigen::MatrixXcd b(s.basis);
        // Orthonormal, an eigenspace of the row element's U, invariant under H.
        CHECK((b.adjoint() * b - Eigen::MatrixXcd::Identity(b.cols(), b.cols())).norm() < 1e-12);
        CHECK((Eigen::MatrixXcd(um * b) - s.eigenvalue * b).norm() < 1e-11);
        const Eigen::MatrixXcd hb = h * b;
        CHECK((hb - b * (b.adjoint() * hb)).norm() < 1e-9 * std::max(1.0, hb.norm()));
        // The irrep's character projector from all |2G| operators leaves the row as it is, and its
        // dimension is the irrep's multiplicity, (1/|G|) sum_g chi(g)^* tr U(g).
        Eigen::MatrixXcd projected = Eigen::MatrixXcd::Zero(n, b.cols());
        std::complex<double> multiplicity = 0;
        for (std::size_t e = 0; e < ops.size(); ++e) {
          projected += std::conj(chi[e]) * Eigen::MatrixXcd(phased_permutation_matrix(ops[e].image, ops[e].phase, f.D) * b);
          multiplicity += std::conj(chi[e]) * trace[e];
        }
        CHECK((projected * (s.multiplicity / order) - b).norm() < 1e-10);
        CHECK(std::abs(multiplicity / order - static_cast<double>(b.cols())) < 1e-9);
      }
      // The rows together solve (sum d_Gamma) / |G| of the space, |G| the rotation group's order.
      CHECK(static_cast<double>(solved_states(sectors)) / static_cast<double>(n) == Approx(dimensions / (order / 2)).margin(0.03));
      for (std::size_t s = 0; s < sectors.size(); ++s)
        for (std::size_t r = s + 1; r < sectors.size(); ++r)
          CHECK(Eigen::MatrixXcd(sectors[s].basis.adjoint() * sectors[r].basis).norm() < 1e-12);
    }
}

TEST_CASE("the surface spectrum by sectors and by irrep rows is the full matrix's, manifold by manifold", "[surface]") {
  for (const char* surface : {"tetrahedron", "octahedron", "icosahedron"})
    for (long M : {4L, 5L})
      for (SolverMethod method : {SolverMethod::Sectors, SolverMethod::Rows}) {
      INFO(surface << " M = " << M << (method == SolverMethod::Rows ? " by rows" : " by sectors"));
      const int nd = std::string(surface) == "icosahedron" ? 24 : 36;  // well above the dense limit
      const SurfaceSpectrum a = surface_spectrum(surface, M, nd, 6, {}, false, method);
      const SurfaceSpectrum b = surface_spectrum(surface, M, nd, 6, {}, false, SolverMethod::Full);
      REQUIRE(a.solver.status == SolverStatus::Converged);
      REQUIRE(b.solver.status == SolverStatus::Converged);
      CHECK(a.solver.detail.find("per symmetry sector") != std::string::npos);
      CHECK((a.solver.detail.find("one row of each irrep") != std::string::npos) == (method == SolverMethod::Rows));
      REQUIRE(a.manifolds.size() == b.manifolds.size());
      for (std::size_t m = 0; m < a.manifolds.size(); ++m) {
        // Both solvers' residual target is 1e-8 relative (EigenOptions::tolerance); the energies
        // agree to within the sum of the two manifolds' bounds, 1e-7 relative is far above it.
        CHECK(a.manifolds[m].energy == Approx(b.manifolds[m].energy).epsilon(1e-7));
        CHECK(a.manifolds[m].degeneracy == b.manifolds[m].degeneracy);
        CHECK(a.manifolds[m].label == b.manifolds[m].label);
      }
    }
}

TEST_CASE("the tetrahedron's exactly degenerate manifolds by sectors: orthonormal vectors, the full matrix's labels", "[surface]") {
  // M = 5, N_d = 19 (the Table III analogue's column): each sector holds exact pairs from two
  // different irreps (the flat tetrahedron's accidental degeneracy), which a one-vector Lanczos
  // block can return twice along one vector; the copy must be dropped and the partner found.
  const SurfaceSpectrum a = surface_spectrum("tetrahedron", 5, kSurfaceTableNd, 10, {}, true);
  const SurfaceSpectrum b = surface_spectrum("tetrahedron", 5, kSurfaceTableNd, 10, {}, false, SolverMethod::Full);
  REQUIRE(a.solver.status == SolverStatus::Converged);
  const Eigen::MatrixXcd& v = a.solver.vectors;
  CHECK((v.adjoint() * v - Eigen::MatrixXcd::Identity(v.cols(), v.cols())).cwiseAbs().maxCoeff() < 1e-10);
  REQUIRE(a.manifolds.size() == b.manifolds.size());
  for (std::size_t m = 0; m < a.manifolds.size(); ++m) {
    INFO("manifold " << m + 1 << ": " << a.manifolds[m].detail);
    CHECK(a.manifolds[m].label.has_value());
    CHECK(a.manifolds[m].label == b.manifolds[m].label);
  }
}

TEST_CASE("a request ending inside the tetrahedron's degenerate level is widened, not reported as a count mismatch", "[surface]") {
  // M = 25 at N_d = 30 (the proof rule's mesh): two manifolds asked, each sector's share ends inside
  // the 26-state lowest level, whose sector thirds are near-degenerate clusters.
  const SurfaceSpectrum s = surface_spectrum("tetrahedron", 25, 30, 2);
  INFO(s.solver.detail);
  REQUIRE(s.solver.status == SolverStatus::Converged);
  REQUIRE(s.manifolds.size() == 2);
  std::size_t states = 0;
  for (const Manifold& m : s.manifolds) states += m.degeneracy;
  CHECK(states >= 26);
}
