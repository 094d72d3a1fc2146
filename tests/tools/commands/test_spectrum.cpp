// spectrum, oracle and corners, run as a user would (and every solving command when the solver does not converge).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "numdiff.h"
#include "test_support.h"
#include "tools/cli_runner.h"


TEST_CASE("spectrum: text, JSON and CSV with labels and traces", "[tools]") {
  Result r = run("cubemono spectrum --M 1 --Nd 18 --manifolds 3");
  CHECK(r.status == 0);
  CHECK(r.out.find("1.045") != std::string::npos);
  CHECK(r.out.find(" G1 ") != std::string::npos);
  auto j = nlohmann::json::parse(run("cubemono spectrum --M 4 --Nd 18 --manifolds 2 --format json").out);
  CHECK(j["M"] == 4);
  CHECK(j["Nd"] == 18);
  REQUIRE(j["manifolds"].size() == 2);
  CHECK(j["manifolds"][0]["label"] == "T2");
  CHECK(j["manifolds"][0]["degeneracy"] == 3);
  CHECK(j["manifolds"][1]["label"] == "E");
  CHECK(j["manifolds"][0]["near_degenerate"] == true);
  CHECK(j["manifolds"][0]["traces"]["E"][0].get<double>() == Approx(3.0));
  CHECK(j["manifolds"][0]["residuals"].size() == 3);
  Result csv = run("cubemono spectrum --M 2 --Nd 8 --manifolds 2 --format csv");
  CHECK(csv.out.rfind("manifold,energy,degeneracy,label,", 0) == 0);
  CHECK(run("cubemono spectrum --M 24 --Nd 10 --manifolds 2 --hofstadter").status == 0);
}

TEST_CASE("spectrum --cross-check: MPFR labels next to the double ones, in every format", "[tools]") {
  Result r = run("cubemono spectrum --M 3 --Nd 6 --manifolds 3 --cross-check 128");
  CHECK(r.status == 0);
  CHECK(r.out.find("high-precision cross-check (MPFR, 128 bits") != std::string::npos);
  CHECK(r.out.find("  FAIL") == std::string::npos);
  CHECK(r.out.find("  UNDECIDED") == std::string::npos);
  CHECK(r.err.find("cross-check 3/3 manifolds") != std::string::npos);
  auto j = nlohmann::json::parse(run("cubemono spectrum --M 3 --Nd 6 --manifolds 2 --cross-check 96 --format json").out);
  REQUIRE(j["cross_check"]["manifolds"].size() == 2);
  // At least the precision asked for, and less than one decimal digit (log2 10 < 4 bits) more: Boost
  // sets MPFR's precision in decimal digits.
  CHECK(j["cross_check"]["bits"] >= 96);
  CHECK(j["cross_check"]["bits"] < 100);
  CHECK(j["cross_check"]["manifolds"][0]["label"] == j["manifolds"][0]["label"]);
  CHECK(j["cross_check"]["manifolds"][0]["verdict"] == "holds");
  Result csv = run("cubemono spectrum --M 3 --Nd 6 --manifolds 2 --cross-check 96 --format csv");
  CHECK(csv.out.find(",cross_check_label,cross_check_bound,cross_check_energy,cross_check_spread,cross_check_agrees\n") != std::string::npos);
  expect_usage_error("cubemono spectrum --M 3 --Nd 6 --manifolds 2 --cross-check 32", "32");
}

