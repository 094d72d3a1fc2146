#pragma once
/// \file surface_sectors.h
/// The symmetry sectors the spectrum solver works in on a triangle-faced surface (tetrahedron,
/// octahedron, icosahedron), built as the cube's (sectors.h): the k eigenspaces of the
/// gauge-modified rotation U by 2 pi/k about solid vertex 0 (k its valence: 3, 4 or 5; the
/// continuum-fixed generator of surface_rotation.h), lambda_s = exp(i pi (M + 2 s)/k).
/// Where the group has a half-turn W perpendicular to that axis (O and I: W U W^-1 = U^-1, since
/// C4 and C4^-1, C5 and C5^-1 are conjugate there; T has none, its C3 and C3^-1 lie in different
/// classes) the sector of lambda and that of conj(lambda) have one spectrum and are solved once,
/// and for even M (W^2 = U(-1) = 1) a sector of real lambda splits into W = +-1. No multiplet of
/// the groups has a repeated eigenvalue of U beyond its dimension's share, so each sector is
/// about N/k states: N/3 (T), N/4 (O) and N/5 (I) per solve.
#include <vector>

#include "cubemono/numeric/sector_solver.h"
#include "cubemono/spectrum/irrep_sectors.h"
#include "cubemono/surface/surface_rotation.h"

namespace cubemono {

/// The element of 2G whose operator the sectors diagonalise (vertex_generator at vertex 0), and
/// the half-turn that inverts it (-1 if none: T), as indices into g.
struct SurfaceSectorOperators {
  int rotation = -1;
  int order = 0;      // k, the valence of vertex 0
  int mirror = -1;
};
SurfaceSectorOperators surface_sector_operators(const Polyhedron& solid, const SurfaceGroup& g);

/// The sectors of the field's surface, as above. \pre ops = surface_rotations(f, g).
std::vector<Sector> surface_symmetry_sectors(const SurfaceGaugeField& f, const SurfaceGroup& g, const std::vector<SurfaceRotation>& ops);

/// The full-group alternative: one row of each irrep of 2G (irrep_sectors.h), the row picked by
/// the same vertex rotation. Every irrep of 2T, 2O and 2I has an eigenvalue of multiplicity one
/// under it, so a row is about d_Gamma N / |G| states (|G| the rotation group's order) and the rows
/// together (sum_Gamma d_Gamma) N / |G|: T 6/12 = 0.5 N for either parity, O 10/24 = 0.42 N (even
/// M) and 8/24 = 0.33 N (odd M), I 16/60 = 0.27 N and 14/60 = 0.23 N; each row eigenvalue stands
/// for its whole multiplet. A row has d_Gamma columns per orbit of sites, coupled in d x d blocks,
/// so its sparse factor is denser: the rows serve the dense solves (all eigenpairs, the
/// butterfly), where the work is the cube of the dimension, and SolverMethod::Rows.
std::vector<Sector> surface_irrep_sectors(const SurfaceGaugeField& f, const SurfaceGroup& g, const std::vector<SurfaceRotation>& ops);

/// What the rows need of the group: the characters of the surface's double group per element
/// (2O's table for the octahedral solids, the derived 2T and 2I tables otherwise), the row
/// element (vertex_generator at vertex 0) and the element -1 acting as (-1)^M.
IrrepRowGroup surface_irrep_row_group(const Polyhedron& solid, const SurfaceGroup& g, long M);

}  // namespace cubemono
