// Explicit irreps of 2T and 2I (group/polyhedral_representation.h): each a homomorphism on all
// pairs of elements, its traces the derived characters (an independent computation: Burnside's
// algorithm never sees a matrix), its dimension the character's degree.
#include "cubemono/group/polyhedral_representation.h"
#include "test_support.h"

using namespace cubemono;

TEST_CASE("2T: every irrep as explicit matrices over Q(zeta12), a homomorphism with the derived character", "[representation]") {
  const PolyhedralGroup& g = polyhedral_group_named("2T");
  const auto& t = cached_binary_tetrahedral_table();
  const auto reps = binary_tetrahedral_irreps();
  REQUIRE(reps.size() == t.irr.size());
  for (std::size_t i = 0; i < reps.size(); ++i) {
    INFO(reps[i].name);
    CHECK(reps[i].name == t.irrep_names[i]);
    CHECK(static_cast<long>(reps[i].dimension()) == t.irr[i][0].coefficients()[0].get_num().get_si());
    CHECK(check_polyhedral_character(g, t, i, reps[i]).holds());
    CHECK(check_polyhedral_homomorphism(g, reps[i]).holds());
    CHECK(check_polyhedral_homomorphism_by_generators(g, reps[i]).holds());
  }
  // A wrong matrix is found: both homomorphism checks can fail.
  auto broken = reps[3];
  broken.images[5] = broken.images[6];
  CHECK_FALSE(check_polyhedral_homomorphism(g, broken).holds());
  CHECK_FALSE(check_polyhedral_homomorphism_by_generators(g, broken).holds());
}

TEST_CASE("2I: every irrep as explicit matrices over Q(zeta20), a homomorphism with the derived character", "[representation]") {
  const PolyhedralGroup& g = polyhedral_group_named("2I");
  const auto& t = cached_binary_icosahedral_table();
  const auto reps = binary_icosahedral_irreps();
  REQUIRE(reps.size() == t.irr.size());
  const std::vector<long> sym_n = {0, 2, 6, 6, 4, 1, 7, 3, 5};  // A T1 T2 G H E1/2 E7/2 G3/2 I5/2: the first D^(n/2) holding each once
  for (std::size_t i = 0; i < reps.size(); ++i) {
    INFO(reps[i].name);
    CHECK(reps[i].name == t.irrep_names[i]);
    CHECK(reps[i].n == sym_n[i]);
    CHECK(static_cast<long>(reps[i].dimension()) == t.irr[i][0].coefficients()[0].get_num().get_si());
    CHECK(check_polyhedral_character(g, t, i, reps[i]).holds());
    // All pairs: the next case (4 s); by the generators is the same conclusion, 60 times cheaper.
    CHECK(check_polyhedral_homomorphism_by_generators(g, reps[i]).holds());
  }
  auto broken = reps[8];
  broken.images[7] = broken.images[9];
  CHECK_FALSE(check_polyhedral_homomorphism_by_generators(g, broken).holds());
}

// 4.4 s on one core with the FLINT-backed field (46 s with the first, GMP-vector one).
TEST_CASE("2I: every irrep is a homomorphism on all 14400 pairs", "[representation]") {
  const PolyhedralGroup& g = polyhedral_group_named("2I");
  for (const auto& rho : binary_icosahedral_irreps()) {
    INFO(rho.name);
    CHECK(check_polyhedral_homomorphism(g, rho).holds());
  }
}
