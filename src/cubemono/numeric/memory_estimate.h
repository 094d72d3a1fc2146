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
/// refusing a problem before allocating it. `solved_fraction`: the share of the N states the
/// factors are built on (1 for the whole matrix; the irrep rows solve at most 0.45 N), and
/// `largest_fraction` that of the largest single solve (a sector), of which options.threads are
/// in flight at once with their Lanczos bases; the matrix and the returned vectors are of the
/// whole space either way.
double estimated_solver_bytes(std::size_t n, std::size_t k, const EigenOptions& options = {}, double solved_fraction = 1.0,
                              double largest_fraction = 1.0);
/// The memory this process may still take, in bytes: MemAvailable from /proc/meminfo, capped by
/// the process's address-space limit (ulimit -v: RLIMIT_AS, less what it maps already) and by
/// cgroup_memory_headroom() of its own cgroup; 0 if none is known.
double available_memory_bytes();
/// The least room (limit less usage, in bytes) over the memory cgroups that hold the process,
/// its own and every ancestor, given the text of /proc/self/cgroup and the cgroup mount (normally
/// /sys/fs/cgroup): v2 ("0::/path": memory.max, memory.current) and v1 (a "memory" controller
/// line: memory/<path>/memory.limit_in_bytes, memory.usage_in_bytes). -1 when no group limits
/// memory. A path missing under the mount (a cgroup namespace) is read as the mount's root.
double cgroup_memory_headroom(const std::string& proc_self_cgroup, const std::string& cgroup_root);
/// At most 256 lines of a small system file (empty if it cannot be read).
std::string read_small_file(const std::string& path);
/// Refuses a request before it allocates: throws std::invalid_argument "<what> needs about X GB,
/// more than 80% of the Y GB available (...)" when need_bytes exceeds 80% of
/// available_memory_bytes(). Does nothing when the available memory is unknown.
void require_memory(double need_bytes, const std::string& what);
/// Bytes of the dense Hermitian eigenvalue solves of n x n matrices, `concurrent` at a time (the
/// matrix and Eigen's tridiagonalization workspace, about 2 n^2 complex values each), plus `kept`
/// eigenvalues stored and an allowance of 24 bytes each for their rendering as text.
double estimated_dense_bytes(std::size_t n, std::size_t concurrent, std::size_t kept);

}  // namespace cubemono
