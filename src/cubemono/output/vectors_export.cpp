#include "cubemono/output/vectors_export.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cubemono/output/lattice_report.h"
#include "cubemono/io/npy.h"
#include "cubemono/output/spectrum_report.h"
#include "cubemono/spectrum/c4_eigenbasis.h"

namespace cubemono {

std::vector<std::pair<std::string, std::string>> vectors_export_files(const SpectrumResult& s, const GaugeField& f,
                                                                  const std::string& prefix) {
  if (s.solver.vectors.cols() != s.solver.values.size() || s.solver.vectors.cols() == 0)
    throw std::invalid_argument("--vectors: the spectrum carries no eigenvectors");
  if (static_cast<std::size_t>(s.solver.vectors.rows()) != f.lattice->sites.size())
    throw std::invalid_argument("--vectors: the spectrum and the lattice differ");
  const GaugeRotation c4 = gauge_generators(f).first;
  std::vector<std::pair<std::string, std::string>> files;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  Eigen::Index offset = 0;
  for (std::size_t k = 0; k < s.manifolds.size(); ++k) {
    const Manifold& m = s.manifolds[k];
    const auto d = static_cast<Eigen::Index>(m.degeneracy);
    const C4Eigenbasis b = c4_eigenbasis(f, c4, s.solver.vectors.middleCols(offset, d));
    // Built as a string: a fixed buffer would have to hold 20 digits of k for the compiler to see
    // that it cannot truncate (-Wformat-truncation).
    const std::string number = std::to_string(k + 1);
    const std::string file = prefix + "manifold_" + (number.size() < 2 ? "0" : "") + number + ".npy";
    files.emplace_back(file, npy_bytes(b.basis));
    nlohmann::ordered_json lambda = nlohmann::ordered_json::array(), phase = nlohmann::ordered_json::array();
    for (const std::complex<double>& z : b.lambda) {
      lambda.push_back({z.real(), z.imag()});
      phase.push_back(std::arg(z) / M_PI);
    }
    std::vector<double> values(s.solver.values.data() + offset, s.solver.values.data() + offset + d);
    list.push_back({{"file", file},
                    {"energy", m.energy},
                    {"degeneracy", m.degeneracy},
                    {"label", label_text(m.label)},
                    {"eigenvalues", values},
                    {"lambda", lambda},
                    {"lambda_phase_over_pi", phase}});
    offset += d;
  }
  const nlohmann::ordered_json index = {
      {"M", s.M},
      {"Nd", s.nd},
      {"hamiltonian", hamiltonian_kind_name(s.kind)},
      {"sites", "sites.csv"},
      {"convention", "each manifold_XX.npy is complex128, N x degeneracy, C order; row i is site i of sites.csv; "
                     "column j is an eigenvector of the gauge-modified C4 (rotation by pi/2 about +z) with eigenvalue "
                     "lambda[j], (U psi)(R r) = exp(i pi chi(R r)) psi(r); the columns are orthonormal"},
      {"manifolds", list}};
  files.emplace_back("sites.csv", site_table_csv(*f.lattice));
  files.emplace_back(prefix + "index.json", index.dump(1) + "\n");
  return files;
}

}  // namespace cubemono
