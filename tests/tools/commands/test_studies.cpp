// butterfly and continuum, run as a user would.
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


TEST_CASE("butterfly: whole spectra against the flux, CSV and JSON", "[tools]") {
  Result r = run("cubemono butterfly --Nd 4 --Mmin 2 --Mmax 4");
  CHECK(r.status == 0);
  CHECK(r.out.rfind("M,flux,energy\n", 0) == 0);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1 + 3 * 56);  // 56 sites, three values of M
  auto j = nlohmann::json::parse(run("cubemono butterfly --Nd 4 --Mmax 1 --onsite --format json").out);
  CHECK(j["hamiltonian"] == "onsite");
  REQUIRE(j["columns"].size() == 2);
  CHECK(j["columns"][1]["energies"].size() == 56);
  Result torus = run("cubemono butterfly --torus 3x4 --Mmax 2");
  CHECK(torus.status == 0);
  CHECK(std::count(torus.out.begin(), torus.out.end(), '\n') == 1 + 3 * 12);
  expect_usage_error("cubemono butterfly --torus 3y4 --Mmax 2", "'3y4'");
  expect_usage_error("cubemono butterfly --torus 3x4 --Nd 4 --Mmax 2", "--torus");
  expect_usage_error("cubemono butterfly --torus 3x4 --Mmax 13", "13");
  expect_usage_error("cubemono butterfly --Nd 4 --Mmax 55", "55");
  expect_usage_error("cubemono butterfly --Nd 30 --Mmax 1", "30");
}

