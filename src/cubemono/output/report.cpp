#include "cubemono/output/report.h"

#include "cubemono/output/checks_report.h"

#include <iomanip>
#include <sstream>

namespace cubemono {

namespace {

std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

}  // namespace

std::string text_character_table(const CharacterTable& t) {
  std::ostringstream out;
  out << "Character table of " << t.group << " (order " << t.order << "), derived by Burnside's algorithm\n";
  out << pad(t.group, 6);
  for (const std::string& c : t.class_names) out << pad(c, 8);
  out << "\n";
  for (std::size_t i = 0; i < t.irr.size(); ++i) {
    out << pad(t.irrep_names[i], 6);
    for (const QSqrt2& v : t.irr[i]) out << pad(to_string(v), 8);
    out << "\n";
  }
  out << text_checks(consistency_checks(t));
  return out.str();
}

Json json_character_table(const CharacterTable& t) {
  Json j;
  j["group"] = t.group;
  j["order"] = t.order;
  j["classes"] = Json::array();
  for (std::size_t c = 0; c < t.class_names.size(); ++c)
    j["classes"].push_back({{"name", t.class_names[c]}, {"size", t.class_sizes[c]}, {"element_order", t.class_orders[c]}});
  j["irreps"] = Json::array();
  for (std::size_t i = 0; i < t.irr.size(); ++i) {
    Json exact = Json::array(), approx = Json::array();
    for (const QSqrt2& v : t.irr[i]) {
      exact.push_back(to_string(v));
      approx.push_back(v.to_double());
    }
    j["irreps"].push_back({{"name", t.irrep_names[i]},
                           {"dimension", t.dimension(i)},
                           {"characters", exact},
                           {"characters_float", approx}});
  }
  j["checks"] = json_checks(consistency_checks(t));
  return j;
}

Json json_branching(const Branching& b) {
  const CharacterTable& t = cached_character_table(group_for_monopole(b.M));
  Json decomposition = Json::object();
  for (std::size_t i = 0; i < b.multiplicity.size(); ++i)
    if (b.multiplicity[i] != 0) decomposition[t.irrep_names[i]] = b.multiplicity[i];
  return {{"M", b.M}, {"j", spin_text(b.M)}, {"group", b.group}, {"decomposition", decomposition}, {"dimension", dimension(b)}};
}

std::string text_branching_row(const Branching& b) {
  return pad(std::to_string(b.M), 6) + pad(spin_text(b.M), 8) + pad(b.group, 4) + decomposition_text(b);
}

std::string text_verification(const BranchingVerification& v) {
  std::ostringstream out;
  out << "# D^(j), j = M/2, restricted to O (M even) or 2O (M odd); exact arithmetic in Q(sqrt2)\n";
  out << "# per row: multiplicities exact non-negative integers; dimension sum = M+1;\n";
  out << "#   sum_Gamma n_Gamma chi_Gamma = chi_j on every class; chi_j = U_2j(w) equals the weight sum"
      << " (M <= " << kWeightCheckLimit << ")\n";
  out << pad("M", 6) << pad("j", 8) << pad("grp", 4) << pad("decomposition", 34) << "check\n";
  std::size_t failed = 0;
  for (const BranchingCheck& r : v.rows) {
    long d = dimension(r.row);
    failed += r.verdict() == Verdict::Holds ? 0 : 1;
    std::string check = "dim " + std::to_string(d) + " = M+1 " + ok_word(r.dimension);
    check += ", characters " + ok_word(r.characters);
    if (r.weights) check += ", weights " + ok_word(*r.weights);
    out << pad(std::to_string(r.row.M), 6) << pad(spin_text(r.row.M), 8) << pad(r.row.group, 4)
        << pad(decomposition_text(r.row), 34) << check << "\n";
  }
  if (v.periodicity_checked_up_to >= 0)
    out << "periodicity n(M+24) = n(M) + dim: M = 0.." << v.periodicity_checked_up_to << " "
        << (v.periodicity->holds() ? "ok" : "FAIL (" + v.periodicity->detail + ")") << "\n";
  else
    out << "periodicity n(M+24) = n(M) + dim: not checked (needs Mmax >= 24)\n";
  out << "verdict: " << verdict_word(v.verdict()) << " - " << v.rows.size() - failed << " of " << v.rows.size()
      << " decompositions exact with every check passed\n";
  return out.str();
}

Json json_verification(const BranchingVerification& v) {
  Json rows = Json::array();
  for (const BranchingCheck& r : v.rows) {
    Json row = json_branching(r.row);
    row["dimension_check"] = r.dimension.holds();
    row["characters_check"] = r.characters.holds();
    row["weights_checked"] = r.weights.has_value();
    row["weights_check"] = !r.weights || r.weights->holds();
    rows.push_back(row);
  }
  const bool periodic = !v.periodicity || v.periodicity->holds();
  Json periodicity = {{"checked_up_to", v.periodicity_checked_up_to}, {"holds", periodic}};
  if (!periodic) periodicity["failure"] = v.periodicity->detail;
  return {{"Mmax", v.rows.empty() ? -1 : v.rows.back().row.M},
          {"rows", rows},
          {"periodicity", periodicity},
          {"verdict", v.verdict() == Verdict::Holds ? "pass" : "fail"}};
}

}  // namespace cubemono
