#include "cubemono/core/json.h"
#include "cubemono/output/continuum_report.h"

#include "cubemono/core/version.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "cubemono/output/format.h"
#include "cubemono/output/latex.h"
#include "cubemono/output/spectrum_report.h"

namespace cubemono {
namespace {


std::string group_of(long M) { return M % 2 == 0 ? "O" : "2O"; }

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

std::string fmt(const char* f, const char* text) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, text);
  return buf;
}

Json optional_number(const std::optional<double>& x) { return x ? Json(*x) : Json(nullptr); }

Json json_series(const std::vector<std::optional<double>>& v) {
  Json a = Json::array();
  for (const auto& x : v) a.push_back(optional_number(x));
  return a;
}

// The continuum fields of one extrapolated quantity.
void put_fit(Json& j, const Extrapolation& e) {
  j["continuum"] = e.ok ? Json(e.value) : Json(nullptr);
  j["zero_to_rounding"] = e.zero_to_rounding;
  j["error"] = e.ok ? Json(e.error) : Json(nullptr);
  j["order"] = std::isfinite(e.order) ? Json(e.order) : Json(nullptr);
  Json orders = Json::array();
  for (double p : e.local_orders) orders.push_back(std::isfinite(p) ? Json(p) : Json(nullptr));
  j["local_orders"] = orders;
  j["model"] = e.model;
  j["error_parts"] = {{"fit", e.fit_error}, {"drop_coarsest", e.drop_shift}, {"order", e.order_shift}, {"model", e.model_shift}};
  if (!e.ok) j["detail"] = e.detail;
}

std::string fit_text(const Extrapolation& e) {
  if (!e.ok) return "no fit (" + e.detail + ")";
  if (e.zero_to_rounding) return "|x| < " + bound_text(e.error);
  return format_with_error(e.value, e.error);
}

std::string latex_fit(const Extrapolation& e) {
  if (!e.ok) return "no fit";
  if (e.zero_to_rounding) {
    const std::string b = bound_text(e.error);  // "2e-10"
    return "$|x| < " + b.substr(0, b.find('e')) + "\\times 10^{" + std::to_string(std::stoi(b.substr(b.find('e') + 1))) + "}$";
  }
  return "$" + format_with_error(e.value, e.error, true) + "$";
}

// The continuum value and its error bar for the CSV: the error to two significant digits, the
// value to the same last place (a quantity zero to rounding: 0 and its bound on the decade grid).
std::pair<std::string, std::string> csv_fit(const Extrapolation& e) {
  if (!e.ok) return {"", ""};
  if (e.zero_to_rounding) return {"0", bound_text(e.error)};
  if (!(e.error > 0) || !std::isfinite(e.error)) return {fmt("%.10g", e.value), fmt("%g", e.error)};
  const int k = static_cast<int>(std::floor(std::log10(e.error)));
  const double unit = std::pow(10.0, k - 1);
  const double v = std::round(e.value / unit) * unit;
  const int digits = v == 0 ? 0 : std::max(0, static_cast<int>(std::floor(std::log10(std::abs(v)))) - (k - 1));
  return {v == 0 ? "0" : fmt(("%." + std::to_string(digits) + "e").c_str(), v), fmt("%.1e", e.error)};
}

std::string order_text(const Extrapolation& e) { return std::isfinite(e.order) ? fixed(e.order, 2) : "-"; }

std::string latex_level_name(const std::string& name) {
  // "2nd T1" -> "2nd $T_1$"
  const std::size_t space = name.rfind(' ');
  const std::string label = space == std::string::npos ? name : name.substr(space + 1);
  const std::string prefix = space == std::string::npos ? "" : name.substr(0, space + 1);
  return prefix + "$" + latex_label(label) + "$";
}

}  // namespace

