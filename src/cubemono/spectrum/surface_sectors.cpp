// The symmetry sectors of a Platonic surface: one row of each irrep of its double group.
#include "cubemono/spectrum/surface_sectors.h"

#include "cubemono/group/character_table.h"
#include "cubemono/group/polyhedral_characters.h"

namespace cubemono {

namespace {

template <class Table>
void set_characters(IrrepRowGroup& out, const Table& table, const SurfaceGroup& g) {
  out.irrep_names = table.irrep_names;
  for (const auto& chi : table.irr) {
    std::vector<std::complex<double>> per_element(g.table.order());
    for (std::size_t e = 0; e < per_element.size(); ++e) {
      const auto& value = chi[static_cast<std::size_t>(g.class_of[e])];
      if constexpr (std::is_same_v<std::decay_t<decltype(value)>, QSqrt2>) per_element[e] = value.to_double();
      else per_element[e] = value.to_complex();
    }
    out.characters.push_back(std::move(per_element));
  }
}

}  // namespace

IrrepRowGroup surface_irrep_row_group(const Polyhedron& solid, const SurfaceGroup& g, long M) {
  IrrepRowGroup out;
  out.table = &g.table;
  // The surface group's classes are in its table's class order (surface_group.h).
  if (solid.group == "O") set_characters(out, cached_character_table(cached_binary_octahedral()), g);
  else if (solid.group == "T") set_characters(out, cached_binary_tetrahedral_table(), g);
  else set_characters(out, cached_binary_icosahedral_table(), g);
  out.row_element = vertex_generator(solid, g, 0);
  out.central = g.minus_one;
  out.central_sign = M % 2 == 0 ? 1 : -1;
  return out;
}

std::vector<Sector> surface_symmetry_sectors(const SurfaceGaugeField& f, const SurfaceGroup& g, const std::vector<SurfaceRotation>& ops) {
  const long M = f.M.get_num().get_si();
  const IrrepRowGroup group = surface_irrep_row_group(*f.mesh->solid, g, M);
  std::vector<SiteAction> generators;
  for (int e : generating_set(g.table, group.row_element)) {
    const SurfaceRotation& u = ops.at(static_cast<std::size_t>(e));
    generators.push_back({e, &u.image, &u.phase});
  }
  return irrep_row_sectors(f.mesh->site_count(), generators, f.D, group);
}

}  // namespace cubemono
