#pragma once
/// \file sectors.h
/// The symmetry sectors the spectrum solver works in on the cube: one row of each irrep of the
/// group of M (irrep_sectors.h), picked by the gauge-modified C4 about +z. No irrep of O or 2O
/// has a repeated C4 eigenvalue, so every multiplet of H has exactly one vector in its irrep's row.
#include <vector>

#include "cubemono/lattice/gauge_rotation.h"
#include "cubemono/numeric/sector_solver.h"

namespace cubemono {

/// For even M the five rows of O (A1 A2 E T1 T2: about N/24, N/24, 2N/24, 3N/24, 3N/24 states,
/// 0.42 N in all); for odd M the three of 2O (8N/24 = 0.33 N). Each row eigenvalue stands for its
/// whole multiplet (Sector::multiplicity, Sector::partners).
/// \pre ops as from gauge_rotations (indexed like 2O), with at least sector_operator_indices() built.
std::vector<Sector> symmetry_sectors(const GaugeField& f, const std::vector<GaugeRotation>& ops);

/// The elements of 2O whose operators the sectors are built from (C4 about +z, which picks the
/// rows, and C3 about (1,1,1); together they generate 2O), as indices for gauge_rotations(f, elements).
std::vector<int> sector_operator_indices();

}  // namespace cubemono
