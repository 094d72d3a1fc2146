// The characters of T, 2T, I and 2I by Burnside's algorithm (group/polyhedral_characters.h): both
// orthogonality relations and integrality checked exactly, the degrees against the known ones
// (T: 1 1 1 3; 2T: 1 1 1 2 2 2 3; I: 1 3 3 4 5; 2I: 1 2 2 3 3 4 4 5 6; e.g. Altmann and Herzig,
// "Point-Group Theory Tables", 1994), and the geometric characters among them (tr R, 2w).
#include <algorithm>

#include "cubemono/group/polyhedral_characters.h"
#include "test_support.h"

using namespace cubemono;

namespace {

template <int N>
void check_table(const PolyhedralGroup& g, const std::vector<PolyhedralClassFunction<N>>& chars, std::vector<long> degrees) {
  using F = Cyclotomic<N>;
  INFO(g.name);
  const std::size_t k = g.classes.size();
  REQUIRE(chars.size() == k);
  std::vector<long> dims;
  long sum_squares = 0;
  for (const auto& chi : chars) {
    REQUIRE(chi[0].is_rational());
    const long d = chi[0].coefficients()[0].get_num().get_si();
    dims.push_back(d);
    sum_squares += d * d;
    // Every value is an algebraic integer: integral coordinates in Z[zeta_N].
    for (const F& v : chi)
      for (const Rational& c : v.coefficients()) CHECK(c.get_den() == 1);
  }
  std::sort(dims.begin(), dims.end());
  CHECK(dims == degrees);
  CHECK(sum_squares == static_cast<long>(g.table.order()));
  const F order(static_cast<long>(g.table.order()));
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j) {
      F row(0), column(0);
      for (std::size_t c = 0; c < k; ++c) row += F(static_cast<long>(g.classes[c].size())) * chars[i][c] * chars[j][c].conj();
      for (std::size_t a = 0; a < k; ++a) column += chars[a][i] * chars[a][j].conj();
      CHECK(row == (i == j ? order : F(0)));
      CHECK(column == (i == j ? order / F(static_cast<long>(g.classes[i].size())) : F(0)));
    }
}

// Whether f (rational-valued, from the group's geometry) is one of the characters.
template <int N>
bool among(const std::vector<PolyhedralClassFunction<N>>& chars, const PolyhedralClassFunction<N>& f) {
  return std::find(chars.begin(), chars.end(), f) != chars.end();
}

}  // namespace

TEST_CASE("quadratic_integer_roots: roots in Z[phi] and Z[zeta_3], each once, decided exactly", "[polyhedral_characters]") {
  using C5 = Cyclotomic<5>;
  using C3 = Cyclotomic<3>;
  // (x^2 - x - 1)^2 (x - 2): phi, 1 - phi (twice each) and 2.
  const std::vector<Rational> golden = {-2, -3, 4, 3, -4, 1};
  const auto r = quadratic_integer_roots<5>(golden, 5, C5::sqrt5());
  CHECK(r.size() == 3);
  for (const C5& x : {C5::golden_ratio(), C5(1) - C5::golden_ratio(), C5(2)}) CHECK(std::count(r.begin(), r.end(), x) == 1);
  // x^2 + x + 1: the primitive cube roots of unity; x^2 - 2 has no root in Z[zeta_3].
  const auto w = quadratic_integer_roots<3>({1, 1, 1}, -3, C3::zeta() - C3::zeta(-1));
  CHECK(w.size() == 2);
  CHECK(std::count(w.begin(), w.end(), C3::zeta()) == 1);
  CHECK(quadratic_integer_roots<3>({-2, 0, 1}, -3, C3::zeta() - C3::zeta(-1)).empty());
}

