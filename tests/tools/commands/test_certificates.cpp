// make-tables, make-certificates and check-certificate, run as a user would.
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


TEST_CASE("make-tables and make-certificates regenerate the committed files: exact ones byte for byte", "[tools]") {
  // Tables I, II, IV and the exact certificates are exact: byte for byte. Table III holds energies
  // of the double-precision solver to three decimals, written on another machine: compared by
  // meaning (numdiff.h), its text and integers (labels, degeneracies) exactly and each energy
  // within one unit of its last digit (the energies are good to 1e-10, so only a value within 1e-10
  // of a rounding boundary can print differently). The numerical certificates of
  // proofs/lowest_landau_level/ have tests of their own (tests/proofs/, tests/certify/).
  namespace fs = std::filesystem;
  const std::string src = CUBEMONO_SOURCE_DIR;
  cubemono::test::NumdiffRules table3;
  table3.separator = '&';
  table3.other = {cubemono::test::FieldKind::Mixed, 1e-9};
  for (const auto& [cmd, dir] : {std::pair<std::string, std::string>{"make-tables", "tables"}, {"make-certificates", "proofs"}}) {
    fs::path out = fresh_dir(dir);
    Result r = run("cubemono " + cmd + " --out " + out.string());
    REQUIRE(r.status == 0);
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(out)) {
      if (e.is_directory()) continue;
      ++n;
      INFO(e.path());
      // The tables' line naming the generating commit aside (test::without_provenance).
      const std::string fresh = cubemono::test::without_provenance(cubemono::test::read_file(e.path().string()));
      const std::string committed =
          cubemono::test::without_provenance(cubemono::test::read_file(src + "/" + dir + "/" + e.path().filename().string()));
      if (e.path().filename() == "table3_spectrum.tex") {
        const auto diffs = cubemono::test::numdiff(committed, fresh, table3);
        for (const std::string& d : diffs) INFO(d);
        CHECK(diffs.empty());
      } else {
        CHECK(fresh == committed);
      }
    }
    CHECK(n >= (dir == "tables" ? 4u : 8u));
    fs::remove_all(out);
  }
}

TEST_CASE("check-certificate refutes a tampered file with exit 1", "[tools]") {
  namespace fs = std::filesystem;
  fs::path dir = fresh_dir("tamper");
  fs::create_directories(dir);
  std::string text = cubemono::test::read_file(std::string(CUBEMONO_SOURCE_DIR) + "/proofs/branching.json");
  auto c = nlohmann::ordered_json::parse(text);
  c["data"]["rows"][4]["decomposition"]["E"] = 2;
  std::ofstream(dir / "bad.json") << c.dump(1);
  Result r = run("cubemono check-certificate " + (dir / "bad.json").string());
  CHECK(r.status == 1);
  CHECK(r.out.find("FAIL") != std::string::npos);
  Result good = run("cubemono check-certificate " + std::string(CUBEMONO_SOURCE_DIR) + "/proofs/periodicity.json");
  CHECK(good.status == 0);
  Result missing = run("cubemono check-certificate /nonexistent/x.json");
  CHECK(missing.status == 2);
  // Unreadable or non-JSON input is bad input (2), not a refuted claim (1).
  std::ofstream(dir / "empty.json").close();
  expect_usage_error("cubemono check-certificate " + (dir / "empty.json").string(), "is not valid JSON");
  expect_usage_error("cubemono check-certificate " + dir.string(), "is a directory");
  std::ofstream(dir / "cut.json") << text.substr(0, text.size() / 2);
  expect_usage_error("cubemono check-certificate " + (dir / "cut.json").string(), "is not valid JSON");
  fs::remove_all(dir);
}

