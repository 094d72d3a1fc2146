#include <filesystem>
#include <fstream>
#include <memory>

#include <Eigen/Dense>

#include "cubemono/analysis/claims.h"
#include "cubemono/group/character_table.h"
#include "cubemono/lattice/gauge_rotation.h"
#include "cubemono/io/claims_file.h"
#include "cubemono/io/npy.h"
#include "independent_manifold.h"
#include "test_support.h"

using namespace cubemono;
using test::IndependentManifold;
using test::claims_from;

namespace {

// A small solver of the tests' own, independent of cubemono's: dense diagonalization of H, the
// eigenvalues grouped where they differ by less than 1e-6, and each group labelled by projecting
// its eigenvectors with the gauge-modified rotations written out as dense matrices.
std::vector<IndependentManifold> independent_solver(int nd, long M, std::size_t count) {
  const GaugeField f = gauge_field(Rational(M), nd);
  const Eigen::MatrixXcd h = Eigen::MatrixXcd(build_hamiltonian(f));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(h);
  const std::vector<GaugeRotation> ops = gauge_rotations(f);
  const CubeGroup& g = group_for_monopole(M);
  const CharacterTable& t = cached_character_table(g);
  const std::vector<int> reps = class_operator_indices(g);
  std::vector<Eigen::MatrixXcd> u;
  for (int e : reps) u.push_back(test::dense_operator(ops[e].image, ops[e].phase, f.D));
  return test::grouped_manifolds(es, count, [&](const Eigen::MatrixXcd& v) {
    std::string label;
    for (std::size_t irrep = 0; irrep < t.irr.size(); ++irrep) {
      std::complex<double> s = 0;
      for (std::size_t c = 0; c < u.size(); ++c)
        s += static_cast<double>(t.class_sizes[c]) * t.irr[irrep][c].to_double() * (v.adjoint() * u[c] * v).trace();
      const long n = std::lround(s.real() / static_cast<double>(t.order));
      if (n > 0) label += (label.empty() ? "" : "+") + (n > 1 ? std::to_string(n) : "") + t.irrep_names[irrep];
    }
    return label;
  });
}

std::string temp_dir() {
  const auto dir = std::filesystem::temp_directory_path() / ("cubemono_claims_" + std::to_string(test::rng()()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

void write(const std::string& path, const std::string& content) { std::ofstream(path, std::ios::binary) << content; }

}  // namespace

TEST_CASE("claims: an independent solver's labelled spectrum is confirmed, with and without its vectors", "[claims]") {
  const auto ms = independent_solver(6, 4, 5);
  REQUIRE(ms[0].label == "T2");  // the paper's Table III order at M = 4: T2 below E
  REQUIRE(ms[1].label == "E");
  for (bool vectors : {false, true}) {
    test::check_confirmed(judge_claims(claims_from("cube", 6, 4, ms, vectors), 0), vectors);
  }
}

TEST_CASE("claims: a planted wrong label, a dropped partner and a dropped multiplet are caught", "[claims]") {
  const auto ms = independent_solver(6, 4, 5);
  SECTION("a wrong label (T1 for the lowest T2), with its vectors") {
    ClaimSet c = claims_from("cube", 6, 4, ms, true);
    c.claims[0].label = "T1";
    const ClaimsReport r = judge_claims(c, 0);
    CHECK(r.verdict() == Verdict::Fails);
    CHECK(r.findings[0].label == Verdict::Fails);
    CHECK(*r.findings[0].vectors == Verdict::Fails);  // the vectors themselves say T2
    CHECK(r.findings[0].vector_label == std::optional<std::string>("T2"));
    CHECK(*r.lowest_landau_level == Verdict::Fails);
    CHECK(r.findings[1].verdict() == Verdict::Holds);
  }
  SECTION("a partner dropped: the T2 claimed with two states") {
    ClaimSet c = claims_from("cube", 6, 4, ms, false);
    c.claims[0].degeneracy = 2;
    const ClaimsReport r = judge_claims(c, 0);
    CHECK(r.verdict() == Verdict::Fails);
    CHECK(r.findings[0].degeneracy == Verdict::Fails);
  }
  SECTION("a whole multiplet dropped") {
    ClaimSet c = claims_from("cube", 6, 4, ms, false);
    c.claims.erase(c.claims.begin() + 2);
    const ClaimsReport r = judge_claims(c, 0);
    CHECK(r.verdict() == Verdict::Fails);
    CHECK(r.unclaimed == std::vector<std::size_t>{2});
  }
  SECTION("an energy that is no eigenvalue") {
    ClaimSet c = claims_from("cube", 6, 4, ms, false);
    c.claims[3].energy += 0.01;
    const ClaimsReport r = judge_claims(c, 0);
    CHECK(r.findings[3].energy == Verdict::Fails);
    CHECK(r.verdict() == Verdict::Fails);
  }
}

TEST_CASE("claims files: read back with their vectors, and every malformed case named", "[claims]") {
  const auto ms = independent_solver(6, 3, 2);
  const std::string dir = temp_dir();
  write(dir + "/v0.npy", npy_bytes(ms[0].vectors));
  const std::string good = R"({"M": 3, "Nd": 6, "hamiltonian": "continuum", "manifolds": [
      {"energy": )" + std::to_string(ms[0].energy) + R"(, "degeneracy": 4, "label": "H", "vectors": "v0.npy"}]})";
  write(dir + "/good.json", good);
  const ClaimSet c = read_claims(dir + "/good.json");
  REQUIRE(c.claims.size() == 1);
  REQUIRE(c.claims[0].vectors.has_value());
  CHECK((*c.claims[0].vectors - ms[0].vectors).norm() == 0.0);  // the .npy round trip is exact
  CHECK(judge_claims(c, 0).findings[0].verdict() == Verdict::Holds);

