#pragma once
/// \file memory_estimate.h
/// How much memory a solve will take, so that a request can be refused before anything large is
/// allocated.
#include <cstddef>
#include <string>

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
/// Refuses a request before it allocates: throws std::invalid_argument "<what> needs about X GB,
/// more than 80% of the Y GB available (...)" when need_bytes exceeds 80% of
/// available_memory_bytes(). Does nothing when the available memory is unknown.
void require_memory(double need_bytes, const std::string& what);
/// Bytes of the dense Hermitian eigenvalue solves of n x n matrices, `concurrent` at a time (the
/// matrix and Eigen's tridiagonalization workspace, about 2 n^2 complex values each), plus `kept`
/// eigenvalues stored and an allowance of 24 bytes each for their rendering as text.
double estimated_dense_bytes(std::size_t n, std::size_t concurrent, std::size_t kept);

}  // namespace cubemono