std::string text_continuum(const ContinuumStudy& s) {
  std::ostringstream out;
  const bool cube = s.surface == "cube";
  if (cube)
    out << "continuum limit, M = " << s.M << ", " << hamiltonian_kind_name(s.kind) << " Hamiltonian, labels by " << group_of(s.M)
        << "; h = 1/(N_d - 1)\n";
  else
    out << "continuum limit on the " << s.surface << " (unit edge), M = " << s.M << ", cotangent Laplacian, labels by " << s.group
        << ", b = 2 pi M / area = " << fixed(s.field_strength, 6) << "; h = 1/(N_d - 1)\n";
  out << "# each energy extrapolated to h -> 0 by least squares in powers of h; error bar = fit + stability\n"
         "# (drop the coarsest N_d, one term more, other models the data allows): an estimate, not a bound\n";
  out << "level        deg";
  for (int nd : s.ladder) out << fmt("  %11s", ("N_d=" + std::to_string(nd)).c_str());
  out << "  continuum                  order  model";
  if (s.M > 0) out << (cube ? "                 vs E_n = (pi/3)(2n+1)M" : "                 vs E_n = (2n+1)b");
  out << "\n";
  for (const ContinuumLevel& l : s.levels) {
    out << fmt("%-12s", level_name(l.label, l.occurrence).c_str()) << fmt(" %3.0f", static_cast<double>(l.degeneracy));
    for (const auto& e : l.energies) out << fmt("  %11s", e ? fixed(*e, 6).c_str() : "-");
    out << "  " << fmt("%-25s", fit_text(l.fit).c_str()) << "  " << fmt("%5s", order_text(l.fit).c_str()) << "  "
        << fmt("%-21s", l.fit.model.c_str());
    if (s.M > 0 && l.landau_n >= 0) out << "  n = " << l.landau_n << ", offset " << fmt("%+.4g", l.landau_offset);
    out << "\n";
  }
  const ContinuumLll& lll = s.lll;
  out << "lowest Landau level (" << s.M + 1 << (s.M == 0 ? " state, " : " states, ") << lll.manifolds << " manifold" << (lll.manifolds == 1 ? "" : "s")
      << " at N_d = " << s.ladder.back() << "):\n";
  for (const LllSplitting& sp : lll.splittings) {
    const auto i = finest_index(sp.values);
    out << "  " << sp.upper << " - " << sp.lower << ": " << (i ? significant(*sp.values[*i], 4, sp.bounds[*i]) : "-")
        << " at the finest N_d, "
        << (sp.fit.zero_to_rounding ? fit_text(sp.fit) + " at every N_d (zero to rounding)"
                                    : fit_text(sp.fit) + " in the continuum (order " + order_text(sp.fit) + ")")
        << "\n";
  }
  out << (cube ? "  mean - pi M/3: " : "  mean - b: ")
      << (lll.mean_fit.zero_to_rounding ? fit_text(lll.mean_fit) + " at every N_d (zero to rounding)"
                                        : fit_text(lll.mean_fit) + " in the continuum (order " + order_text(lll.mean_fit) + ")")
      << "\n";
  out << "conclusion: " << continuum_conclusion_name(lll.conclusion) << " (" << lll.detail << ")\n";
  out << fmt("solves: %.2f s\n", s.seconds);
  return out.str();
}

Json json_continuum(const ContinuumStudy& s) {
  Json j;
  if (s.surface != "cube") {
    j["surface"] = s.surface;
    j["field_strength"] = s.field_strength;
  }
  j["M"] = s.M;
  j["hamiltonian"] = hamiltonian_kind_name(s.kind);
  j["group"] = s.surface == "cube" ? group_of(s.M) : s.group;
  j["Nd"] = s.ladder;
  j["h"] = s.h;
  Json levels = Json::array();
  for (const ContinuumLevel& l : s.levels) {
    Json x;
    x["label"] = l.label ? Json(*l.label) : Json(nullptr);
    x["occurrence"] = l.occurrence;
    x["degeneracy"] = l.degeneracy;
    x["energies"] = json_series(l.energies);
    x["bounds"] = l.energy_bounds;
    put_fit(x, l.fit);
    if (s.M > 0 && l.landau_n >= 0) {
      x["landau_n"] = l.landau_n;
      x["landau_offset"] = l.landau_offset;
    }
    levels.push_back(x);
  }
  j["levels"] = levels;
  Json lll;
  lll["manifolds"] = s.lll.manifolds;
  Json splittings = Json::array();
  for (const LllSplitting& sp : s.lll.splittings) {
    Json x;
    x["between"] = {sp.lower, sp.upper};
    x["values"] = json_series(sp.values);
    x["bounds"] = sp.bounds;
    put_fit(x, sp.fit);
    splittings.push_back(x);
  }
  lll["splittings"] = splittings;
  Json mean;
  mean["values"] = json_series(s.lll.mean_minus_B);
  mean["bounds"] = s.lll.mean_bounds;
  put_fit(mean, s.lll.mean_fit);
  lll["mean_minus_B"] = mean;
  lll["conclusion"] = continuum_conclusion_name(s.lll.conclusion);
  lll["detail"] = s.lll.detail;
  j["lll"] = lll;
  j["seconds"] = s.seconds;
  return j;
}

