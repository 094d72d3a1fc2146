// spectrum --surface and verify-branching --surface, run as a user would: the commands,
// JSON next to text, and every refusal with exit 2 and the bad value named.
#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "test_support.h"
#include "tools/cli_runner.h"

TEST_CASE("spectrum --surface icosahedron: labelled manifolds with bounds", "[tools]") {
  Result r = run("cubemono spectrum --surface icosahedron --M 5 --Nd 12 --manifolds 10");
  REQUIRE(r.status == 0);
  CHECK(r.out.find("surface icosahedron: 1212 sites") != std::string::npos);
  CHECK(r.out.find("I5/2") != std::string::npos);
  CHECK(r.out.find("PASS, 13 checks") != std::string::npos);
  auto j = nlohmann::json::parse(run("cubemono spectrum --surface octahedron --M 3 --Nd 10 --manifolds 3 --format json").out);
  CHECK(j["surface"] == "octahedron");
  CHECK(j["group"] == "2O");
  CHECK(j["sites"] == 4 * 81 + 2);
  REQUIRE(j["manifolds"].size() == 3);
  CHECK(j["manifolds"][0]["label"] == "H");  // j = 3/2 is the 4-dimensional irrep of 2O
  CHECK(j["checks"]["verdict"] == "holds");
}

TEST_CASE("spectrum --surface --cross-check: every label relabelled in MPFR, in text and JSON", "[tools]") {
  Result r = run("cubemono spectrum --surface tetrahedron --M 3 --Nd 9 --manifolds 3 --cross-check 128");
  REQUIRE(r.status == 0);
  CHECK(r.out.find("high-precision cross-check (MPFR, 128 bits") != std::string::npos);
  CHECK(r.err.find("cross-check 3/3 manifolds") != std::string::npos);
  auto j = nlohmann::json::parse(run("cubemono spectrum --surface icosahedron --M 2 --Nd 6 --manifolds 2 --cross-check 128 --format json").out);
  REQUIRE(j["cross_check"]["manifolds"].size() == 2);
  CHECK(j["cross_check"]["manifolds"][0]["label"] == j["manifolds"][0]["label"]);
  r = run("cubemono spectrum --surface octahedron --M 1 --Nd 6 --manifolds 2 --cross-check 32");
  CHECK(r.status == 2);
  CHECK(r.err.find("32") != std::string::npos);
}

TEST_CASE("oracle --surface: another solver's values of a surface, with exit status 0 or 1", "[tools]") {
  // cubemono's own CSV as the other solver's list (the values to 12 digits, each repeated by its
  // degeneracy): consistent; without the last value the top multiplet is cut.
  auto j = nlohmann::json::parse(run("cubemono spectrum --surface octahedron --M 2 --Nd 8 --manifolds 4 --format json").out);
  std::string values;
  std::size_t count = 0;
  for (const auto& m : j["manifolds"])
    for (int k = 0; k < m["degeneracy"].get<int>(); ++k, ++count) values += std::to_string(m["energy"].get<double>()) + "\n";
  const std::string all = cubemono::test::scratch_file("oracle_surface", "all.txt", values);
  Result r = run("cubemono oracle --surface octahedron --M 2 --Nd 8 --eigenvalues " + all);
  CHECK(r.status == 0);
  CHECK(r.out.find("the octahedron's cotangent Laplacian") != std::string::npos);
  const std::string cut = cubemono::test::scratch_file("oracle_surface", "cut.txt", values.substr(0, values.rfind('\n', values.size() - 2) + 1));
  auto k = nlohmann::json::parse(run("cubemono oracle --surface octahedron --M 2 --Nd 8 --format json --eigenvalues " + cut).out);
  CHECK(k["surface"] == "octahedron");
  CHECK(k["verdict"] == "fails");
  r = run("cubemono oracle --surface octahedron --M 2 --Nd 8 --hofstadter --eigenvalues " + all);
  CHECK(r.status == 2);
  CHECK(r.err.find("--hofstadter") != std::string::npos);
  CHECK(count == 11);  // T1, T2, E, T1
}

