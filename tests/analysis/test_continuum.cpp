#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "cubemono/analysis/continuum.h"
#include "cubemono/output/continuum_report.h"
#include "cubemono/output/format.h"
#include "test_support.h"

using namespace cubemono;

TEST_CASE("M = 0: the A2 level extrapolates to 2 pi^2 within an error bar below 1e-4", "[continuum]") {
  // sin(pi x) sin(pi y) sin(pi z) restricted to the surface of the cube [-1/2, 1/2]^3 is an
  // eigenfunction of the surface Laplacian with eigenvalue 2 pi^2 (on each face it is
  // +-sin(pi u) sin(pi v), continuous across the edges with its normal derivative): the exact
  // continuum value, computed nowhere in cubemono. This is the check that the error bars are honest.
  const ContinuumStudy s = continuum_limit(0);
  REQUIRE(s.levels.size() == 5);
  const ContinuumLevel* a2 = nullptr;
  for (const ContinuumLevel& l : s.levels)
    if (l.label == std::optional<std::string>("A2")) a2 = &l;
  REQUIRE(a2 != nullptr);
  REQUIRE(a2->fit.ok);
  const double exact = 2 * M_PI * M_PI;
  INFO("A2: " << a2->fit.value << " +- " << a2->fit.error << ", exact " << exact);
  CHECK(std::abs(a2->fit.value - exact) <= a2->fit.error);
  CHECK(a2->fit.error < 1e-4);
  CHECK(a2->fit.order == Approx(2).margin(0.05));
  // The A1 ground state is the constant, exactly 0 at every N_d.
  CHECK(std::abs(s.levels.front().fit.value) < 1e-9);
  CHECK(s.lll.conclusion == ContinuumConclusion::Degenerate);
}

TEST_CASE("M = 4: T2 and E extrapolate to one level at B = 4 pi/3", "[continuum]") {
  const ContinuumStudy s = continuum_limit(4);
  REQUIRE(s.lll.manifolds == 2);
  REQUIRE(s.lll.splittings.size() == 1);
  const LllSplitting& split = s.lll.splittings.front();
  CHECK(split.lower == "T2");
  CHECK(split.upper == "E");
  // Resolved at every N_d of the ladder, and shrinking like h^2.
  for (const auto& v : split.values) {
    REQUIRE(v);
    CHECK(*v > 0);
  }
  REQUIRE(split.fit.ok);
  CHECK(std::abs(split.fit.value) <= kDegenerateSigma * split.fit.error);
  CHECK(split.fit.error < 1e-5);
  CHECK(s.lll.conclusion == ContinuumConclusion::Degenerate);
  // The mean of the level tends to B = pi M / 3, the continuum lowest Landau level.
  REQUIRE(s.lll.mean_fit.ok);
  CHECK(std::abs(s.lll.mean_fit.value) <= kDegenerateSigma * s.lll.mean_fit.error);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(s.levels[i].landau_n == 0);
    CHECK(std::abs(s.levels[i].landau_offset) < 1e-5);
  }
}

TEST_CASE("continuum JSON carries the documented fields", "[continuum]") {
  ContinuumOptions o;
  o.ladder = {9, 11, 13, 15, 17, 19};
  const ContinuumStudy s = continuum_limit(3, o);
  const auto j = json_continuum(s);
  CHECK(j["M"] == 3);
  CHECK(j["group"] == "2O");
  CHECK(j["Nd"].size() == 6);
  REQUIRE(!j["levels"].empty());
  for (const char* key : {"label", "degeneracy", "energies", "continuum", "error", "order", "model"})
    CHECK(j["levels"][0].contains(key));
  CHECK(j["levels"][0]["label"] == "H");
  CHECK(j["levels"][0]["energies"].size() == 6);
  CHECK(j["lll"]["splittings"].empty());       // one irrep, H
  CHECK(j["lll"]["conclusion"] == "degenerate");
  CHECK(j["lll"]["mean_minus_B"].contains("continuum"));
}

TEST_CASE("continuum requests out of range are refused before any solve", "[continuum]") {
  ContinuumOptions o;
  o.ladder = {9, 8, 10, 11, 12};
  CHECK_THROWS_AS(continuum_limit(2, o), std::invalid_argument);
  o.ladder = {2, 9, 10, 11, 12};
  CHECK_THROWS_AS(continuum_limit(2, o), std::invalid_argument);
  CHECK_THROWS_AS(continuum_limit(-1), std::invalid_argument);
  o.ladder = {};
  CHECK_THROWS_AS(continuum_limit(2, o), std::invalid_argument);
}

