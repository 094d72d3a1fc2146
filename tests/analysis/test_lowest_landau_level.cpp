#include <map>
#include <sstream>

#include "cubemono/analysis/lowest_landau_level.h"
#include "cubemono/group/character_table.h"
#include "test_support.h"

using namespace cubemono;

namespace {

// "A1+E+2T2" as irrep -> count.
std::map<std::string, long> parse_decomposition(const std::string& text) {
  std::map<std::string, long> out;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, '+');) {
    std::size_t digits = 0;
    while (digits < part.size() && std::isdigit(static_cast<unsigned char>(part[digits]))) ++digits;
    out[part.substr(digits)] += digits ? std::stol(part.substr(0, digits)) : 1;
  }
  return out;
}

std::map<std::string, long> named(long M, const std::vector<long>& multiplicity) {
  const CharacterTable& t = cached_character_table(group_for_monopole(M));
  std::map<std::string, long> out;
  for (std::size_t i = 0; i < multiplicity.size(); ++i)
    if (multiplicity[i] != 0) out[t.irrep_names[i]] = multiplicity[i];
  return out;
}

}  // namespace

TEST_CASE("Table IV: the certified lowest Landau level of the lattice carries the paper's decomposition, M = 0..12",
          "[lowest_landau_level]") {
  auto rows = test::reference_rows("table4_lll_branching.txt");
  REQUIRE(rows.size() == 13);
  for (const auto& row : rows) {
    const long M = std::stol(row[0]);
    INFO("M = " << M);
    const LllVerification l = verify_lowest_landau_level(M);
    CHECK(l.verdict == Verdict::Holds);
    CHECK(named(M, l.content) == parse_decomposition(row[2]));
    // The level is what the rule says: M + 1 states, a certified gap above its width.
    std::size_t states = 0;
    for (const LllManifold& m : l.manifolds) {
      states += m.degeneracy;
      CHECK(m.certified());
      CHECK(m.cross_checked);
      CHECK(m.hp_label == m.label);
      CHECK(m.hp_bound < m.bound);  // 128 bits sharpen the double bound
    }
    CHECK(states == static_cast<std::size_t>(M + 1));
    CHECK(l.certified_gap > l.width);
    CHECK(l.margin() > 0.49);
    CHECK(l.tried.back() == l.nd);
  }
}

TEST_CASE("the ladder rule takes the smallest N_d that separates the level; a fixed N_d that cannot is undecided",
          "[lowest_landau_level]") {
  // M = 11 is the first level that N_d = 3 does not separate (its certified gap is below its width).
  const LllVerification l = verify_lowest_landau_level(11);
  REQUIRE(l.verdict == Verdict::Holds);
  CHECK(l.tried == std::vector<int>{3, 4});
  LllOptions at3;
  at3.nd = 3;
  const LllVerification coarse = verify_lowest_landau_level(11, at3);
  CHECK(coarse.verdict == Verdict::Inconclusive);
  CHECK(coarse.content.empty());
  CHECK(coarse.note.find("not above their width") != std::string::npos);
  // N_d = 3 has 26 states: M = 30 asks for 31.
  const LllVerification small = verify_lowest_landau_level(30, at3);
  CHECK(small.verdict == Verdict::Inconclusive);
  CHECK(small.manifolds.empty());
}

TEST_CASE("a larger N_d gives the same content (M = 4, 9 at N_d = 12)", "[lowest_landau_level]") {
  LllOptions at12;
  at12.nd = 12;
  for (long M : {4L, 9L}) {
    const LllVerification fine = verify_lowest_landau_level(M, at12);
    CHECK(fine.verdict == Verdict::Holds);
    CHECK(fine.content == verify_lowest_landau_level(M).content);
  }
}

TEST_CASE("verify_lowest_landau_levels equals the levels one by one, and the verdicts combine", "[lowest_landau_level]") {
  const std::vector<LllVerification> all = verify_lowest_landau_levels(8);
  REQUIRE(all.size() == 9);
  for (long M = 0; M <= 8; ++M) {
    CHECK(all[M].M == M);
    CHECK(all[M].nd == verify_lowest_landau_level(M).nd);
    CHECK(all[M].content == verify_lowest_landau_level(M).content);
  }
  CHECK(combined_verdict(all) == Verdict::Holds);
  std::vector<LllVerification> mixed = all;
  mixed[3].verdict = Verdict::Inconclusive;
  CHECK(combined_verdict(mixed) == Verdict::Inconclusive);
  mixed[5].verdict = Verdict::Fails;
  CHECK(combined_verdict(mixed) == Verdict::Fails);
  CHECK_THROWS_AS(verify_lowest_landau_level(-1), std::invalid_argument);
  LllOptions bad;
  bad.nd = 1;
  CHECK_THROWS_AS(verify_lowest_landau_level(2, bad), std::invalid_argument);
}
