#include "cubemono/output/analysis_report.h"

#include <cmath>
#include <charconv>
#include <cstdio>
#include <sstream>

#include "cubemono/output/format.h"
#include "cubemono/spectrum/surface_spectrum.h"

namespace cubemono {

namespace {

std::string match_text(const OracleManifold& m) {
  switch (m.match) {
    case Match::Complete: return "ok";
    case Match::Extra: return "extra " + std::to_string(m.found - m.degeneracy);
    case Match::Cut: return "cut: " + std::to_string(m.found) + " of " + std::to_string(m.degeneracy);
    case Match::Missing: return "missing " + std::to_string(m.degeneracy - m.found);
  }
  return "";
}

}  // namespace

std::string text_oracle(const OracleReport& r) {
  char line[256];
  std::snprintf(line, sizeof line, "matching tolerance %.3g; largest deviation %.3g\n", r.tolerance, r.max_deviation);
  std::string out = line;
  out += "  #  energy        deg  label        found  deviation  match\n";
  for (std::size_t k = 0; k < r.manifolds.size(); ++k) {
    const OracleManifold& m = r.manifolds[k];
    std::snprintf(line, sizeof line, "%3zu  %-12.6f %4zu  %-12s %5zu  %-9.2g  %s\n", k + 1, m.energy, m.degeneracy,
                  label_text(m.label).c_str(), m.found, m.max_deviation, match_text(m).c_str());
    out += line;
  }
  for (double v : r.unmatched) {
    std::snprintf(line, sizeof line, "unmatched: %.12g is within the tolerance of no eigenvalue\n", v);
    out += line;
  }
  if (!r.undecided.empty()) return out + "verdict: UNDECIDED: " + r.undecided + "\n";
  if (r.consistent()) return out + "verdict: PASS (consistent: every multiplet complete, no ghosts, no strays)\n";
  out += "verdict: FAIL (inconsistent):";
  if (r.missing) out += " " + std::to_string(r.missing) + " partner(s) missing;";
  if (r.extra) out += " " + std::to_string(r.extra) + " extra copies;";
  if (r.cut) out += " the list ends inside the top multiplet;";
  if (!r.unmatched.empty()) out += " " + std::to_string(r.unmatched.size()) + " value(s) match no eigenvalue;";
  out.back() = '\n';
  return out;
}



nlohmann::ordered_json json_oracle(const OracleReport& r) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const OracleManifold& m : r.manifolds)
    list.push_back({{"energy", m.energy},
                    {"degeneracy", m.degeneracy},
                    {"label", label_text(m.label)},
                    {"found", m.found},
                    {"max_deviation", m.max_deviation},
                    {"match", match_text(m)}});
  return {{"verdict", verdict_name(r.verdict())}, {"detail", r.undecided}, {"tolerance", r.tolerance}, {"max_deviation", r.max_deviation},
          {"missing", r.missing},       {"extra", r.extra},         {"cut", r.cut},
          {"unmatched", r.unmatched},   {"manifolds", list}};
}



namespace {

std::string manifold_list(const std::vector<std::size_t>& ms, const ClaimsReport& r) {
  std::string out;
  for (std::size_t m : ms) {
    char text[64];
    std::snprintf(text, sizeof text, "%s#%zu (%.6f)", out.empty() ? "" : ", ", m + 1,
                  m < r.manifold_energies.size() ? r.manifold_energies[m] : NAN);
    out += text;
  }
  return out;
}

}  // namespace

