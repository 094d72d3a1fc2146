#include "cubemono/group/branching.h"
#include "cubemono/group/representation.h"
#include "test_support.h"

using namespace cubemono;

TEST_CASE("explicit irreps of O and 2O are homomorphisms with the derived characters", "[representation]") {
  for (const CubeGroup* g : {&cached_octahedral(), &cached_binary_octahedral()}) {
    const CharacterTable& t = cached_character_table(*g);
    std::vector<Representation> reps = explicit_irreps(*g, t);
    REQUIRE(reps.size() == t.irr.size());
    for (std::size_t i = 0; i < reps.size(); ++i) {
      INFO(g->name << " " << reps[i].name);
      CHECK(reps[i].name == t.irrep_names[i]);
      CHECK(static_cast<long>(reps[i].dimension()) == t.dimension(i));
      CHECK(check_homomorphism(*g, reps[i]).holds());
      CHECK(character_of(*g, reps[i]) == t.irr[i]);
    }
  }
}

TEST_CASE("a broken representation fails the homomorphism check", "[representation]") {
  const CubeGroup& g = cached_binary_octahedral();
  Representation rho = su2_representation(g);
  rho.images[5] = rho.images[5].scaled(Cyc8(-1));
  CHECK(check_homomorphism(g, rho).fails());
}

TEST_CASE("SU(2) matrices: unitary, det 1, trace 2w, and a homomorphism", "[representation]") {
  const CubeGroup& g = cached_binary_octahedral();
  for (const Quat& q : g.lifts) {
    RepMatrix u = su2_matrix(q);
    RepMatrix uh(2, 2);
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) uh(r, c) = u(c, r).conj();
    CHECK(u * uh == RepMatrix::identity(2));
    CHECK(u(0, 0) * u(1, 1) - u(0, 1) * u(1, 0) == Cyc8(1));
    CHECK(u.trace() == Cyc8(QSqrt2(2) * q.w));
  }
  CHECK(check_homomorphism(g, su2_representation(g)).holds());
}

TEST_CASE("chi_j a second way: traces of symmetric powers of the G1 matrices (j <= 4)", "[representation][branching]") {
  const CubeGroup& g = cached_binary_octahedral();
  for (int twice_j = 0; twice_j <= 8; ++twice_j) {
    INFO("2j = " << twice_j);
    ClassFunction by_sym = class_function(g, [&](int e) {
      Cyc8 tr = symmetric_power(su2_matrix(g.lifts[e]), twice_j).trace();
      REQUIRE(tr.is_real());
      return tr.real();
    });
    CHECK(by_sym == su2_character(g, twice_j));
  }
}

TEST_CASE("isotypic_component refuses an irrep that does not occur exactly once", "[representation]") {
  const CubeGroup& g = cached_binary_octahedral();
  const CharacterTable& t = cached_character_table(g);
  Representation t1 = rotation_representation(g);
  CHECK_THROWS_AS(isotypic_component(g, t, t1, t.irrep_index("E")), std::invalid_argument);
  Representation t1t1 = tensor_product(t1, t1);
  Representation e = isotypic_component(g, t, t1t1, t.irrep_index("E"));
  CHECK(e.dimension() == 2);
  CHECK(check_homomorphism(g, e).holds());
}
