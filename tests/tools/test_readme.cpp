// The README's sample outputs are the real output: every "$ build/bin/..." command shown in a code
// block is run, and the lines shown after it must appear in the output in that order ("..." stands
// for lines left out; a sample that starts with "{" is compared as JSON). Commands that read a
// file the README only describes (--eigenvalues) are skipped.
#include <array>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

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
std::string rtrim(std::string s) {
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::string run(const std::string& command) {
  FILE* p = popen((std::string(CUBEMONO_BIN_DIR) + "/" + command + " 2>/dev/null").c_str(), "r");
  REQUIRE(p != nullptr);
  std::string out;
  std::array<char, 4096> buf;
  for (std::size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) out.append(buf.data(), n);
  pclose(p);
  return out;
}

}  // namespace

TEST_CASE("every sample output in the README is what the command prints", "[tools][readme]") {
  const std::vector<Sample> samples = readme_samples();
  CHECK(samples.size() >= 7);
  for (const Sample& s : samples) {
    if (s.command.find("--eigenvalues") != std::string::npos) continue;
    INFO("README: $ build/bin/" << s.command);
    const std::string out = run(s.command);
    if (!s.expected.empty() && s.expected.front().rfind("{", 0) == 0) {
      std::string text;
      for (const std::string& l : s.expected) text += l + "\n";
      CHECK(nlohmann::json::parse(out) == nlohmann::json::parse(text));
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
        while (at < got.size() && got[at] != want) ++at;
      REQUIRE(at < got.size());
      CHECK(got[at] == want);
      ++at;
      skipping = false;
    }
  }
}
