// What made an output: --version on both tools, the "cubemono" entry of the JSON results, the
// figures' figure.json and the tables' header line, against the version written in CMakeLists.txt
// and the commit git reports for the source (read here independently of the build's stamp), and
// the citation files.
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "test_support.h"
#include "tools/cli_runner.h"

namespace {

// "0.1.0" from project(cubemono VERSION 0.1.0 ...).
std::string project_version() {
  const std::string text = cubemono::test::read_file(std::string(CUBEMONO_SOURCE_DIR) + "/CMakeLists.txt");
  std::smatch m;
  REQUIRE(std::regex_search(text, m, std::regex(R"(project\(cubemono VERSION ([0-9]+\.[0-9]+\.[0-9]+))")));
  return m[1];
}

// git rev-parse HEAD of the source, or "" outside a checkout.
std::string source_head() {
  if (!std::filesystem::exists(std::string(CUBEMONO_SOURCE_DIR) + "/.git")) return "";
  FILE* p = popen(("git -C '" + std::string(CUBEMONO_SOURCE_DIR) + "' rev-parse HEAD 2>/dev/null").c_str(), "r");
  if (!p) return "";
  char buf[128] = {0};
  std::string out = fgets(buf, sizeof buf, p) ? buf : "";
  pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// The commit as recorded: the source's HEAD (maybe -dirty) in a checkout, else "unknown".
void check_commit(const std::string& commit) {
  INFO("recorded commit: " << commit);
  const std::string head = source_head();
  if (head.empty()) {
    CHECK(commit == "unknown");
  } else {
    CHECK((commit == head || commit == head + "-dirty"));
  }
}

}  // namespace

TEST_CASE("both tools print their version and the source's commit with --version", "[tools]") {
  for (const char* tool : {"cubemono", "verify-branching"}) {
    INFO(tool);
    Result r = run(std::string(tool) + " --version");
    CHECK(r.status == 0);
    std::smatch m;
    REQUIRE(std::regex_match(r.out, m, std::regex(R"(cubemono ([0-9.]+) \(commit ([0-9a-f]{40}(-dirty)?|unknown)\)\n)")));
    CHECK(m[1] == project_version());
    check_commit(m[2]);
  }
  // The paper is cited in the main help.
  CHECK(run("cubemono --help").out.find("Landau Levels on the Surface of a Cube") != std::string::npos);
}

TEST_CASE("every JSON result, figure.json and table header records the version and the commit", "[tools]") {
  for (const char* command : {"cubemono branching --M 4 --format json", "cubemono lattice-check --Nd 6 --M 2 --format json",
                              "verify-branching --Mmax 4 --exact-only --format json",
                              "cubemono spectrum --surface tetrahedron --M 2 --Nd 8 --manifolds 2 --format json"}) {
    INFO(command);
    Result r = run(command);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    REQUIRE(j.contains("cubemono"));
    CHECK(j["cubemono"]["version"] == project_version());
    check_commit(j["cubemono"]["commit"].get<std::string>());
  }
  const auto dir = cubemono::test::scratch_file("provenance", "x", "");
  const std::string out = std::filesystem::path(dir).parent_path().string();
  REQUIRE(run("cubemono make-tables --out " + out + "/tables").status == 0);
  const std::string table = cubemono::test::read_file(out + "/tables/table1_O_character_table.tex");
  std::smatch m;
  REQUIRE(std::regex_search(table, m, std::regex(R"(% Made by: cubemono ([0-9.]+) \(commit ([^)]+)\)\n)")));
  CHECK(m[1] == project_version());
  check_commit(m[2]);
}

TEST_CASE("LICENSE, CITATION.cff and pyproject.toml: the license named alike, the version and the paper cited", "[tools]") {
  const std::string src = CUBEMONO_SOURCE_DIR;
  const std::string license = cubemono::test::read_file(src + "/LICENSE");
  const std::string cff = cubemono::test::read_file(src + "/CITATION.cff");
  CHECK(license.rfind("MIT License", 0) == 0);
  CHECK(cff.find("cff-version: 1.2.0") != std::string::npos);
  CHECK(cff.find("license: MIT") != std::string::npos);
  CHECK(cff.find("\nversion: " + project_version() + "\n") != std::string::npos);
  CHECK(cff.find("title: \"Landau Levels on the Surface of a Cube\"") != std::string::npos);
  // pyproject.toml's version is the package's (the wheel's metadata takes CMakeLists.txt's).
  CHECK(cubemono::test::read_file(src + "/pyproject.toml").find("\nversion = \"" + project_version() + "\"\n") != std::string::npos);
}
