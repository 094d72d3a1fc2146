#include "cubemono/lattice/hamiltonian.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace cubemono {

std::complex<double> unit_phase(long long k, long long D) {
  const long long r = reduce_phase(k, D);
  // Exact angles first: the cardinal points come out exactly, everything else is rounded once.
  if (r == 0) return {1.0, 0.0};
  if (2 * r == D) return {0.0, 1.0};
  if (r == D) return {-1.0, 0.0};
  if (2 * r == 3 * D) return {0.0, -1.0};
  const double angle = M_PI * (static_cast<double>(r) / static_cast<double>(D));
  return {std::cos(angle), std::sin(angle)};
}

HamiltonianRule hamiltonian_rule(const CubeLattice& l, HamiltonianKind kind) {
  HamiltonianRule r;
  r.scale = kind == HamiltonianKind::Continuum ? static_cast<long>(l.n) * l.n : 1;
  r.diagonal = kind != HamiltonianKind::Hofstadter;
  return r;
}

SparseComplex build_hamiltonian(const GaugeField& f, HamiltonianKind kind) {
  const CubeLattice& l = *f.lattice;
  const HamiltonianRule rule = hamiltonian_rule(l, kind);
  const double scale = static_cast<double>(rule.scale);
  std::vector<Eigen::Triplet<std::complex<double>>> t;
  t.reserve(l.sites.size() + 2 * l.links.size());
  if (rule.diagonal) {
    std::vector<int> deg = coordination(l);
    for (std::size_t i = 0; i < deg.size(); ++i) t.emplace_back(i, i, scale * deg[i]);
  }
  for (std::size_t e = 0; e < l.links.size(); ++e) {
    const int i = l.links[e][0], j = l.links[e][1];
    std::complex<double> hop = -scale * unit_phase(-f.theta[e], f.D);  // -exp(-i theta_ij)
    t.emplace_back(i, j, hop);
    t.emplace_back(j, i, std::conj(hop));
  }
  SparseComplex h(l.sites.size(), l.sites.size());
  h.setFromTriplets(t.begin(), t.end());
  h.makeCompressed();
  return h;
}

std::string hamiltonian_kind_name(HamiltonianKind k) {
  switch (k) {
    case HamiltonianKind::Continuum: return "continuum";
    case HamiltonianKind::Hofstadter: return "hofstadter";
    case HamiltonianKind::Onsite: return "onsite";
  }
  return "?";
}

HamiltonianKind parse_hamiltonian_kind(const std::string& name) {
  for (const HamiltonianKind k : {HamiltonianKind::Continuum, HamiltonianKind::Hofstadter, HamiltonianKind::Onsite})
    if (hamiltonian_kind_name(k) == name) return k;
  throw std::invalid_argument("'" + name + "' is not continuum, hofstadter or onsite");
}

std::vector<std::complex<double>> unit_phases(const std::vector<long long>& k, long long D) {
  std::vector<std::complex<double>> out(k.size());
  for (std::size_t i = 0; i < k.size(); ++i) out[i] = unit_phase(k[i], D);
  return out;
}

SparseComplex phased_permutation_matrix(const std::vector<int>& image, const std::vector<long long>& phase, long long D) {
  const auto n = static_cast<Eigen::Index>(image.size());
  std::vector<Eigen::Triplet<std::complex<double>>> t;
  for (Eigen::Index i = 0; i < n; ++i) {
    const int r = image[static_cast<std::size_t>(i)];
    t.emplace_back(r, i, unit_phase(phase[static_cast<std::size_t>(r)], D));
  }
  SparseComplex m(n, n);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

SparseComplex operator_matrix(const GaugeField& f, const GaugeRotation& u) { return phased_permutation_matrix(u.image, u.phase, f.D); }

}  // namespace cubemono
