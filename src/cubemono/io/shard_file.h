#pragma once
/// \file shard_file.h
/// Reading the N shard files of one sharded sweep back (the format of output/shard_report.h) for
/// `cubemono merge-shards`. Strict: each file a regular file of at most 1 GiB with no key twice in
/// an object; every shard of one command and one request (compared as JSON values), with one count
/// N, each index 0..N-1 exactly once; and together exactly the sweep's items: every M of
/// Mmin..Mmax once (butterfly), every (M, N_d) of the request's Ms x ladder once (continuum).
/// Anything else is an std::invalid_argument naming the file and what is wrong, or the missing item.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cubemono/analysis/butterfly.h"
#include "cubemono/analysis/continuum.h"

namespace cubemono {

/// Largest shard file: the butterfly's columns at N_d = 24 are 3174 doubles each.
constexpr std::uintmax_t kMaxShardBytes = std::uintmax_t{1} << 30;

/// The sweep the shards make up: its request, read back, and its results.
struct ShardedSweep {
  std::string command;                   // "butterfly" or "continuum"
  ButterflyRequest butterfly;            // butterfly: what of, and M = Mmin..Mmax
  long Mmin = 0, Mmax = 0;
  ContinuumOptions continuum;            // continuum: the options and the M studied
  std::vector<long> Ms;
  std::vector<ButterflyColumn> columns;  // butterfly: ascending M
  std::vector<ContinuumPoint> points;    // continuum: by M in the request's order, then by N_d
};

ShardedSweep read_shards(const std::vector<std::string>& paths);

}  // namespace cubemono
