#include "cubemono/output/spectrum_report.h"

#include "cubemono/output/format.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace cubemono {

namespace {

std::string sci(double x) {
  if (!std::isfinite(x)) return "inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1e", x);
  return buf;
}

nlohmann::ordered_json reached_pairs(const SpectrumResult& s) {
  nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
  if (s.solver.status == SolverStatus::Converged) return pairs;
  for (Eigen::Index i = 0; i < s.solver.values.size(); ++i)
    pairs.push_back({{"eigenvalue", s.solver.values[i]}, {"residual", s.solver.residuals[i]}});
  return pairs;
}

nlohmann::ordered_json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(); }

}  // namespace

std::string text_spectrum(const SpectrumResult& s) {
  std::string out = "spectrum N_d = " + std::to_string(s.nd) + ", M = " + std::to_string(s.M) + ", " +
                    hamiltonian_kind_name(s.kind) + " Hamiltonian, labels by " + s.group + "\n";
  out += "solver: " + solver_status_name(s.solver.status) + "; " + s.solver.detail + "\n";
  out += "residual target " + sci(s.solver.residual_tolerance) + "; manifolds: values within the sum of their residuals (+" +
         sci(100 * std::numeric_limits<double>::epsilon() * s.solver.norm_bound) + ")\n";
  if (s.solver.status != SolverStatus::Converged) {
    out += "reached (eigenvalue, residual):";
    for (Eigen::Index i = 0; i < s.solver.values.size(); ++i)
      out += " (" + fixed(s.solver.values[i], 6) + ", " + sci(s.solver.residuals[i]) + ")";
    return out + "\n";
  }
  out += "  #  energy        deg  label        bound    residual  gap above\n";
  for (std::size_t i = 0; i < s.manifolds.size(); ++i) {
    const Manifold& m = s.manifolds[i];
    char line[256];
    // The bound and the residual are sums of rounding errors: rounded up onto the 1-2-5 grid.
    std::snprintf(line, sizeof line, "%3zu  %-12s  %3zu  %-11s  %-7s  %-8s  %s%s\n", i + 1, fixed(m.energy, 6).c_str(),
                  m.degeneracy, label_text(m.label).c_str(), bound_text(m.label_bound).c_str(), bound_text(m.max_residual).c_str(),
                  fixed(m.gap_above, 6).c_str(), m.near_degenerate ? "  near-degenerate" : "");
    out += line;
    if (!m.label) {
      out += "     " + m.detail + "; traces:";
      for (std::size_t c = 0; c < m.traces.size(); ++c)
        out += " " + s.class_names[c] + "=" + fixed(m.traces[c].real(), 6) + signed_fixed(m.traces[c].imag(), 6) + "i";
      out += "\n";
    }
  }
  return out;
}

nlohmann::ordered_json json_spectrum(const SpectrumResult& s) {
  using J = nlohmann::ordered_json;
  J manifolds = J::array();
  std::size_t offset = 0;
  for (const Manifold& m : s.manifolds) {
    J traces = J::object();
    for (std::size_t c = 0; c < m.traces.size(); ++c) traces[s.class_names[c]] = {m.traces[c].real(), m.traces[c].imag()};
    J mult = J::object();
    for (std::size_t i = 0; i < m.multiplicity.size(); ++i)
      if (m.multiplicity[i] != 0) mult[s.irrep_names[i]] = m.multiplicity[i];
    J values = J::array(), residuals = J::array();
    for (std::size_t i = 0; i < m.degeneracy; ++i) {
      values.push_back(s.solver.values[offset + i]);
      residuals.push_back(s.solver.residuals[offset + i]);
    }
    offset += m.degeneracy;
    J entry = {{"energy", m.energy},
               {"degeneracy", m.degeneracy},
               {"label", label_text(m.label)},
               {"decomposition", mult},
               {"traces", traces},
               {"label_bound", m.label_bound},
               {"eigenvalues", values},
               {"residuals", residuals},
               {"gap_below", finite_or_null(m.gap_below)},
               {"gap_above", finite_or_null(m.gap_above)},
               {"near_degenerate", m.near_degenerate}};
    if (!m.detail.empty()) entry["detail"] = m.detail;
    manifolds.push_back(entry);
  }
  return {{"M", s.M},
          {"Nd", s.nd},
          {"hamiltonian", hamiltonian_kind_name(s.kind)},
          {"group", s.group},
          {"solver",
           {{"status", solver_status_name(s.solver.status)},
            {"detail", s.solver.detail},
            {"residual_tolerance", s.solver.residual_tolerance},
            {"manifold_tolerance", s.solver.cluster_tolerance},
            {"norm_bound", s.solver.norm_bound},
            {"sylvester_count", s.solver.inertia_count},
            {"next_eigenvalue", finite_or_null(s.solver.next_value)}}},
          {"manifolds", manifolds},
          {"reached", reached_pairs(s)}};
}

std::string csv_spectrum(const SpectrumResult& s) {
  std::string out = "manifold,energy,degeneracy,label,label_bound,max_residual,gap_above,near_degenerate\n";
  for (std::size_t i = 0; i < s.manifolds.size(); ++i) {
    const Manifold& m = s.manifolds[i];
    char line[256];
    std::snprintf(line, sizeof line, "%zu,%.12g,%zu,%s,%.3g,%.3g,%.12g,%d\n", i + 1, m.energy, m.degeneracy, label_text(m.label).c_str(),
                  m.label_bound, m.max_residual, m.gap_above, m.near_degenerate ? 1 : 0);
    out += line;
  }
  return out;
}

}  // namespace cubemono
