#include <map>

#include "cubemono/group/branching.h"
#include "test_support.h"

using namespace cubemono;

TEST_CASE("Table IV: branching of D^(M/2) for M = 0..12 equals the paper's, row by row", "[branching]") {
  auto rows = test::reference_rows("table4_lll_branching.txt");
  REQUIRE(rows.size() == 13);
  for (const auto& row : rows) {
    long M = std::stol(row[0]);
    INFO("M = " << M);
    Branching b = branching(M);
    CHECK(spin_text(M) == row[1]);
    std::string text = decomposition_text(b);
    std::string compact;
    for (char ch : text)
      if (ch != ' ') compact += ch;
    CHECK(compact == row[2]);
    CHECK(b.group == (M % 2 == 0 ? "O" : "2O"));
  }
}

TEST_CASE("branching_table agrees with branching(M) row by row", "[branching]") {
  std::vector<Branching> table = branching_table(60);
  for (long M = 0; M <= 60; ++M) {
    Branching b = branching(M);
    CHECK(table[M].multiplicity == b.multiplicity);
    CHECK(dimension(b) == M + 1);
  }
}

TEST_CASE("chi_j by U_2j equals chi_j by the weight sum for M <= 80", "[branching]") {
  for (long M = 0; M <= 80; ++M) {
    const CubeGroup& g = group_for_monopole(M);
    INFO("M = " << M);
    CHECK(su2_character(g, M) == su2_character_by_weights(g, M));
  }
}

TEST_CASE("the incremental weight sum equals the direct one and tells multiplets apart", "[branching]") {
  // WeightSum adds the weights +-(j+1) row by row; su2_character_by_weights sums all 2j+1 weights
  // afresh. Both are exact, so they must agree on every class of both groups.
  for (int parity = 0; parity < 2; ++parity) {
    const CubeGroup& g = parity == 0 ? cached_octahedral() : cached_binary_octahedral();
    WeightSum sum(g, parity);
    for (long twice_j = parity; twice_j <= 120; twice_j += 2, sum.advance()) {
      INFO("2j = " << twice_j);
      REQUIRE(sum.twice_j() == twice_j);
      CHECK(sum.value() == su2_character_by_weights(g, twice_j));
      CHECK(sum.value() == su2_character(g, twice_j));
      // One row off is a different class function (the identity class counts the dimension).
      CHECK(sum.value() != su2_character(g, twice_j + 2));
    }
  }
}

TEST_CASE("the periodicity law n(M+24) = n(M) + dim holds for M <= 1000", "[branching]") {
  std::vector<Branching> table = branching_table(1024);
  CHECK(check_periodicity(table, 1000).holds());
  // The check can fail: corrupt one multiplicity.
  table[500].multiplicity[0] += 1;
  CHECK(check_periodicity(table, 1000).fails());
}

TEST_CASE("the law's increment is the regular representation: M = 24 is A1 + O's regular rep", "[branching]") {
  Branching b = branching(24);
  CHECK(decomposition_text(b) == "2A1 + A2 + 2E + 3T1 + 3T2");
  Branching b25 = branching(25);  // G1 + (2 G1 + 2 G2 + 4 H)
  CHECK(decomposition_text(b25) == "3G1 + 2G2 + 4H");
}

TEST_CASE("verify_branching passes for Mmax = 30 with the periodicity law on 0..6", "[branching]") {
  BranchingVerification v = verify_branching(30);
  CHECK(v.verdict() == Verdict::Holds);
  CHECK(v.rows.size() == 31);
  CHECK(v.periodicity_checked_up_to == 6);
  for (const BranchingCheck& r : v.rows) {
    CHECK(r.dimension.holds());
    CHECK(r.characters.holds());
    CHECK(r.weights.holds());
  }
}

TEST_CASE("branching rejects M outside 0..kMaxMonopole", "[branching]") {
  CHECK_THROWS_AS(branching(-1), std::invalid_argument);
  CHECK_THROWS_AS(branching(kMaxMonopole + 1), std::invalid_argument);
  CHECK_THROWS_AS(branching_table(-3), std::invalid_argument);
}

TEST_CASE("Chebyshev U at the class angles", "[branching]") {
  QSqrt2 half(make_rational(1, 2));
  // U_n(cos pi/3) = sin((n+1) pi/3) / sin(pi/3): 1, 1, 0, -1, -1, 0, ...
  std::vector<long> expected{1, 1, 0, -1, -1, 0, 1, 1};
  for (long n = 0; n < 8; ++n) CHECK(chebyshev_u(n, half) == QSqrt2(expected[n]));
  CHECK(chebyshev_u(10, QSqrt2(1)) == QSqrt2(11));
  CHECK(chebyshev_u(10, QSqrt2(-1)) == QSqrt2(11));
  CHECK(chebyshev_u(9, QSqrt2(-1)) == QSqrt2(-10));
}