TEST_CASE("T and 2T: characters over Q(zeta_3), orthogonal, integral, with tr R and 2w among them", "[polyhedral_characters]") {
  using C3 = Cyclotomic<3>;
  const PolyhedralGroup t = tetrahedral_group(), two_t = binary_tetrahedral_group();
  const auto ct = tetrahedral_characters(t), c2t = tetrahedral_characters(two_t);
  check_table<3>(t, ct, {1, 1, 1, 3});
  check_table<3>(two_t, c2t, {1, 1, 1, 2, 2, 2, 3});
  PolyhedralClassFunction<3> trace, spin;
  for (const auto& cls : t.classes) trace.push_back(C3(t.rotations[static_cast<std::size_t>(cls.front())].trace().coefficients()[0]));
  for (const auto& cls : two_t.classes) spin.push_back(C3(Rational(2) * two_t.lifts[static_cast<std::size_t>(cls.front())].w.coefficients()[0]));
  CHECK(among(ct, trace));
  CHECK(among(c2t, spin));
  // Two of T's one-dimensional characters take the values omega, omega^2 on 4C3: not real.
  long complex_valued = 0;
  for (const auto& chi : ct) complex_valued += std::any_of(chi.begin(), chi.end(), [](const C3& v) { return v != v.conj(); }) ? 1 : 0;
  CHECK(complex_valued == 2);
  CHECK_THROWS_AS(tetrahedral_characters(icosahedral_group()), std::invalid_argument);
}

TEST_CASE("I and 2I: characters over Q(sqrt5), orthogonal, integral, with tr R and 2w among them", "[polyhedral_characters]") {
  using C5 = Cyclotomic<5>;
  const PolyhedralGroup i = icosahedral_group(), two_i = binary_icosahedral_group();
  const auto ci = icosahedral_characters(i), c2i = icosahedral_characters(two_i);
  check_table<5>(i, ci, {1, 3, 3, 4, 5});
  check_table<5>(two_i, c2i, {1, 2, 2, 3, 3, 4, 4, 5, 6});
  PolyhedralClassFunction<5> trace, spin;
  for (const auto& cls : i.classes) trace.push_back(i.rotations[static_cast<std::size_t>(cls.front())].trace());
  for (const auto& cls : two_i.classes) spin.push_back(C5(2) * two_i.lifts[static_cast<std::size_t>(cls.front())].w);
  CHECK(among(ci, trace));
  CHECK(among(c2i, spin));
  // Every character of I and 2I is real (each class is its own inverse), and tr R takes phi on 12C5.
  for (const auto& chi : c2i)
    for (const C5& v : chi) CHECK(v == v.conj());
  CHECK(trace[1] == C5::golden_ratio());
}

TEST_CASE("the named tables: every irrep named once by its defining character", "[polyhedral_characters]") {
  using C5 = Cyclotomic<5>;
  const auto t = tetrahedral_character_table(tetrahedral_group());
  CHECK(t.irrep_names == std::vector<std::string>{"A", "1E", "2E", "T"});
  CHECK(t.irr[1][2] == Cyclotomic<3>::zeta());  // 1E on 4C3
  CHECK(t.irr[2] == std::vector<Cyclotomic<3>>{t.irr[1][0].conj(), t.irr[1][1].conj(), t.irr[1][2].conj(), t.irr[1][3].conj()});
  const auto t2 = tetrahedral_character_table(binary_tetrahedral_group());
  CHECK(t2.irrep_names == std::vector<std::string>{"A", "1E", "2E", "T", "E1/2", "1F3/2", "2F3/2"});
  const auto ico = icosahedral_character_table(icosahedral_group());
  CHECK(ico.irrep_names == std::vector<std::string>{"A", "T1", "T2", "G", "H"});
  CHECK(ico.irr[1][1] == C5::golden_ratio());         // T1 on 12C5: 1 + 2 cos(2 pi/5)
  CHECK(ico.irr[2][1] == C5(1) - C5::golden_ratio());  // T2 there: its Galois partner
  const auto ico2 = icosahedral_character_table(binary_icosahedral_group());
  CHECK(ico2.irrep_names == std::vector<std::string>{"A", "T1", "T2", "G", "H", "E1/2", "E7/2", "G3/2", "I5/2"});
}

