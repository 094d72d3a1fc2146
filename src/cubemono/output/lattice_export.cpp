#include "cubemono/output/lattice_export.h"

#include "cubemono/output/lattice_report.h"

#include <nlohmann/json.hpp>

#include "cubemono/lattice/hamiltonian.h"

namespace cubemono {

std::string symmetry_operators_json(const GaugeField& f, const std::vector<GaugeRotation>& ops) {
  nlohmann::ordered_json j;
  j["Nd"] = f.lattice->nd;
  j["M"] = to_string(f.M);
  j["convention"] = "(U psi)(r) = exp(i pi phase_over_pi[r]) psi(R^-1 r); image[i] = index of R(site i); 0-based";
  j["operators"] = nlohmann::ordered_json::array();
  for (const GaugeRotation& u : ops) {
    nlohmann::ordered_json phases = nlohmann::ordered_json::array();
    for (long long p : u.phase) phases.push_back(to_string(f.phase_over_pi(p)));
    j["operators"].push_back(
        {{"element", to_string(u.element)}, {"class", u.class_name}, {"image", u.image}, {"phase_over_pi", phases}});
  }
  return j.dump() + "\n";
}

std::vector<std::pair<std::string, std::string>> lattice_export_files(const GaugeField& f,
                                                                      const std::vector<GaugeRotation>& ops) {
  const CubeLattice& l = *f.lattice;
  const std::string header = "cubemono continuum Hamiltonian H = (N_d-1)^2 (D - A_U), N_d = " + std::to_string(l.nd) +
                             ", M = " + to_string(f.M) + " (B = M pi/3)\n"
                             "H_ij = -(N_d-1)^2 exp(-i theta_ij) for neighbours; exact phases in hamiltonian_phases.csv\n"
                             "site order and coordinates: sites.csv";
  nlohmann::ordered_json manifest = {
      {"Nd", l.nd},
      {"M", to_string(f.M)},
      {"sites", l.sites.size()},
      {"links", l.links.size()},
      {"hamiltonian", "hamiltonian.mtx: H = (N_d-1)^2 (D - A_U), complex Hermitian, lower triangle, 1-based"},
      {"phases", "hamiltonian_phases.csv: row,col,theta_over_pi with H_row,col = -(N_d-1)^2 exp(-i pi theta_over_pi)"},
      {"gauge", "two-patch Wu-Yang gauge, cut at z = 0 (sites with z >= 0 in gauge I), Lambda = 3Bs/2, seam at x = y = -1/2"},
      {"operators", "symmetry_operators.json: one gauge-modified rotation per element of 2O"},
      {"site_order", "lexicographic in (z, y, x)"}};
  return {{"hamiltonian.mtx", matrix_market(build_hamiltonian(f), header)},
          {"hamiltonian_phases.csv", hamiltonian_phase_table(f)},
          {"sites.csv", site_table_csv(l)},
          {"sites.json", site_table_json(l)},
          {"symmetry_operators.json", symmetry_operators_json(f, ops)},
          {"manifest.json", manifest.dump(1) + "\n"}};
}

}  // namespace cubemono