TEST_CASE("continuum prints the documented JSON and refuses bad ladders with exit 2", "[tools]") {
  Result r = run("cubemono continuum --M 2 --Nd 9,11,13,15,17 --format json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["M"] == 2);
  CHECK(j["Nd"] == nlohmann::json({9, 11, 13, 15, 17}));
  REQUIRE(!j["levels"].empty());
  CHECK(j["levels"][0]["label"] == "T1");
  CHECK(j["levels"][0]["degeneracy"] == 3);
  CHECK(j["levels"][0]["energies"].size() == 5);
  for (const char* key : {"continuum", "error", "order"}) CHECK(j["levels"][0][key].is_number());
  CHECK(j["lll"]["conclusion"] == "degenerate");
  CHECK(r.err.find("N_d 5/5") != std::string::npos);  // progress on stderr

  for (const char* bad : {"--M 2 --Nd 9,8,10,11,12", "--M 2 --Nd 9,11", "--M 2 --Nd 9,x,10,11,12",
                                 "--M 2 --Nd 2,9,10,11,12", "--M 2 --tables /tmp/x", "--M 2 --Mmax 3", ""}) {
    INFO(bad);
    Result b = run(std::string("cubemono continuum ") + bad);
    CHECK(b.status == 2);
    CHECK(b.out.empty());
  }
  CHECK(run("cubemono continuum --M 2 --Nd 9,x,10,11,12").err.find("'x'") != std::string::npos);
}

TEST_CASE("continuum table: --Mmax 12 --tables regenerates tables/continuum_lll.* (by meaning)", "[tools]") {
  // A regression guard (same generator); the real checks are tests/analysis/test_continuum.cpp
  // (2 pi^2, the M = 4 level at B) and the one below, against the continuum theory: the mean of
  // the lowest Landau level tends to B = pi M / 3 (paper Sec. V), for every M in the table.
  // The committed files were generated on another machine: text and integers must be equal,
  // numbers agree within the tolerances below and one unit of their last printed digit (numdiff.h).
  // The tolerances: a value at the finest N_d within twice its row's bound (both values are within
  // their bounds of the same eigenvalues); a bound within 80% of the larger, a factor of 5 (two
  // steps of its 1-2-5 grid: residuals vary by up to 2.9x between the native g++, portable g++ and
  // portable clang builds); continuum values and error bars within 1e-9 absolute, ten times the largest
  // change measured between those builds (1e-10, the residuals amplified by the fit); orders
  // within 1e-4 (measured: 3e-6).
  namespace fs = std::filesystem;
  using cubemono::test::FieldKind;
  fs::path out = fresh_dir("continuum_tables");
  Result r = run("cubemono continuum --Mmax 12 --tables " + out.string());
  REQUIRE(r.status == 0);
  cubemono::test::NumdiffRules csv_rules;
  csv_rules.separator = ',';
  csv_rules.fields = {{FieldKind::Text},  {FieldKind::Text},         {FieldKind::Text},         {FieldKind::Text},
                      {FieldKind::Number, 0, 0, 5, 2.0},             {FieldKind::Number, 0, 0.8, -1, 0, false},
                      {FieldKind::Number, 1e-9}, {FieldKind::Number, 1e-9}, {FieldKind::Number, 1e-4}, {FieldKind::Text}};
  cubemono::test::NumdiffRules tex_rules;
  tex_rules.separator = '&';
  tex_rules.fields = {{FieldKind::Text}, {FieldKind::Text}, {FieldKind::Mixed, 1e-9}, {FieldKind::Mixed, 1e-9}, {FieldKind::Text}};
  for (const auto& [name, rules] : {std::pair{"continuum_lll.tex", tex_rules}, std::pair{"continuum_lll.csv", csv_rules}}) {
    INFO(name);
    // The line naming the generating commit aside (test::without_provenance).
    const auto diffs = cubemono::test::numdiff(
        cubemono::test::without_provenance(cubemono::test::read_file(std::string(CUBEMONO_SOURCE_DIR) + "/tables/" + name)),
        cubemono::test::without_provenance(cubemono::test::read_file((out / name).string())), rules);
    for (const std::string& d : diffs) INFO(d);
    CHECK(diffs.empty());
  }
  std::istringstream csv(cubemono::test::read_file((out / "continuum_lll.csv").string()));
  std::string line;
  std::getline(csv, line);
  int means = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    REQUIRE(f.size() >= 9);
    INFO(line);
    // at_finest_Nd is printed to the decade above ten times its bound (format.h, supported_unit):
    // its last digit's unit is at least ten times the bound as printed (rounded up onto the 1-2-5
    // grid, at most to that decade), and no finer digit is shown. The bound is two residuals at most, each below the solver's target 1e-12 ||H||
    // (||H|| <= 16 (N_d - 1)^2 = 102400 at N_d = 81).
    const double bound = std::stod(f[5]);
    CHECK(bound > 0);
    CHECK(bound <= 2 * 1e-12 * 102400 * 2.5);  // 2.5: the grid's widest step, 2 -> 5
    CHECK((f[5][0] == '1' || f[5][0] == '2' || f[5][0] == '5'));
    if (f[4] != "0") {
      const std::size_t e = f[4].find('e'), point = f[4].find('.');
      const int decimals = point == std::string::npos ? 0 : static_cast<int>(e - point - 1);
      const double unit = std::pow(10.0, std::stoi(f[4].substr(e + 1)) - decimals);
      CHECK(unit >= 10 * bound * (1 - 1e-12));
      CHECK(unit <= 100 * bound);
    }
    // The continuum value has the last place of its error bar's second digit.
    if (f[6] != "0" && f[1] == "splitting") {
      const std::size_t e6 = f[6].find('e'), p6 = f[6].find('.');
      const int d6 = p6 == std::string::npos ? 0 : static_cast<int>(e6 - p6 - 1);
      CHECK(std::pow(10.0, std::stoi(f[6].substr(e6 + 1)) - d6) == Approx(std::pow(10.0, std::stoi(f[7].substr(f[7].find('e') + 1)) - 1)));
    }
    if (f[1] != "mean_minus_B") continue;
    ++means;
    CHECK(std::abs(std::stod(f[6])) <= 2 * std::stod(f[7]));
  }
  CHECK(means == 13);
  fs::remove_all(out);
}
