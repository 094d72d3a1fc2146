// The 48 gauge-modified rotations of the N_d = 5, M = 3 lattice (lattice/gauge_rotation.h): each
// commutes with the Hamiltonian, exactly.
#include <iostream>
#include <memory>

#include "cubemono/lattice/gauge_rotation.h"

int main() {
  using namespace cubemono;
  const GaugeField f = gauge_field(Rational(3), 5);
  const std::vector<GaugeRotation> ops = gauge_rotations(f);
  int failures = 0;
  for (const GaugeRotation& u : ops)
    if (!check_commutes_with_hamiltonian(f, u).holds()) ++failures;
  std::cout << ops.size() << " operators, " << ops.size() - failures << " commute with H\n";
  return ops.size() == 48 && failures == 0 ? 0 : 1;
}