TEST_CASE("oracle: another solver's eigenvalues from a file, with exit status 0 or 1", "[tools]") {
  auto j = nlohmann::json::parse(run("cubemono spectrum --M 2 --Nd 9 --manifolds 4 --format json").out);
  std::vector<double> values;
  for (const auto& m : j["manifolds"])
    for (const auto& v : m["eigenvalues"]) values.push_back(v.get<double>());
  const std::string dir = fresh_dir("oracle").string();
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& name, std::size_t drop) {
    std::ofstream out(dir + "/" + name);
    out << "# lowest eigenvalues, one per line\n";
    for (std::size_t i = 0; i < values.size(); ++i)
      if (i != drop) out << std::setprecision(17) << values[i] << (i % 2 ? "\n" : ", ");
    return dir + "/" + name;
  };
  Result good = run("cubemono oracle --M 2 --Nd 9 --eigenvalues " + write("good.txt", values.size()));
  CHECK(good.status == 0);
  CHECK(good.out.find("verdict: PASS") != std::string::npos);
  Result bad = run("cubemono oracle --M 2 --Nd 9 --format json --eigenvalues " + write("missing.txt", 1));
  CHECK(bad.status == 1);
  auto report = nlohmann::json::parse(bad.out);
  CHECK(report["verdict"] == "fails");
  CHECK(report["missing"] == 1);
  CHECK(report["Nd"] == 9);
  std::ofstream(dir + "/junk.txt") << "1.0 2.0 three\n";
  expect_usage_error("cubemono oracle --M 2 --Nd 9 --eigenvalues " + dir + "/junk.txt", "'three' is not a number");
  expect_usage_error("cubemono oracle --M 2 --Nd 9 --eigenvalues " + dir + "/none.txt", "cannot read");
  expect_usage_error("cubemono oracle --M 2 --Nd 9 --tolerance -1 --eigenvalues " + dir + "/good.txt", "'-1'");
  expect_usage_error("cubemono oracle --M 2 --Nd 9", "give --eigenvalues FILE");
  expect_usage_error("cubemono oracle --eigenvalues x.txt --M 2", "needs --Nd and --M");
  expect_usage_error("cubemono oracle --claims c.json --M 2", "--M");
}

TEST_CASE("corners: the corner states against their exact irreps, exit 0 on a match and 1 otherwise", "[tools]") {
  Result r = run("cubemono corners --Nd 16 --M 24 --manifolds 12 --hofstadter");
  CHECK(r.status == 0);
  CHECK(r.out.find("l = 0: A1+A2+T1+T2") != std::string::npos);
  CHECK(r.out.find("verdict: PASS") != std::string::npos);
  auto j = nlohmann::json::parse(run("cubemono corners --Nd 16 --M 23 --manifolds 12 --hofstadter --format json").out);
  CHECK(j["verdict"] == "holds");
  CHECK(j["prediction"][0]["label"] == "G1+G2+H");
  CHECK(j["groups"][0]["states"] == 8);
  CHECK(run("cubemono corners --Nd 16 --M 4 --manifolds 6 --hofstadter").status == 1);
  expect_usage_error("cubemono corners --Nd 16 --M 4 --manifolds 6 --radius 0", "--radius");
}

TEST_CASE("spectrum: non-convergence exits 1 and prints the residuals reached", "[tools]") {
  Result r = run("cubemono spectrum --M 3 --Nd 24 --manifolds 3 --max-basis 6");
  CHECK(r.status == 1);
  CHECK(r.out.find("solver: not converged") != std::string::npos);
  CHECK(r.out.find("largest residual") != std::string::npos);
  CHECK(r.err.find("not converged") != std::string::npos);
}

