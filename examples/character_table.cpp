// The character table of O, derived by Burnside's algorithm (group/character_table.h), and the
// row orthogonality sum_C |C| chi_a(C) conj(chi_b(C)) = |G| delta_ab checked in exact arithmetic.
#include <iostream>

#include "cubemono/group/character_table.h"

int main() {
  using namespace cubemono;
  const CharacterTable t = character_table(cached_octahedral());
  int failures = 0;
  for (std::size_t a = 0; a < t.irr.size(); ++a) {
    std::cout << t.irrep_names[a] << " (dimension " << t.dimension(a) << ")\n";
    for (std::size_t b = 0; b < t.irr.size(); ++b) {
      QSqrt2 sum;
      // The characters of O are real, so conj(chi_b) = chi_b.
      for (std::size_t c = 0; c < t.class_sizes.size(); ++c) sum = sum + t.irr[a][c] * t.irr[b][c] * QSqrt2(t.class_sizes[c]);
      if (sum != QSqrt2(a == b ? t.order : 0)) ++failures;
    }
  }
  std::cout << (failures == 0 ? "rows orthogonal, exactly\n" : "orthogonality FAILS\n");
  return failures == 0 ? 0 : 1;
}
