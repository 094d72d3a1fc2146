#pragma once
/// \file shards.h
/// A sweep (the butterfly over M, the continuum study over M and N_d) run as N independent tasks,
/// for MPI ranks or a scheduler's job array: task K of N (`--shard K/N`) computes its share and
/// writes a shard file (io/shard_file.h), and one merge step (`cubemono merge-shards`) checks that
/// the N shards are of one request, each once, and prints what the whole sweep prints. The shares
/// are fixed by (K, N) and the request alone, so the tasks need not talk to each other.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cubemono {

struct Shard {
  int index = 0;  // K, 0 <= K < count
  int count = 1;  // N
};

/// Largest number of shards of one sweep.
constexpr int kMaxShards = 100000;

/// "K/N" with 0 <= K < N <= kMaxShards. \throws std::invalid_argument naming the text otherwise.
Shard parse_shard(const std::string& text);

/// The shard's contiguous block of first..last (blocks of equal size to within one, in order; the
/// butterfly's columns all cost the same), or nothing when there are more shards than values.
std::optional<std::pair<long, long>> shard_block(long first, long last, Shard shard);

/// The shard's items among costs.size() items of the given (relative) costs: the items in
/// descending cost (ties by index), each to the shard with the least cost so far (ties to the
/// lowest K), so that the slowest shard takes at most the mean plus the largest single item.
/// Returned ascending; the N shards' items partition 0..n-1.
std::vector<std::size_t> balanced_shard_items(const std::vector<double>& costs, Shard shard);

}  // namespace cubemono