TEST_CASE("every command that solves exits as its --help says when the solver does not converge", "[tools]") {
  // CUBEMONO_FAULT_UNCONVERGED makes every solve report non-convergence (spectrum/spectrum.cpp).
  // Each command must answer with the exit code its --help gives, say why, and never call it an
  // internal error (non-convergence is a status, not an exception).
  namespace fs = std::filesystem;
  const fs::path dir = fresh_dir("unconverged");
  fs::create_directories(dir);
  std::ofstream(dir / "values.txt") << "1.0\n";
  std::ofstream(dir / "claims.json") << (R"({"M": 0, "Nd": 6, "hamiltonian": "continuum", "manifolds": [{"energy": 0.0, "degeneracy": 1, "label": "A1"}]})");
  struct Case {
    std::string args;
    int status;
    std::string says;
  };
  const std::vector<Case> cases = {
      {"cubemono spectrum --M 1 --Nd 6 --manifolds 2", 1, "not converged"},
      {"cubemono corners --M 1 --Nd 6 --manifolds 2", 1, "not converged"},
      {"cubemono oracle --M 1 --Nd 6 --eigenvalues " + (dir / "values.txt").string(), 1, "UNDECIDED: cubemono's solver did not converge"},
      {"cubemono oracle --claims " + (dir / "claims.json").string(), 1, "UNDECIDED: cubemono's solver did not converge"},
      {"cubemono continuum --M 1 --Nd 5,6,7,8,9", 1, "undecided (the solver did not converge at N_d = 5"},
      {"cubemono make-tables --out " + (dir / "tables").string(), 1, "did not converge"},
      {"verify-branching --Mmax 1 --bits 0", 1, "did not converge"},
      {"cubemono figures --quick --only low_energy_irreps --out " + (dir / "figures").string(), 2, "could not be computed"},
  };
  ::setenv("CUBEMONO_FAULT_UNCONVERGED", "1", 1);
  for (const Case& c : cases) {
    INFO(c.args);
    const Result r = run(c.args);
    INFO(r.out << r.err);
    CHECK(r.status == c.status);
    CHECK((r.out + r.err).find(c.says) != std::string::npos);
    CHECK(r.err.find("internal error") == std::string::npos);
  }
  ::unsetenv("CUBEMONO_FAULT_UNCONVERGED");
  // Nothing was written where nothing could be computed.
  CHECK_FALSE(fs::exists(dir / "tables"));
  CHECK_FALSE(fs::exists(dir / "figures" / "low_energy_irreps"));
  // And without the hook the same small problems converge (the hook, not the problems, failed them).
  CHECK(run("cubemono spectrum --M 1 --Nd 6 --manifolds 2").status == 0);
  CHECK(run("cubemono oracle --claims " + (dir / "claims.json").string()).err.find("did not converge") == std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("oracle --claims: the paper's labelled Table III (an independent solver) is confirmed; planted errors exit 1, malformed files 2",
          "[tools]") {
  // The paper's M = 3 column at N_d = 18, three decimals: a tolerance of 6e-4 covers its rounding
  // and stays below half of every gap in range (the closest pair, G1 and G2, is 0.078 apart).
  std::string manifolds;
  for (const auto& row : cubemono::test::reference_rows("table3_spectrum.txt")) {
    if (row[0] != "3" || std::stoi(row[1]) > 6) continue;
    manifolds += std::string(manifolds.empty() ? "" : ", ") + "{\"energy\": " + row[2] + ", \"degeneracy\": " + row[4] +
                 ", \"label\": \"" + row[3] + "\"}";
  }
  const std::string head = R"({"M": 3, "Nd": 18, "hamiltonian": "continuum", "manifolds": [)";
  const std::filesystem::path base = fresh_dir("claims");
  std::filesystem::create_directories(base);
  const std::string dir = base.string();
  auto write_text = [](const std::string& path, const std::string& text) { std::ofstream(path) << text; };
  write_text(dir + "/paper.json", head + manifolds + "]}");
  Result ok = run("cubemono oracle --claims " + dir + "/paper.json --tolerance 6e-4");
  CHECK(ok.status == 0);
  CHECK(ok.out.find("verdict: PASS") != std::string::npos);
  CHECK(ok.out.find("lowest Landau level: the claimed content equals the branching") != std::string::npos);
  auto j = nlohmann::json::parse(run("cubemono oracle --claims " + dir + "/paper.json --tolerance 6e-4 --format json").out);
  CHECK(j["verdict"] == "holds");
  CHECK(j["claims"].size() == 6);

  std::string wrong = manifolds;
  wrong.replace(wrong.find("\"G2\""), 4, "\"G1\"");  // the first G2 (15.098) called G1
  write_text(dir + "/wrong.json", head + wrong + "]}");
  Result refuted = run("cubemono oracle --claims " + dir + "/wrong.json --tolerance 6e-4");
  CHECK(refuted.status == 1);
  CHECK(refuted.out.find("FAIL") != std::string::npos);

  std::string dropped = manifolds;
  const std::string second = ", {\"energy\": 12.619, \"degeneracy\": 4, \"label\": \"H\"}";
  REQUIRE(dropped.find(second) != std::string::npos);
  dropped.erase(dropped.find(second), second.size());
  write_text(dir + "/dropped.json", head + dropped + "]}");
  Result missing = run("cubemono oracle --claims " + dir + "/dropped.json --tolerance 6e-4");
  CHECK(missing.status == 1);
  CHECK(missing.out.find("missing: cubemono's manifolds #2") != std::string::npos);

  write_text(dir + "/bad.json", head + R"({"energy": 3.133, "degeneracy": 4, "label": "Q"}]})");
  expect_usage_error("cubemono oracle --claims " + dir + "/bad.json", "manifolds[0].label");
  write_text(dir + "/short.json", head);
  expect_usage_error("cubemono oracle --claims " + dir + "/short.json", "not valid JSON");
  std::filesystem::remove_all(dir);
}
