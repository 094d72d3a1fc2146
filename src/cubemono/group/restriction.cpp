// Restriction of the irreps of 2O and 2I to 2T, by locating each Hurwitz unit in the larger group.
#include "cubemono/group/restriction.h"

#include <stdexcept>

#include "cubemono/group/branching.h"
#include "cubemono/group/character_table.h"
#include "cubemono/group/cube_groups.h"
#include "cubemono/group/polyhedral_characters.h"

namespace cubemono {

namespace {

using Cyc3 = Cyclotomic<3>;

Rational rational_value_of(const QSqrt2& x) {
  if (!x.is_rational()) throw std::logic_error("a character of 2O is irrational on 2T: " + to_string(x));
  return x.rational_part();
}

// The values of the larger group's irreps on the classes of 2T: value[i][c].
std::vector<std::vector<Cyc3>> restricted_values(const std::string& family, std::vector<std::string>& names) {
  const PolyhedralGroup& t = polyhedral_group_named("2T");
  std::vector<std::vector<Cyc3>> value;
  if (family == "O") {
    const CubeGroup& o = cached_binary_octahedral();
    const CharacterTable& table = cached_character_table(o);
    names = table.irrep_names;
    value.assign(table.irr.size(), {});
    for (const auto& cls : t.classes) {
      const GoldenQuat& q = t.lifts[static_cast<std::size_t>(cls.front())];
      int found = -1;
      for (std::size_t e = 0; e < o.lifts.size() && found < 0; ++e) {
        const Quat& p = o.lifts[e];
        if (p.w == QSqrt2(rational_value(q.w)) && p.x == QSqrt2(rational_value(q.x)) && p.y == QSqrt2(rational_value(q.y)) &&
            p.z == QSqrt2(rational_value(q.z)))
          found = static_cast<int>(e);
      }
      if (found < 0) throw std::logic_error("a Hurwitz unit is not in 2O");
      const auto c = static_cast<std::size_t>(o.class_of[static_cast<std::size_t>(found)]);
      for (std::size_t i = 0; i < table.irr.size(); ++i) value[i].push_back(Cyc3(rational_value_of(table.irr[i][c])));
    }
  } else {
    const PolyhedralGroup& g = polyhedral_group_named("2I");
    const PolyhedralCharacterTable<5>& table = cached_binary_icosahedral_table();
    names = table.irrep_names;
    value.assign(table.irr.size(), {});
    for (const auto& cls : t.classes) {
      const GoldenQuat& q = t.lifts[static_cast<std::size_t>(cls.front())];
      int found = -1;
      for (std::size_t e = 0; e < g.lifts.size() && found < 0; ++e)
        if (g.lifts[e] == q) found = static_cast<int>(e);
      if (found < 0) throw std::logic_error("a Hurwitz unit is not in 2I");
      const auto c = static_cast<std::size_t>(g.class_of[static_cast<std::size_t>(found)]);
      for (std::size_t i = 0; i < table.irr.size(); ++i) value[i].push_back(Cyc3(rational_value(table.irr[i][c])));
    }
  }
  return value;
}

}  // namespace

Restriction restriction_to_binary_tetrahedral(const std::string& family) {
  if (family != "O" && family != "I")
    throw std::invalid_argument("restriction_to_binary_tetrahedral: the family is '" + family + "', not O or I");
  const PolyhedralCharacterTable<3>& sub = cached_binary_tetrahedral_table();
  Restriction r;
  r.family = family;
  r.sub_irrep_names = sub.irrep_names;
  const std::vector<std::vector<Cyc3>> value = restricted_values(family, r.irrep_names);
  for (std::size_t i = 0; i < value.size(); ++i) {
    std::vector<long> row;
    for (std::size_t k = 0; k < sub.irr.size(); ++k) {
      Cyc3 s(0);
      for (std::size_t c = 0; c < sub.class_sizes.size(); ++c) s += Cyc3(sub.class_sizes[c]) * value[i][c] * sub.irr[k][c].conj();
      s /= Cyc3(24);
      if (!s.is_rational() || s.coefficients()[0].get_den() != 1 || s.coefficients()[0] < 0)
        throw std::logic_error("the multiplicity of " + sub.irrep_names[k] + " in " + r.irrep_names[i] + " restricted to 2T is " + to_string(s));
      row.push_back(s.coefficients()[0].get_num().get_si());
    }
    r.multiplicity.push_back(std::move(row));
  }
  return r;
}

std::vector<long> tetrahedral_branching_through(const std::string& family, long M) {
  const Restriction r = restriction_to_binary_tetrahedral(family);
  const std::vector<long> n = family == "O" ? branching(M).multiplicity : polyhedral_branching_row("I", M).multiplicity;
  std::vector<long> out(r.sub_irrep_names.size(), 0);
  // branching(M) for O lists O's irreps (even M) or all of 2O's (odd M), so align by name.
  const std::vector<std::string>& big_names =
      family == "O" ? cached_character_table(group_for_monopole(M)).irrep_names : r.irrep_names;
  for (std::size_t i = 0; i < n.size(); ++i) {
    std::size_t row = 0;
    while (row < r.irrep_names.size() && r.irrep_names[row] != big_names[i]) ++row;
    if (row == r.irrep_names.size()) throw std::logic_error("the irrep " + big_names[i] + " is not in the restriction table");
    for (std::size_t k = 0; k < out.size(); ++k) out[k] += n[i] * r.multiplicity[row][k];
  }
  return out;
}

}  // namespace cubemono
