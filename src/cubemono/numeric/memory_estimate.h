#pragma once
/// \file memory_estimate.h
/// How much memory a solve will take, so that a request can be refused before anything large is
/// allocated.
#include <cstddef>

#include "cubemono/numeric/eigensolver.h"

namespace cubemono {

/// Bytes the solver needs for an N x N lattice Hamiltonian and k wanted pairs (matrix, Cholesky
/// factor with an allowance for fill-in, the Lanczos basis and the Ritz vectors): an estimate for
/// refusing a problem before allocating it.
double estimated_solver_bytes(std::size_t n, std::size_t k, const EigenOptions& options = {});
/// MemAvailable from /proc/meminfo in bytes (0 if unknown).
double available_memory_bytes();

}  // namespace cubemono
