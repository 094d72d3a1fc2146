#pragma once
/// \file lattice_report.h
/// Text, CSV and JSON renderings (strings; the library never prints).
#include <string>

#include <nlohmann/json.hpp>

#include "cubemono/lattice/cube_lattice.h"
#include "cubemono/lattice/hamiltonian.h"

namespace cubemono {

/// The site table as CSV (index,face,x,y,z with exact rational coordinates) and as JSON.
std::string site_table_csv(const CubeLattice& l);

std::string site_table_json(const CubeLattice& l);

/// Matrix Market text ("coordinate complex hermitian", lower triangle, 1-based, 17 digits).
std::string matrix_market(const SparseComplex& h, const std::string& comment);

/// The sidecar of the continuum H: one row per stored off-diagonal entry (row > col, 1-based):
/// row,col,theta_over_pi with H_row,col = -(N_d-1)^2 exp(-i pi theta), plus the diagonal rule.
std::string hamiltonian_phase_table(const GaugeField& f);

}  // namespace cubemono
