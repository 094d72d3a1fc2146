#include "cubemono/output/report.h"

#include "cubemono/core/lll_rule.h"

#include "cubemono/output/checks_report.h"
#include "cubemono/output/format.h"
#include "cubemono/output/spectrum_report.h"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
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

namespace {

// The head of every character table's JSON: group, order and the classes with sizes and orders.
template <class Table>
Json character_table_head(const Table& t, long order) {
  Json j;
  j["group"] = t.group;
  j["order"] = order;
  j["classes"] = Json::array();
  for (std::size_t c = 0; c < t.class_names.size(); ++c)
    j["classes"].push_back({{"name", t.class_names[c]}, {"size", t.class_sizes[c]}, {"element_order", t.class_orders[c]}});
  j["irreps"] = Json::array();
  return j;
}

}  // namespace

Json json_character_table(const CharacterTable& t) {
  Json j = character_table_head(t, t.order);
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

namespace {

std::string label_list(const LllVerification& l) {
  std::string out;
  for (const LllManifold& m : l.manifolds) out += (out.empty() ? "" : " ") + label_text(m.proved() ? m.proved_label : m.label);
  return out.empty() ? "-" : out;
}

// The rule's numbers: exact formulas in double precision, printed far above their rounding.
std::string ratio_text(const LllVerification& l) { return l.M == 0 ? "inf" : fixed(l.length_ratio, 2); }

std::string text_numerical(const std::vector<LllVerification>& levels) {
  std::ostringstream out;
  out << "# numerical: a proof in ball arithmetic (Arb) that the lowest M+1 states of the lattice Hamiltonian at N_d\n"
      << "#   (the rule: the smallest N_d >= " << kMinRuleNd << " with l_B/h >= " << kMinLengthRatio << ") form a Landau level"
      << " (mean within 5% of B, width below 5% of B,\n"
      << "#   gap above >= B; B_ref = pi/3 for M = 0) whose manifolds carry the irreps listed, in ascending energy;\n"
      << "#   flux: B/(N_d-1)^2 per plaquette (rad); mean/B and gap/2B from the proved intervals (-> 1 in the\n"
      << "#   continuum); radius: the largest radius of the level's n_Gamma balls (a label is proved below 1/2),\n"
      << "#   rounded up to 1, 2 or 5 times a power of ten; every label also relabelled by the MPFR cross-check\n";
  out << pad("M", 4) << pad("N_d", 5) << pad("l_B/h", 7) << pad("flux", 7) << pad("labels (ascending energy)", 38)
      << pad("mean/B", 8) << pad("gap/2B", 8) << pad("radius", 8) << "result\n";
  double smallest = std::numeric_limits<double>::infinity();
  long at = -1;
  for (const LllVerification& l : levels) {
    const double margin = l.margin();
    if (!std::isnan(margin) && margin < smallest) {
      smallest = margin;
      at = l.M;
    }
    const char* result = verdict_word(l.verdict);
    out << pad(std::to_string(l.M), 4) << pad(std::to_string(l.nd), 5) << pad(ratio_text(l), 7) << pad(fixed(l.flux_per_plaquette, 3), 7)
        << pad(label_list(l), 38) << pad(l.separated ? fixed(l.mean_over_b(), 4) : "-", 8)
        << pad(l.separated ? fixed(l.gap_over_2b(), 3) : "-", 8) << pad(std::isnan(margin) ? "-" : bound_text(0.5 - margin), 8)
        << result << (l.verdict == Verdict::Holds ? "" : " (" + l.detail + ")") << "\n";
  }
  if (at >= 0) out << "smallest margin: 1/2 - " << bound_text(0.5 - smallest) << " at M = " << at << " (its largest label radius)\n";
  return out.str();
}

Json interval_json(const ProvedInterval& p) { return {{"lower", p.lower}, {"upper", p.upper}}; }

Json json_numerical(const LllVerification& l) {
  Json manifolds = Json::array();
  for (const LllManifold& m : l.manifolds)
    manifolds.push_back({{"energy", m.energy},
                         {"degeneracy", m.degeneracy},
                         {"label", label_text(m.proved() ? m.proved_label : m.label)},
                         {"proved", m.proved()},
                         {"enclosure", interval_json(m.enclosure)},
                         {"label_radius", m.label_radius},
                         {"cross_check_label", m.cross_checked ? Json(label_text(m.cross_check_label)) : Json(nullptr)},
                         {"cross_check_bound", m.cross_checked ? Json(m.cross_check_bound) : Json(nullptr)}});
  const double margin = l.margin();
  return {{"Nd", l.nd},
          {"rule_Nd", l.rule},
          {"length_ratio", l.M == 0 ? Json(nullptr) : Json(l.length_ratio)},
          {"flux_per_plaquette", l.flux_per_plaquette},
          {"manifolds", manifolds},
          {"shift", l.shift},
          {"below_shift", l.below_shift},
          {"separated", l.separated},
          {"mean", interval_json(l.mean)},
          {"mean_over_B", l.separated ? Json(l.mean_over_b()) : Json(nullptr)},
          {"width_upper", l.width_upper},
          {"gap_lower", l.gap_lower},
          {"gap_over_2B", l.separated ? Json(l.gap_over_2b()) : Json(nullptr)},
          {"landau_level", l.landau},
          {"verdict", verdict_name(l.verdict)},
          {"margin", std::isnan(margin) ? Json(nullptr) : Json(margin)},
          {"seconds", {{"solve", l.solve_seconds}, {"proof", l.proof_seconds}, {"cross_check", l.cross_check_seconds}}},
          {"detail", l.detail}};
}

}  // namespace

std::string text_verification(const BranchingVerification& v, const std::vector<LllVerification>& numerical) {
  std::ostringstream out;
  out << "# D^(j), j = M/2, restricted to O (M even) or 2O (M odd); exact arithmetic in Q(sqrt2)\n";
  out << "# per row: multiplicities exact non-negative integers; dimension sum = M+1;\n";
  out << "#   sum_Gamma n_Gamma chi_Gamma = chi_j on every class; chi_j = U_2j(w) equals the weight sum\n";
  out << pad("M", 6) << pad("j", 8) << pad("grp", 4) << pad("decomposition", 34) << "check\n";
  std::size_t failed = 0;
  for (const BranchingCheck& r : v.rows) {
    long d = dimension(r.row);
    failed += r.verdict() == Verdict::Holds ? 0 : 1;
    std::string check = "dim " + std::to_string(d) + " = M+1 " + verdict_word(r.dimension.verdict);
    check += std::string(", characters ") + verdict_word(r.characters.verdict);
    check += std::string(", weights ") + verdict_word(r.weights.verdict);
    out << pad(std::to_string(r.row.M), 6) << pad(spin_text(r.row.M), 8) << pad(r.row.group, 4)
        << pad(decomposition_text(r.row), 34) << check << "\n";
  }
  if (v.periodicity_checked_up_to >= 0)
    out << "periodicity n(M+24) = n(M) + dim: M = 0.." << v.periodicity_checked_up_to << " "
        << (v.periodicity->holds() ? std::string("PASS") : "FAIL (" + v.periodicity->detail + ")") << "\n";
  else
    out << "periodicity n(M+24) = n(M) + dim: not checked (needs Mmax >= 24)\n";
  out << text_periodicity_proof(v.proof);
  if (numerical.empty()) {
    out << "verdict: " << verdict_word(v.verdict()) << " - " << v.rows.size() - failed << " of " << v.rows.size()
        << " decompositions exact with every check passed\n";
    return out.str();
  }
  out << text_numerical(numerical);
  const Verdict all = combine(v.verdict(), combined_verdict(numerical));
  std::size_t agreeing = 0;
  for (const LllVerification& l : numerical) agreeing += l.verdict == Verdict::Holds ? 1 : 0;
  out << "verdict: " << verdict_word(all) << " - " << v.rows.size() - failed << " of " << v.rows.size()
      << " decompositions exact with every check passed; " << agreeing << " of " << numerical.size()
      << " lowest Landau levels proved and equal to them\n";
  return out.str();
}

namespace {

// A verified row's JSON: the decomposition's fields and the flags of its three checks (the weight
// sum runs on every M: it costs O(1) per row).
Json json_checked_row(Json row, const Check& dimension, const Check& characters, const Check& weights) {
  row["dimension_check"] = dimension.holds();
  row["characters_check"] = characters.holds();
  row["weights_checked"] = true;
  row["weights_check"] = weights.holds();
  return row;
}

// The law checked directly on the rows (where they allow) and its proof for every M.
Json json_periodicity(const std::optional<Check>& direct, long checked_up_to, const PeriodicityProof& proof) {
  const bool periodic = !direct || direct->holds();
  Json out = {{"checked_up_to", checked_up_to}, {"verdict", verdict_name(periodic ? Verdict::Holds : Verdict::Fails)}};
  if (!periodic) out["detail"] = direct->detail;
  out["proof"] = json_periodicity_proof(proof);
  return out;
}

}  // namespace

Json json_verification(const BranchingVerification& v, const std::vector<LllVerification>& numerical) {
  Json rows = Json::array();
  for (const BranchingCheck& r : v.rows) {
    Json row = json_checked_row(json_branching(r.row), r.dimension, r.characters, r.weights);
    const auto M = static_cast<std::size_t>(r.row.M);
    if (M < numerical.size()) row["numerical"] = json_numerical(numerical[M]);
    rows.push_back(row);
  }
  const Json periodicity = json_periodicity(v.periodicity, v.periodicity_checked_up_to, v.proof);
  Json out = {{"Mmax", v.rows.empty() ? -1 : v.rows.back().row.M}, {"rows", rows}, {"periodicity", periodicity}};
  Verdict all = v.verdict();
  if (!numerical.empty()) {
    out["numerical"] = {{"Mmax", numerical.size() - 1},
                        {"rule", {{"length_ratio_min", kMinLengthRatio},
                                  {"Nd_min", kMinRuleNd},
                                  {"mean_tolerance", kMeanTolerance},
                                  {"width_tolerance", kWidthTolerance},
                                  {"gap_min_over_B", kMinGapOverB},
                                  {"statement", "N_d: the smallest >= 8 with (N_d - 1)^2 >= 3 pi M (l_B/h >= 3); the level "
                                                "counts if its mean is within 5% of B, its width below 5% of B and the gap "
                                                "above it at least B (B_ref = pi/3 for M = 0), all proved in ball arithmetic"}}}};
    all = combine(all, combined_verdict(numerical));
  }
  out["verdict"] = verdict_name(all);
  return out;
}

namespace {

template <int N>
std::string text_polyhedral(const PolyhedralCharacterTable<N>& t) {
  long order = 0;
  for (long s : t.class_sizes) order += s;
  std::ostringstream out;
  out << "Character table of " << t.group << " (order " << order << "), derived by Burnside's algorithm\n";
  std::vector<std::vector<std::string>> cells;
  std::size_t width = 8;
  for (const auto& chi : t.irr) {
    cells.emplace_back();
    for (const auto& v : chi) {
      cells.back().push_back(polyhedral_value_text(v));
      width = std::max(width, cells.back().back().size() + 2);
    }
  }
  for (const std::string& c : t.class_names) width = std::max(width, c.size() + 2);
  out << pad(t.group, 8);
  for (const std::string& c : t.class_names) out << pad(c, width);
  out << "\n";
  for (std::size_t i = 0; i < t.irr.size(); ++i) {
    out << pad(t.irrep_names[i], 8);
    for (const std::string& v : cells[i]) out << pad(v, width);
    out << "\n";
  }
  out << text_checks(polyhedral_consistency_checks(t));
  return out.str();
}

template <int N>
Json json_polyhedral(const PolyhedralCharacterTable<N>& t) {
  long order = 0;
  for (long s : t.class_sizes) order += s;
  Json j = character_table_head(t, order);
  for (std::size_t i = 0; i < t.irr.size(); ++i) {
    Json exact = Json::array(), approx = Json::array();
    for (const auto& v : t.irr[i]) {
      exact.push_back(polyhedral_value_text(v));
      const std::complex<double> z = v.to_complex();
      if (N == 3) approx.push_back({z.real(), z.imag()});
      else approx.push_back(z.real());
    }
    j["irreps"].push_back({{"name", t.irrep_names[i]},
                           {"dimension", t.irr[i][0].coefficients()[0].get_num().get_si()},
                           {"characters", exact},
                           {"characters_float", approx}});
  }
  j["checks"] = json_checks(polyhedral_consistency_checks(t));
  return j;
}

}  // namespace

std::string text_character_table(const PolyhedralCharacterTable<3>& t) { return text_polyhedral(t); }
std::string text_character_table(const PolyhedralCharacterTable<5>& t) { return text_polyhedral(t); }
Json json_character_table(const PolyhedralCharacterTable<3>& t) { return json_polyhedral(t); }
Json json_character_table(const PolyhedralCharacterTable<5>& t) { return json_polyhedral(t); }

std::string text_branching_row(const PolyhedralBranching& b) {
  return pad(std::to_string(b.M), 6) + pad(spin_text(b.M), 8) + pad(b.group, 4) + decomposition_text(b);
}

Json json_branching(const PolyhedralBranching& b) {
  Json decomposition = Json::object();
  for (std::size_t i = 0; i < b.multiplicity.size(); ++i)
    if (b.multiplicity[i] != 0) decomposition[b.irrep_names[i]] = b.multiplicity[i];
  return {{"M", b.M}, {"j", spin_text(b.M)}, {"group", b.group}, {"decomposition", decomposition}, {"dimension", b.M + 1}};
}

Json json_periodicity_proof(const PeriodicityProof& p) {
  return {{"period", p.period},
          {"lemma", verdict_name(p.lemma.verdict)},
          {"increment", verdict_name(p.increment.verdict)},
          {"orthonormality", verdict_name(p.orthonormal.verdict)},
          {"statement", periodicity_statement(p.family)},
          {"verdict", verdict_name(p.verdict())}};
}

std::string text_periodicity_proof(const PeriodicityProof& p) {
  const std::string P = std::to_string(p.period);
  std::string detail;
  for (const Check* c : {&p.lemma, &p.increment, &p.orthonormal})
    if (!c->holds()) detail += "; " + c->name + ": " + verdict_word(c->verdict) + (c->detail.empty() ? "" : " (" + c->detail + ")");
  return "periodicity law n(M+" + P + ") = n(M) + dim for every M, by its proof (U_{n+" + P + "} = U_n off E and Ebar " +
         verdict_word(p.lemma.verdict) + ", increment = allowed regular character " + verdict_word(p.increment.verdict) +
         ", orthonormality " + verdict_word(p.orthonormal.verdict) + "): " + verdict_word(p.verdict()) + detail + "\n";
}

namespace {
std::string field_of(const std::string& family) { return family == "T" ? "Q(zeta3)" : "Q(zeta5) (Q(sqrt5) for the lifts)"; }
}  // namespace

std::string text_verification(const PolyhedralVerification& v) {
  std::ostringstream out;
  const std::string P = std::to_string(v.proof.period);
  out << "# D^(j), j = M/2, restricted to " << v.family << " (M even) or 2" << v.family << " (M odd); exact arithmetic in "
      << field_of(v.family) << "\n";
  out << "# per row: multiplicities exact non-negative integers; dimension sum = M+1;\n";
  out << "#   sum_Gamma n_Gamma chi_Gamma = chi_j on every class; chi_j = U_2j(w) equals the weight sum\n";
  out << pad("M", 6) << pad("j", 8) << pad("grp", 4) << pad("decomposition", 40) << "check\n";
  std::size_t failed = 0;
  for (const PolyhedralBranchingCheck& r : v.rows) {
    failed += r.verdict() == Verdict::Holds ? 0 : 1;
    out << pad(std::to_string(r.row.M), 6) << pad(spin_text(r.row.M), 8) << pad(r.row.group, 4) << pad(decomposition_text(r.row), 40)
        << "dim " << r.dimension_sum << " = M+1 " << verdict_word(r.dimension.verdict) << ", characters " << verdict_word(r.characters.verdict)
        << ", weights " << verdict_word(r.weights.verdict) << "\n";
  }
  out << text_periodicity_proof(v.proof);
  if (v.periodicity)
    out << "periodicity n(M+" << P << ") = n(M) + dim, directly: M = 0.." << v.periodicity_checked_up_to << " "
        << (v.periodicity->holds() ? std::string("PASS") : "FAIL (" + v.periodicity->detail + ")") << "\n";
  else
    out << "periodicity n(M+" << P << ") = n(M) + dim, directly: not checked (needs Mmax >= " << P << ")\n";
  out << "verdict: " << verdict_word(v.verdict()) << " - " << v.rows.size() - failed << " of " << v.rows.size()
      << " decompositions exact with every check passed; the periodicity law " << (v.proof.verdict() == Verdict::Holds ? "holds for every M" : "is not proved")
      << "\n";
  return out.str();
}

Json json_verification(const PolyhedralVerification& v) {
  Json rows = Json::array();
  for (const PolyhedralBranchingCheck& r : v.rows) {
    rows.push_back(json_checked_row(json_branching(r.row), r.dimension, r.characters, r.weights));
  }
  const Json periodicity = json_periodicity(v.periodicity, v.periodicity_checked_up_to, v.proof);
  return {{"Mmax", v.rows.empty() ? -1 : v.rows.back().row.M}, {"group", v.family}, {"rows", rows}, {"periodicity", periodicity},
          {"verdict", verdict_name(v.verdict())}};
}

}  // namespace cubemono
