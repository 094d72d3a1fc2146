// The branching of the j = M/2 multiplet into irreps of O and 2O (group/branching.h).
// Checks the paper's lowest rows (Table IV): M = 1 G1, M = 2 T1, M = 3 H, M = 4 E + T2.
#include <iostream>

#include "cubemono/group/branching.h"

int main() {
  using namespace cubemono;
  const char* expected[] = {"A1", "G1", "T1", "H", "E + T2"};
  int failures = 0;
  for (long M = 0; M <= 4; ++M) {
    const std::string text = decomposition_text(branching(M));
    std::cout << "M = " << M << " (j = " << M << "/2): " << text << "\n";
    if (text != expected[M]) ++failures;
  }
  return failures == 0 ? 0 : 1;
}
