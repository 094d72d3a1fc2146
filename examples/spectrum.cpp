// The lowest manifolds of the N_d = 12, M = 4 continuum Hamiltonian (spectrum/spectrum.h), and
// the lowest Landau level against the branching rule: its M + 1 states carry D^(M/2) = E + T2.
#include <iostream>

#include "cubemono/group/branching.h"
#include "cubemono/spectrum/spectrum.h"

int main() {
  using namespace cubemono;
  const long M = 4;
  SpectrumOptions options;
  options.keep_vectors = false;
  const SpectrumResult s = lowest_manifolds(M, 12, 3, options);
  if (s.solver.status != SolverStatus::Converged) return 1;
  std::vector<long> lll(s.irrep_names.size(), 0);
  std::size_t states = 0;
  for (const Manifold& m : s.manifolds) {
    std::cout << m.energy << "  " << m.degeneracy << "  " << m.label.value_or("(undecided)") << "\n";
    if (states >= static_cast<std::size_t>(M + 1)) continue;
    if (!m.label) return 1;
    states += m.degeneracy;
    for (std::size_t i = 0; i < lll.size(); ++i) lll[i] += m.multiplicity[i];
  }
  const bool agrees = states == static_cast<std::size_t>(M + 1) && lll == branching(M).multiplicity;
  std::cout << "lowest Landau level " << (agrees ? "carries" : "does not carry") << " the branching rule\n";
  return agrees ? 0 : 1;
}
