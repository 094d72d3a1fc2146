#include "cubemono/output/surface_report.h"

#include "cubemono/surface/surface_hamiltonian.h"

#include <cmath>
#include <cstdio>

#include "cubemono/output/checks_report.h"
#include "cubemono/output/cross_check_report.h"
#include "cubemono/output/format.h"
#include "cubemono/output/spectrum_report.h"

namespace cubemono {


std::string text_surface_spectrum(const SurfaceSpectrum& s, const std::vector<CrossCheck>& cross_checks, int bits) {
  std::string out = "surface " + s.surface + ": " + std::to_string(s.sites) + " sites at N_d = " + std::to_string(s.nd) +
                    " (unit edge, h = 1/" + std::to_string(s.nd - 1) + "), field strength b = 2 pi M / area = " + fixed(s.field_strength, 6) +
                    " (the continuum's lowest Landau level)\n";
  out += "checks (mesh, exact flux, gauge-modified rotations of " + std::string(s.M % 2 ? s.group : "2" + s.group) + "): " +
         verdict_word(s.checks.verdict()) + ", " + std::to_string(s.checks.size()) + " checks\n";
  if (!s.checks.holds()) out += text_checks(s.checks, "  ");
  const SpectrumResult r = as_spectrum_result(s);
  return out + text_spectrum(r) + (cross_checks.empty() ? "" : text_cross_check(r, cross_checks, bits));
}

nlohmann::ordered_json json_surface_spectrum(const SurfaceSpectrum& s, const std::vector<CrossCheck>& cross_checks, int bits) {
  nlohmann::ordered_json j = {{"surface", s.surface}, {"sites", s.sites}, {"field_strength", s.field_strength}};
  const nlohmann::ordered_json spectrum = json_spectrum(as_spectrum_result(s));  // kept alive through the loop
  for (const auto& [key, value] : spectrum.items()) j[key] = value;
  j["checks"] = {{"verdict", verdict_name(s.checks.verdict())}, {"list", json_checks(s.checks)}};
  if (!cross_checks.empty()) j["cross_check"] = json_cross_check(cross_checks, bits);
  return j;
}

std::string csv_surface_spectrum(const SurfaceSpectrum& s, const std::vector<CrossCheck>& cross_checks) {
  const SpectrumResult r = as_spectrum_result(s);
  return cross_checks.empty() ? csv_spectrum(r) : csv_with_cross_check(r, cross_checks);
}

std::string text_surface_levels(const std::string& surface, const std::vector<SurfaceLevelCheck>& levels) {
  std::string out = "lowest Landau levels on the " + surface +
                    " (the rule: N_d >= 8 with l_B/h >= 3; mean within 5% of b, width < 5% of b, gap >= b;\n"
                    "proved in ball arithmetic (Arb): Kahan's enclosure of the level, Sylvester's count on a ball LDL^H at the\n"
                    "shift, its content as n_Gamma balls by Davis-Kahan on the exact operators; bounds below are the proof's)\n";
  out += "   M  N_d  l_B/h   b           mean/b    width/b   gap/b     n radius  content                      verdict\n";
  for (const SurfaceLevelCheck& c : levels) {
    const double ref = c.M == 0 ? 2 * M_PI / surface_area(*cached_platonic_solid(surface)) : c.field_strength;
    const bool proved = !c.proved_content.empty();
    char radius[32];
    std::snprintf(radius, sizeof radius, "%.1e", c.proved_radius);
    char line[640];
    std::snprintf(line, sizeof line, "%4ld  %3d  %-6s  %-10s  %-8s  %-8s  %-8s  %-8s  %-27s  %s%s\n", c.M, c.nd,
                  std::isfinite(c.length_ratio) ? fixed(c.length_ratio, 2).c_str() : "inf", fixed(c.field_strength, 5).c_str(),
                  c.separated ? fixed(c.proved_mean_upper / ref, 4).c_str() : "-", c.separated ? fixed(c.proved_width_upper / ref, 4).c_str() : "-",
                  c.separated ? fixed(c.proved_gap_lower / ref, 3).c_str() : "-", proved ? radius : "-",
                  (proved ? irrep_label(c.irrep_names, c.proved_content) : std::string("-")).c_str(), verdict_word(c.verdict),
                  c.detail.empty() ? "" : ("  " + c.detail).c_str());
    out += line;
  }
  Verdict all = levels.empty() ? Verdict::Inconclusive : Verdict::Holds;
  for (const SurfaceLevelCheck& c : levels) all = combine(all, c.verdict);
  return out + "lattice check: " + verdict_word(all) + "\n";
}

nlohmann::ordered_json json_surface_levels(const std::string& surface, const std::vector<SurfaceLevelCheck>& levels) {
  using J = nlohmann::ordered_json;
  J rows = J::array();
  Verdict all = levels.empty() ? Verdict::Inconclusive : Verdict::Holds;
  for (const SurfaceLevelCheck& c : levels) {
    all = combine(all, c.verdict);
    J content = J::object(), expected = J::object(), proved = c.proved_content.empty() ? J(nullptr) : J::object();
    for (std::size_t i = 0; i < c.expected.size(); ++i) {
      if (i < c.proved_content.size() && c.proved_content[i] != 0) proved[c.irrep_names[i]] = c.proved_content[i];
      if (i < c.content.size() && c.content[i] != 0) content[c.irrep_names[i]] = c.content[i];
      if (c.expected[i] != 0) expected[c.irrep_names[i]] = c.expected[i];
    }
    J row = {{"M", c.M},
             {"Nd", c.nd},
             {"group", c.group},
             {"field_strength", c.field_strength},
             {"length_ratio", std::isfinite(c.length_ratio) ? J(c.length_ratio) : J(nullptr)},
             {"labels", c.labels},
             {"mean", c.mean},
             {"width", c.width},
             {"gap_above", c.gap_above},
             {"label_bound", c.label_bound},
             {"level_bound", c.level_bound},
             {"sylvester_count", c.sylvester_count},
             {"content", c.content.empty() ? J(nullptr) : content},
             {"expected", expected},
             {"proof", {{"shift", c.shift},
                        {"below_shift", c.below_shift},
                        {"separated", c.separated},
                        {"mean", {{"lower", c.proved_mean_lower}, {"upper", c.proved_mean_upper}}},
                        {"width_upper", c.proved_width_upper},
                        {"gap_lower", c.proved_gap_lower},
                        {"radius", c.proved_radius},
                        {"content", proved},
                        {"criteria", c.criteria}}},
             {"verdict", verdict_name(c.verdict)}};
    if (!c.detail.empty()) row["detail"] = c.detail;
    rows.push_back(row);
  }
  return {{"surface", surface},
          {"kind", "proved"},
          {"basis", "ball arithmetic (Arb): Kahan enclosure, Sylvester count on a ball LDL^H, Davis-Kahan n_Gamma balls; "
                    "content/label_bound/level_bound are the double-precision certificate beside it"},
          {"levels", rows},
          {"verdict", verdict_name(all)}};
}

}  // namespace cubemono
