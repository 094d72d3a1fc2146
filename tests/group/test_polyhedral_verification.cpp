// verify-branching for T and I (group/polyhedral_verification.h) and the restriction chains
// O ⊃ T, I ⊃ T (group/restriction.h). The rows are compared with the per-M path
// (polyhedral_branching_row, its own recurrence from scratch); the restrictions with the
// correlation tables of Altmann and Herzig, "Point-Group Theory Tables" (1994), O -> T and I -> T;
// the branching into T directly with the branching into O and into I followed by restriction.
#include <map>

#include "cubemono/group/branching.h"
#include "cubemono/group/polyhedral_verification.h"
#include "cubemono/group/restriction.h"
#include "test_support.h"

using namespace cubemono;

TEST_CASE("verify-branching --group T and I: every row agrees with the per-M path, and every check holds", "[branching]") {
  for (const std::string family : {"T", "I"}) {
    INFO(family);
    const long top = 2 * periodicity_period(family) + 7;
    const PolyhedralVerification v = verify_polyhedral_branching(family, top);
    REQUIRE(v.rows.size() == static_cast<std::size_t>(top + 1));
    for (const PolyhedralBranchingCheck& r : v.rows) {
      INFO("M = " << r.row.M);
      const PolyhedralBranching direct = polyhedral_branching_row(family, r.row.M);
      CHECK(r.row.multiplicity == direct.multiplicity);
      CHECK(r.row.group == direct.group);
      CHECK(r.dimension_sum == r.row.M + 1);
      CHECK(r.verdict() == Verdict::Holds);
    }
    CHECK(v.proof.verdict() == Verdict::Holds);
    REQUIRE(v.periodicity.has_value());
    CHECK(v.periodicity->holds());
    CHECK(v.periodicity_checked_up_to == top - periodicity_period(family));
    CHECK(v.verdict() == Verdict::Holds);
  }
}

TEST_CASE("the periodicity law: P = |G| in M for T, O, I, proved, and half of it is not a period", "[branching]") {
  CHECK(periodicity_period("T") == 12);
  CHECK(periodicity_period("O") == 24);
  CHECK(periodicity_period("I") == 60);
  for (const std::string family : {"T", "O", "I"}) {
    INFO(family);
    const PeriodicityProof p = periodicity_proof(family);
    CHECK(p.lemma.holds());
    CHECK(p.increment.holds());
    CHECK(p.orthonormal.holds());
    CHECK(p.verdict() == Verdict::Holds);
    CHECK(periodicity_statement(family).find("n_Gamma(M + " + std::to_string(p.period) + ")") != std::string::npos);
  }
  // The law with P/2 fails somewhere: the proof's period is not an artefact of a too-short check.
  for (const std::string family : {"T", "I"}) {
    const long half = periodicity_period(family) / 2;
    const PolyhedralVerification v = verify_polyhedral_branching(family, 3 * half);
    bool all_shift = true;
    for (long M = 0; M + half <= 3 * half; ++M) {
      const auto& a = v.rows[static_cast<std::size_t>(M)].row.multiplicity;
      const auto& b = v.rows[static_cast<std::size_t>(M + half)].row.multiplicity;
      long grown = 0;
      for (std::size_t i = 0; i < a.size(); ++i) grown += b[i] - a[i];
      all_shift = all_shift && grown == 0;
    }
    CHECK_FALSE(all_shift);
  }
  // O's proof agrees with the direct check of the cube's table.
  const BranchingVerification o = verify_branching(60);
  CHECK(o.proof.verdict() == Verdict::Holds);
  REQUIRE(o.periodicity.has_value());
  CHECK(o.periodicity->holds());
}

TEST_CASE("verify_polyhedral_branching refuses a bad family or range", "[branching]") {
  CHECK_THROWS_AS(verify_polyhedral_branching("O", 3), std::invalid_argument);
  CHECK_THROWS_AS(verify_polyhedral_branching("2I", 3), std::invalid_argument);
  CHECK_THROWS_AS(verify_polyhedral_branching("I", -1), std::invalid_argument);
  CHECK_THROWS_AS(verify_polyhedral_branching("T", kMaxMonopole + 1), std::invalid_argument);
  CHECK_THROWS_AS(periodicity_period("D6"), std::invalid_argument);
}

namespace {

// The restriction of each named irrep as {2T irrep: multiplicity}, zeros left out.
std::map<std::string, std::map<std::string, long>> as_map(const Restriction& r) {
  std::map<std::string, std::map<std::string, long>> out;
  for (std::size_t i = 0; i < r.irrep_names.size(); ++i) {
    auto& row = out[r.irrep_names[i]];
    for (std::size_t k = 0; k < r.sub_irrep_names.size(); ++k)
      if (r.multiplicity[i][k] != 0) row[r.sub_irrep_names[k]] = r.multiplicity[i][k];
  }
  return out;
}

}  // namespace

TEST_CASE("O ⊃ T and I ⊃ T: the restrictions are the correlation tables of Altmann and Herzig", "[branching]") {
  using Row = std::map<std::string, long>;
  const auto o = as_map(restriction_to_binary_tetrahedral("O"));
  CHECK(o.at("A1") == Row{{"A", 1}});
  CHECK(o.at("A2") == Row{{"A", 1}});
  CHECK(o.at("E") == Row{{"1E", 1}, {"2E", 1}});
  CHECK(o.at("T1") == Row{{"T", 1}});
  CHECK(o.at("T2") == Row{{"T", 1}});
  CHECK(o.at("G1") == Row{{"E1/2", 1}});   // E1/2 of 2O
  CHECK(o.at("G2") == Row{{"E1/2", 1}});   // E5/2 of 2O
  CHECK(o.at("H") == Row{{"1F3/2", 1}, {"2F3/2", 1}});
  const auto i = as_map(restriction_to_binary_tetrahedral("I"));
  CHECK(i.at("A") == Row{{"A", 1}});
  CHECK(i.at("T1") == Row{{"T", 1}});
  CHECK(i.at("T2") == Row{{"T", 1}});
  CHECK(i.at("G") == Row{{"A", 1}, {"T", 1}});
  CHECK(i.at("H") == Row{{"1E", 1}, {"2E", 1}, {"T", 1}});
  CHECK(i.at("E1/2") == Row{{"E1/2", 1}});
  CHECK(i.at("E7/2") == Row{{"E1/2", 1}});
  CHECK(i.at("G3/2") == Row{{"1F3/2", 1}, {"2F3/2", 1}});
  CHECK(i.at("I5/2") == Row{{"E1/2", 1}, {"1F3/2", 1}, {"2F3/2", 1}});
  CHECK_THROWS_AS(restriction_to_binary_tetrahedral("T"), std::invalid_argument);
}

TEST_CASE("the branching into T directly equals the branching into O, and into I, restricted to T", "[branching]") {
  for (long M = 0; M <= 130; ++M) {
    INFO("M = " << M);
    const std::vector<long> direct = polyhedral_branching_row("T", M).multiplicity;
    CHECK(tetrahedral_branching_through("O", M) == direct);
    CHECK(tetrahedral_branching_through("I", M) == direct);
  }
}
