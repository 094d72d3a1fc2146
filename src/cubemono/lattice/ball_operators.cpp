#include "cubemono/lattice/ball_operators.h"

#include <stdexcept>

namespace cubemono {

ball::HermitianBallMatrix ball_hamiltonian(const GaugeField& f, HamiltonianKind kind, ball::PhaseTable& phases) {
  if (phases.denominator() != f.D) throw std::invalid_argument("ball_hamiltonian: the phase table's denominator is not the field's");
  const CubeLattice& l = *f.lattice;
  const HamiltonianRule rule = hamiltonian_rule(l, kind);
  ball::HermitianBallMatrix h(static_cast<int>(l.sites.size()), phases.precision());
  if (rule.diagonal) {
    const std::vector<int> degree = coordination(l);
    for (std::size_t i = 0; i < degree.size(); ++i) h.add_diagonal(static_cast<int>(i), rule.scale * degree[i]);
  }
  for (std::size_t e = 0; e < l.links.size(); ++e) h.add_pair(l.links[e][0], l.links[e][1], -rule.scale, -f.theta[e], phases);
  h.finish();
  return h;
}

ball::PhasePermutation ball_operator(const GaugeRotation& u) { return {u.image, u.phase}; }

}  // namespace cubemono