TEST_CASE("spectrum --surface --method: by sectors (the default) and on the full matrix, the same manifolds", "[tools]") {
  auto a = nlohmann::json::parse(run("cubemono spectrum --surface icosahedron --M 4 --Nd 24 --manifolds 5 --format json").out);
  auto b = nlohmann::json::parse(run("cubemono spectrum --surface icosahedron --M 4 --Nd 24 --manifolds 5 --method full --format json").out);
  CHECK(a["solver"]["detail"].get<std::string>().find("per symmetry sector (6 sectors, 4 solved") != std::string::npos);
  CHECK(b["solver"]["detail"].get<std::string>().find("per symmetry sector") == std::string::npos);
  REQUIRE(a["manifolds"].size() == 5);
  REQUIRE(b["manifolds"].size() == 5);
  for (std::size_t m = 0; m < 5; ++m) {
    CHECK(a["manifolds"][m]["label"] == b["manifolds"][m]["label"]);
    // Both within their residual target 1e-8 relative of H's bound (~36): 1e-6 apart at most.
    CHECK(std::abs(a["manifolds"][m]["energy"].get<double>() - b["manifolds"][m]["energy"].get<double>()) < 1e-6);
  }
}

TEST_CASE("oracle --claims on a surface: the file's surface key, judged and reported", "[tools]") {
  // cubemono's own labels as the claims, one of them wrong.
  auto j = nlohmann::json::parse(run("cubemono spectrum --surface tetrahedron --M 3 --Nd 9 --manifolds 3 --format json").out);
  std::string manifolds;
  for (const auto& m : j["manifolds"])
    manifolds += std::string(manifolds.empty() ? "" : ",") + "{\"energy\": " + std::to_string(m["energy"].get<double>()) +
                 ", \"degeneracy\": " + std::to_string(m["degeneracy"].get<int>()) + ", \"label\": \"" + m["label"].get<std::string>() + "\"}";
  const std::string head = "{\"surface\": \"tetrahedron\", \"M\": 3, \"Nd\": 9, \"hamiltonian\": \"continuum\", \"manifolds\": [";
  const std::string good = cubemono::test::scratch_file("claims_surface", "good.json", head + manifolds + "]}");
  Result r = run("cubemono oracle --claims " + good);
  CHECK(r.status == 0);
  CHECK(r.out.find("(the tetrahedron, N_d = 9, M = 3, continuum)") != std::string::npos);
  auto k = nlohmann::json::parse(run("cubemono oracle --claims " + good + " --format json").out);
  CHECK(k["surface"] == "tetrahedron");
  CHECK(k["verdict"] == "holds");
  CHECK(k["lowest_landau_level"] == "holds");
  std::string wrong = manifolds;
  const std::string first = j["manifolds"][0]["label"].get<std::string>();
  std::string other = j["manifolds"][1]["label"].get<std::string>();
  if (other == first) other = j["manifolds"][2]["label"].get<std::string>();
  REQUIRE(other != first);
  wrong.replace(wrong.find(first), first.size(), other);
  const std::string bad = cubemono::test::scratch_file("claims_surface", "bad.json", head + wrong + "]}");
  r = run("cubemono oracle --claims " + bad);
  CHECK(r.status == 1);
  r = run("cubemono oracle --claims " + good + " --surface octahedron");
  CHECK(r.status == 2);
}

