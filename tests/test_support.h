#pragma once
// Helpers shared by the tests: seeded random exact numbers, trial counts, reference files.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cubemono/core/verdict.h"
#include "cubemono/exact/cyclotomic8.h"
#include "cubemono/exact/qsqrt2.h"

namespace cubemono::test {

/// Trials for randomized tests: base * CUBEMONO_TEST_MULTIPLIER (default 1).
inline int trials(int base) {
  const char* m = std::getenv("CUBEMONO_TEST_MULTIPLIER");
  return base * (m ? std::max(1, std::atoi(m)) : 1);
}

/// A generator seeded from Catch's --rng-seed (printed by the test main).
inline std::mt19937_64& rng() {
  static std::mt19937_64 g(Catch::rngSeed());
  return g;
}

inline Rational random_rational(long bound = 50) {
  std::uniform_int_distribution<long> num(-bound, bound), den(1, bound);
  return make_rational(num(rng()), den(rng()));
}
inline QSqrt2 random_qsqrt2() { return QSqrt2(random_rational(), random_rational()); }
inline Cyc8 random_cyc8() { return Cyc8(random_qsqrt2(), random_qsqrt2()); }

/// Non-comment, non-empty lines of a file in tests/reference, split into words.
inline std::vector<std::vector<std::string>> reference_rows(const std::string& file) {
  std::ifstream in(std::string(CUBEMONO_SOURCE_DIR) + "/tests/reference/" + file);
  REQUIRE(in.good());
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::vector<std::string> row;
    for (std::string w; words >> w;) row.push_back(w);
    rows.push_back(row);
  }
  return rows;
}

/// The checks of `v` that do not hold, one "name: detail" line each (for an INFO before the
/// CHECK of the verdict: an INFO inside a loop is gone before the CHECK after the loop).
inline std::string failing_checks(const CheckList& v) {
  std::string out;
  for (const Check& c : v.checks())
    if (!c.holds()) out += c.name + ": " + (c.detail.empty() ? std::string("(no detail)") : c.detail) + "\n";
  return out;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `text` without its provenance lines (a table's "% Made by: cubemono <version> (commit <hash>)", a
/// certificate's "commit": "<hash>"): they name the commit that generated a file, so a committed
/// file and a fresh one differ there and only there; everything else is compared byte for byte.
inline std::string without_provenance(const std::string& text) {
  std::string out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    end = end == std::string::npos ? text.size() : end + 1;
    const std::size_t first = text.find_first_not_of(' ', start);
    const bool commit_line = first < end && text.compare(first, 11, "\"commit\": \"") == 0;  // a certificate's
    if (text.compare(start, 20, "% Made by: cubemono ") != 0 && !commit_line) out.append(text, start, end - start);
    start = end;
  }
  return out;
}

/// A file `name` holding `content` in a fresh folder under the system's temporary directory (one per
/// call, named after `prefix` and a seeded random number); returns its path.
inline std::string scratch_file(const std::string& prefix, const std::string& name, const std::string& content) {
  const auto dir = std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(rng()()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

}  // namespace cubemono::test
