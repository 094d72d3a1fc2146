// Smoke and bad-input tests of the executables, run as a user would run them.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <sstream>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include <gmp.h>

#include "numdiff.h"
#include "cli/process_tuning.h"
#include "test_support.h"

namespace {

struct Result {
  int status;
  std::string out;
  std::string err;
};

Result run(const std::string& args) {
  namespace fs = std::filesystem;
  static int counter = 0;
  fs::path err = fs::temp_directory_path() / ("cubemono_cli_err_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::string cmd = std::string(CUBEMONO_BIN_DIR) + "/" + args + " 2>" + err.string();
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::string out;
  std::array<char, 4096> buf;
  for (std::size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) out.append(buf.data(), n);
  int status = pclose(p);
  Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, cubemono::test::read_file(err.string())};
  fs::remove(err);
  return r;
}

std::filesystem::path fresh_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("cubemono_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

void expect_usage_error(const std::string& args, const std::string& named) {
  INFO(args);
  Result r = run(args);
  CHECK(r.status == 2);
  CHECK(r.err.find(named) != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);  // one line
  CHECK(r.out.empty());
}

}  // namespace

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

TEST_CASE("bad input exits 2 with one line naming the bad value", "[tools]") {
  expect_usage_error("verify-branching --Mmax -1", "-1");
  expect_usage_error("verify-branching --Mmax abc", "'abc'");
  expect_usage_error("verify-branching --Mmax 100001", "100001");
  expect_usage_error("verify-branching --Mmax 99999999999999999999", "99999999999999999999");
  expect_usage_error("verify-branching --Mmax 3 --frobnicate", "--frobnicate");
  expect_usage_error("verify-branching", "--Mmax");
  expect_usage_error("verify-branching --Mmax 3 --format xml", "'xml'");
  expect_usage_error("cubemono character-table --group D4", "'D4'");
  expect_usage_error("cubemono branching --M 1.5", "'1.5'");
  expect_usage_error("cubemono frobnicate", "'frobnicate'");
  expect_usage_error("cubemono lattice-check --Nd 1 --M 2", "got 1");
  expect_usage_error("cubemono lattice-check --Nd 100000 --M 2", "100000");
  expect_usage_error("cubemono lattice-check --Nd 4 --M x/2", "'x/2'");
  expect_usage_error("cubemono lattice-check --Nd 4 --M 1/0", "'1/0'");
  expect_usage_error("cubemono lattice --Nd 4 --M 1/2 --export /tmp/cubemono_never", "'1/2'");
  expect_usage_error("cubemono dirac --Nd two", "'two'");
  expect_usage_error("cubemono spectrum --M 1/2 --Nd 4 --manifolds 2", "'1/2'");
  expect_usage_error("cubemono spectrum --M 1 --Nd 3 --manifolds 27", "27");
  expect_usage_error("cubemono spectrum --M 1 --Nd 3 --manifolds 0", "got 0");
  expect_usage_error("cubemono spectrum --M 1 --Nd 5 --manifolds 2 --hofstadter --onsite", "--onsite");
  expect_usage_error("cubemono spectrum --M 1 --Nd 1024 --manifolds 2", "refused before allocating");
}

TEST_CASE("every command answers --help", "[tools]") {
  for (const char* c : {"verify-branching --help", "cubemono --help", "cubemono character-table --help", "cubemono branching --help",
                        "cubemono make-tables --help", "cubemono make-certificates --help", "cubemono check-certificate --help",
                        "cubemono lattice-check --help", "cubemono lattice-sweep --help", "cubemono dirac --help",
                        "cubemono lattice --help", "cubemono spectrum --help", "cubemono continuum --help",
                        "cubemono figures --help"}) {
    INFO(c);
    Result r = run(c);
    CHECK(r.status == 0);
    CHECK(r.out.find("usage:") != std::string::npos);
  }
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
      const std::string fresh = cubemono::test::read_file(e.path().string());
      const std::string committed = cubemono::test::read_file(src + "/" + dir + "/" + e.path().filename().string());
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

TEST_CASE("a failed command leaves no output file behind", "[tools]") {
  namespace fs = std::filesystem;
  fs::path out = fresh_dir("bad_tables");
  Result r = run("cubemono make-tables --out " + out.string() + " --Mmax abc");
  CHECK(r.status == 2);
  CHECK(!fs::exists(out));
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

TEST_CASE("strict command lines: the cases of issue 13 are refused with exit 2", "[tools]") {
  // A side beyond int once wrapped to 3 and ran a 3 x 5 torus.
  expect_usage_error("cubemono butterfly --torus 4294967299x5 --Mmax 1", "'4294967299x5'");
  // Integers with a leading newline, vertical tab or a trailing carriage return once ran as 5.
  expect_usage_error("cubemono branching --M \"$(printf '\\n5')\"", "must be an integer");
  expect_usage_error("cubemono branching --M \"$(printf '\\v5')\"", "must be an integer");
  expect_usage_error("cubemono branching --M \"$(printf '5\\r')\"", "must be an integer");
  expect_usage_error("cubemono branching --M ' 5'", "must be an integer");
  // Stray positional arguments, and options that do not apply to the chosen mode.
  expect_usage_error("cubemono branching --M 5 extra", "extra");
  expect_usage_error("cubemono lattice --sites csv --M abc", "'abc'");
  expect_usage_error("cubemono lattice --sites csv --Nd 3 --export /tmp/cubemono_never", "--export");
  // A branching certificate's Mmax far beyond the budget is malformed before anything is allocated.
  namespace fs = std::filesystem;
  fs::path dir = fresh_dir("strict");
  fs::create_directories(dir);
  auto c = nlohmann::ordered_json::parse(cubemono::test::read_file(std::string(CUBEMONO_SOURCE_DIR) + "/proofs/branching.json"));
  c["data"]["Mmax"] = 1000000000;
  std::ofstream(dir / "huge.json") << c.dump();
  expect_usage_error("cubemono check-certificate " + (dir / "huge.json").string(), "/data/Mmax: expected an integer in 0..100000");
  fs::remove_all(dir);
}

TEST_CASE("lattice-check passes for integer M and fails for M = 1/2 naming the plaquette", "[tools]") {
  Result ok = run("cubemono lattice-check --Nd 7 --M 5");
  CHECK(ok.status == 0);
  CHECK(ok.out.find("verdict: PASS") != std::string::npos);
  CHECK(ok.out.find("group law: U(a) U(b) = U(ab) for all 2304 pairs") != std::string::npos);
  Result bad = run("cubemono lattice-check --Nd 7 --M 1/2");
  CHECK(bad.status == 1);
  CHECK(bad.out.find("fails at 1: [plaquette") != std::string::npos);
  CHECK(bad.out.find("verdict: FAIL") != std::string::npos);
  auto j = nlohmann::json::parse(run("cubemono lattice-check --Nd 3 --M 2 --format json").out);
  CHECK(j["verdict"] == "holds");
  CHECK(j["Nd"] == 3);
  CHECK(!std::filesystem::exists("/tmp/cubemono_never"));
}

TEST_CASE("dirac derives B in (pi/3) Z", "[tools]") {
  Result r = run("cubemono dirac --Nd 6");
  CHECK(r.status == 0);
  CHECK(r.out.find("allowed: B in (pi/3) Z, i.e. B = M pi/3 with M in Z") != std::string::npos);
  auto j = nlohmann::json::parse(run("cubemono dirac --Nd 6 --format json").out);
  CHECK(j["allowed_M_multiples_of"] == "1");
  CHECK(j["plaquette_constraints"].size() == 1);
}

TEST_CASE("lattice --sites prints the canonical site table; lattice-sweep runs a small range", "[tools]") {
  Result r = run("cubemono lattice --Nd 3 --sites csv");
  CHECK(r.status == 0);
  CHECK(r.out.rfind("index,face,x,y,z\n0,1,-1/2,-1/2,-1/2\n", 0) == 0);
  Result s = run("cubemono lattice-sweep --Ndmax 4 --Mmax 3");
  CHECK(s.status == 0);
  CHECK(s.out.find("N_d = 4: M = 0..3 all PASS") != std::string::npos);
}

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

TEST_CASE("butterfly: whole spectra against the flux, CSV and JSON", "[tools]") {
  Result r = run("cubemono butterfly --Nd 4 --Mmin 2 --Mmax 4");
  CHECK(r.status == 0);
  CHECK(r.out.rfind("M,flux,energy\n", 0) == 0);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1 + 3 * 56);  // 56 sites, three values of M
  auto j = nlohmann::json::parse(run("cubemono butterfly --Nd 4 --Mmax 1 --onsite --format json").out);
  CHECK(j["hamiltonian"] == "onsite");
  REQUIRE(j["columns"].size() == 2);
  CHECK(j["columns"][1]["energies"].size() == 56);
  Result torus = run("cubemono butterfly --torus 3x4 --Mmax 2");
  CHECK(torus.status == 0);
  CHECK(std::count(torus.out.begin(), torus.out.end(), '\n') == 1 + 3 * 12);
  expect_usage_error("cubemono butterfly --torus 3y4 --Mmax 2", "'3y4'");
  expect_usage_error("cubemono butterfly --torus 3x4 --Nd 4 --Mmax 2", "--torus");
  expect_usage_error("cubemono butterfly --torus 3x4 --Mmax 13", "13");
  expect_usage_error("cubemono butterfly --Nd 4 --Mmax 55", "55");
  expect_usage_error("cubemono butterfly --Nd 30 --Mmax 1", "30");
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

TEST_CASE("inputs that are not bounded regular files, or repeat a JSON key, exit 2 at once", "[tools]") {
  const std::filesystem::path base = fresh_dir("hostile");
  std::filesystem::create_directories(base);
  const std::string dir = base.string();
  auto write_text = [](const std::string& path, const std::string& text) { std::ofstream(path) << text; };
  // Devices and folders: once read for 42 s to 16.9 GB, or an internal error.
  expect_usage_error("cubemono oracle --M 2 --Nd 9 --eigenvalues /dev/zero", "not a regular file");
  expect_usage_error("cubemono oracle --claims " + dir, "is a directory");
  expect_usage_error("cubemono check-certificate " + dir, "is a directory");
  expect_usage_error("cubemono check-certificate /dev/zero", "not a regular file");
  std::filesystem::create_symlink("/dev/zero", dir + "/zero.npy");
  expect_usage_error("cubemono oracle --M 2 --Nd 9 --eigenvalues " + dir + "/zero.npy", "not a regular file");
  write_text(dir + "/vectors.json", R"({"M": 2, "Nd": 9, "hamiltonian": "continuum", "manifolds": [)"
                                    R"({"energy": 1.0, "degeneracy": 1, "label": "A1", "vectors": "zero.npy"}]})");
  expect_usage_error("cubemono oracle --claims " + dir + "/vectors.json", "not a regular file");
  // A key given twice: last-wins would claim G1.
  write_text(dir + "/twice.json", R"({"M": 1, "Nd": 9, "hamiltonian": "continuum", "manifolds": [)"
                                  R"({"energy": 1.0, "degeneracy": 2, "label": "H", "label": "G1"}]})");
  expect_usage_error("cubemono oracle --claims " + dir + "/twice.json", "\"label\" appears twice");
  std::string certificate = cubemono::test::read_file(std::string(CUBEMONO_SOURCE_DIR) + "/proofs/branching.json");
  REQUIRE(certificate.find("{") == 0);
  REQUIRE(certificate.find("\"kind\"") != std::string::npos);
  write_text(dir + "/twice_cert.json", "{\"kind\": \"x\", " + certificate.substr(1));
  expect_usage_error("cubemono check-certificate " + dir + "/twice_cert.json", "\"kind\" appears twice");
  // Over the certificates' limit of 8 MiB (their document tree takes up to 14 times the text), and
  // more manifolds claimed than the lattice has states (152 at N_d = 6): refused before storing any.
  write_text(dir + "/large_cert.json", "{\"kind\": \"branching\", \"pad\": \"" + std::string(9u << 20, 'x') + "\"}");
  expect_usage_error("cubemono check-certificate " + dir + "/large_cert.json", "above the limit of 8 MiB");
  std::string many = R"({"M": 0, "Nd": 6, "hamiltonian": "continuum", "manifolds": [)";
  for (int i = 0; i < 153; ++i) many += std::string(i ? "," : "") + R"({"energy": 1.0, "degeneracy": 1, "label": "A1"})";
  write_text(dir + "/many.json", many + "]}");
  expect_usage_error("cubemono oracle --claims " + dir + "/many.json", "153 claimed, more than the 152 states");
  std::filesystem::remove_all(dir);
}

namespace {

// The peak resident memory (bytes) of `cubemono ARGS...` run as a child, and its exit status.
std::pair<long, int> peak_memory(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::vector<char*> argv;
    const std::string program = std::string(CUBEMONO_BIN_DIR) + "/cubemono";
    argv.push_back(const_cast<char*>(program.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::freopen("/dev/null", "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    execv(program.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  struct rusage usage {};
  REQUIRE(wait4(pid, &status, 0, &usage) == pid);
  return {usage.ru_maxrss * 1024L, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

}  // namespace

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CUBEMONO_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define CUBEMONO_TEST_ASAN 1
#endif

TEST_CASE("reading a claim's vectors takes at most twice the file's size in memory", "[tools]") {
#ifdef CUBEMONO_TEST_ASAN
  return;  // AddressSanitizer's shadow memory and redzones are part of the peak: measured elsewhere
#endif
  // N_d = 9 has 386 sites; a 386 x 10866 complex128 array is 67 MB. It is read in full, then
  // refused for its width (one claimed state): exit 2 either way, and the peak is measured.
  const std::filesystem::path base = fresh_dir("memory");
  std::filesystem::create_directories(base);
  const std::string dir = base.string();
  auto npy = [&](const std::string& name, long cols) {
    std::string dict = "{'descr': '<c16', 'fortran_order': False, 'shape': (386, " + std::to_string(cols) + "), }";
    dict.append((64 - (10 + dict.size() + 1) % 64) % 64, ' ');
    dict += '\n';
    std::ofstream out(dir + "/" + name, std::ios::binary);
    out << std::string("\x93NUMPY", 6) << '\x01' << '\x00' << static_cast<char>(dict.size() & 0xff)
        << static_cast<char>(dict.size() >> 8) << dict;
    const std::vector<char> row(static_cast<std::size_t>(cols) * 16, '\0');
    for (int i = 0; i < 386; ++i) out.write(row.data(), static_cast<std::streamsize>(row.size()));
    return static_cast<long>(std::filesystem::file_size(dir + "/" + name));
  };
  auto claims = [&](const std::string& name, const std::string& vectors) {
    std::ofstream(dir + "/" + name) << R"({"M": 2, "Nd": 9, "hamiltonian": "continuum", "manifolds": [)"
                                    << R"({"energy": 1.0, "degeneracy": 1, "label": "A1", "vectors": ")" << vectors << "\"}]}";
    return dir + "/" + name;
  };
  npy("small.npy", 2);
  const long size = npy("large.npy", 10866);
  const auto [base_peak, base_status] = peak_memory({"oracle", "--claims", claims("small.json", "small.npy")});
  const auto [peak, status] = peak_memory({"oracle", "--claims", claims("large.json", "large.npy")});
  CHECK(base_status == 2);
  CHECK(status == 2);
  INFO("peak " << peak << " bytes against " << base_peak << " for a small file; the file is " << size << " bytes");
  CHECK(peak - base_peak <= 2 * size + (8L << 20));  // 8 MB for allocator slack
  std::filesystem::remove_all(dir);
}

TEST_CASE("a long claims file or eigenvalue list takes at most twice its size in memory", "[tools]") {
#ifdef CUBEMONO_TEST_ASAN
  return;  // AddressSanitizer's shadow memory and redzones are part of the peak
#endif
  // 400000 claims (26 MB) and 3 million eigenvalues (27 MB) for N_d = 1024: read in full, then
  // refused by the solver's memory estimate (exit 2); the peak is measured against a short file's.
  // The claims are read as a stream of JSON events into 80-byte claims (a JSON document tree took
  // 13 times the text).
  const std::filesystem::path base = fresh_dir("json_memory");
  std::filesystem::create_directories(base);
  const std::string dir = base.string();
  auto claims = [&](const std::string& name, int count) {
    std::ofstream out(dir + "/" + name);
    out << R"({"M": 0, "Nd": 1024, "hamiltonian": "continuum", "manifolds": [)";
    for (int i = 0; i < count; ++i) out << (i ? "," : "") << R"({"energy": )" << 0.5 + i * 1e-6 << R"(, "degeneracy": 1, "label": "A1"})";
    out << "]}";
    return dir + "/" + name;
  };
  auto values = [&](const std::string& name, int count) {
    std::ofstream out(dir + "/" + name);
    for (int i = 0; i < count; ++i) out << 0.5 + i * 1e-6 << "\n";
    return dir + "/" + name;
  };
  struct Case {
    std::vector<std::string> small, large;
    std::string file;
  };
  const std::string big_claims = claims("large.json", 400000), big_values = values("large.txt", 3000000);
  for (const Case& c : {Case{{"oracle", "--claims", claims("small.json", 10)}, {"oracle", "--claims", big_claims}, big_claims},
                        Case{{"oracle", "--M", "0", "--Nd", "1024", "--eigenvalues", values("small.txt", 10)},
                             {"oracle", "--M", "0", "--Nd", "1024", "--eigenvalues", big_values}, big_values}}) {
    const long size = static_cast<long>(std::filesystem::file_size(c.file));
    const auto [base_peak, base_status] = peak_memory(c.small);
    const auto [peak, status] = peak_memory(c.large);
    INFO(c.file << ": peak " << peak << " bytes against " << base_peak << " for a short file; the file is " << size << " bytes");
    CHECK(base_status == 2);
    CHECK(status == 2);
    CHECK(peak - base_peak <= 2 * size + (8L << 20));  // 8 MB for allocator slack
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("an eigenvalue file's numbers: a subnormal is one, an embedded NUL is refused", "[tools]") {
  const std::filesystem::path base = fresh_dir("numbers");
  std::filesystem::create_directories(base);
  const std::string dir = base.string();
  std::ofstream(dir + "/tiny.txt") << "4.9e-324\n";
  const Result tiny = run("cubemono oracle --M 2 --Nd 9 --eigenvalues " + dir + "/tiny.txt");
  CHECK(tiny.status == 1);  // read, and answered: no eigenvalue is that small
  {
    std::ofstream nul(dir + "/nul.txt", std::ios::binary);
    nul << "1.5" << '\0' << "garbage\n";
  }
  expect_usage_error("cubemono oracle --M 2 --Nd 9 --eigenvalues " + dir + "/nul.txt", "'1.5\\0garbage' is not a number");
  std::filesystem::remove_all(dir);
}

TEST_CASE("an empty path, list or name is refused, naming the option", "[tools]") {
  expect_usage_error("cubemono spectrum --M 4 --Nd 8 --manifolds 2 --vectors ''", "--vectors");
  expect_usage_error("cubemono continuum --M 4 --Nd ''", "--Nd");
  expect_usage_error("cubemono continuum --Mmax 2 --tables ''", "--tables");
  expect_usage_error("cubemono figures --out /tmp/cubemono_never --only ''", "--only");
  expect_usage_error("cubemono figures --out /tmp/cubemono_never --only link_variables,", "empty figure name");
  expect_usage_error("cubemono figures --out ''", "--out");
  expect_usage_error("cubemono oracle --M 2 --Nd 9 --eigenvalues ''", "--eigenvalues");
  expect_usage_error("cubemono oracle --claims ''", "--claims");
  expect_usage_error("cubemono lattice --Nd 4 --M 1 --export ''", "--export");
  expect_usage_error("cubemono make-tables --out ''", "--out");
  expect_usage_error("cubemono check-certificate ''", "FILE");
  expect_usage_error("cubemono butterfly --torus '' --Mmax 2", "--torus");
  CHECK_FALSE(std::filesystem::exists("/tmp/cubemono_never"));
}

TEST_CASE("output that cannot be written exits 2 and says so", "[tools]") {
  if (!std::filesystem::exists("/dev/full")) return;
  for (const char* command : {"cubemono branching --M 3", "verify-branching --Mmax 3 --exact-only", "cubemono character-table --group O"}) {
    INFO(command);
    Result r = run(std::string(command) + " >/dev/full");
    CHECK(r.status == 2);
    CHECK(r.err.find("cannot write the output") != std::string::npos);
  }
}

TEST_CASE("continuum prints the documented JSON and refuses bad ladders with exit 2", "[tools]") {
  Result r = run("cubemono continuum --M 2 --Nd 9,11,13,15,17 --format json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["M"] == 2);
  CHECK(j["Nd"] == nlohmann::json({9, 11, 13, 15, 17}));
  REQUIRE(!j["levels"].empty());
  CHECK(j["levels"][0]["label"] == "T1");
  CHECK(j["levels"][0]["degeneracy"] == 3);
  CHECK(j["levels"][0]["energies"].size() == 5);
  for (const char* key : {"continuum", "error", "order"}) CHECK(j["levels"][0][key].is_number());
  CHECK(j["lll"]["conclusion"] == "degenerate");
  CHECK(r.err.find("N_d 5/5") != std::string::npos);  // progress on stderr

  for (const char* bad : {"--M 2 --Nd 9,8,10,11,12", "--M 2 --Nd 9,11", "--M 2 --Nd 9,x,10,11,12",
                                 "--M 2 --Nd 2,9,10,11,12", "--M 2 --tables /tmp/x", "--M 2 --Mmax 3", ""}) {
    INFO(bad);
    Result b = run(std::string("cubemono continuum ") + bad);
    CHECK(b.status == 2);
    CHECK(b.out.empty());
  }
  CHECK(run("cubemono continuum --M 2 --Nd 9,x,10,11,12").err.find("'x'") != std::string::npos);
}

TEST_CASE("continuum table: --Mmax 12 --tables regenerates tables/continuum_lll.* (by meaning)", "[tools]") {
  // A regression guard (same generator); the real checks are tests/analysis/test_continuum.cpp
  // (2 pi^2, the M = 4 level at B) and the one below, against the continuum theory: the mean of
  // the lowest Landau level tends to B = pi M / 3 (paper Sec. V), for every M in the table.
  // The committed files were generated on another machine: text and integers must be equal,
  // numbers agree within the tolerances below and one unit of their last printed digit (numdiff.h).
  // The tolerances: a value at the finest N_d within twice its row's bound (both values are within
  // their bounds of the same eigenvalues); a bound within 80% of the larger, a factor of 5 (two
  // steps of its 1-2-5 grid: residuals vary by up to 2.9x between the native g++, portable g++ and
  // portable clang builds); continuum values and error bars within 1e-9 absolute, ten times the largest
  // change measured between those builds (1e-10, the residuals amplified by the fit); orders
  // within 1e-4 (measured: 3e-6).
  namespace fs = std::filesystem;
  using cubemono::test::FieldKind;
  fs::path out = fresh_dir("continuum_tables");
  Result r = run("cubemono continuum --Mmax 12 --tables " + out.string());
  REQUIRE(r.status == 0);
  cubemono::test::NumdiffRules csv_rules;
  csv_rules.separator = ',';
  csv_rules.fields = {{FieldKind::Text},  {FieldKind::Text},         {FieldKind::Text},         {FieldKind::Text},
                      {FieldKind::Number, 0, 0, 5, 2.0},             {FieldKind::Number, 0, 0.8, -1, 0, false},
                      {FieldKind::Number, 1e-9}, {FieldKind::Number, 1e-9}, {FieldKind::Number, 1e-4}, {FieldKind::Text}};
  cubemono::test::NumdiffRules tex_rules;
  tex_rules.separator = '&';
  tex_rules.fields = {{FieldKind::Text}, {FieldKind::Text}, {FieldKind::Mixed, 1e-9}, {FieldKind::Mixed, 1e-9}, {FieldKind::Text}};
  for (const auto& [name, rules] : {std::pair{"continuum_lll.tex", tex_rules}, std::pair{"continuum_lll.csv", csv_rules}}) {
    INFO(name);
    const auto diffs = cubemono::test::numdiff(cubemono::test::read_file(std::string(CUBEMONO_SOURCE_DIR) + "/tables/" + name),
                                               cubemono::test::read_file((out / name).string()), rules);
    for (const std::string& d : diffs) INFO(d);
    CHECK(diffs.empty());
  }
  std::istringstream csv(cubemono::test::read_file((out / "continuum_lll.csv").string()));
  std::string line;
  std::getline(csv, line);
  int means = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    REQUIRE(f.size() >= 9);
    INFO(line);
    // at_finest_Nd is printed to the decade above ten times its bound (format.h, supported_unit):
    // its last digit's unit is at least ten times the bound as printed (rounded up onto the 1-2-5
    // grid, at most to that decade), and no finer digit is shown. The bound is two residuals at most, each below the solver's target 1e-12 ||H||
    // (||H|| <= 16 (N_d - 1)^2 = 102400 at N_d = 81).
    const double bound = std::stod(f[5]);
    CHECK(bound > 0);
    CHECK(bound <= 2 * 1e-12 * 102400 * 2.5);  // 2.5: the grid's widest step, 2 -> 5
    CHECK((f[5][0] == '1' || f[5][0] == '2' || f[5][0] == '5'));
    if (f[4] != "0") {
      const std::size_t e = f[4].find('e'), point = f[4].find('.');
      const int decimals = point == std::string::npos ? 0 : static_cast<int>(e - point - 1);
      const double unit = std::pow(10.0, std::stoi(f[4].substr(e + 1)) - decimals);
      CHECK(unit >= 10 * bound * (1 - 1e-12));
      CHECK(unit <= 100 * bound);
    }
    // The continuum value has the last place of its error bar's second digit.
    if (f[6] != "0" && f[1] == "splitting") {
      const std::size_t e6 = f[6].find('e'), p6 = f[6].find('.');
      const int d6 = p6 == std::string::npos ? 0 : static_cast<int>(e6 - p6 - 1);
      CHECK(std::pow(10.0, std::stoi(f[6].substr(e6 + 1)) - d6) == Approx(std::pow(10.0, std::stoi(f[7].substr(f[7].find('e') + 1)) - 1)));
    }
    if (f[1] != "mean_minus_B") continue;
    ++means;
    CHECK(std::abs(std::stod(f[6])) <= 2 * std::stod(f[7]));
  }
  CHECK(means == 13);
  fs::remove_all(out);
}

TEST_CASE("figures refuses unknown names and leaves nothing behind when drawing fails", "[tools]") {
  namespace fs = std::filesystem;
  fs::path out = fresh_dir("figures");
  Result bad = run("cubemono figures --quick --out " + out.string() + " --only link_variables,nope");
  CHECK(bad.status == 2);
  CHECK(bad.err.find("'nope'") != std::string::npos);
  CHECK(!fs::exists(out / "link_variables"));
  // A plotting step that fails: exit 2, and neither the figure's folder nor its staging folder stays.
  ::setenv("CUBEMONO_PYTHON", "/bin/false", 1);
  Result failed = run("cubemono figures --quick --out " + out.string() + " --only link_variables");
  ::unsetenv("CUBEMONO_PYTHON");
  CHECK(failed.status == 2);
  CHECK(failed.err.find("could not be drawn") != std::string::npos);
  CHECK(!fs::exists(out / "link_variables"));
  // The output folder it made for the figure goes too.
  CHECK(!fs::exists(out));
  fs::remove_all(out);
}

namespace {

// A command run under an address-space limit, with its status and its merged output.
std::pair<int, std::string> run_limited(const std::string& args, long kilobytes) {
  const std::string cmd = "bash -c 'ulimit -v " + std::to_string(kilobytes) + "; exec " + std::string(CUBEMONO_BIN_DIR) +
                          "/cubemono " + args + "' 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return {-1, "popen failed"};
  std::string out;
  std::array<char, 4096> buf;
  for (std::size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace

TEST_CASE("spectrum, butterfly and dirac respect the process's own memory limit (ulimit -v)", "[tools]") {
  // AddressSanitizer maps terabytes of shadow memory and cannot start under ulimit -v.
  if (std::getenv("ASAN_OPTIONS")) return;
  // Each is estimated above the limit and must be refused up front with exit 2, not die allocating:
  // N_d = 160 at about 3 GB; the 120 x 120 torus at about 6.6 GB per dense solve (its measured
  // peak at 50 x 50 is the estimate's 200 MB); dirac at N_d = 1024 at about 2.5 GB (it aborted in
  // GMP's allocator before it had an estimate).
  for (const std::string args : {"spectrum --M 4 --Nd 160 --manifolds 5", "butterfly --torus 120x120 --Mmax 0",
                                 "butterfly --Nd 24 --Mmax 3000", "dirac --Nd 1024"}) {
    const auto [status, out] = run_limited(args, 400000);
    INFO(args << "\n" << out);
    CHECK(status == 2);
    CHECK(out.find("refused before allocating") != std::string::npos);
    CHECK(out.find("needs about") != std::string::npos);
  }
}

TEST_CASE("GMP running out of memory is an exception the command line answers, not an abort", "[tools]") {
  if (std::getenv("ASAN_OPTIONS")) return;  // AddressSanitizer cannot run under an address-space limit
  // In a child limited to 256 MB: 3^(2^32) needs 850 MB of limbs. With GMP's own allocation
  // functions this aborts (SIGABRT); with the tools' it throws std::bad_alloc.
  auto outcome = [](bool throwing) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      rlimit limit{256L << 20, 256L << 20};
      ::setrlimit(RLIMIT_AS, &limit);
      if (throwing) cubemono::cli::throw_when_gmp_runs_out();
      try {
        mpz_t x;
        mpz_init(x);
        mpz_ui_pow_ui(x, 3, 1UL << 32);
      } catch (const std::bad_alloc&) {
        ::_exit(7);
      }
      ::_exit(0);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return status;
  };
  const int with = outcome(true), without = outcome(false);
  CHECK(WIFEXITED(with));
  CHECK(WEXITSTATUS(with) == 7);
  CHECK(WIFSIGNALED(without));  // the failure the throwing functions replace
}

TEST_CASE("one rule for blanks in numbers, control characters escaped, unknown options named", "[tools]") {
  const std::string ev = (std::filesystem::temp_directory_path() / ("cubemono_blank_" + std::to_string(::getpid()) + ".txt")).string();
  std::ofstream(ev) << "1.0\n";
  // Blanks around a number are refused for every kind of number, integer, fraction or real.
  expect_usage_error("cubemono spectrum --M ' 4' --Nd 6 --manifolds 2", "' 4'");
  expect_usage_error("cubemono lattice-check --Nd 4 --M ' 1/2'", "' 1/2'");
  expect_usage_error("cubemono oracle --M 1 --Nd 6 --eigenvalues " + ev + " --tolerance ' 1e-3'", "' 1e-3'");
  expect_usage_error("cubemono oracle --M 1 --Nd 6 --eigenvalues " + ev + " --tolerance '1e-3 '", "'1e-3 '");
  expect_usage_error("cubemono continuum --M 1 --Nd ' 6,8,10,12,14'", "' 6'");
  // A newline, a tab or an escape character in a value is spelled out, on one line.
  expect_usage_error("cubemono spectrum --M \"$(printf '4\\n5')\" --Nd 6 --manifolds 2", "'4\\n5'");
  expect_usage_error("cubemono oracle --M 1 --Nd 6 --eigenvalues \"$(printf 'a\\tb\\033[31m')\"", "'a\\tb\\x1b[31m'");
  // An unknown option is named, even where a required one is missing too.
  expect_usage_error("cubemono --bogus", "'--bogus'");
  expect_usage_error("cubemono spectrum --bogus --M 2", "'--bogus'");
  std::filesystem::remove(ev);
}