std::string latex_continuum_table(const std::vector<ContinuumStudy>& studies) {
  std::ostringstream out;
  const std::vector<int> ladder = studies.empty() ? std::vector<int>{} : studies.front().ladder;
  out << "% Continuum limit of the lowest Landau level, M = " << (studies.empty() ? 0 : studies.front().M) << ".."
      << (studies.empty() ? 0 : studies.back().M) << ", N_d =";
  for (int nd : ladder) out << " " << nd;
  out << "\n% Generated by: cubemono continuum --Mmax 12 --tables tables (do not edit by hand)\n"
      << "% Made by: " << provenance_line() << "\n"
         "% Error bars: least-squares extrapolation in h = 1/(N_d-1), fit + stability (an estimate, not a bound);\n"
         "% |x| < b: zero to rounding at every N_d (each value within its residual bound of 0), nothing extrapolated.\n";
  out << "\\begin{table}[hbt!]\n\\centering\n\\small\n";
  out << "\\caption{Continuum limit of the lowest Landau level. For each $M$: its irreps, the largest splitting at $N_d="
      << (ladder.empty() ? 0 : ladder.back())
      << "$, each splitting and the mean energy minus $B=\\pi M/3$ extrapolated to $h=1/(N_d-1)\\to 0$ with error bars "
         "($|x|<b$: zero within its residual bound at every $N_d$, not extrapolated), and the conclusion.}\n";
  out << "\\label{tab:continuum_lll}\n\\begin{tabular}{rllll}\n\\hline\\hline\n"
         "$M$ & LLL & splittings (continuum) & $\\bar E-\\pi M/3$ & conclusion \\\\\n\\hline\n";
  for (const ContinuumStudy& s : studies) {
    std::string irreps, splittings;
    for (std::size_t i = 0; i < s.lll.manifolds && i < s.levels.size(); ++i)
      irreps += (i ? ", " : "") + latex_level_name(level_name(s.levels[i].label, s.levels[i].occurrence));
    double largest = 0, largest_bound = 0;
    for (const LllSplitting& sp : s.lll.splittings) {
      if (auto i = finest_index(sp.values); i && std::abs(*sp.values[*i]) >= largest) {
        largest = std::abs(*sp.values[*i]);
        largest_bound = sp.bounds[*i];
      }
      if (!splittings.empty()) splittings += "; ";
      splittings += latex_fit(sp.fit);
    }
    if (splittings.empty()) splittings = "--";
    else splittings = significant(largest, 3, largest_bound) + ": " + splittings;
    const std::string mean = latex_fit(s.lll.mean_fit);
    out << s.M << " & " << irreps << " & " << splittings << " & " << mean << " & " << continuum_conclusion_name(s.lll.conclusion) << " \\\\\n";
  }
  out << "\\hline\\hline\n\\end{tabular}\n\\end{table}\n";
  return out.str();
}

std::string csv_continuum_table(const std::vector<ContinuumStudy>& studies) {
  std::ostringstream out;
  out << "M,quantity,between,finest_Nd,at_finest_Nd,bound,continuum,error,order,conclusion\n";
  auto row = [&](const ContinuumStudy& s, const std::string& quantity, const std::string& between,
                 const std::vector<std::optional<double>>& values, const std::vector<double>& bounds, const Extrapolation& e) {
    const auto i = finest_index(values);
    const double bound = i && *i < bounds.size() ? bounds[*i] : 0.0;
    const auto [continuum, error] = csv_fit(e);
    out << s.M << "," << quantity << "," << between << "," << s.ladder.back() << ","
        << (i ? format_to_bound(*values[*i], bound) : "") << "," << (i ? bound_text(bound) : "") << "," << continuum << ","
        << error << "," << (std::isfinite(e.order) ? fixed(e.order, 2) : "") << "," << continuum_conclusion_name(s.lll.conclusion) << "\n";
  };
  for (const ContinuumStudy& s : studies) {
    for (const LllSplitting& sp : s.lll.splittings) row(s, "splitting", sp.upper + " - " + sp.lower, sp.values, sp.bounds, sp.fit);
    row(s, "mean_minus_B", "", s.lll.mean_minus_B, s.lll.mean_bounds, s.lll.mean_fit);
  }
  return out.str();
}

Json json_continuum(const std::vector<ContinuumStudy>& studies) {
  if (studies.size() == 1) return json_continuum(studies.front());
  Json all = Json::array();
  for (const ContinuumStudy& s : studies) all.push_back(json_continuum(s));
  return all;
}

}  // namespace cubemono
