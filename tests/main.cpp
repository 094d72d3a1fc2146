// Shared test main: every run uses a random seed that it prints, so a failure replays with
// --rng-seed N; CUBEMONO_TEST_MULTIPLIER scales the number of random trials.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <chrono>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  bool has_seed = false, listing = false;
  for (const std::string& a : args) {
    has_seed = has_seed || a.rfind("--rng-seed", 0) == 0;
    listing = listing || a.rfind("--list", 0) == 0;
  }
  if (!has_seed) {
    auto seed = static_cast<unsigned>(std::chrono::steady_clock::now().time_since_epoch().count() % 1000000007u);
    args.push_back("--rng-seed");
    args.push_back(std::to_string(seed));
    if (!listing) std::cerr << "cubemono tests: random seed " << seed << " (replay with --rng-seed " << seed << ")\n";
  }
  std::vector<char*> cargs;
  for (std::string& a : args) cargs.push_back(a.data());
  return Catch::Session().run(static_cast<int>(cargs.size()), cargs.data());
}