TEST_CASE("lattice-check --surface and dirac --surface: the exact checks and the derived condition", "[tools]") {
  Result r = run("cubemono lattice-check --surface icosahedron --Nd 5 --M 3");
  CHECK(r.status == 0);
  CHECK(r.out.find("all 120 operators of 2I commute with H link by link") != std::string::npos);
  CHECK(r.out.find("verdict: PASS") != std::string::npos);
  // A fractional M fails at the root plaquette only (the last, 35 of 36 at N_d = 4), and no operators are built.
  r = run("cubemono lattice-check --surface tetrahedron --Nd 4 --M 7/3 --format json");
  CHECK(r.status == 1);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["surface"] == "tetrahedron");
  CHECK(j["verdict"] == "fails");
  int failing = 0;
  for (const auto& c : j["checks"]) failing += c["verdict"] == "fails" ? 1 : 0;
  CHECK(failing == 1);
  CHECK(r.out.find("plaquette 35") != std::string::npos);
  r = run("cubemono dirac --surface octahedron --Nd 5 --format json");
  CHECK(r.status == 0);
  j = nlohmann::json::parse(r.out);
  CHECK(j["plaquettes"] == 8 * 16);
  CHECK(j["incidence_cancels"] == true);
  CHECK(j["allowed_B_over_pi_multiples_of"] == "1/4");
  r = run("cubemono lattice-sweep --surface tetrahedron --Ndmin 2 --Ndmax 5 --Mmax 3");
  CHECK(r.status == 0);
  CHECK(r.out.find("N_d = 5: M = 0..3 all PASS") != std::string::npos);
  r = run("cubemono dirac --surface octahedron --Nd 300");
  CHECK(r.status == 2);
  CHECK(r.err.find("300") != std::string::npos);
}

