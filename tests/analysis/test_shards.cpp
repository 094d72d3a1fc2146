// The shares of a sharded sweep: every item in exactly one shard, blocks in order, loads balanced.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "cubemono/analysis/shards.h"
#include "test_support.h"

using namespace cubemono;

TEST_CASE("parse_shard: K/N with 0 <= K < N, anything else refused with the text", "[shards]") {
  CHECK(parse_shard("0/1").count == 1);
  CHECK(parse_shard("6/7").index == 6);
  for (const char* bad : {"", "3", "3/", "/3", "3/3", "-1/3", "1/0", "a/2", "1/2/3", "1/ 2", "0/100001", "1234567/2"}) {
    INFO(bad);
    CHECK_THROWS_AS(parse_shard(bad), std::invalid_argument);
  }
  CHECK_THROWS_WITH(parse_shard("5/4"), Catch::Contains("'5/4'"));
}

TEST_CASE("shard_block: the N blocks are first..last in order, sizes within one, empty past the values", "[shards]") {
  for (int n : {1, 2, 3, 7, 30}) {
    long next = 5;
    for (int k = 0; k < n; ++k) {
      const auto b = shard_block(5, 24, Shard{k, n});  // 20 values
      if (!b) {
        CHECK(n > 20);
        continue;
      }
      CHECK(b->first == next);
      const long size = b->second - b->first + 1;
      CHECK(size >= 20 / n);
      CHECK(size <= 20 / n + 1);
      next = b->second + 1;
    }
    CHECK(next == 25);
  }
}

TEST_CASE("balanced_shard_items: a partition of the items, no shard above the mean plus the largest item", "[shards]") {
  std::vector<double> costs;
  for (int m = 0; m < 4; ++m)
    for (int nd : {17, 21, 25, 33, 41, 49, 65, 81}) costs.push_back(std::pow(nd, 2.6));
  const double total = std::accumulate(costs.begin(), costs.end(), 0.0), largest = *std::max_element(costs.begin(), costs.end());
  for (int n : {1, 2, 3, 5, 8, 40}) {
    std::vector<int> owner(costs.size(), -1);
    for (int k = 0; k < n; ++k) {
      const auto mine = balanced_shard_items(costs, Shard{k, n});
      CHECK(std::is_sorted(mine.begin(), mine.end()));
      double load = 0;
      for (std::size_t i : mine) {
        CHECK(owner[i] == -1);  // in one shard only
        owner[i] = k;
        load += costs[i];
      }
      CHECK(load <= total / n + largest);
    }
    CHECK(std::count(owner.begin(), owner.end(), -1) == 0);  // every item somewhere
  }
}