std::string text_claims(const ClaimsReport& r) {
  char line[512];
  const std::string where = r.claims.surface == "cube" ? "" : "the " + r.claims.surface + ", ";
  std::snprintf(line, sizeof line, "claims: %zu manifolds against cubemono's certified spectrum (%sN_d = %d, M = %ld, %s); tolerance %.3g\n",
                r.claims.claims.size(), where.c_str(), r.claims.nd, r.claims.M, hamiltonian_kind_name(r.claims.kind).c_str(), r.tolerance);
  std::string out = line;
  out += "  #  energy        deg  label        cubemono      energy  degeneracy  label      vectors\n";
  for (std::size_t i = 0; i < r.findings.size(); ++i) {
    const Claim& k = r.claims.claims[i];
    const ClaimFinding& f = r.findings[i];
    std::string theirs = f.manifold ? label_text(f.cubemono_label) + " (" + std::to_string(f.cubemono_degeneracy) + ")" : "-";
    std::string vectors = !f.vectors ? "-" : std::string(verdict_word(*f.vectors)) + (f.vector_label ? " (" + *f.vector_label + ")" : "");
    std::snprintf(line, sizeof line, "%3zu  %-12.6f %4zu  %-12s %-13s %-7s %-11s %-10s %s\n", i + 1, k.energy, k.degeneracy,
                  k.label.c_str(), theirs.c_str(), verdict_word(f.energy), f.manifold ? verdict_word(f.degeneracy) : "-",
                  f.manifold ? verdict_word(f.label) : "-", vectors.c_str());
    out += line;
  }
  if (!r.unclaimed.empty()) out += "missing: cubemono's manifolds " + manifold_list(r.unclaimed, r) + " are claimed by none\n";
  if (!r.claimed_twice.empty()) out += "claimed twice: " + manifold_list(r.claimed_twice, r) + "\n";
  if (r.lowest_landau_level)
    out += std::string("lowest Landau level: the claimed content ") +
           (*r.lowest_landau_level == Verdict::Holds ? "equals" : "does NOT equal") + " the branching of D^(M/2)\n";
  const Verdict v = r.verdict();
  return out + "verdict: " + verdict_word(v) + (v == Verdict::Holds ? " (consistent)" : v == Verdict::Fails ? " (inconsistent)" : "") +
         (r.undecided.empty() ? "" : ": " + r.undecided) + "\n";
}

nlohmann::ordered_json json_claims(const ClaimsReport& r) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.findings.size(); ++i) {
    const Claim& k = r.claims.claims[i];
    const ClaimFinding& f = r.findings[i];
    nlohmann::ordered_json e = {{"energy", k.energy},
                                {"degeneracy", k.degeneracy},
                                {"label", k.label},
                                {"matched", f.manifold ? nlohmann::ordered_json(*f.manifold + 1) : nlohmann::ordered_json(nullptr)},
                                {"deviation", f.deviation},
                                {"cubemono_degeneracy", f.cubemono_degeneracy},
                                {"cubemono_label", f.manifold ? nlohmann::ordered_json(label_text(f.cubemono_label)) : nlohmann::ordered_json(nullptr)},
                                {"energy_check", verdict_name(f.energy)},
                                {"degeneracy_check", verdict_name(f.degeneracy)},
                                {"label_check", verdict_name(f.label)},
                                {"vectors_check", f.vectors ? nlohmann::ordered_json(verdict_name(*f.vectors)) : nlohmann::ordered_json(nullptr)},
                                {"vector_label", f.vector_label ? nlohmann::ordered_json(*f.vector_label) : nlohmann::ordered_json(nullptr)},
                                {"vector_bound", f.vectors ? nlohmann::ordered_json(f.vector_bound) : nlohmann::ordered_json(nullptr)},
                                {"verdict", verdict_name(f.verdict())}};
    list.push_back(e);
  }
  std::vector<std::size_t> missing, twice;
  for (std::size_t m : r.unclaimed) missing.push_back(m + 1);
  for (std::size_t m : r.claimed_twice) twice.push_back(m + 1);
  return {{"surface", r.claims.surface},
          {"M", r.claims.M},
          {"Nd", r.claims.nd},
          {"hamiltonian", hamiltonian_kind_name(r.claims.kind)},
          {"tolerance", r.tolerance},
          {"claims", list},
          {"missing", missing},
          {"claimed_twice", twice},
          {"lowest_landau_level", r.lowest_landau_level ? nlohmann::ordered_json(verdict_name(*r.lowest_landau_level)) : nlohmann::ordered_json(nullptr)},
          {"verdict", verdict_name(r.verdict())},
          {"detail", r.undecided}};
}

namespace {

// Six decimals, with parts below the last digit shown as 0 (the sign of a rounding-level part
// would differ between machines).
std::string lambda_text(const std::complex<double>& z) {
  auto part = [](double x) { return std::abs(x) < 5e-7 ? 0.0 : x; };
  char t[64];
  std::snprintf(t, sizeof t, "%.6f%+.6fi", part(z.real()), part(z.imag()));
  return t;
}

}  // namespace

