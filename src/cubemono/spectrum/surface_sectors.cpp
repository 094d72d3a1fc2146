// The symmetry sectors of a Platonic surface: the eigenspaces of a vertex rotation (the sparse
// solves), and one row of each irrep of the double group (the dense ones).
#include "cubemono/spectrum/surface_sectors.h"

#include "cubemono/group/character_table.h"
#include "cubemono/group/polyhedral_characters.h"
#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/spectrum/sectors.h"

namespace cubemono {

SurfaceSectorOperators surface_sector_operators(const Polyhedron& solid, const SurfaceGroup& g) {
  SurfaceSectorOperators out;
  out.rotation = vertex_generator(solid, g, 0);
  out.order = solid.vertex_valence();
  const std::vector<int> inv = inverses(g.table);
  const int r = out.rotation;
  // The first w with w r w^-1 = r^-1: every such w is a half-turn about an axis perpendicular to
  // r's (the dihedral group's reflections, as rotations), so w^2 = -1 in 2G.
  for (std::size_t w = 0; w < g.table.order(); ++w)
    if (g.table.multiply(g.table.multiply(static_cast<int>(w), r), inv[w]) == inv[static_cast<std::size_t>(r)]) {
      out.mirror = static_cast<int>(w);
      break;
    }
  return out;
}

std::vector<Sector> surface_symmetry_sectors(const SurfaceGaugeField& f, const SurfaceGroup& g, const std::vector<SurfaceRotation>& ops) {
  const SurfaceSectorOperators which = surface_sector_operators(*f.mesh->solid, g);
  const SurfaceRotation& u = ops.at(static_cast<std::size_t>(which.rotation));
  std::vector<Sector> sectors = rotation_sectors(u.image, u.phase, f.D, which.order, f.M.get_d());
  if (which.mirror < 0) return sectors;
  const SurfaceRotation& w = ops.at(static_cast<std::size_t>(which.mirror));
  const auto wm = phased_permutation_matrix(w.image, w.phase, f.D);
  mark_mirror_sectors(wm, sectors);
  // W^2 = U(-1) = (-1)^M: the split into W = +-1 needs W^2 = 1.
  if (f.M.get_num().get_si() % 2 == 0) split_sectors_by(wm, sectors);
  return sectors;
}

IrrepRowGroup surface_irrep_row_group(const Polyhedron& solid, const SurfaceGroup& g, long M) {
  IrrepRowGroup out;
  out.table = &g.table;
  // The surface group's classes are in its table's class order (surface_group.h).
  if (solid.group == "O") set_irrep_characters(out, cached_character_table(cached_binary_octahedral()), g.class_of);
  else if (solid.group == "T") set_irrep_characters(out, cached_binary_tetrahedral_table(), g.class_of);
  else set_irrep_characters(out, cached_binary_icosahedral_table(), g.class_of);
  out.row_element = vertex_generator(solid, g, 0);
  out.central = g.minus_one;
  out.central_sign = M % 2 == 0 ? 1 : -1;
  return out;
}

std::vector<Sector> surface_irrep_sectors(const SurfaceGaugeField& f, const SurfaceGroup& g, const std::vector<SurfaceRotation>& ops) {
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
