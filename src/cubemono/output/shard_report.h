#pragma once
/// \file shard_report.h
/// The shard file of one task of a sharded sweep (analysis/shards.h), JSON, read back by
/// io/shard_file.h:
///   {"shard": {"command": "butterfly" | "continuum", "index": K, "count": N, "request": {...}},
///    "columns": [{"M": m, "flux": f, "energies": [...]}, ...]                      (butterfly)
///    "points": [{"M": m, "Nd": n, "field_strength": b, "seconds": t, "group": "O",
///                "status": "converged", "detail": "...",
///                "manifolds": [{"energy": E, "degeneracy": d, "label": "T2" | null,
///                               "max_residual": r, "multiplicity": [...]}, ...]}, ...]}  (continuum)
/// The request is what every shard of the sweep must share: for the butterfly {"surface", "torus"
/// ([LX, LY] or null), "Nd", "hamiltonian", "Mmin", "Mmax"}, for the continuum {"surface",
/// "hamiltonian", "Ms", "ladder", "manifolds"}. Doubles are written as nlohmann-json writes them
/// (the shortest text that reads back as the same double), so the merge step computes from the
/// very numbers the tasks found and prints what one process would have printed.
#include <vector>

#include <nlohmann/json.hpp>

#include "cubemono/analysis/butterfly.h"
#include "cubemono/analysis/continuum.h"
#include "cubemono/analysis/shards.h"

namespace cubemono {

/// A butterfly's request (as above) and a shard's columns.
nlohmann::ordered_json butterfly_shard_request(const ButterflyRequest& r, long Mmin, long Mmax);
nlohmann::ordered_json json_butterfly_shard(const nlohmann::ordered_json& request, Shard shard, const std::vector<ButterflyColumn>& columns);

/// A continuum study's request (as above) and a shard's points.
nlohmann::ordered_json continuum_shard_request(const ContinuumOptions& options, const std::vector<long>& Ms);
nlohmann::ordered_json json_continuum_shard(const nlohmann::ordered_json& request, Shard shard, const std::vector<ContinuumPoint>& points);

}  // namespace cubemono
