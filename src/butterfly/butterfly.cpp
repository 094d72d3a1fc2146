#include "butterfly/butterfly.h"

#include <algorithm>
#include <cstdio>
#include <mutex>
#include <stdexcept>

#include <Eigen/Dense>

#include "parallel/parallel_for.h"
#include "spectrum/spectrum.h"

namespace cubemono {

ButterflyColumn full_spectrum(int nd, long M, HamiltonianKind kind) {
  if (nd < 2 || nd > kMaxButterflyNd)
    throw std::invalid_argument("butterfly: N_d = " + std::to_string(nd) + " is outside 2.." + std::to_string(kMaxButterflyNd));
  const long period = 6L * (nd - 1) * (nd - 1);
  if (M < 0 || M > period)
    throw std::invalid_argument("butterfly: M = " + std::to_string(M) + " is outside 0.." + std::to_string(period) +
                                " (one period of the flux per plaquette at N_d = " + std::to_string(nd) + ")");
  if (kind == HamiltonianKind::Continuum)
    throw std::invalid_argument("butterfly: the butterfly is of the hopping matrices (Hofstadter or onsite)");
  auto lattice = std::make_shared<const CubeLattice>(cube_lattice(nd));
  GaugeField f = gauge_field(lattice, Rational(M));
  const std::vector<GaugeRotation> ops = gauge_rotations(f);
  const SparseComplex h = build_hamiltonian(f, kind);
  const std::vector<Sector> sectors = symmetry_sectors(f, ops);
  std::vector<Eigen::VectorXd> values(sectors.size());
  for (std::size_t s = 0; s < sectors.size(); ++s) {
    if (sectors[s].mirror_of >= 0 || sectors[s].basis.cols() == 0) continue;
    const Eigen::MatrixXcd hs = Eigen::MatrixXcd(SparseComplex(sectors[s].basis.adjoint() * (h * sectors[s].basis)));
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(hs, Eigen::EigenvaluesOnly);
    if (es.info() != Eigen::Success) throw std::runtime_error("butterfly: a dense sector solve failed");
    values[s] = es.eigenvalues();
  }
  ButterflyColumn c;
  c.M = M;
  c.flux = static_cast<double>(M) / static_cast<double>(period);
  for (std::size_t s = 0; s < sectors.size(); ++s) {
    const Eigen::VectorXd& v = values[sectors[s].mirror_of >= 0 ? static_cast<std::size_t>(sectors[s].mirror_of) : s];
    c.energies.insert(c.energies.end(), v.data(), v.data() + v.size());
  }
  if (c.energies.size() != lattice->sites.size()) throw std::logic_error("butterfly: the sectors do not give N eigenvalues");
  std::sort(c.energies.begin(), c.energies.end());
  return c;
}

std::vector<ButterflyColumn> hofstadter_butterfly(int nd, long Mmin, long Mmax, HamiltonianKind kind,
                                                  const std::function<void(std::size_t, std::size_t)>& progress) {
  if (Mmin > Mmax) throw std::invalid_argument("butterfly: Mmin = " + std::to_string(Mmin) + " exceeds Mmax = " + std::to_string(Mmax));
  full_spectrum(nd, Mmax, kind);  // the argument checks before the long part (and a column we redo: cheap)
  const std::size_t total = static_cast<std::size_t>(Mmax - Mmin + 1);
  std::vector<ButterflyColumn> out(total);
  std::mutex progress_mutex;
  std::size_t done = 0;
  parallel_for(total, 0, [&](std::size_t i) {
    out[i] = full_spectrum(nd, Mmin + static_cast<long>(i), kind);
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++done;
    if (progress) progress(done, total);
  });
  return out;
}

std::string csv_butterfly(const std::vector<ButterflyColumn>& columns) {
  std::string out = "M,flux,energy\n";
  char line[96];
  for (const ButterflyColumn& c : columns)
    for (double e : c.energies) {
      std::snprintf(line, sizeof line, "%ld,%.12g,%.12g\n", c.M, c.flux, e);
      out += line;
    }
  return out;
}

nlohmann::ordered_json json_butterfly(int nd, HamiltonianKind kind, const std::vector<ButterflyColumn>& columns) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const ButterflyColumn& c : columns) list.push_back({{"M", c.M}, {"flux", c.flux}, {"energies", c.energies}});
  return {{"Nd", nd}, {"hamiltonian", hamiltonian_kind_name(kind)}, {"columns", list}};
}

}  // namespace cubemono
