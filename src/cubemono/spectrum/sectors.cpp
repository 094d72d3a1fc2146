// The cube's symmetry sectors: one row of each irrep of O or 2O.
#include "cubemono/spectrum/sectors.h"

#include "cubemono/spectrum/irrep_sectors.h"

namespace cubemono {

std::vector<int> sector_operator_indices() {
  const CubeGroup& g = cached_binary_octahedral();
  return {element_index(g, generator_q4()), element_index(g, generator_q3())};
}

std::vector<Sector> symmetry_sectors(const GaugeField& f, const std::vector<GaugeRotation>& ops) {
  return cube_irrep_sectors(f, ops);
}

}  // namespace cubemono
