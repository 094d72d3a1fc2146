#pragma once
/// \file butterfly.h
/// The Hofstadter butterfly of the cube (Sec. VI): the whole spectrum of the pure hopping matrix
/// -A_U (or of D - A_U) as a function of the flux, M = 0, 1, 2, ... monopole units, i.e. a flux
/// per plaquette of M pi / (3 (N_d - 1)^2), periodic in M with period 6 (N_d - 1)^2.
///
/// Each spectrum is exact to double precision: the symmetry sectors of the spectrum solver
/// (C4, and U_x for the real C4 eigenvalues; mirror pairs solved once) are diagonalized densely,
/// so every eigenvalue appears with its multiplicity and the union is checked to have N values.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hamiltonian/hamiltonian.h"

namespace cubemono {

struct ButterflyColumn {
  long M = 0;
  double flux = 0;                 // flux per plaquette over 2 pi: M / (6 (N_d - 1)^2)
  std::vector<double> energies;    // ascending, all N of them
};

/// Largest N_d for the butterfly: the dense sector solves grow like (N/4)^3.
constexpr int kMaxButterflyNd = 24;

/// The whole spectrum at one M. Throws std::invalid_argument for N_d outside 2..kMaxButterflyNd or
/// M outside 0..6 (N_d - 1)^2, or kind Continuum (the butterfly is of the hopping matrices).
ButterflyColumn full_spectrum(int nd, long M, HamiltonianKind kind);

/// Columns for M = Mmin..Mmax, computed concurrently (one M per core); `progress(done, total)` after
/// each (if given, never concurrently).
std::vector<ButterflyColumn> hofstadter_butterfly(int nd, long Mmin, long Mmax, HamiltonianKind kind,
                                                  const std::function<void(std::size_t, std::size_t)>& progress = {});

/// CSV rows "M,flux,energy" (one per eigenvalue) and JSON {Nd, hamiltonian, columns: [{M, flux, energies}]}.
std::string csv_butterfly(const std::vector<ButterflyColumn>& columns);
nlohmann::ordered_json json_butterfly(int nd, HamiltonianKind kind, const std::vector<ButterflyColumn>& columns);

}  // namespace cubemono
