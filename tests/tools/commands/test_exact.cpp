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

TEST_CASE("character-table --group T, 2T, I, 2I: derived tables with the literature's values", "[tools]") {
  // Values as tabulated (e.g. Altmann and Herzig, "Point-Group Theory Tables", 1994): T1 of I is
  // (1 + sqrt5)/2 on 12C5 and (1 - sqrt5)/2 on 12C5^2; G3/2 of 2I is 1, -1, -1, 1 on the four
  // five-fold classes; 1E of T is omega = -1/2 + i sqrt3/2 on 4C3.
  Result r = run("cubemono character-table --group 2I --format json");
  REQUIRE(r.status == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["order"] == 120);
  REQUIRE(j["irreps"].size() == 9);
  auto row = [&](const std::string& name) {
    for (const auto& i : j["irreps"])
      if (i["name"] == name) return i;
    return nlohmann::json();
  };
  CHECK(row("T1")["characters"][2] == "1/2+1/2*sqrt5");
  CHECK(row("T1")["characters"][4] == "1/2-1/2*sqrt5");
  CHECK(row("G3/2")["characters"] == nlohmann::json({"4", "-4", "1", "-1", "-1", "1", "-1", "1", "0"}));
  CHECK(std::abs(row("T1")["characters_float"][2].get<double>() - 1.6180339887) < 1e-9);
  for (const auto& c : j["checks"]) CHECK(c["verdict"] == "holds");
  Result t = run("cubemono character-table --group T --format json");
  REQUIRE(t.status == 0);
  auto tj = nlohmann::json::parse(t.out);
  CHECK(tj["irreps"][1]["name"] == "1E");
  CHECK(tj["irreps"][1]["characters"][2] == "-1/2+1/2*i*sqrt3");
  CHECK(std::abs(tj["irreps"][1]["characters_float"][2][1].get<double>() - std::sqrt(3.0) / 2) < 1e-12);
  Result text = run("cubemono character-table --group 2T");
  CHECK(text.status == 0);
  CHECK(text.out.find("2F3/2") != std::string::npos);
  CHECK(text.out.find("FAIL") == std::string::npos);
  expect_usage_error("cubemono character-table --group I --format latex", "only for O and 2O");
  expect_usage_error("cubemono character-table --group 3T", "3T");
}

TEST_CASE("branching --group T and I: the binary cover for odd M, the literature's contents", "[tools]") {
  // l = 6 into I as tabulated for C60 (A + T1 + G + H); j = 3/2 into 2T (1F3/2 + 2F3/2); O the default.
  Result r = run("cubemono branching --group I --M 12 --format json");
  REQUIRE(r.status == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["group"] == "I");
  CHECK(j["decomposition"] == nlohmann::json({{"A", 1}, {"T1", 1}, {"G", 1}, {"H", 1}}));
  CHECK(j["dimension"] == 13);
  Result t = run("cubemono branching --group T --M 3");
  CHECK(t.status == 0);
  CHECK(t.out.find("2T") != std::string::npos);
  CHECK(t.out.find("1F3/2 + 2F3/2") != std::string::npos);
  Result o = run("cubemono branching --M 4");
  CHECK(o.out.find("E + T2") != std::string::npos);
  expect_usage_error("cubemono branching --group 2I --M 3", "2I");
}