TEST_CASE("the restriction from I to T: T1, T2 -> T; G -> A + T; H -> 1E + 2E + T", "[polyhedral_characters]") {
  // T < I as rotations (test_polyhedral_groups.cpp). I's characters restricted to T's classes are
  // rational there (T has no 5-fold elements), so the multiplicities are computed in Q(zeta_3).
  using C3 = Cyclotomic<3>;
  const PolyhedralGroup ti = tetrahedral_group(), ii = icosahedral_group();
  const auto t = tetrahedral_character_table(ti);
  const auto ico = icosahedral_character_table(ii);
  std::vector<std::size_t> image;  // the class of I holding each class of T
  for (const auto& cls : ti.classes) {
    const auto at = std::find(ii.rotations.begin(), ii.rotations.end(), ti.rotations[static_cast<std::size_t>(cls.front())]);
    REQUIRE(at != ii.rotations.end());
    image.push_back(static_cast<std::size_t>(ii.class_of[static_cast<std::size_t>(at - ii.rotations.begin())]));
  }
  const std::vector<std::vector<long>> expected = {{1, 0, 0, 0}, {0, 0, 0, 1}, {0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 1, 1}};
  for (std::size_t a = 0; a < ico.irr.size(); ++a) {
    std::vector<long> counts;
    for (std::size_t b = 0; b < t.irr.size(); ++b) {
      C3 s(0);
      for (std::size_t c = 0; c < ti.classes.size(); ++c) {
        const auto& v = ico.irr[a][image[c]];
        REQUIRE(v.is_rational());
        s += C3(static_cast<long>(ti.classes[c].size())) * C3(v.coefficients()[0]) * t.irr[b][c].conj();
      }
      s /= C3(12);
      REQUIRE(s.is_rational());
      counts.push_back(s.coefficients()[0].get_num().get_si());
    }
    INFO(ico.irrep_names[a]);
    CHECK(counts == expected[a]);
  }
}

namespace {

// The irreps with their multiplicities, as "T2 + G" (names in table order).
template <int N>
std::string content(const PolyhedralCharacterTable<N>& t, const std::vector<long>& n) {
  std::string out;
  for (std::size_t i = 0; i < n.size(); ++i)
    for (long k = 0; k < n[i]; ++k) out += (out.empty() ? "" : " + ") + t.irrep_names[i];
  return out;
}

// D^(M/2 + P) = D^(M/2) + the regular representation of G (of 2G for odd M): each irrep of M's
// parity gains its degree, for M = 0..mmax, P = period / 2 in j.
template <int N>
void check_period(const PolyhedralGroup& g, const PolyhedralCharacterTable<N>& t, long mmax, long period_in_M) {
  for (long M = 0; M <= mmax; ++M) {
    const auto a = polyhedral_branching(g, t, M), b = polyhedral_branching(g, t, M + period_in_M);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const long d = t.irr[i][0].coefficients()[0].get_num().get_si();
      const bool spinorial = t.irr[i][1] == -t.irr[i][0];
      CHECK(b[i] - a[i] == (spinorial == (M % 2 == 1) ? d : 0));
    }
  }
}

}  // namespace

TEST_CASE("branching into I and 2I: the icosahedral content of the l multiplets, and period 30 in j", "[polyhedral_characters]") {
  // Integer l as tabulated for C60 and icosahedral quasicrystals (e.g. Dresselhaus, Dresselhaus and
  // Eklund, "Science of Fullerenes and Carbon Nanotubes", 1996, Table 4.6: l = 0..6), and the
  // half-integer j = 1/2..9/2 of the double group (Altmann and Herzig, 1994).
  const PolyhedralGroup g = binary_icosahedral_group();
  const auto t = icosahedral_character_table(g);
  const std::vector<std::string> l = {"A", "T1", "H", "T2 + G", "G + H", "T1 + T2 + H", "A + T1 + G + H"};
  for (long k = 0; k < 7; ++k) CHECK(content(t, polyhedral_branching(g, t, 2 * k)) == l[static_cast<std::size_t>(k)]);
  const std::vector<std::string> half = {"E1/2", "G3/2", "I5/2", "E7/2 + I5/2", "G3/2 + I5/2"};
  for (long k = 0; k < 5; ++k) CHECK(content(t, polyhedral_branching(g, t, 2 * k + 1)) == half[static_cast<std::size_t>(k)]);
  check_period(g, t, 61, 60);  // period 30 in j
}

TEST_CASE("branching into T and 2T: the tetrahedral content of the low multiplets, and period 6 in j", "[polyhedral_characters]") {
  const PolyhedralGroup g = binary_tetrahedral_group();
  const auto t = tetrahedral_character_table(g);
  const std::vector<std::string> l = {"A", "T", "1E + 2E + T", "A + T + T"};
  for (long k = 0; k < 4; ++k) CHECK(content(t, polyhedral_branching(g, t, 2 * k)) == l[static_cast<std::size_t>(k)]);
  CHECK(content(t, polyhedral_branching(g, t, 1)) == "E1/2");
  CHECK(content(t, polyhedral_branching(g, t, 3)) == "1F3/2 + 2F3/2");
  check_period(g, t, 13, 12);  // period 6 in j
}