TEST_CASE("check-certificate: the edits that once crashed, hung or passed are refused (issue 13)", "[tools]") {
  namespace fs = std::filesystem;
  using Json = nlohmann::ordered_json;
  fs::path dir = fresh_dir("hardened");
  fs::create_directories(dir);
  auto load = [](const std::string& name) {
    return Json::parse(cubemono::test::read_file(std::string(CUBEMONO_SOURCE_DIR) + "/proofs/" + name));
  };
  struct Edit {
    std::string file;
    std::function<void(Json&)> apply;
    int status;
    std::string named;  // the JSON pointer for exit 2, a failing check's words for exit 1
  };
  const std::vector<Edit> edits = {
      // once SIGFPE
      {"character_table_O.json", [](Json& c) { c["data"]["classes"][2]["size"] = 0; }, 2, "/data/classes/2/size"},
      {"lattice.json", [](Json& c) { c["data"]["lattices"][1]["fields"][1]["D"] = 0; }, 2, "/data/lattices/1/fields/1/D"},
      {"lattice.json", [](Json& c) { c["data"]["lattices"][0]["Nd"] = 1; }, 2, "/data/lattices/0/Nd"},
      // once SIGSEGV or SIGABRT
      {"character_table_2O.json", [](Json& c) { c["data"]["classes"] = Json::array(); }, 2, "/data/classes"},
      {"character_table_2O.json", [](Json& c) { c["data"]["classes"][3].erase("w"); }, 2, "/data/classes/3"},
      {"branching.json", [](Json& c) { c["data"]["rows"][3]["M"] = -1; }, 2, "/data/rows/3/M"},
      {"lattice.json", [](Json& c) { c["data"]["lattices"][2]["fields"][3]["C4"]["image"][5] = -1; }, 2,
       "/data/lattices/2/fields/3/C4/image/5"},
      // once hung
      {"branching.json", [](Json& c) { c["data"]["rows"][7]["M"] = 100000000; }, 2, "/data/rows/7/M"},
      {"periodicity.json", [](Json& c) { c["data"]["direct_check_Mmax"] = 1000000000; }, 2, "/data/direct_check_Mmax"},
      // once read out of bounds
      {"lattice.json", [](Json& c) { c["data"]["lattices"][1]["fields"][2]["theta"].erase(0); }, 2, "/data/lattices/1/fields/2/theta"},
      {"lattice.json", [](Json& c) { c["data"]["lattices"][1]["fields"][2]["C3"]["phase"].erase(0); }, 2,
       "/data/lattices/1/fields/2/C3/phase"},
      // once narrowed to int and passed
      {"lattice.json", [](Json& c) { c["data"]["lattices"][0]["links"][0][0] = 4294967296LL; }, 2, "/data/lattices/0/links/0/0"},
      {"character_table_O.json", [](Json& c) { c["data"]["order"] = 4294967320LL; }, 2, "/data/order"},
      // once passed: names, the angle w, the spinorial flag, the generators, O's class names
      {"character_table_O.json", [](Json& c) { c["data"]["irreps"][3]["name"] = "T2"; c["data"]["irreps"][4]["name"] = "T1"; }, 1, "define its name"},
      {"character_table_2O.json", [](Json& c) { c["data"]["classes"][5]["w"] = "1/2*sqrt2"; }, 1, "scalar part of its representative"},
      {"character_table_2O.json", [](Json& c) { c["data"]["irreps"][5]["spinorial"] = !c["data"]["irreps"][5]["spinorial"].get<bool>(); }, 1, "spinorial"},
      {"cube_groups.json", [](Json& c) { c["data"]["generators"][1] = "1/2 1/2 1/2 -1/2"; }, 1, "stored generators"},
      {"cube_groups.json", [](Json& c) { c["data"]["class_sizes_O"][3]["name"] = "6C2p"; c["data"]["class_sizes_O"][4]["name"] = "3C2"; }, 1, "named by their rotations"},
      {"representations_2O.json", [](Json& c) { std::swap(c["data"]["irreps"][5]["name"], c["data"]["irreps"][6]["name"]); }, 1, "define its name"},
      {"representations_O.json", [](Json& c) { c["data"]["irreps"][1]["name"] = "A1"; }, 1, "named A1, A2, E, T1, T2, once each"},
      {"branching.json", [](Json& c) { c["data"]["rows"][9] = c["data"]["rows"][7]; }, 1, "every decomposition"},
      // a format string is what the checker reads by
      {"lattice.json", [](Json& c) { c["data"]["phase_format"] = "degrees"; }, 2, "/data/phase_format"},
  };
  for (std::size_t k = 0; k < edits.size(); ++k) {
    const Edit& e = edits[k];
    Json c = load(e.file);
    e.apply(c);
    const fs::path f = dir / ("edit" + std::to_string(k) + ".json");
    std::ofstream(f) << c.dump();
    Result r = run("cubemono check-certificate " + f.string());
    INFO(e.file << ": " << e.named << "\n" << r.err << r.out.substr(0, 2000));
    CHECK(r.status == e.status);
    if (e.status == 2) {
      CHECK(r.err.find("malformed at " + e.named + ":") != std::string::npos);
      CHECK(r.out.empty());
    } else {
      CHECK(r.out.find("FAIL") != std::string::npos);
      CHECK(r.out.find(e.named) != std::string::npos);
    }
  }
  // Checking scales like making: the M = 0..10000 branching certificate is re-checked (the run
  // time is measured in the closing note; the tests only require that it holds).
  Result made = run("cubemono make-certificates --out " + (dir / "big").string() + " --Mmax 10000 --lll-Mmax 0");
  REQUIRE(made.status == 0);
  CHECK(run("cubemono check-certificate " + (dir / "big" / "branching.json").string()).status == 0);
  // The schemas are printed for writers of certificates.
  Result schema = run("cubemono check-certificate --schema branching");
  CHECK(schema.status == 0);
  const Json s = Json::parse(schema.out);
  CHECK(s.at("properties").at("data").at("properties").at("Mmax").at("maximum") == 100000);
  CHECK(s.at("$defs").contains("table"));
  expect_usage_error("cubemono check-certificate --schema nonsense", "nonsense");
  expect_usage_error("cubemono check-certificate", "FILE is required");
  fs::remove_all(dir);
}