TEST_CASE("values are printed to the digit their error bar supports", "[continuum]") {
  CHECK(format_with_error(19.73920653, 7.8e-6) == "19.7392065 +- 0.0000078");
  CHECK(format_with_error(-1.1e-6, 2.4e-6) == "(-1.1 +- 2.4)e-06");
  CHECK(format_with_error(4.18, 0.012) == "4.180 +- 0.012");
  CHECK(format_with_error(2.5, 0) == "2.5");
  CHECK(format_with_error(-1.1e-6, 2.4e-6, true) == "(-1.1 \\pm 2.4)\\times 10^{-6}");
  CHECK(format_with_error(-1e-12, 2.4e-6) == "(0.0 +- 2.4)e-06");  // no sign on a value that rounds to 0
  // To the decade above ten times the bound: the last digit printed is within a fraction of a unit
  // of the exact value, on this machine and on one whose bound is a few times larger.
  CHECK(supported_unit(4e-11) == Approx(1e-9).epsilon(1e-12));
  CHECK(format_to_bound(4.982299e-05, 4e-11) == "4.9823e-05");
  CHECK(format_to_bound(4.982297e-05, 4e-11) == "4.9823e-05");  // the two runs of the same value
  CHECK(format_to_bound(-1.1607369e-03, 4e-11) == "-1.160737e-03");
  CHECK(format_to_bound(-1.18e-11, 3e-11) == "0");
  CHECK(format_to_bound(9.96, 0.005) == "1.00e+01");  // rounding carries into the exponent
  // A value that is not finite is spelled as fixed() spells it (infinities once printed "nan").
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& [v, text] : {std::pair<double, std::string>{inf, "inf"}, {-inf, "-inf"}, {std::nan(""), "nan"}}) {
    CHECK(format_to_bound(v, 1e-10) == text);
    CHECK(significant(v, 4, 1e-10) == text);
    CHECK(format_with_error(v, 1e-3) == text);
    CHECK(fixed(v, 2) == text);
  }
  // On either side of a decade of ten times the bound.
  CHECK(format_to_bound(3.412254e-04, 9.7e-12) == "3.412254e-04");
  CHECK(format_to_bound(3.412254e-04, 1.2e-11) == "3.41225e-04");
  CHECK(format_to_bound(2.5, 0) == "2.500000e+00");
  // Significant digits, but never below the bound's supported unit.
  CHECK(significant(4.98230e-05, 4, 5e-11) == "4.982e-05");
  CHECK(significant(3.2e-11, 4, 5e-11) == "0");
  CHECK(significant(1.23456e-8, 4, 5e-11) == "1.2e-08");
}

TEST_CASE("the decade grid and fixed decimals do not print what rounding moves", "[continuum]") {
  CHECK(decade_ceiling(3.4e-11) == Approx(1e-10).epsilon(1e-12));
  CHECK(decade_ceiling(9.99e-11) == Approx(1e-10).epsilon(1e-12));
  CHECK(decade_ceiling(1e-10) == Approx(1e-9).epsilon(1e-12));  // strictly above
  CHECK(decade_ceiling(1.01e-10) == Approx(1e-9).epsilon(1e-12));
  for (double b : {1e-300, 3e-17, 7.7e-13, 0.5, 1.0, 42.0, 1e200}) {
    INFO(b);
    CHECK(decade_ceiling(b) > b);
    CHECK(decade_ceiling(b) / 10 <= b);
  }
  // Residuals of 4e-11 and 4.9e-11, measured on two machines, print alike.
  CHECK(bound_text(4.3e-11) == "5e-11");
  CHECK(bound_text(4.9e-11) == "5e-11");
  CHECK(bound_text(6e-11) == "1e-10");
  CHECK(bound_text(1.2e-10) == "2e-10");
  CHECK(bound_text(2e-10) == "2e-10");
  CHECK(bound_text(0.5) == "5e-01");
  for (double b : {1e-300, 3e-17, 4.3e-11, 6e-11, 1e-10, 7.7e-13, 0.5, 1.0, 42.0, 1e200}) {
    INFO(b);
    CHECK(bound_ceiling(b) >= b);
    CHECK(bound_ceiling(b) <= 2.5 * b);  // the grid's widest step, 2 -> 5
    CHECK(std::stod(bound_text(b)) >= b * (1 - 1e-15));
  }
  CHECK(fixed(-1e-13, 6) == "0.000000");
  CHECK(fixed(-4e-7, 6) == "0.000000");
  CHECK(fixed(-6e-7, 6) == "-0.000001");
  CHECK(fixed(1.5, 2) == "1.50");
}

