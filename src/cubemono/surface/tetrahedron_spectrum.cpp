#include "cubemono/surface/tetrahedron_spectrum.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace cubemono {

std::vector<TetrahedronLevel> tetrahedron_continuum_levels(int count) {
  if (count < 1) throw std::invalid_argument("tetrahedron_continuum_levels: count must be positive");
  // Count the lattice vectors of each norm in a box that holds every norm below the bound
  // (|m|^2 <= 4/3 norm for the hexagonal form, so |m1|, |m2| <= sqrt(4/3 bound)), doubling the
  // bound until `count` norms are complete.
  for (long bound = 64;; bound *= 2) {
    const long reach = static_cast<long>(std::sqrt(4.0 * bound / 3)) + 2;
    std::map<long, int> vectors;
    for (long a = -reach; a <= reach; ++a)
      for (long b = -reach; b <= reach; ++b) {
        const long norm = a * a - a * b + b * b;
        if (norm <= bound) ++vectors[norm];
      }
    if (static_cast<int>(vectors.size()) < count) continue;
    std::vector<TetrahedronLevel> levels;
    for (const auto& [norm, number] : vectors) {
      if (static_cast<int>(levels.size()) == count) break;
      levels.push_back({norm, norm == 0 ? 1 : number / 2, 4 * M_PI * M_PI / 3 * static_cast<double>(norm)});
    }
    return levels;
  }
}

std::vector<double> tetrahedron_mesh_eigenvalues(int n) {
  if (n < 1) throw std::invalid_argument("tetrahedron_mesh_eigenvalues: n must be positive");
  std::vector<double> values;
  const long period = 2L * n;
  for (long a = 0; a < period; ++a)
    for (long b = 0; b < period; ++b) {
      // One of each pair {m, -m}: keep m when it is not after -m in the scan order.
      const long ma = (period - a) % period, mb = (period - b) % period;
      if (ma * period + mb < a * period + b) continue;
      const double x = M_PI / n;
      values.push_back(2.0 * n * n / 3 * (6 - 2 * std::cos(x * a) - 2 * std::cos(x * b) - 2 * std::cos(x * (a - b))));
    }
  std::sort(values.begin(), values.end());
  return values;
}

}  // namespace cubemono
