#include <cmath>
#include <map>
#include <sstream>

#include "cubemono/analysis/lowest_landau_level.h"
#include "cubemono/core/lll_rule.h"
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

TEST_CASE("Table IV: the proved lowest Landau level of the lattice carries the paper's decomposition, M = 0..12",
          "[lowest_landau_level]") {
  auto rows = test::reference_rows("table4_lll_branching.txt");
  REQUIRE(rows.size() == 13);
  for (const auto& row : rows) {
    const long M = std::stol(row[0]);
    INFO("M = " << M);
    const LllVerification l = verify_lowest_landau_level(M);
    INFO(l.detail);
    CHECK(l.verdict == Verdict::Holds);
    CHECK(named(M, l.content) == parse_decomposition(row[2]));
    // The lattice of the rule: l_B/h >= 3 and N_d >= 8.
    CHECK(l.nd == rule_nd(M));
    CHECK(l.nd >= 8);
    CHECK((M == 0 || l.length_ratio >= 3));
    // M + 1 states, exactly the proved count below the shift, in disjoint enclosures.
    std::size_t states = 0;
    double previous = -1;
    for (const LllManifold& m : l.manifolds) {
      states += m.degeneracy;
      CHECK(m.proved());
      CHECK(m.enclosure.lower > previous);
      // The solver's mean is an approximation: within its residuals (1e-9 here) of the proved interval.
      CHECK(m.enclosure.lower - 1e-9 <= m.energy);
      CHECK(m.energy <= m.enclosure.upper + 1e-9);
      previous = m.enclosure.upper;
      CHECK(m.cross_checked);
      CHECK(m.cross_check_label == m.proved_label);
      CHECK(m.label == m.proved_label);  // the double-precision label agrees too
    }
    CHECK(states == static_cast<std::size_t>(M + 1));
    CHECK(l.below_shift == M + 1);
    CHECK(std::stod(l.shift) > previous);
    // A Landau level: the continuum's mean B (0 for M = 0) and gap 2B within the rule's tolerances.
    CHECK(l.landau);
    CHECK(std::abs(0.5 * (l.mean.lower + l.mean.upper) - M_PI * M / 3) < 0.05 * reference_field(M));
    CHECK(l.gap_lower > reference_field(M));
    CHECK(l.margin() > 0.49);
  }
}

TEST_CASE("the rule's N_d; a lattice below it or one that does not resolve the level is not proved", "[lowest_landau_level]") {
  // (N_d - 1)^2 >= 3 pi M: 17^2 = 289 >= 282.7 at M = 30, 16^2 = 256 < 263.9 at M = 28.
  CHECK(rule_nd(0) == 8);
  CHECK(rule_nd(5) == 8);   // 7^2 = 49 >= 47.1
  CHECK(rule_nd(6) == 9);   // 49 < 56.5
  CHECK(rule_nd(28) == 18);
  CHECK(rule_nd(30) == 18);
  for (long M = 0; M <= 200; ++M) {
    const int nd = rule_nd(M);
    CHECK(((nd - 1.0) * (nd - 1.0) >= 3 * M_PI * M));
    CHECK((nd == 8 || (nd - 2.0) * (nd - 2.0) < 3 * M_PI * M));
  }
  // N_d = 3: the 26-site Hofstadter graph; its lowest band is no Landau level (mean far below B).
  LllOptions at3;
  at3.nd = 3;
  const LllVerification coarse = verify_lowest_landau_level(10, at3);
  CHECK(coarse.verdict == Verdict::Inconclusive);
  CHECK(!coarse.landau);
  // N_d = 3 has 26 states: M = 30 asks for 31.
  const LllVerification small = verify_lowest_landau_level(30, at3);
  CHECK(small.verdict == Verdict::Inconclusive);
  CHECK(small.manifolds.empty());
  // Below the rule but a Landau level all the same: still not counted (the rule is the claim).
  LllOptions at12;
  at12.nd = 12;
  const LllVerification below = verify_lowest_landau_level(20, at12);
  CHECK(below.verdict != Verdict::Holds);
}

TEST_CASE("a larger N_d gives the same content (M = 4, 9 at N_d = 14)", "[lowest_landau_level]") {
  LllOptions at14;
  at14.nd = 14;
  for (long M : {4L, 9L}) {
    const LllVerification fine = verify_lowest_landau_level(M, at14);
    INFO(fine.detail);
    CHECK(fine.verdict == Verdict::Holds);
    CHECK(fine.content == verify_lowest_landau_level(M).content);
  }
}

TEST_CASE("verify_lowest_landau_levels equals the levels one by one, and the verdicts combine", "[lowest_landau_level]") {
  LllOptions quick;
  quick.bits = 0;  // the proof alone
  const std::vector<LllVerification> all = verify_lowest_landau_levels(8, quick);
  REQUIRE(all.size() == 9);
  for (long M = 0; M <= 8; ++M) {
    CHECK(all[M].M == M);
    CHECK(all[M].nd == verify_lowest_landau_level(M, quick).nd);
    CHECK(all[M].content == verify_lowest_landau_level(M, quick).content);
  }
  CHECK(combined_verdict(all) == Verdict::Holds);
  std::vector<LllVerification> mixed = all;
  mixed[3].verdict = Verdict::Inconclusive;
  CHECK(combined_verdict(mixed) == Verdict::Inconclusive);
  mixed[5].verdict = Verdict::Fails;
  CHECK(combined_verdict(mixed) == Verdict::Fails);
  CHECK(combined_verdict({}) == Verdict::Inconclusive);  // nothing proved is no proof, as for an empty CheckList
  CHECK_THROWS_AS(verify_lowest_landau_level(-1), std::invalid_argument);
  LllOptions bad;
  bad.nd = 2;
  CHECK_THROWS_AS(verify_lowest_landau_level(2, bad), std::invalid_argument);
}
