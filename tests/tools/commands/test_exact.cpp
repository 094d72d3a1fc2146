// verify-branching, character-table, branching and the old command names, run as a user would.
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


TEST_CASE("verify-branching JSON has M, j, group and decomposition without zeros", "[tools]") {
  // The exact rows alone: the lattice half's JSON is the next test's.
  Result r = run("verify-branching --Mmax 30 --exact-only --format json");
  REQUIRE(r.status == 0);
  auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["rows"].size() == 31);
  auto row = j["rows"][5];
  CHECK(row["M"] == 5);
  CHECK(row["j"] == "5/2");
  CHECK(row["group"] == "2O");
  CHECK(row["decomposition"] == nlohmann::json({{"G2", 1}, {"H", 1}}));
  CHECK(j["rows"][9]["decomposition"]["H"] == 2);
  CHECK(j["verdict"] == "holds");
  CHECK_FALSE(j["rows"][5].contains("numerical"));
  Result tex = run("verify-branching --Mmax 12 --format latex");
  CHECK(tex.out.find("\\begin{tabular}{ccl}") != std::string::npos);
}

// One run of the main job serves both halves of its output (it takes most of a minute natively).

TEST_CASE("verify-branching --Mmax 30 prints every exact row and the lattice's proved lowest Landau level next to it",
          "[tools]") {
  Result r = run("verify-branching --Mmax 30");
  REQUIRE(r.status == 0);
  CHECK(r.out.find("\n5     5/2     2O  G2 + H ") != std::string::npos);
  CHECK(r.out.find("\n30    15      O   A1 + 2A2 + 2E + 4T1 + 4T2 ") != std::string::npos);
  CHECK(r.out.find("verdict: PASS - 31 of 31") != std::string::npos);
  CHECK(r.out.find("FAIL") == std::string::npos);
  CHECK(r.out.find("31 of 31 lowest Landau levels proved and equal to them") != std::string::npos);
  CHECK(r.out.find("smallest margin: ") != std::string::npos);
  CHECK(r.err.find("numerical 31/31 levels done") != std::string::npos);
  auto j = nlohmann::json::parse(run("verify-branching --Mmax 12 --format json").out);
  for (const auto& row : j["rows"]) {
    const auto& n = row["numerical"];
    INFO("M = " << row["M"]);
    CHECK(n["verdict"] == "holds");
    CHECK(n.at("Nd") >= 8);
    CHECK(n.at("rule_Nd") == true);
    CHECK(n.at("landau_level") == true);
    CHECK(n.at("below_shift") == row["M"].get<long>() + 1);
    long states = 0;
    nlohmann::json content = nlohmann::json::object();
    for (const auto& m : n.at("manifolds")) {
      states += m.at("degeneracy").get<long>();
      CHECK(m.at("proved") == true);
      CHECK(m.at("cross_check_label") == m.at("label"));
      CHECK(m.at("label_radius").get<double>() < 0.5);
      CHECK(m.at("enclosure").at("lower").get<double>() <= m.at("enclosure").at("upper").get<double>());
      // The label of one manifold, "E+T2" or "2H", added into the level's content.
      std::string label = m["label"], part;
      std::stringstream in(label);
      while (std::getline(in, part, '+')) {
        const long k = std::isdigit(static_cast<unsigned char>(part[0])) ? part[0] - '0' : 1;
        const std::string name = std::isdigit(static_cast<unsigned char>(part[0])) ? part.substr(1) : part;
        content[name] = content.value(name, 0L) + k;
      }
    }
    CHECK(states == row["M"].get<long>() + 1);
    CHECK(content == row["decomposition"]);  // the exact row, from the other half of the run
  }
  // --exact-only: no lattice; a fixed N_d that cannot hold the level leaves it undecided: exit 1.
  auto exact = nlohmann::json::parse(run("verify-branching --Mmax 12 --exact-only --format json").out);
  CHECK_FALSE(exact["rows"][3].contains("numerical"));
  Result coarse = run("verify-branching --Mmax 10 --Nd 3");
  CHECK(coarse.status == 1);  // N_d = 3 does not resolve the magnetic length: no Landau level
  CHECK(coarse.out.find("not a Landau level by the rule") != std::string::npos);
  Result cut = run("verify-branching --Mmax 30 --Nd 3");
  CHECK(cut.status == 1);
  CHECK(cut.out.find("UNDECIDED") != std::string::npos);
  CHECK(cut.out.find("verdict: UNDECIDED") != std::string::npos);
  expect_usage_error("verify-branching --Mmax 3 --exact-only --Nd 5", "--Nd");
  expect_usage_error("verify-branching --Mmax 3 --Nd 1", "1");
  expect_usage_error("verify-branching --Mmax 3 --Nd 2", "2");  // the 8-vertex cube graph holds no Landau level
  expect_usage_error("verify-branching --Mmax 3 --bits 10", "10");
}

TEST_CASE("the old names make-proofs and chartable still run, say on stderr that they are deprecated, and record the new name", "[tools]") {
  const Result old_name = run("cubemono chartable --group O --format json");
  const Result new_name = run("cubemono character-table --group O --format json");
  CHECK(old_name.status == 0);
  CHECK(old_name.out == new_name.out);
  CHECK(old_name.err.find("'chartable' is deprecated") != std::string::npos);
  CHECK(old_name.err.find("use 'character-table'") != std::string::npos);
  CHECK(new_name.err.empty());
  const Result help = run("cubemono make-proofs --help");
  CHECK(help.status == 0);
  CHECK(help.err.find("'make-proofs' is deprecated") != std::string::npos);
  // What the artefacts record is the canonical command.
  const std::string cube = cubemono::test::read_file(std::string(CUBEMONO_SOURCE_DIR) + "/proofs/cube_groups.json");
  CHECK(cube.find("cubemono make-certificates --out proofs") != std::string::npos);
  CHECK(cube.find("make-proofs") == std::string::npos);
}

TEST_CASE("cubemono character-table --format json gives classes and exact and float characters", "[tools]") {
  Result r = run("cubemono character-table --group 2O --format json");
  REQUIRE(r.status == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["classes"][7]["name"] == "12C2p");
  CHECK(j["classes"][7]["size"] == 12);
  auto g2 = j["irreps"][6];
  CHECK(g2["name"] == "G2");
  CHECK(g2["dimension"] == 2);
  CHECK(g2["characters"][4] == "-sqrt2");
  // The float is the exact value rounded once to double; 1e-15 allows that one rounding.
  CHECK(std::abs(g2["characters_float"][4].get<double>() + std::sqrt(2.0)) < 1e-15);
  Result o = run("cubemono character-table --group O");
  CHECK(o.out.find("6C2p") != std::string::npos);
  Result b = run("cubemono branching --M 9 --format json");
  CHECK(nlohmann::json::parse(b.out)["decomposition"] == nlohmann::json({{"G1", 1}, {"H", 2}}));
}
