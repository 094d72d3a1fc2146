#pragma once
/// \file surface_sectors.h
/// The symmetry sectors the spectrum solver works in on a Platonic surface: one row of each irrep
/// of the double group 2G (irrep_sectors.h), the row picked by the gauge-modified rotation by
/// 2 pi/k about solid vertex 0 (k its valence; the continuum-fixed generator of
/// surface_rotation.h). Every irrep of 2T, 2O and 2I has an eigenvalue of multiplicity one under
/// that rotation, so a row is about d_Gamma N / |G| states (|G| the rotation group's order) and
/// the rows together (sum_Gamma d_Gamma) N / |G|: T 6/12 = 0.5 N for either parity, O 10/24 =
/// 0.42 N (even M) and 8/24 = 0.33 N (odd M), I 16/60 = 0.27 N and 14/60 = 0.23 N. Each row
/// eigenvalue stands for its whole multiplet.
#include <vector>

#include "cubemono/numeric/sector_solver.h"
#include "cubemono/spectrum/irrep_sectors.h"
#include "cubemono/surface/surface_rotation.h"

namespace cubemono {

/// The characters of the surface's double group per element (2O's table for the octahedral
/// solids, the derived 2T and 2I tables otherwise), the row element (vertex_generator at vertex
/// 0) and the element -1 acting as (-1)^M.
IrrepRowGroup surface_irrep_row_group(const Polyhedron& solid, const SurfaceGroup& g, long M);

/// The rows for the field's surface. \pre ops = surface_rotations(f, g) (indexed like g).
std::vector<Sector> surface_symmetry_sectors(const SurfaceGaugeField& f, const SurfaceGroup& g, const std::vector<SurfaceRotation>& ops);

}  // namespace cubemono
