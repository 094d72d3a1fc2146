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
/// The memory this process may still take, in bytes: MemAvailable from /proc/meminfo, capped by
/// the process's address-space limit (RLIMIT_AS, less what it maps already) and by its cgroup's
/// memory.max (less memory.current); 0 if none is known.
double available_memory_bytes();

}  // namespace cubemono
