// lattice-check, dirac, lattice and lattice-sweep, run as a user would.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "numdiff.h"
#include "test_support.h"
#include "tools/cli_runner.h"


TEST_CASE("lattice-check passes for integer M and fails for M = 1/2 naming the plaquette", "[tools]") {
  Result ok = run("cubemono lattice-check --Nd 7 --M 5");
  CHECK(ok.status == 0);
  CHECK(ok.out.find("verdict: PASS") != std::string::npos);
  CHECK(ok.out.find("group law: U(a) U(b) = U(ab) for all 2304 pairs") != std::string::npos);
  Result bad = run("cubemono lattice-check --Nd 7 --M 1/2");
  CHECK(bad.status == 1);
  CHECK(bad.out.find("fails at 1: [plaquette") != std::string::npos);
  CHECK(bad.out.find("verdict: FAIL") != std::string::npos);
  auto j = nlohmann::json::parse(run("cubemono lattice-check --Nd 3 --M 2 --format json").out);
  CHECK(j["verdict"] == "holds");
  CHECK(j["Nd"] == 3);
  CHECK(!std::filesystem::exists("/tmp/cubemono_never"));
}

TEST_CASE("dirac derives B in (pi/3) Z", "[tools]") {
  Result r = run("cubemono dirac --Nd 6");
  CHECK(r.status == 0);
  CHECK(r.out.find("allowed: B in (pi/3) Z, i.e. B = M pi/3 with M in Z") != std::string::npos);
  auto j = nlohmann::json::parse(run("cubemono dirac --Nd 6 --format json").out);
  CHECK(j["allowed_M_multiples_of"] == "1");
  CHECK(j["plaquette_constraints"].size() == 1);
}

TEST_CASE("lattice --sites prints the canonical site table; lattice-sweep runs a small range", "[tools]") {
  Result r = run("cubemono lattice --Nd 3 --sites csv");
  CHECK(r.status == 0);
  CHECK(r.out.rfind("index,face,x,y,z\n0,1,-1/2,-1/2,-1/2\n", 0) == 0);
  Result s = run("cubemono lattice-sweep --Ndmax 4 --Mmax 3");
  CHECK(s.status == 0);
  CHECK(s.out.find("N_d = 4: M = 0..3 all PASS") != std::string::npos);
}
