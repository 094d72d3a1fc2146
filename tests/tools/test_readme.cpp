// The README's sample outputs are the real output: every "$ build/bin/..." command shown in a code
// block is run, and the lines shown after it must appear in the output in that order ("..." stands
// for lines left out; a sample that starts with "{" is compared as JSON). Commands that read a
// file the README only describes (--eigenvalues) are skipped.
#include <sstream>

#include <cmath>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "test_support.h"

namespace {

struct Sample {
  std::string command;
  std::vector<std::string> expected;
};

std::vector<Sample> readme_samples() {
  std::istringstream in(cubemono::test::read_file(std::string(CUBEMONO_SOURCE_DIR) + "/README.md"));
  std::vector<Sample> out;
  bool in_block = false, in_sample = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("```", 0) == 0) {
      in_block = !in_block;
      in_sample = false;
      continue;
    }
    if (!in_block) continue;
    if (line.rfind("$ build/bin/", 0) == 0) {
      out.push_back({line.substr(12), {}});
      in_sample = true;
    } else if (in_sample) {
      out.back().expected.push_back(line);
    }
  }
  return out;
}

// Markdown does not keep trailing blanks, so lines are compared without them.
// A sample line against the output: the same words, except that numbers at rounding level (bounds
// and residuals below 1e-6) may differ by a factor of up to 3. cubemono prints them rounded up
// onto the grid 1, 2, 5 times a power of ten (output/format.h), and they are sums of rounding
// errors, which vary between compilers, optimization levels and vector units: another machine may
// print the next step of the grid (5e-13 for 2e-13, a factor of at most 2.5). Everything else,
// exact values and values printed to the digits their bounds support, must match exactly.
bool same_line(const std::string& got, const std::string& want) {
  if (got == want) return true;
  std::istringstream a(got), b(want);
  std::vector<std::string> x, y;
  for (std::string w; a >> w;) x.push_back(w);
  for (std::string w; b >> w;) y.push_back(w);
  if (x.size() != y.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] == y[i]) continue;
    char *ex = nullptr, *ey = nullptr;
    const double u = std::strtod(x[i].c_str(), &ex), v = std::strtod(y[i].c_str(), &ey);
    const bool numbers = *ex == '\0' && *ey == '\0' && ex != x[i].c_str() && ey != y[i].c_str();
    if (!numbers || std::abs(u) >= 1e-6 || std::abs(v) >= 1e-6 || u * v <= 0 || std::abs(std::log(u / v)) > std::log(3.0))
      return false;
  }
  return true;
}

std::string rtrim(std::string s) {
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

}  // namespace

TEST_CASE("every sample output in the README is what the command prints", "[tools][readme]") {
  const std::vector<Sample> samples = readme_samples();
  CHECK(samples.size() >= 7);
  for (const Sample& s : samples) {
    if (s.command.find("--eigenvalues") != std::string::npos) continue;
    INFO("README: $ build/bin/" << s.command);
    const std::string out = cubemono::test::run(s.command).out;
    if (!s.expected.empty() && s.expected.front().rfind("{", 0) == 0) {
      std::string text;
      for (const std::string& l : s.expected) text += l + "\n";
      // The samples leave out the "cubemono" entry (the version and the commit, which change with
      // every commit); the output must have it.
      nlohmann::json got = nlohmann::json::parse(out);
      CHECK(got.contains("cubemono"));
      got.erase("cubemono");
      CHECK(got == nlohmann::json::parse(text));
      continue;
    }
    std::istringstream lines(out);
    std::vector<std::string> got;
    for (std::string l; std::getline(lines, l);) got.push_back(rtrim(l));
    std::size_t at = 0;
    bool skipping = false;
    for (const std::string& line : s.expected) {
      const std::string want = rtrim(line);
      if (want == "...") {
        skipping = true;
        continue;
      }
      INFO("expected line: " << want);
      if (skipping)
        while (at < got.size() && !same_line(got[at], want)) ++at;
      REQUIRE(at < got.size());
      CHECK(same_line(got[at], want));
      ++at;
      skipping = false;
    }
  }
}