TEST_CASE("a quantity zero to rounding at every N_d is reported as such, not extrapolated", "[continuum]") {
  // M = 0: the lowest Landau level is the constant ground state, exactly 0 at every N_d; its
  // computed energies are rounding errors of either sign.
  ContinuumOptions o;
  o.ladder = {9, 11, 13, 15, 17, 19};
  const ContinuumStudy s = continuum_limit(0, o);
  const Extrapolation& mean = s.lll.mean_fit;
  REQUIRE(mean.ok);
  CHECK(mean.zero_to_rounding);
  CHECK(mean.value == 0);
  CHECK(mean.error > 0);
  CHECK(mean.error < 1e-9);
  for (std::size_t i = 0; i < s.ladder.size(); ++i) {
    REQUIRE(s.lll.mean_minus_B[i]);
    CHECK(std::abs(*s.lll.mean_minus_B[i]) <= mean.error);
  }
  CHECK(!std::isfinite(mean.order));
  CHECK(s.levels.front().fit.zero_to_rounding);
  CHECK(!s.levels[1].fit.zero_to_rounding);  // the next level is far from 0
  const std::string csv = csv_continuum_table({s});
  // The row: M, quantity, between, finest N_d, its value (0), that value's bound, the continuum
  // value (0) and its error. The bounds' leading digits are the rounding's (bounds, on a 1-2-5
  // grid), so they are read back as numbers, not compared as text.
  const std::string row = "0,mean_minus_B,,19,0,";
  const std::size_t at = csv.find(row);
  REQUIRE(at != std::string::npos);
  std::vector<std::string> fields;
  std::stringstream line(csv.substr(at, csv.find('\n', at) - at));
  for (std::string f; std::getline(line, f, ',');) fields.push_back(f);
  REQUIRE(fields.size() >= 8);
  CHECK(fields[4] == "0");
  CHECK(fields[6] == "0");
  for (std::size_t i : {5u, 7u}) {
    const double bound = std::stod(fields[i]);
    CHECK(bound > 0);
    CHECK(bound < 1e-9);
  }
  CHECK(latex_continuum_table({s}).find("$|x| < ") != std::string::npos);
  CHECK(latex_continuum_table({s}).find("\\times 10^{-") != std::string::npos);
  CHECK(text_continuum(s).find("mean - pi M/3: |x| < ") != std::string::npos);
}

TEST_CASE("continuum verdicts on twelve ladders of M = 0 4 12 30 are degenerate or undecided and never split", "[continuum]") {
  // The three ladders that gave spurious splits (five points: one degree of freedom, and the
  // model-spread term dropped), then three more per M; M = 0's A2 level must land on 2 pi^2
  // within its error bar on each.
  const std::vector<std::pair<long, std::vector<int>>> cases = {
      {12, {41, 49, 57, 65, 81}}, {12, {17, 25, 33, 41, 49}}, {30, {12, 16, 20, 24, 28}},
      {0, {13, 17, 21, 25, 29}},  {0, {17, 21, 25, 29, 33, 37}}, {0, {21, 25, 29, 33, 37, 41, 45}},
      {4, {13, 17, 21, 25, 29}},  {4, {17, 21, 25, 29, 33, 37}}, {4, {21, 25, 29, 33, 37, 41, 45}},
      {12, {21, 25, 29, 33, 37, 41, 45}}, {30, {20, 24, 28, 32, 36}}, {30, {16, 22, 28, 34, 40, 46}}};
  for (const auto& [M, ladder] : cases) {
    std::ostringstream name;
    for (int nd : ladder) name << nd << " ";
    INFO("M = " << M << ", N_d = " << name.str());
    ContinuumOptions o;
    o.ladder = ladder;
    o.manifolds = M == 0 ? 5 : 0;
    const ContinuumStudy s = continuum_limit(M, o);
    INFO(continuum_conclusion_name(s.lll.conclusion) << ": " << s.lll.detail);
    CHECK((s.lll.conclusion == ContinuumConclusion::Degenerate || s.lll.conclusion == ContinuumConclusion::Undecided));
    if (M == 0) {
      const ContinuumLevel* a2 = nullptr;
      for (const ContinuumLevel& l : s.levels)
        if (l.label == std::optional<std::string>("A2")) a2 = &l;
      REQUIRE(a2 != nullptr);
      INFO("A2: " << a2->fit.value << " +- " << a2->fit.error);
      CHECK(std::abs(a2->fit.value - 2 * M_PI * M_PI) <= a2->fit.error);
    }
  }
}

TEST_CASE("continuum on the surfaces: the lowest Landau level at E = b, verdicts from the same rules", "[continuum]") {
  ContinuumOptions options;
  options.ladder = {9, 13, 17, 21, 25, 29};
  for (const char* surface : {"tetrahedron", "octahedron", "icosahedron"}) {
    INFO(surface);
    options.surface = surface;
    const ContinuumStudy s = continuum_limit(3, options);
    CHECK(s.group == "2" + std::string(surface == std::string("tetrahedron") ? "T" : surface == std::string("octahedron") ? "O" : "I"));
    // The field strength computed another way: 2 pi M over the area F sqrt3 / 4 of the unit-edge solid.
    const double faces = surface == std::string("tetrahedron") ? 4 : surface == std::string("octahedron") ? 8 : 20;
    CHECK(s.field_strength == Approx(2 * M_PI * 3 / (faces * std::sqrt(3.0) / 4)).epsilon(1e-12));
    // j = 3/2: 1F3/2 + 2F3/2 of 2T (degenerate on the tetrahedron: its levels do not split), H of 2O, G3/2 of 2I.
    REQUIRE(s.lll.mean_fit.ok);
    CHECK(std::abs(s.lll.mean_fit.value) < 1e-4 * s.field_strength);  // the mean tends to b
    CHECK(s.lll.conclusion == ContinuumConclusion::Degenerate);
  }
  options.surface = "dodecahedron";
  CHECK_THROWS_WITH(continuum_limit(3, options), Catch::Contains("dodecahedron"));
  options.surface = "tetrahedron";
  options.kind = HamiltonianKind::Onsite;
  CHECK_THROWS_WITH(continuum_limit(3, options), Catch::Contains("continuum Hamiltonian only"));
}
