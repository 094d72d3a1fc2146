// The high-precision cross-check of the double labels (spectrum/cross_check.h) at 128 bits.
#include <iostream>
#include <memory>

#include "cubemono/spectrum/cross_check.h"

int main() {
  using namespace cubemono;
  const int nd = 6;
  const long M = 3;
  const SpectrumResult s = lowest_manifolds(M, nd, 2);  // keeps the eigenvectors by default
  const GaugeField f = gauge_field(Rational(M), nd);
  CrossCheckOptions options;
  options.bits = 128;
  const std::vector<CrossCheck> checks = cross_check_labels(s, f, gauge_rotations(f), s.kind, options);
  int agreed = 0;
  for (std::size_t i = 0; i < checks.size(); ++i) {
    std::cout << s.manifolds[i].label.value_or("-") << " / " << checks[i].label.value_or("-") << ": bound "
              << checks[i].bound << ", " << verdict_name(checks[i].agreement) << "\n";
    agreed += checks[i].agreement == Verdict::Holds && checks[i].bound < 1e-20 ? 1 : 0;
  }
  return agreed == 2 ? 0 : 1;
}