  const std::vector<std::pair<std::string, std::string>> bad = {
      {R"({"M": 3, "Nd": 6, "hamiltonian": "continuum", "manifolds": [)", "not valid JSON"},
      {R"({"M": 3, "Nd": 6, "hamiltonian": "continuum", "manifolds": [{"energy": "nan", "degeneracy": 4, "label": "H"}]})", "manifolds[0].energy"},
      {R"({"M": 3, "Nd": 6, "hamiltonian": "continuum", "manifolds": [{"energy": 1.0, "degeneracy": 4, "label": "T3"}]})", "'T3' is not an irrep of 2O"},
      {R"({"M": 3, "Nd": 6, "hamiltonian": "magnetic", "manifolds": [{"energy": 1.0, "degeneracy": 4, "label": "H"}]})", "'magnetic'"},
      {R"({"M": 3, "Nd": 6, "hamiltonian": "continuum", "manifolds": [{"energy": 1.0, "degeneracy": 4.5, "label": "H"}]})", "manifolds[0].degeneracy"},
      {R"({"M": 3, "Nd": 6, "hamiltonian": "continuum", "manifolds": [{"energy": 1.0, "label": "H"}]})", "'degeneracy' is missing"},
      {R"({"M": 3, "Nd": 6, "hamiltonian": "continuum", "manifolds": [{"energy": 1.0, "degeneracy": 4, "label": "H", "spin": 1}]})", "unknown key 'spin'"},
      {R"({"M": 3, "Nd": 7, "hamiltonian": "continuum", "manifolds": [{"energy": 1.0, "degeneracy": 4, "label": "H", "vectors": "v0.npy"}]})", "sites"},
      {R"({"M": 3, "Nd": 6, "hamiltonian": "continuum", "manifolds": [{"energy": 1.0, "degeneracy": 2, "label": "G1", "vectors": "v0.npy"}]})", "the degeneracy is 2"},
      {R"({"M": 3, "Nd": 6, "hamiltonian": "continuum", "manifolds": [{"energy": 1.0, "degeneracy": 4, "label": "H", "vectors": "none.npy"}]})", "manifolds[0].vectors"},
      {R"({"M": 3, "Nd": 4294967302, "hamiltonian": "continuum", "manifolds": []})", "Nd"},
      // a number beyond a double once escaped as nlohmann's out_of_range (found by fuzz_readers)
      {R"({"M": 3, "Nd": 6, "hamiltonian": "continuum", "manifolds": [{"energy": 4E1111111111, "degeneracy": 4, "label": "H"}]})", "not valid JSON"},
  };
  for (const auto& [text, named] : bad) {
    write(dir + "/bad.json", text);
    INFO(text);
    try {
      read_claims(dir + "/bad.json");
      FAIL("accepted");
    } catch (const std::invalid_argument& e) {
      CHECK(std::string(e.what()).find(named) != std::string::npos);
      CHECK(std::string(e.what()).find("bad.json") != std::string::npos);
    }
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("npy files: a truncated file, another dtype and a wrong shape are refused", "[claims]") {
  const std::string dir = temp_dir();
  Eigen::MatrixXcd m(3, 2);
  m << 1.0, std::complex<double>(0, 2), 3.0, 4.0, -5.0, std::complex<double>(6, -7);
  std::string bytes = npy_bytes(m);
  write(dir + "/m.npy", bytes);
  CHECK(read_npy_complex(dir + "/m.npy") == m);
  CHECK(bytes.size() % 16 == 0);  // header padded to 64 bytes, then 6 complex128 entries
  write(dir + "/short.npy", bytes.substr(0, bytes.size() - 3));
  CHECK_THROWS_AS(read_npy_complex(dir + "/short.npy"), std::invalid_argument);
  CHECK_THROWS_AS(read_npy_real(dir + "/m.npy"), std::invalid_argument);  // complex, not float64
  write(dir + "/text.npy", "not numpy");
  CHECK_THROWS_AS(read_npy_complex(dir + "/text.npy"), std::invalid_argument);
  std::filesystem::remove_all(dir);
}
