#include "cubemono/output/cross_check_report.h"

#include <cstdio>

#include "cubemono/output/spectrum_report.h"

namespace cubemono {

namespace {

std::string agreement_text(Verdict v) {
  return v == Verdict::Holds ? "" : std::string("  ") + verdict_word(v);
}

}  // namespace

std::string text_cross_check(const SpectrumResult& s, const std::vector<CrossCheck>& checks, int bits) {
  // The precision used, which is at least the one asked for (Boost sets it in decimal digits).
  if (!checks.empty()) bits = checks.front().bits;
  std::string out = "high-precision cross-check (MPFR, " + std::to_string(bits) +
                    " bits; subspace inverse iteration, bound by Davis-Kahan):\n"
                    "  #  label        hp label     hp bound  residual  spread    energy (30 digits)\n";
  for (std::size_t i = 0; i < checks.size(); ++i) {
    const CrossCheck& c = checks[i];
    char line[512];
    std::snprintf(line, sizeof line, "%3zu  %-12s %-12s %-9.1e %-9.1e %-9.1e %s%s%s\n", i + 1, label_text(s.manifolds[i].label).c_str(),
                  label_text(c.label).c_str(), c.bound, c.residual, c.spread, c.energy.c_str(), agreement_text(c.agreement).c_str(),
                  c.detail.empty() ? "" : ("  (" + c.detail + ")").c_str());
    out += line;
  }
  return out;
}

nlohmann::ordered_json json_cross_check(const std::vector<CrossCheck>& checks, int bits) {
  if (!checks.empty()) bits = checks.front().bits;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const CrossCheck& c : checks)
    list.push_back({{"label", label_text(c.label)},
                    {"decomposition", c.multiplicity},
                    {"bound", c.bound},
                    {"residual", c.residual},
                    {"energy", c.energy},
                    {"spread", c.spread},
                    {"integer_distance", c.integer_distance},
                    {"iterations", c.iterations},
                    {"verdict", verdict_name(c.agreement)},
                    {"detail", c.detail}});
  return {{"bits", bits}, {"manifolds", list}};
}

std::string csv_with_cross_check(const SpectrumResult& s, const std::vector<CrossCheck>& checks) {
  const std::string plain = csv_spectrum(s);
  std::string out;
  std::size_t row = 0, begin = 0;
  for (std::size_t end; (end = plain.find('\n', begin)) != std::string::npos; begin = end + 1, ++row) {
    out += plain.substr(begin, end - begin);
    if (row == 0) {
      out += ",cross_check_label,cross_check_bound,cross_check_energy,cross_check_spread,cross_check_agrees\n";
    } else {
      const CrossCheck& c = checks.at(row - 1);
      char tail[160];
      std::snprintf(tail, sizeof tail, ",%s,%.3g,%s,%.3g,%d\n", label_text(c.label).c_str(), c.bound, c.energy.c_str(), c.spread,
                    c.agreement == Verdict::Holds ? 1 : 0);
      out += tail;
    }
  }
  return out;
}

}  // namespace cubemono
