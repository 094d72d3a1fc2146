#include "cubemono/analysis/corner_states.h"
#include "cubemono/group/character_table.h"
#include "cubemono/output/analysis_report.h"
#include "test_support.h"

using namespace cubemono;

namespace {

CornerPrediction predict(int nd, long M) {
  auto lattice = std::make_shared<const CubeLattice>(cube_lattice(nd));
  GaugeField f = gauge_field(lattice, Rational(M));
  return corner_prediction(f, gauge_rotations(f));
}

}  // namespace

TEST_CASE("corner prediction: the representation induced from a corner's stabilizer, exactly", "[corner_states]") {
  CHECK(predict(6, 24).induced[0].label == "A1+A2+T1+T2");
  CHECK(predict(6, 26).induced[0].label == "E+T1+T2");
  CHECK(predict(6, 23).induced[0].label == "G1+G2+H");
  CHECK(predict(6, 27).induced[0].label == "2H");
  CHECK(predict(6, 0).induced[0].label == "A1+A2+T1+T2");  // no field: the plain permutation of the corners
  for (long M = 0; M <= 13; ++M) {
    INFO("M = " << M);
    CornerPrediction p = predict(5, M);
    REQUIRE(p.corners.size() == 8);
    const CharacterTable& t = cached_character_table(group_for_monopole(M));
    std::vector<long> total(t.irr.size(), 0);
    for (const CornerInduced& ind : p.induced) {
      CHECK(ind.character[0] == 8);  // the identity fixes all eight corners
      long dimension = 0;
      for (std::size_t i = 0; i < t.irr.size(); ++i) {
        dimension += ind.multiplicity[i] * t.dimension(i);
        total[i] += ind.multiplicity[i];
      }
      CHECK(dimension == 8);
      if (M % 2) CHECK(ind.character[1] == -8);  // -1 in 2O acts as -1
    }
    // The three windings together are induced from the trivial subgroup (or from {+1, -1} with
    // -1 acting as -1): every irrep of the right parity appears as often as its dimension.
    for (std::size_t i = 0; i < t.irr.size(); ++i)
      CHECK(total[i] == (t.is_spinorial(i) == (M % 2 != 0) ? t.dimension(i) : 0));
  }
  // The prediction does not depend on N_d (the phases at the corners are fixed by the relations).
  for (long M : {7L, 20L}) CHECK(predict(4, M).induced[0].multiplicity == predict(9, M).induced[0].multiplicity);
}

TEST_CASE("corner states of the Hofstadter cube at N_d = 16: eight, carrying the predicted irreps", "[corner_states]") {
  for (long M : {24L, 23L, 26L}) {
    INFO("M = " << M);
    auto lattice = std::make_shared<const CubeLattice>(cube_lattice(16));
    GaugeField f = gauge_field(lattice, Rational(M));
    SpectrumOptions o;
    o.kind = HamiltonianKind::Hofstadter;
    SpectrumResult s = lowest_manifolds(M, 16, 12, o);
    CornerReport r = corner_states(s, f, gauge_rotations(f));
    INFO(text_corner_states(s, r));
    CHECK(r.verdict == Verdict::Holds);
    REQUIRE_FALSE(r.groups.empty());
    CHECK(r.groups[0].states == 8);
    CHECK(r.groups[0].label == r.prediction.induced[0].label);
    CHECK(r.radius == 3);
    // The band below them avoids the corners, and holds M - 7 states: with the eight corner states
    // these are the M + 1 of the lowest Landau level, of which the corners took eight into the gap
    // (restoring the onsite terms puts them back into the band, Sec. VI).
    std::size_t below = 0;
    for (std::size_t k = 0; k < r.groups[0].manifolds.front(); ++k) {
      below += s.manifolds[k].degeneracy;
      CHECK(r.weight[k] < r.even_share);
    }
    CHECK(below + 8 == static_cast<std::size_t>(M + 1));
  }
}

TEST_CASE("corner states: no match is reported as such, and the eigenvectors are required", "[corner_states]") {
  auto lattice = std::make_shared<const CubeLattice>(cube_lattice(16));
  GaugeField f = gauge_field(lattice, Rational(4));
  SpectrumOptions o;
  o.kind = HamiltonianKind::Hofstadter;
  SpectrumResult s = lowest_manifolds(4, 16, 6, o);
  CornerReport r = corner_states(s, f, gauge_rotations(f));
  CHECK(r.verdict == Verdict::Fails);
  CHECK_FALSE(r.detail.empty());
  o.keep_vectors = false;
  SpectrumResult lean = lowest_manifolds(4, 16, 2, o);
  CHECK_THROWS_AS(corner_states(lean, f, gauge_rotations(f)), std::invalid_argument);
}
