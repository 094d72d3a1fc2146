// The Wu-Yang gauge field of a monopole on the N_d = 4 cube (lattice/gauge_field.h): every
// plaquette carries B / (N_d - 1)^2 = M pi / (3 (N_d - 1)^2), an exact rational multiple of pi.
#include <iostream>
#include <memory>

#include "cubemono/lattice/gauge_field.h"

int main() {
  using namespace cubemono;
  const int nd = 4;
  const long M = 1;
  const GaugeField f = gauge_field(Rational(M), nd);
  const Rational per_plaquette = f.phase_over_pi(f.flux_per_plaquette());
  const Rational expected = Rational(M) / Rational(3 * (nd - 1) * (nd - 1));
  std::cout << "N_d = " << nd << ", M = " << M << ": flux per plaquette " << pi_multiple_text(per_plaquette)
            << " (expected " << pi_multiple_text(expected) << "), " << f.theta.size() << " links\n";
  return per_plaquette == expected ? 0 : 1;
}
