// The shares of a sharded sweep: contiguous blocks and longest-first balancing.
#include "cubemono/analysis/shards.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace cubemono {

Shard parse_shard(const std::string& text) {
  const auto bad = [&] {
    return std::invalid_argument("'" + text + "' is not K/N with 0 <= K < N <= " + std::to_string(kMaxShards));
  };
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) throw bad();
  const std::string k = text.substr(0, slash), n = text.substr(slash + 1);
  const auto digits = [](const std::string& s) { return s.size() <= 6 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }); };
  if (!digits(k) || !digits(n)) throw bad();
  Shard s{std::stoi(k), std::stoi(n)};
  if (s.count < 1 || s.count > kMaxShards || s.index >= s.count) throw bad();
  return s;
}

std::optional<std::pair<long, long>> shard_block(long first, long last, Shard shard) {
  const long n = last - first + 1, k = shard.index, N = shard.count;
  // Block K is [K n / N, (K + 1) n / N): sizes differ by at most one, in order.
  const long begin = first + k * n / N, end = first + (k + 1) * n / N;
  if (begin >= end) return std::nullopt;
  return std::make_pair(begin, end - 1);
}

std::vector<std::size_t> balanced_shard_items(const std::vector<double>& costs, Shard shard) {
  std::vector<std::size_t> order(costs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return costs[a] > costs[b]; });
  std::vector<double> load(static_cast<std::size_t>(shard.count), 0.0);
  std::vector<std::size_t> mine;
  for (std::size_t item : order) {
    const auto lightest = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    load[lightest] += costs[item];
    if (lightest == static_cast<std::size_t>(shard.index)) mine.push_back(item);
  }
  std::sort(mine.begin(), mine.end());
  return mine;
}

}  // namespace cubemono
