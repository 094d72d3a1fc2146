// The memory estimate that lets a request be refused before anything large is allocated.
#include "cubemono/numeric/memory_estimate.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "cubemono/numeric/shift_invert.h"

namespace cubemono {

double estimated_solver_bytes(std::size_t n, std::size_t k, const EigenOptions& opt) {
  const double bytes = 16.0;  // complex double
  const double logn = std::log2(std::max<double>(n, 2));
  double matrix = 7.0 * n * (bytes + 4);
  // AMD on a surface mesh: fill grows like N log N. Measured (peak RSS of `spectrum --M 4
  // --manifolds 5`, everything included): 2.9, 2.4, 2.3 and 2.2 kB per site at N_d = 40, 80, 160,
  // 240, i.e. about 4 N log2 N factor entries; 8 N log2 N keeps a factor of two in hand (40 before
  // refused N_d = 320, which needs about 1.5 GB, as 27 GB).
  double factor = 8.0 * n * logn * (bytes + 4);
  std::size_t b = opt.block_size;
  double basis = static_cast<double>(opt.max_basis ? opt.max_basis : detail::automatic_basis(n, k, b)) * n * bytes;
  double ritz = static_cast<double>(k + 3 * b) * n * bytes * 2;
  return matrix * 3 + factor * 2 + basis + ritz;
}

double available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double value;
  std::string unit;
  while (in >> key >> value >> unit)
    if (key == "MemAvailable:") return value * 1024.0;
  return 0;
}

}  // namespace cubemono