std::string text_vector_labels(const VectorLabelReport& r) {
  const std::string where = r.where.surface == "cube" ? "" : "the " + r.where.surface + ", ";
  std::string out = "vectors labelled: " + where + "N_d = " + std::to_string(r.where.nd) + ", M = " + std::to_string(r.where.M) + ", " +
                    hamiltonian_kind_name(r.where.kind) + " Hamiltonian; a span of dimension " + std::to_string(r.dimension) + "\n";
  if (!r.undecided.empty()) return out + "undecided: " + r.undecided + "\n";
  char line[256];
  out += "Ritz values (largest residual " + bound_text(r.residuals.maxCoeff()) + "):";
  for (Eigen::Index i = 0; i < r.ritz_values.size(); ++i) {
    std::snprintf(line, sizeof line, " %.6f", r.ritz_values[i]);
    out += line;
  }
  out += "\n";
  std::snprintf(line, sizeof line, "nearest certified manifold: %.6f (%zu, %s)", r.nearest.energy, r.nearest.degeneracy, label_text(r.nearest.label).c_str());
  out += line;
  out += r.manifold ? ", manifold " + std::to_string(*r.manifold + 1) + ": the span lies in it\n"
                    : ": the span does not lie in one manifold (tolerance " + bound_text(r.tolerance) + ")\n";
  out += "label of the span: " + (r.own.label ? *r.own.label + " (bound " + bound_text(r.own.label_bound) + ")" : std::string("undecided")) + "\n";
  out += r.rotation + " on the span:";
  for (const auto& z : r.rotation_eigenvalues) out += " " + lambda_text(z);
  out += " (invariance " + bound_text(r.rotation_invariance) + ")\n";
  return out;
}

nlohmann::ordered_json json_vector_labels(const VectorLabelReport& r) {
  nlohmann::ordered_json lambdas = nlohmann::ordered_json::array();
  for (const auto& z : r.rotation_eigenvalues) lambdas.push_back({z.real(), z.imag()});
  const LabelTable& table = r.where.surface == "cube" ? cube_label_table(r.where.M) : surface_label_table(r.where.surface, r.where.M);
  nlohmann::ordered_json decomposition = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < r.own.multiplicity.size() && r.own.label; ++i)
    if (r.own.multiplicity[i] != 0) decomposition[table.irrep_names[i]] = r.own.multiplicity[i];
  const bool judged = r.undecided.empty();
  return {{"surface", r.where.surface},
          {"M", r.where.M},
          {"Nd", r.where.nd},
          {"hamiltonian", hamiltonian_kind_name(r.where.kind)},
          {"dimension", r.dimension},
          {"ritz_values", std::vector<double>(r.ritz_values.data(), r.ritz_values.data() + r.ritz_values.size())},
          {"residuals", std::vector<double>(r.residuals.data(), r.residuals.data() + r.residuals.size())},
          {"tolerance", r.tolerance},
          {"manifold", r.manifold ? nlohmann::ordered_json(*r.manifold + 1) : nlohmann::ordered_json(nullptr)},
          {"nearest", judged ? nlohmann::ordered_json{{"energy", r.nearest.energy}, {"degeneracy", r.nearest.degeneracy},
                                                      {"label", label_text(r.nearest.label)}}
                             : nlohmann::ordered_json(nullptr)},
          {"label", r.own.label ? nlohmann::ordered_json(*r.own.label) : nlohmann::ordered_json(nullptr)},
          {"label_bound", judged ? nlohmann::ordered_json(r.own.label_bound) : nlohmann::ordered_json(nullptr)},
          {"decomposition", decomposition},
          {"rotation", r.rotation},
          {"rotation_eigenvalues", lambdas},
          {"rotation_invariance", r.rotation_invariance},
          {"detail", r.undecided}};
}

