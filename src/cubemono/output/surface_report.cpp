#include "cubemono/output/surface_report.h"

#include "cubemono/surface/surface_hamiltonian.h"

#include <cmath>
#include <sstream>
#include <algorithm>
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

std::string text_vertex_states(const VertexStateStudy& v) {
  const LandauFan& f = v.fan;
  const FanColumn& c = f.columns.front();
  const double unit = 2 * M_PI / f.area;
  std::ostringstream out;
  out << "vertex states on the " << f.surface << ", N_d = " << f.nd << ", M = " << c.M << " (" << f.sites << " sites, " << f.vertices
      << " vertices where " << f.valence << " faces meet)\n";
  out << "cone prediction (exact): nu = 2 pi / cone angle = " << f.nu.get_str() << "; the m = -1 state about each vertex at (1 + 2 nu) b = "
      << f.first_cone_level.get_str() << " b, so " << f.predicted_in_gap << " states between the n = 1 and n = 2 levels\n";
  out << "measured (dense, double precision): " << c.in_gap << " states in the window (7/2, 9/2) b";
  if (c.in_gap > 0) out << ", mean " << fixed(c.in_gap_mean, 4) << " b";
  out << "; lowest level " << c.lll_states << " states (M + 1 = " << c.M + 1 << ")\n";
  if (!c.in_gap_profile.empty()) {
    out << "where they sit (density at graph distance d from the nearest vertex over an even spread's):";
    for (std::size_t d = 0; d < c.in_gap_profile.size(); ++d) out << " " << d << ":" << fixed(c.in_gap_profile[d], 2);
    out << "\n";
  }
  out << "  #  energy        E/b       deg  label\n";
  for (std::size_t k = 0; k < v.spectrum.manifolds.size(); ++k) {
    const Manifold& m = v.spectrum.manifolds[k];
    const bool inside = std::find(v.in_gap_manifolds.begin(), v.in_gap_manifolds.end(), k) != v.in_gap_manifolds.end();
    char line[256];
    std::snprintf(line, sizeof line, "%3zu  %-12s  %-8s  %3zu  %-14s%s\n", k + 1, fixed(m.energy, 6).c_str(),
                  c.M > 0 ? fixed(m.energy / unit / static_cast<double>(c.M), 4).c_str() : "-", m.degeneracy, label_text(m.label).c_str(),
                  inside ? "  in the gap" : "");
    out << line;
  }
  out << "verdict: " << verdict_word(v.verdict) << (v.detail.empty() ? "" : " - " + v.detail) << "\n";
  return out.str();
}

nlohmann::ordered_json json_vertex_states(const VertexStateStudy& v) {
  using J = nlohmann::ordered_json;
  const LandauFan& f = v.fan;
  const FanColumn& c = f.columns.front();
  J manifolds = J::array();
  for (std::size_t k = 0; k < v.spectrum.manifolds.size(); ++k) {
    const Manifold& m = v.spectrum.manifolds[k];
    manifolds.push_back({{"energy", m.energy},
                         {"degeneracy", m.degeneracy},
                         {"label", m.label ? J(*m.label) : J(nullptr)},
                         {"label_bound", m.label_bound},
                         {"in_gap", std::find(v.in_gap_manifolds.begin(), v.in_gap_manifolds.end(), k) != v.in_gap_manifolds.end()}});
  }
  J j = {{"surface", f.surface}, {"Nd", f.nd}, {"M", c.M}, {"sites", f.sites}, {"vertices", f.vertices}, {"valence", f.valence},
         {"cone_nu", f.nu.get_str()}, {"first_cone_level_over_b", f.first_cone_level.get_str()}, {"predicted_in_gap", f.predicted_in_gap},
         {"in_gap", c.in_gap}, {"in_gap_mean_over_b", c.in_gap_mean}, {"lll_states", c.lll_states}, {"in_gap_profile", c.in_gap_profile},
         {"radius", f.radius}, {"even_share", f.even_share}, {"manifolds", manifolds}, {"verdict", verdict_name(v.verdict)}};
  if (!v.detail.empty()) j["detail"] = v.detail;
  return j;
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
