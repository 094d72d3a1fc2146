#include "cubemono/group/branching.h"
#include "cubemono/group/character_table.h"
#include "test_support.h"

using namespace cubemono;

namespace {

// Compares a derived table with the transcription of the paper's table entry by entry.
void compare_with_paper(const CharacterTable& t, const std::string& file) {
  auto rows = test::reference_rows(file);
  REQUIRE(rows.size() == t.irr.size() + 1);
  REQUIRE(rows[0][0] == "classes");
  std::vector<std::string> classes(rows[0].begin() + 1, rows[0].end());
  CHECK(classes == t.class_names);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const std::string& name = rows[r][0];
    INFO(t.group << " irrep " << name);
    REQUIRE(rows[r].size() == t.class_names.size() + 1);
    std::size_t i = t.irrep_index(name);
    CHECK(i == r - 1);  // same row order as the paper
    for (std::size_t c = 0; c < t.class_names.size(); ++c) {
      INFO("class " << t.class_names[c]);
      CHECK(t.irr[i][c] == parse_qsqrt2(rows[r][c + 1]));
    }
  }
}

}  // namespace

TEST_CASE("Table I: the derived character table of O equals the paper's, entry by entry", "[character_table]") {
  const CharacterTable& t = cached_character_table(cached_octahedral());
  compare_with_paper(t, "table1_O_character_table.txt");
}

TEST_CASE("Table II: the derived character table of 2O equals the paper's, entry by entry", "[character_table]") {
  const CharacterTable& t = cached_character_table(cached_binary_octahedral());
  compare_with_paper(t, "table2_2O_character_table.txt");
}

TEST_CASE("derived tables are internally consistent", "[character_table]") {
  for (const CubeGroup* g : {&cached_octahedral(), &cached_binary_octahedral()}) {
    const CharacterTable& t = cached_character_table(*g);
    const CheckList checks = consistency_checks(t);
    CHECK(checks.size() == 6u);  // a list that came back empty would pass the loop
    for (const Check& c : checks.checks()) {
      INFO(t.group << ": " << c.name << " " << c.detail);
      CHECK(c.holds());
    }
    CHECK(burnside_characters(*g).size() == g->classes.size());
  }
}

TEST_CASE("a corrupted table fails the consistency checks", "[character_table]") {
  CharacterTable t = cached_character_table(cached_binary_octahedral());
  t.irr[5][4] = -t.irr[5][4];  // flip G1 on 6C4
  CHECK_FALSE(is_internally_consistent(t));
}

TEST_CASE("irrep names follow their defining characters", "[character_table]") {
  const CubeGroup& g = cached_binary_octahedral();
  const CharacterTable& t = cached_character_table(g);
  // G1 is the j = 1/2 character, H the j = 3/2 one, T1 the j = 1 one (computed by branching's U_2j).
  CHECK(t.irr[t.irrep_index("G1")] == su2_character(g, 1));
  CHECK(t.irr[t.irrep_index("T1")] == su2_character(g, 2));
  CHECK(t.irr[t.irrep_index("H")] == su2_character(g, 3));
  CHECK(t.irr[t.irrep_index("G2")] == product(t.irr[t.irrep_index("G1")], t.irr[t.irrep_index("A2")]));
  CHECK(t.is_spinorial(t.irrep_index("H")));
  CHECK_FALSE(t.is_spinorial(t.irrep_index("E")));
  CHECK_THROWS_AS(t.irrep_index("X9"), std::invalid_argument);
}