TEST_CASE("lattice --surface --export: the matrix agrees with its exact sidecar entry by entry", "[tools]") {
  const std::string dir = fresh_dir("surface_export").string();
  Result r = run("cubemono lattice --surface octahedron --Nd 4 --M 3 --export " + dir);
  REQUIRE(r.status == 0);
  // H_row,col = -4 n^2 exp(-i pi theta) / sqrt(k_row k_col), recomputed here from the sidecar's exact
  // phase and triangle counts, against the Matrix Market value (17 digits; tolerance 1e-12).
  std::map<std::pair<int, int>, std::complex<double>> mtx;
  {
    std::istringstream in(cubemono::test::read_file(dir + "/hamiltonian.mtx"));
    std::string line;
    bool size_line = true;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '%') continue;
      if (size_line) { size_line = false; continue; }
      std::istringstream row(line);
      int a, b;
      double re, im;
      row >> a >> b >> re >> im;
      mtx[{a, b}] = {re, im};
    }
  }
  const int n = 3;
  std::istringstream phases(cubemono::test::read_file(dir + "/hamiltonian_phases.csv"));
  std::string line;
  std::getline(phases, line);
  std::size_t rows = 0;
  while (std::getline(phases, line)) {
    int a, b, ka, kb;
    char comma;
    std::string theta;
    std::istringstream row(line);
    row >> a >> comma >> b >> comma;
    std::getline(row, theta, ',');
    row >> ka >> comma >> kb;
    const auto slash = theta.find('/');
    const double t = slash == std::string::npos ? std::stod(theta) : std::stod(theta.substr(0, slash)) / std::stod(theta.substr(slash + 1));
    const std::complex<double> expected = -4.0 * n * n * std::exp(std::complex<double>(0, -M_PI * t)) / std::sqrt(double(ka) * kb);
    REQUIRE(mtx.count({a, b}) == 1);
    CHECK(std::abs(mtx[{a, b}] - expected) < 1e-12);
    ++rows;
  }
  CHECK(rows == 3 * 8 * n * n / 2);  // the links
  auto manifest = nlohmann::json::parse(cubemono::test::read_file(dir + "/manifest.json"));
  CHECK(manifest["sites"] == 4 * n * n + 2);
  auto ops = nlohmann::json::parse(cubemono::test::read_file(dir + "/symmetry_operators.json"));
  CHECK(ops["group"] == "2O");
  CHECK(ops["operators"].size() == 48);
  r = run("cubemono lattice --surface octahedron --Nd 4 --sites csv");
  CHECK(r.status == 0);
  CHECK(r.out.rfind("site,x,y,z,vertex,triangles,key\n", 0) == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("corners --surface: the vertex states against the cone prediction", "[tools]") {
  // The octahedron (nu = 3/2): six states between n = 1 and n = 2 at 4 b, one per vertex; the
  // tetrahedron (nu = 2): none, its m = -1 level is n = 2 itself.
  Result r = run("cubemono corners --surface octahedron --Nd 11 --M 8 --manifolds 14 --format json");
  REQUIRE(r.status == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["cone_nu"] == "3/2");
  CHECK(j["first_cone_level_over_b"] == "4");
  CHECK(j["in_gap"] == 6);
  CHECK(j["predicted_in_gap"] == 6);
  int in_gap = 0;
  for (const auto& m : j["manifolds"]) in_gap += m["in_gap"].get<bool>() ? m["degeneracy"].get<int>() : 0;
  CHECK(in_gap == 6);
  // Where they sit: a ring about each vertex (the m = -1 state, density r^3 e^{-b r^2/2}), little at
  // the vertex itself and most a few links out.
  double peak = 0;
  for (const auto& x : j["in_gap_profile"]) peak = std::max(peak, x.get<double>());
  CHECK(j["in_gap_profile"][0].get<double>() < 0.2 * peak);
  CHECK(peak > 1.5);
  r = run("cubemono corners --surface tetrahedron --Nd 13 --M 6 --manifolds 6");
  CHECK(r.status == 0);
  CHECK(r.out.find("(1 + 2 nu) b = 5 b, so 0 states") != std::string::npos);
  r = run("cubemono corners --surface icosahedron --Nd 30 --M 6 --manifolds 6");
  CHECK(r.status == 2);
  CHECK(r.err.find("8412 sites") != std::string::npos);
  r = run("cubemono corners --surface icosahedron --Nd 8 --M 6 --manifolds 6 --hofstadter");
  CHECK(r.status == 2);
  CHECK(r.err.find("--hofstadter") != std::string::npos);
}

TEST_CASE("butterfly --surface: the triangle mesh's hopping spectra against exact traces and the period", "[tools]") {
  // The icosahedron at N_d = 4 (n = 3, P = 180 triangles, 92 sites, 270 links): for every M the
  // eigenvalues of -A_U add up to tr H = 0 and their squares to tr H^2 = 2 links = 540 (exact, from
  // the graph); M = P is M = 0 (flux 2 pi per triangle) and M, P - M are complex conjugates.
  Result r = run("cubemono butterfly --surface icosahedron --Nd 4 --Mmin 0 --Mmax 180 --format json");
  REQUIRE(r.status == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["surface"] == "icosahedron");
  REQUIRE(j["columns"].size() == 181);
  std::vector<std::vector<double>> e;
  for (const auto& c : j["columns"]) e.push_back(c["energies"].get<std::vector<double>>());
  for (std::size_t m = 0; m < e.size(); ++m) {
    INFO("M = " << m);
    REQUIRE(e[m].size() == 92);
    double sum = 0, squares = 0;
    for (double x : e[m]) {
      sum += x;
      squares += x * x;
    }
    CHECK(std::abs(sum) < 1e-9);
    CHECK(std::abs(squares - 540) < 1e-8);
    for (std::size_t k = 0; k < 92; ++k) CHECK(std::abs(e[m][k] - e[180 - m][k]) < 1e-9);
  }
  for (std::size_t k = 0; k < 92; ++k) CHECK(std::abs(e[0][k] - e[180][k]) < 1e-9);
  r = run("cubemono butterfly --surface icosahedron --Nd 4 --Mmax 181");
  CHECK(r.status == 2);
  CHECK(r.err.find("181") != std::string::npos);
}

TEST_CASE("spectrum --surface refuses what only the cube has, naming it", "[tools]") {
  for (const char* bad : {"--hofstadter", "--onsite", "--vectors d", "--max-basis 50"}) {
    INFO(bad);
    Result r = run(std::string("cubemono spectrum --surface tetrahedron --M 2 --Nd 8 --manifolds 2 ") + bad);
    CHECK(r.status == 2);
    CHECK(r.err.find(std::string(bad).substr(0, std::string(bad).find(' '))) != std::string::npos);
  }
  Result r = run("cubemono spectrum --surface tetrahedron --M 2 --Nd 300 --manifolds 2");
  CHECK(r.status == 2);
  CHECK(r.err.find("300") != std::string::npos);
  r = run("cubemono spectrum --surface dodecahedron --M 2 --Nd 8 --manifolds 2");
  CHECK(r.status == 2);
  CHECK(r.err.find("dodecahedron") != std::string::npos);
}

TEST_CASE("verify-branching --surface S --Mmax 30 proves every level on all three solids", "[tools]") {
  // The done-when, at the rule's meshes (N_d up to 33): every M a proved PASS, none
  // undecided (the tetrahedron's exactly degenerate levels once ended a sector's request inside a
  // level, a Sylvester mismatch at M = 25, 26, 27, 29).
  for (const char* surface : {"tetrahedron", "octahedron", "icosahedron"}) {
    INFO(surface);
    Result r = run(std::string("verify-branching --surface ") + surface + " --Mmax 30");
    CHECK(r.status == 0);
    CHECK(r.out.find("lattice check: PASS") != std::string::npos);
    CHECK(r.out.find("UNDECIDED") == std::string::npos);
  }
}

TEST_CASE("verify-branching --surface: the exact rows and each lowest Landau level", "[tools]") {
  for (const char* surface : {"tetrahedron", "octahedron", "icosahedron"}) {
    INFO(surface);
    Result r = run(std::string("verify-branching --surface ") + surface + " --Mmax 6");
    CHECK(r.status == 0);
    CHECK(r.out.find("lattice check: PASS") != std::string::npos);
    CHECK(r.out.find("proved in ball arithmetic (Arb)") != std::string::npos);
  }
  auto j = nlohmann::json::parse(run("verify-branching --surface icosahedron --Mmax 6 --format json").out);
  CHECK(j["verdict"] == "holds");
  CHECK(j["lattice"]["kind"] == "proved");
  CHECK(j["lattice"]["levels"][5]["proof"]["separated"] == true);
  CHECK(j["lattice"]["levels"][5]["proof"]["below_shift"] == 6);
  CHECK(j["lattice"]["levels"][5]["proof"]["content"]["I5/2"] == 1);
  REQUIRE(j["lattice"]["levels"].size() == 7);
  CHECK(j["lattice"]["levels"][5]["content"]["I5/2"] == 1);
  CHECK(j["lattice"]["levels"][6]["content"]["T2"] == 1);
  CHECK(j["lattice"]["levels"][6]["content"]["G"] == 1);
  Result r = run("verify-branching --surface octahedron --group T --Mmax 4");
  CHECK(r.status == 2);
  CHECK(r.err.find("--group T") != std::string::npos);
  r = run("verify-branching --surface tetrahedron --Mmax 4 --Nd 10");
  CHECK(r.status == 2);
  CHECK(r.err.find("--Nd") != std::string::npos);
  r = run("verify-branching --surface tetrahedron --Mmax 80 --numerical-Mmax 70");
  CHECK(r.status == 2);
  CHECK(r.err.find("70") != std::string::npos);
}

TEST_CASE("continuum --surface: each lowest Landau level's conclusion, mean minus b", "[tools]") {
  Result r = run("cubemono continuum --surface tetrahedron --M 3 --Nd 9,13,17,21,25");
  CHECK(r.status == 0);
  CHECK(r.out.find("continuum limit on the tetrahedron") != std::string::npos);
  CHECK(r.out.find("mean - b:") != std::string::npos);
  CHECK(r.out.find("conclusion: degenerate (one manifold of 2 irreps") != std::string::npos);
  auto j = nlohmann::json::parse(run("cubemono continuum --surface icosahedron --M 2 --Nd 9,13,17,21,25 --format json").out);
  CHECK(j["surface"] == "icosahedron");
  CHECK(j["group"] == "I");
  r = run("cubemono continuum --surface octahedron --Mmax 2 --tables d");
  CHECK(r.status == 2);
  CHECK(r.err.find("--tables") != std::string::npos);
  r = run("cubemono continuum --surface octahedron --M 2 --Nd 9,13,17,21,300");
  CHECK(r.status == 2);
  CHECK(r.err.find("300") != std::string::npos);
}
