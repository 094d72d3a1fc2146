// --shard K/N and merge-shards: the merged output of the N tasks against the unsharded command's
// own output (the same numbers computed in one process), and every way a set of shards can be wrong.
#include <fstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "test_support.h"
#include "tools/cli_runner.h"

namespace {

// Runs `args --shard k/n` for every k into files of `dir`; returns them, space-separated, in reverse
// order (the merge must not depend on the order given).
std::string write_shards(const std::string& args, int n, const std::string& dir) {
  std::string files;
  for (int k = n - 1; k >= 0; --k) {
    const std::string file = dir + "/shard_" + std::to_string(k) + ".json";
    const Result r = run(args + " --shard " + std::to_string(k) + "/" + std::to_string(n));
    REQUIRE(r.status == 0);
    std::ofstream(file) << r.out;
    files += " " + file;
  }
  return files;
}

// The JSON without the wall times, which differ between any two runs.
nlohmann::json without_seconds(nlohmann::json j) {
  if (j.is_object()) {
    j.erase("seconds");
    for (auto& [key, value] : j.items()) value = without_seconds(value);
  } else if (j.is_array()) {
    for (auto& value : j) value = without_seconds(value);
  }
  return j;
}

}  // namespace

TEST_CASE("butterfly --shard: the merged shards print the whole butterfly byte for byte", "[tools][shards]") {
  const std::string dir = made_dir("butterfly_shards");
  for (const std::string args : {"cubemono butterfly --Nd 4 --Mmax 20", "cubemono butterfly --torus 4x5 --Mmin 3 --Mmax 20",
                                 "cubemono butterfly --surface tetrahedron --Nd 3 --Mmax 9"}) {
    INFO(args);
    // Seven shards of 18..21 columns: some blocks of two, one of three.
    const std::string files = write_shards(args, 7, dir);
    CHECK(run("cubemono merge-shards" + files).out == run(args).out);
    CHECK(run("cubemono merge-shards" + files + " --format json").out == run(args + " --format json").out);
  }
  // More shards than columns: the empty ones merge too.
  const std::string many = write_shards("cubemono butterfly --Nd 3 --Mmax 4", 9, dir);
  CHECK(run("cubemono merge-shards" + many).out == run("cubemono butterfly --Nd 3 --Mmax 4").out);
}

TEST_CASE("continuum --shard: the merged shards give the whole study, its tables and exit status", "[tools][shards]") {
  const std::string dir = made_dir("continuum_shards");
  const std::string args = "cubemono continuum --Mmax 3 --Nd 9,11,13,17,21";
  const std::string files = write_shards(args, 3, dir);
  const Result whole = run(args + " --format json"), merged = run("cubemono merge-shards" + files + " --format json");
  REQUIRE(merged.status == whole.status);
  CHECK(without_seconds(nlohmann::json::parse(merged.out)) == without_seconds(nlohmann::json::parse(whole.out)));
  CHECK(run("cubemono merge-shards" + files + " --tables " + dir + "/merged").status == 0);
  CHECK(run(args + " --tables " + dir + "/whole").status == 0);
  for (const char* f : {"/continuum_lll.tex", "/continuum_lll.csv"})
    CHECK(cubemono::test::read_file(dir + "/merged" + f) == cubemono::test::read_file(dir + "/whole" + f));
}

TEST_CASE("merge-shards: a missing, repeated or foreign shard is bad input, named", "[tools][shards]") {
  const std::string dir = made_dir("bad_shards");
  write_shards("cubemono butterfly --Nd 3 --Mmax 6", 3, dir);
  const std::string s0 = dir + "/shard_0.json", s1 = dir + "/shard_1.json", s2 = dir + "/shard_2.json";
  expect_usage_error("cubemono merge-shards " + s0 + " " + s1, "shard 2 of 3 is missing");
  expect_usage_error("cubemono merge-shards " + s0 + " " + s1 + " " + s1 + " " + s2, "shard 1 again");
  const std::string other = dir + "/other.json";
  std::ofstream(other) << run("cubemono butterfly --Nd 3 --Mmax 7 --shard 2/3").out;
  expect_usage_error("cubemono merge-shards " + s0 + " " + s1 + " " + other, "another sweep");
  const std::string broken = dir + "/broken.json";
  std::ofstream(broken) << "{\"shard\": {\"command\": \"butterfly\"}}";
  expect_usage_error("cubemono merge-shards " + broken, "broken.json");
  expect_usage_error("cubemono merge-shards " + dir, "is a directory");
  expect_usage_error("cubemono butterfly --Nd 3 --Mmax 6 --shard 3/3", "3/3");
  expect_usage_error("cubemono continuum --Mmax 1 --Nd 9,11,13,17,21 --shard 0/2 --tables " + dir, "--tables");
}
