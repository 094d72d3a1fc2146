// The README's glossary against what cubemono writes: every JSON key of every command (and of the
// files lattice --export, spectrum --vectors and make-certificates write) is in its key list, every
// listed key is written by something, no retired name appears, and every verdict is spelled one
// of the two ways (holds/fails/inconclusive in JSON, PASS/FAIL/UNDECIDED on text verdict lines).
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "test_support.h"
#include "tools/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// stdout of one command (cli_runner.h).
std::string output_of(const std::string& args) { return cubemono::test::run(args).out; }

// The words of the fenced block ```<info> of the README.
std::set<std::string> readme_block(const std::string& info) {
  std::istringstream in(cubemono::test::read_file(std::string(CUBEMONO_SOURCE_DIR) + "/README.md"));
  std::set<std::string> out;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "```" + info) {
      inside = true;
    } else if (inside && line.rfind("```", 0) == 0) {
      break;
    } else if (inside) {
      std::istringstream words(line);
      for (std::string w; std::getline(words, w, ',');) {
        const auto a = w.find_first_not_of(' '), b = w.find_last_not_of(' ');
        if (a != std::string::npos) out.insert(w.substr(a, b - a + 1));
      }
    }
  }
  return out;
}

// Every key (a decomposition's and traces' own keys are irrep and class names: data), and every
// value of a "verdict" key.
void walk(const json& j, std::set<std::string>& keys, std::set<std::string>& verdicts) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      keys.insert(it.key());
      if (it.key() == "verdict" && it->is_string()) verdicts.insert(it->get<std::string>());
      const bool data_map = it->is_object() && (it.key() == "decomposition" || it.key() == "expected_decomposition" || it.key() == "traces");
      if (!data_map) walk(*it, keys, verdicts);
    }
  } else if (j.is_array()) {
    for (const json& x : j) walk(x, keys, verdicts);
  }
}

// The JSON documents printed one after another.
std::vector<json> documents(const std::string& text) {
  std::vector<json> out;
  std::istringstream in(text);
  while (in >> std::ws && in.peek() != EOF) out.push_back(json::parse(in, nullptr, true, false));
  return out;
}

}  // namespace

TEST_CASE("the README glossary holds every JSON key cubemono writes, and every verdict is spelled its two ways", "[tools]") {
  const fs::path dir = fs::temp_directory_path() / ("cubemono_glossary_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "values.txt") << "0.0\n";
  std::ofstream(dir / "claims.json") << R"({"M": 0, "Nd": 6, "hamiltonian": "continuum", "manifolds": [{"energy": 0.0, "degeneracy": 1, "label": "A1"}]})";
  const std::string src = CUBEMONO_SOURCE_DIR;
  // Each command once, in a configuration that reaches its whole report (the cross-check, the
  // numerical half of verify-branching, a corner group, a torus).
  const std::vector<std::string> commands = {
      "verify-branching --Mmax 3 --numerical-Mmax 2",
      "cubemono character-table --group 2O",
      "cubemono branching --M 5",
      "cubemono lattice-check --Nd 3 --M 1",
      "cubemono dirac --Nd 3",
      "cubemono spectrum --M 3 --Nd 8 --manifolds 3 --cross-check 64",
      "cubemono oracle --M 0 --Nd 6 --eigenvalues " + (dir / "values.txt").string(),
      "cubemono oracle --claims " + (dir / "claims.json").string(),
      "cubemono corners --Nd 8 --M 24 --manifolds 12 --hofstadter",
      "cubemono butterfly --Nd 3 --Mmax 1",
      "cubemono butterfly --torus 3x3 --Mmax 1",
      "cubemono continuum --M 1 --Nd 5,6,7,8,9",
      "cubemono check-certificate " + src + "/proofs/cube_groups.json " + src + "/proofs/lowest_landau_level/M_01.json",
  };
  std::set<std::string> keys, verdicts;
  for (const std::string& c : commands) {
    INFO(c);
    const std::string format = " --format json";
    const std::vector<json> docs = documents(output_of(c + format));
    REQUIRE(docs.size() == 1);
    walk(docs.front(), keys, verdicts);
    // The text report of the same command: its verdict lines say PASS, FAIL or UNDECIDED.
    if (c.rfind("cubemono butterfly", 0) == 0) continue;  // CSV, no verdict
    std::istringstream text(output_of(c));
    for (std::string line; std::getline(text, line);) {
      if (line.rfind("verdict: ", 0) != 0) continue;
      INFO(line);
      const std::string word = line.substr(9, line.find_first_of(" :(", 9) - 9);
      CHECK((word == "PASS" || word == "FAIL" || word == "UNDECIDED"));
    }
  }
  {
    auto docs = documents(output_of("cubemono lattice --Nd 3 --sites json"));
    REQUIRE(docs.size() == 1);
    walk(docs.front(), keys, verdicts);
  }
  // The files the exporting commands write, and the committed certificates.
  output_of("cubemono lattice --Nd 3 --M 1 --export " + (dir / "export").string());
  output_of("cubemono spectrum --M 3 --Nd 6 --manifolds 2 --vectors " + (dir / "vectors").string());
  {
    // Labelling vectors without a claim (oracle --label-vectors), with a manifold's vectors just written.
    auto docs = documents(output_of("cubemono oracle --M 3 --Nd 6 --label-vectors " + (dir / "vectors" / "manifold_01.npy").string() +
                                    " --format json"));
    REQUIRE(docs.size() == 1);
    walk(docs.front(), keys, verdicts);
  }
  std::vector<fs::path> files;
  for (const fs::path& folder : {dir / "export", dir / "vectors", fs::path(src) / "proofs", fs::path(src) / "proofs" / "lowest_landau_level"})
    for (const auto& e : fs::directory_iterator(folder))
      if (e.path().extension() == ".json") files.push_back(e.path());
  CHECK(files.size() >= 3 + 1 + 8 + 31);
  for (const fs::path& f : files) {
    INFO(f.string());
    walk(json::parse(cubemono::test::read_file(f.string())), keys, verdicts);
  }
  fs::remove_all(dir);

  const std::set<std::string> listed = readme_block("keys"), retired = readme_block("retired");
  REQUIRE(listed.size() > 150);
  REQUIRE(retired.size() > 10);
  for (const std::string& k : keys) {
    INFO("key written but not in the README glossary: " << k);
    CHECK(listed.count(k) == 1);
  }
  for (const std::string& k : listed) {
    INFO("key in the README glossary that nothing writes: " << k);
    CHECK(keys.count(k) == 1);
  }
  for (const std::string& k : retired) {
    INFO("retired name still written: " << k);
    CHECK(keys.count(k) == 0);
    CHECK(listed.count(k) == 0);
  }
  for (const std::string& v : verdicts) {
    INFO("verdict spelled " << v);
    CHECK((v == "holds" || v == "fails" || v == "inconclusive"));
  }
}
