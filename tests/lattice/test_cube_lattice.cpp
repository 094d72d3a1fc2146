#include <set>

#include "cubemono/lattice/cube_lattice.h"
#include "cubemono/output/lattice_report.h"
#include "test_support.h"

using namespace cubemono;

TEST_CASE("lattice structure for N_d = 2..14: counts, Euler, coordination, outward plaquettes", "[cube_lattice]") {
  for (int nd = 2; nd <= 14; ++nd) {
    CubeLattice l = cube_lattice(nd);
    const CheckList checks = lattice_structure_checks(l);
    CHECK(checks.size() == 6u);  // a list that came back empty would pass the loop
    for (const Check& c : checks.checks()) {
      INFO("N_d = " << nd << ": " << c.name << " " << c.detail);
      CHECK(c.holds());
    }
  }
}

TEST_CASE("site_index agrees with a brute-force enumeration in (z, y, x) order", "[cube_lattice]") {
  for (int nd : {2, 3, 6}) {
    CubeLattice l = cube_lattice(nd);
    const int n = l.n;
    int k = 0;
    for (int Z = 0; Z <= n; ++Z)
      for (int Y = 0; Y <= n; ++Y)
        for (int X = 0; X <= n; ++X) {
          bool surface = X == 0 || Y == 0 || Z == 0 || X == n || Y == n || Z == n;
          if (!surface) {
            CHECK(l.site_index(X, Y, Z) == -1);
            continue;
          }
          CHECK(l.site_index(X, Y, Z) == k);
          CHECK(l.sites[k] == std::array<int, 3>{X, Y, Z});
          ++k;
        }
    CHECK(k == 6 * nd * nd - 12 * nd + 8);
    CHECK(l.site_index(-1, 0, 0) == -1);
    CHECK(l.site_index(0, 0, n + 1) == -1);
  }
}

TEST_CASE("links are all surface nearest-neighbour pairs, found a second way", "[cube_lattice]") {
  CubeLattice l = cube_lattice(5);
  std::set<std::pair<int, int>> brute;
  for (std::size_t i = 0; i < l.sites.size(); ++i)
    for (std::size_t j = i + 1; j < l.sites.size(); ++j) {
      int d = 0;
      for (int a = 0; a < 3; ++a) d += std::abs(l.sites[i][a] - l.sites[j][a]);
      if (d == 1) brute.insert({static_cast<int>(i), static_cast<int>(j)});
    }
  std::set<std::pair<int, int>> listed;
  for (const auto& e : l.links) listed.insert({std::min(e[0], e[1]), std::max(e[0], e[1])});
  CHECK(listed == brute);
  CHECK(listed.size() == l.links.size());
}

TEST_CASE("site table export: CSV and JSON with exact coordinates", "[cube_lattice]") {
  CubeLattice l = cube_lattice(3);
  std::string csv = site_table_csv(l);
  CHECK(csv.rfind("index,face,x,y,z\n0,1,-1/2,-1/2,-1/2\n", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 27);  // header + 26 sites
  CHECK(csv.find("\n25,0,1/2,1/2,1/2\n") != std::string::npos);
  std::string json = site_table_json(l);
  CHECK(json.find("\"x\": \"0\"") != std::string::npos);
}

TEST_CASE("cube_lattice rejects N_d outside 2..kMaxNd, naming it", "[cube_lattice]") {
  CHECK_THROWS_WITH(cube_lattice(1), Catch::Contains("got 1"));
  CHECK_THROWS_AS(cube_lattice(kMaxNd + 1), std::invalid_argument);
}