std::string text_corner_states(const SpectrumResult& s, const CornerReport& r) {
  std::string out = "corner representations (exact, induced from the gauge phases at the 8 corners): l = 0: " +
                    r.prediction.induced[0].label + "; l = 1: " + r.prediction.induced[1].label + "; l = 2: " +
                    r.prediction.induced[2].label + "\n";
  char line[256];
  std::snprintf(line, sizeof line, "corner weight: probability within %d links of a corner (an even spread gives %.3f)\n",
                r.radius, r.even_share);
  out += line;
  out += "  #  energy        deg  label        weight  corner-localized\n";
  for (std::size_t k = 0; k < s.manifolds.size(); ++k) {
    std::snprintf(line, sizeof line, "%3zu  %-12.6f %4zu  %-12s %-6.3f  %s\n", k + 1, s.manifolds[k].energy,
                  s.manifolds[k].degeneracy, label_text(s.manifolds[k].label).c_str(), r.weight[k], r.localized[k] ? "yes" : "");
    out += line;
  }
  for (std::size_t g = 0; g < r.groups.size(); ++g) {
    const CornerGroup& group = r.groups[g];
    out += "corner group " + std::to_string(g + 1) + ": manifolds " + std::to_string(group.manifolds.front() + 1) + "-" +
           std::to_string(group.manifolds.back() + 1) + ", " + std::to_string(group.states) + " states, " + label_text(group.label) +
           (group.matches_l >= 0 ? " (the l = " + std::to_string(group.matches_l) + " representation)" : "") + "\n";
  }
  if (r.verdict == Verdict::Holds)
    return out + "verdict: PASS (the lowest corner states are eight, carrying " + r.prediction.induced[0].label + ")\n";
  return out + "verdict: " + verdict_word(r.verdict) + ": " + r.detail + "\n";
}



nlohmann::ordered_json json_corner_states(const SpectrumResult& s, const CornerReport& r) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array(), groups = nlohmann::ordered_json::array(),
                         induced = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < s.manifolds.size(); ++k)
    list.push_back({{"energy", s.manifolds[k].energy},
                    {"degeneracy", s.manifolds[k].degeneracy},
                    {"label", label_text(s.manifolds[k].label)},
                    {"corner_weight", r.weight[k]},
                    {"corner_localized", static_cast<bool>(r.localized[k])}});
  for (const CornerGroup& g : r.groups) {
    std::vector<std::size_t> one_based;
    for (std::size_t k : g.manifolds) one_based.push_back(k + 1);
    groups.push_back({{"manifolds", one_based}, {"states", g.states}, {"label", label_text(g.label)}, {"matches_l", g.matches_l}});
  }
  for (const CornerInduced& ind : r.prediction.induced)
    induced.push_back({{"l", ind.l}, {"label", ind.label}, {"character", ind.character}, {"decomposition", ind.multiplicity}});
  return {{"M", s.M},
          {"Nd", s.nd},
          {"hamiltonian", hamiltonian_kind_name(s.kind)},
          {"prediction", induced},
          {"radius", r.radius},
          {"even_share", r.even_share},
          {"groups", groups},
          {"verdict", verdict_name(r.verdict)},
          {"detail", r.detail},
          {"manifolds", list}};
}



std::string csv_butterfly(const std::vector<ButterflyColumn>& columns) {
  // "%ld,%.12g,%.12g" per line, with the column's "M,flux," formatted once and each energy by
  // std::to_chars, which the standard defines to give printf's digits (%.12g: general, precision
  // 12) and which is several times faster: the CSV of a butterfly is 10^5 lines, and its printing
  // was a serial quarter of the whole run.
  std::string out = "M,flux,energy\n";
  char prefix[64], value[40];
  for (const ButterflyColumn& c : columns) {
    const int length = std::snprintf(prefix, sizeof prefix, "%ld,%.12g,", c.M, c.flux);
    out.reserve(out.size() + c.energies.size() * (static_cast<std::size_t>(length) + 20));
    for (double e : c.energies) {
      const auto end = std::to_chars(value, value + sizeof value, e, std::chars_format::general, 12).ptr;
      out.append(prefix, static_cast<std::size_t>(length)).append(value, end).push_back('\n');
    }
  }
  return out;
}



nlohmann::ordered_json json_butterfly(int nd, HamiltonianKind kind, const std::vector<ButterflyColumn>& columns) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const ButterflyColumn& c : columns) list.push_back({{"M", c.M}, {"flux", c.flux}, {"energies", c.energies}});
  return {{"Nd", nd}, {"hamiltonian", hamiltonian_kind_name(kind)}, {"columns", list}};
}

}  // namespace cubemono
