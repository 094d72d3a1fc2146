#include "cubemono/core/json.h"
#include "cubemono/output/command_reports.h"

#include <sstream>

#include "cubemono/output/analysis_report.h"
#include "cubemono/output/checks_report.h"
#include "cubemono/output/cross_check_report.h"
#include "cubemono/output/spectrum_report.h"
#include "cubemono/surface/polyhedron.h"

namespace cubemono {


std::string text_lattice_check(const Rational& M, int nd, const CheckList& checks) {
  return "lattice-check N_d = " + std::to_string(nd) + ", M = " + to_string(M) + " (B = " + pi_multiple_text(M / 3) + ")\n" +
         text_checks(checks) + "verdict: " + verdict_word(checks.verdict()) + "\n";
}

Json json_lattice_check(const Rational& M, int nd, const CheckList& checks) {
  return {{"Nd", nd}, {"M", to_string(M)}, {"checks", json_checks(checks)}, {"verdict", verdict_name(checks.verdict())}};
}

std::string text_sweep_line(const SweepRow& row, long Mmax) {
  std::ostringstream out;
  out << "N_d = " << row.nd << ": M = 0.." << Mmax;
  if (row.failing.empty()) {
    out << " all PASS";
  } else {
    out << " FAIL at M =";
    for (long M : row.failing) out << " " << M;
  }
  out << " (" << row.seconds << " s)\n";
  return out.str();
}

std::string text_sweep_verdict(const std::vector<SweepRow>& rows) {
  double seconds = 0;
  for (const SweepRow& r : rows) seconds += r.seconds;
  std::ostringstream out;
  out << "verdict: " << verdict_word(sweep_verdict(rows)) << " (" << seconds << " s)\n";
  return out.str();
}

std::string text_dirac(const CubeLattice& l, const DiracCondition& d) {
  const Rational m_quantum = d.quantum_over_pi * 3;  // B = M pi/3: the allowed M are multiples of this
  std::ostringstream out;
  out << "Dirac quantization on the N_d = " << l.nd << " lattice, with B a free rational multiple of pi:\n";
  for (std::size_t k = 0; k < d.constraints.size(); ++k)
    out << "  " << plaquette_description(l, d.constraining_plaquettes[k]) << ": sum of phases - B/(N_d-1)^2 = "
        << to_string(d.constraints[k]) << " B, must lie in 2 pi Z\n";
  out << "  belt: Lambda(s=4) - Lambda(s=0) = " << to_string(d.belt_winding) << " B, must lie in 2 pi Z\n";
  out << "  the other " << l.plaquettes.size() - d.constraints.size() << " plaquettes carry B/(N_d-1)^2 for every B\n";
  out << "allowed: B in (" << pi_multiple_text(d.quantum_over_pi) << ") Z, i.e. B = M pi/3 with M in "
      << (m_quantum == 1 ? std::string("Z") : "(" + to_string(m_quantum) + ") Z") << "\n";
  return out.str();
}

Json json_dirac(const CubeLattice& l, const DiracCondition& d) {
  Json constraints = Json::array();
  for (std::size_t k = 0; k < d.constraints.size(); ++k)
    constraints.push_back({{"plaquette", d.constraining_plaquettes[k]},
                           {"where", plaquette_description(l, d.constraining_plaquettes[k])},
                           {"d", to_string(d.constraints[k])}});
  return {{"Nd", l.nd},
          {"plaquette_constraints", constraints},
          {"belt_winding", to_string(d.belt_winding)},
          {"unconstrained_plaquettes", l.plaquettes.size() - d.constraints.size()},
          {"allowed_B_over_pi_multiples_of", to_string(d.quantum_over_pi)},
          {"allowed_M_multiples_of", to_string(d.quantum_over_pi * 3)}};
}

std::string text_surface_lattice_check(const std::string& surface, const Rational& M, int nd, const CheckList& checks) {
  const long faces = static_cast<long>(cached_platonic_solid(surface)->faces.size());
  return "lattice-check " + surface + " N_d = " + std::to_string(nd) + ", M = " + to_string(M) + " (B = " +
         pi_multiple_text(M * make_rational(2, faces)) + " per face)\n" + text_checks(checks) + "verdict: " + verdict_word(checks.verdict()) + "\n";
}

Json json_surface_lattice_check(const std::string& surface, const Rational& M, int nd, const CheckList& checks) {
  return {{"surface", surface}, {"Nd", nd}, {"M", to_string(M)}, {"checks", json_checks(checks)}, {"verdict", verdict_name(checks.verdict())}};
}

std::string text_surface_dirac(const std::string& surface, int nd, const SurfaceDiracCondition& d) {
  const long faces = static_cast<long>(cached_platonic_solid(surface)->faces.size());
  std::ostringstream out;
  out << "Dirac quantization on the " << surface << " at N_d = " << nd << ", with M a free rational:\n"
      << "  each of the " << d.plaquettes << " small triangles carries Phi = 2 pi M / " << d.plaquettes << "; the oriented sums of all of\n"
      << "  them cancel on every link: " << (d.incidence_cancels ? "yes" : "NO") << ", so the total " << d.plaquettes
      << " Phi = 2 pi M must lie in 2 pi Z\n"
      << "allowed: M in Z, i.e. B = 2 pi M / " << faces << " per face in (" << pi_multiple_text(d.quantum_over_pi) << ") Z\n";
  return out.str();
}

Json json_surface_dirac(const std::string& surface, int nd, const SurfaceDiracCondition& d) {
  return {{"surface", surface},
          {"Nd", nd},
          {"plaquettes", d.plaquettes},
          {"incidence_cancels", d.incidence_cancels},
          {"allowed_B_over_pi_multiples_of", to_string(d.quantum_over_pi)},
          {"allowed_M_multiples_of", "1"}};
}

std::string text_certificate_checks(const CertificateResults& results) {
  std::string out;
  for (const auto& [file, checks] : results) out += file + ": " + verdict_word(checks.verdict()) + "\n" + text_checks(checks, "  ");
  return out;
}

Json json_certificate_checks(const CertificateResults& results) {
  Json list = Json::array();
  for (const auto& [file, checks] : results)
    list.push_back({{"file", file},
                    {"verdict", verdict_name(checks.verdict())},
                    {"checks", json_checks(checks)}});
  return list;
}

std::string text_spectrum_report(const SpectrumResult& s, const std::vector<CrossCheck>& checks, int bits) {
  return text_spectrum(s) + (checks.empty() ? "" : text_cross_check(s, checks, bits));
}

Json json_spectrum_report(const SpectrumResult& s, const std::vector<CrossCheck>& checks, int bits) {
  Json j = json_spectrum(s);
  if (!checks.empty()) j["cross_check"] = json_cross_check(checks, bits);
  return j;
}

std::string csv_spectrum_report(const SpectrumResult& s, const std::vector<CrossCheck>& checks) {
  return checks.empty() ? csv_spectrum(s) : csv_with_cross_check(s, checks);
}

std::string text_oracle_report(const OracleReport& r) {
  const std::string problem = r.surface == "cube" ? hamiltonian_kind_name(r.kind) : "the " + r.surface + "'s cotangent Laplacian";
  return "oracle: " + std::to_string(r.values) + " eigenvalues against cubemono's certified spectrum (N_d = " +
         std::to_string(r.nd) + ", M = " + std::to_string(r.M) + ", " + problem + ")\n" + text_oracle(r);
}

Json json_oracle_report(const OracleReport& r) {
  Json j = json_oracle(r);
  j["M"] = r.M;
  j["Nd"] = r.nd;
  if (r.surface != "cube") {
    j["surface"] = r.surface;
    j["hamiltonian"] = "cotangent";
  } else {
    j["hamiltonian"] = hamiltonian_kind_name(r.kind);
  }
  return j;
}

std::string text_corners_report(const SpectrumResult& s, const CornerReport& r) {
  return "corner states, N_d = " + std::to_string(s.nd) + ", M = " + std::to_string(s.M) + ", " +
         hamiltonian_kind_name(s.kind) + " Hamiltonian\n" + text_corner_states(s, r);
}

Json json_torus_butterfly(int lx, int ly, const std::vector<ButterflyColumn>& columns) {
  Json j = json_butterfly(0, HamiltonianKind::Hofstadter, columns);
  j.erase("Nd");
  j["torus"] = {lx, ly};
  j["hamiltonian"] = "hofstadter";
  return j;
}

Json json_surface_butterfly(const std::string& surface, int nd, const std::vector<ButterflyColumn>& columns) {
  Json j = json_butterfly(nd, HamiltonianKind::Hofstadter, columns);
  j["surface"] = surface;
  j["hamiltonian"] = "hopping";
  return j;
}

std::string text_wrote(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  std::string out;
  for (const auto& f : files) out += "wrote " + dir + "/" + f.first + "\n";
  return out;
}

}  // namespace cubemono
