// The claims oracle on the triangle-faced surfaces: an independent solver's labelled spectrum
// (dense diagonalization; labels by projecting with every one of the |2G| operators written out
// as dense matrices, n_i = (1/|G|) sum_g conj chi_i(g) tr(V^* U_g V)) is confirmed with and
// without its vectors, and planted errors are caught; surface claims files are read and refused
// where they do not fit the surface.
#include <filesystem>
#include <algorithm>
#include <cstdio>
#include <fstream>

#include <Eigen/Dense>

#include "cubemono/analysis/claims.h"
#include "cubemono/io/claims_file.h"
#include "cubemono/io/npy.h"
#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/spectrum/surface_spectrum.h"
#include "cubemono/surface/surface_hamiltonian.h"
#include "cubemono/surface/surface_rotation.h"
#include "independent_manifold.h"
#include "test_support.h"

using namespace cubemono;
using test::IndependentManifold;
using test::claims_from;

namespace {

std::vector<IndependentManifold> independent_surface_solver(const std::string& surface, int nd, long M, std::size_t count) {
  const auto solid = cached_platonic_solid(surface);
  const auto mesh = std::make_shared<const SurfaceMesh>(surface_mesh(solid, nd));
  const SurfaceGaugeField f = surface_gauge_field(mesh, make_rational(M));
  const SurfaceGroup g = surface_group(*solid);
  const std::vector<SurfaceRotation> ops = surface_rotations(f, g);
  const Eigen::MatrixXcd h = Eigen::MatrixXcd(build_surface_hamiltonian(f));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(h);
  const LabelTable& t = surface_label_table(surface, M);
  // The class of each element in the table's order: the table's classes are g's for T and I
  // (surface_label_table), O's through the cube's tables, not used here.
  std::vector<Eigen::MatrixXcd> u;
  for (const SurfaceRotation& op : ops) u.push_back(test::dense_operator(op.image, op.phase, f.D));
  return test::grouped_manifolds(es, count, [&](const Eigen::MatrixXcd& v) {
    std::vector<long> multiplicity(t.irrep_names.size(), 0);
    for (std::size_t irrep = 0; irrep < t.irrep_names.size(); ++irrep) {
      std::complex<double> s = 0;
      for (std::size_t e = 0; e < ops.size(); ++e)
        s += std::conj(t.values[irrep][static_cast<std::size_t>(g.class_of[e])]) * (v.adjoint() * u[e] * v).trace();
      multiplicity[irrep] = std::lround(s.real() / static_cast<double>(ops.size()));
    }
    return irrep_label(t, multiplicity);
  });
}

// A double as text that reads back as the same double.
std::string round_trip(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

}  // namespace

TEST_CASE("surface claims: an independent solver's labels are confirmed on the tetrahedron and icosahedron", "[claims]") {
  // 2T at M = 3 (spinorial), T at M = 6 (whole multi-irrep levels, the flat tetrahedron's exact
  // degeneracy; M = 4 at this N_d splits its LLL by 1e-12, too little for a bound), 2I at M = 5
  // (the LLL one I5/2), I at M = 2.
  for (const auto& [surface, nd, M] : {std::tuple<const char*, int, long>{"tetrahedron", 7, 3}, {"tetrahedron", 7, 6},
                                       {"icosahedron", 5, 5}, {"icosahedron", 5, 2}}) {
    INFO(surface << " N_d = " << nd << " M = " << M);
    const auto ms = independent_surface_solver(surface, nd, M, 5);
    if (std::string(surface) == "icosahedron" && M == 5) REQUIRE(ms[0].label == "I5/2");
    for (bool vectors : {false, true}) {
      test::check_confirmed(judge_claims(claims_from(surface, nd, M, ms, vectors), 0), vectors);
    }
  }
}

TEST_CASE("surface claims: a wrong label, vectors of another manifold and a dropped multiplet are caught", "[claims]") {
  const auto ms = independent_surface_solver("tetrahedron", 7, 3, 4);
  {
    // The vectors of manifold 2 claimed for manifold 1, with manifold 1's label: the label from
    // the vectors is judged on their span, which is not a certified manifold's.
    ClaimSet c = claims_from("tetrahedron", 7, 3, ms, true);
    const std::string wrong = ms[1].label != ms[0].label ? ms[1].label : ms[2].label;
    c.claims[0].label = wrong;
    const ClaimsReport r = judge_claims(c, 0);
    CHECK(r.verdict() == Verdict::Fails);
    CHECK(r.findings[0].label == Verdict::Fails);
    REQUIRE(r.findings[0].vectors.has_value());
    CHECK(*r.findings[0].vectors == Verdict::Fails);
    CHECK(r.findings[0].vector_label == std::optional<std::string>(ms[0].label));
  }
  {
    ClaimSet c = claims_from("tetrahedron", 7, 3, ms, false);
    c.claims.erase(c.claims.begin() + 1);
    const ClaimsReport r = judge_claims(c, 0);
    CHECK(r.verdict() == Verdict::Fails);
    CHECK(r.unclaimed == std::vector<std::size_t>{1});
  }
}

TEST_CASE("surface labels parse as they are printed, and what does not fit the surface is refused", "[claims]") {
  // 2T's irreps (A, 1E, 2E, T, E1/2, 1F3/2, 2F3/2): a name that begins with a digit takes a
  // multiplicity set off by a space, as irrep_label prints it.
  const LabelTable& t = surface_label_table("tetrahedron", 4);
  const std::vector<long> m = parse_label("tetrahedron", 4, "2 1E+T+2E");
  CHECK(irrep_label(t, m) == "2 1E+2E+T");
  CHECK(parse_label("tetrahedron", 4, irrep_label(t, m)) == m);
  CHECK(parse_label("tetrahedron", 4, "2T")[3] == 2);
  CHECK_THROWS_WITH(parse_label("tetrahedron", 4, "21E"), Catch::Contains("'21E'"));
  CHECK_THROWS_WITH(parse_label("icosahedron", 4, "E"), Catch::Contains("'E' is not an irrep of I"));
  // For even M only the irreps of G itself: the spinorial ones of 2G are refused.
  CHECK_THROWS_WITH(parse_label("icosahedron", 4, "I5/2"), Catch::Contains("'I5/2' is not an irrep of I"));
  CHECK(parse_label("icosahedron", 5, "I5/2")[static_cast<std::size_t>(std::find(surface_label_table("icosahedron", 5).irrep_names.begin(),
                                                                                 surface_label_table("icosahedron", 5).irrep_names.end(), "I5/2") -
                                                                       surface_label_table("icosahedron", 5).irrep_names.begin())] == 1);

  const auto ms = independent_surface_solver("tetrahedron", 7, 6, 1);
  ClaimSet c = claims_from("tetrahedron", 7, 6, ms, false);
  c.kind = HamiltonianKind::Hofstadter;
  CHECK_THROWS_WITH(check_claims(c), Catch::Contains("hofstadter"));
  c = claims_from("tetrahedron", 300, 6, ms, false);
  CHECK_THROWS_WITH(check_claims(c), Catch::Contains("Nd 300"));
  c = claims_from("dodecahedron", 7, 6, ms, false);
  CHECK_THROWS_WITH(check_claims(c), Catch::Contains("dodecahedron"));
  c = claims_from("tetrahedron", 8, 6, ms, true);  // the N_d = 7 vectors on the N_d = 8 mesh
  CHECK_THROWS_WITH(check_claims(c), Catch::Contains("tetrahedron mesh has 100 sites"));

  // Files: the surface key read, and a surface that is not meshed refused by the reader.
  const auto dir = std::filesystem::temp_directory_path() / ("cubemono_surface_claims_" + std::to_string(test::rng()()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "v.npy", std::ios::binary) << npy_bytes(ms[0].vectors);
  std::ofstream(dir / "good.json") << R"({"surface": "tetrahedron", "M": 6, "Nd": 7, "hamiltonian": "continuum", "manifolds": [
      {"energy": )" + round_trip(ms[0].energy) + R"(, "degeneracy": )" + std::to_string(ms[0].degeneracy) + R"(, "label": ")" +
                                        ms[0].label + R"(", "vectors": "v.npy"}]})";
  const ClaimSet read = read_claims((dir / "good.json").string());
  CHECK(read.surface == "tetrahedron");
  CHECK(judge_claims(read, 0).findings[0].verdict() == Verdict::Holds);
  std::ofstream(dir / "bad.json") << R"({"surface": "dodecahedron", "M": 4, "Nd": 7, "hamiltonian": "continuum", "manifolds": [
      {"energy": 1.0, "degeneracy": 1, "label": "A"}]})";
  CHECK_THROWS_WITH(read_claims((dir / "bad.json").string()), Catch::Contains("surface: 'dodecahedron'"));
  std::ofstream(dir / "bad2.json") << R"({"surface": 3, "M": 4, "Nd": 7, "hamiltonian": "continuum", "manifolds": [
      {"energy": 1.0, "degeneracy": 1, "label": "A"}]})";
  CHECK_THROWS_WITH(read_claims((dir / "bad2.json").string()), Catch::Contains("surface: expected a string"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("label_vectors: a surface manifold's vectors get its label, and the vertex rotation's eigenvalues on them", "[claims]") {
  // The tetrahedron at M = 3: each manifold's span carries its own label, lambda^3 = (-1)^M = -1
  // for the C3 about vertex 0 (gauge-modified: U^3 = U(-1) = (-1)^M), and the span is invariant.
  const SurfaceSpectrum s = surface_spectrum("tetrahedron", 3, 10, 3, {}, true);
  REQUIRE(s.solver.status == SolverStatus::Converged);
  ClaimSet where;
  where.surface = "tetrahedron";
  where.M = 3;
  where.nd = 10;
  Eigen::Index start = 0;
  for (std::size_t k = 0; k < s.manifolds.size(); ++k) {
    INFO("manifold " << k + 1);
    const auto d = static_cast<Eigen::Index>(s.manifolds[k].degeneracy);
    const VectorLabelReport r = label_vectors(where, s.solver.vectors.middleCols(start, d), 0);
    start += d;
    REQUIRE(r.undecided.empty());
    CHECK(r.manifold == k);
    CHECK(r.own.label == s.manifolds[k].label);
    CHECK(r.rotation_invariance < 1e-8);
    REQUIRE(r.rotation_eigenvalues.size() == static_cast<std::size_t>(d));
    for (const auto& z : r.rotation_eigenvalues) CHECK(std::abs(std::pow(z, 3) + 1.0) < 1e-8);
  }
  // One vector from each of two manifolds: in no manifold, no label.
  Eigen::MatrixXcd mixed(s.solver.vectors.rows(), 2);
  mixed << s.solver.vectors.col(0), s.solver.vectors.col(static_cast<Eigen::Index>(s.manifolds[0].degeneracy));
  const VectorLabelReport r = label_vectors(where, mixed, 0);
  CHECK_FALSE(r.manifold.has_value());
  CHECK_FALSE(r.own.label.has_value());
  CHECK_THROWS_WITH(label_vectors(where, Eigen::MatrixXcd::Ones(s.solver.vectors.rows(), 2), 0), Catch::Contains("linearly dependent"));
  CHECK_THROWS_WITH(label_vectors(where, Eigen::MatrixXcd::Ones(7, 1), 0), Catch::Contains("vectors: 7 x 1"));
}
