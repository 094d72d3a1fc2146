#include "cubemono/output/lattice_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace cubemono {

namespace {
// X/n - 1/2 as an exact string.
std::string coordinate(int X, int n) { return to_string(make_rational(2 * X - n, 2 * n)); }
}  // namespace


std::string site_table_csv(const CubeLattice& l) {
  std::string out = "index,face,x,y,z\n";
  for (std::size_t i = 0; i < l.sites.size(); ++i) {
    const auto& s = l.sites[i];
    out += std::to_string(i) + "," + std::to_string(l.home_face[i]) + "," + coordinate(s[0], l.n) + "," +
           coordinate(s[1], l.n) + "," + coordinate(s[2], l.n) + "\n";
  }
  return out;
}



std::string site_table_json(const CubeLattice& l) {
  nlohmann::ordered_json j;
  j["Nd"] = l.nd;
  j["order"] = "lexicographic in (z, y, x); coordinates exact, corners at +-1/2";
  j["faces"] = {"z=+1/2", "z=-1/2", "y=-1/2", "x=+1/2", "y=+1/2", "x=-1/2"};
  j["sites"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < l.sites.size(); ++i) {
    const auto& s = l.sites[i];
    j["sites"].push_back({{"index", i},
                          {"face", l.home_face[i]},
                          {"x", coordinate(s[0], l.n)},
                          {"y", coordinate(s[1], l.n)},
                          {"z", coordinate(s[2], l.n)}});
  }
  return j.dump(1) + "\n";
}



std::string matrix_market(const SparseComplex& h, const std::string& comment) {
  std::vector<std::string> lines;
  std::size_t count = 0;
  std::string body;
  char buf[128];
  for (int col = 0; col < h.outerSize(); ++col)
    for (SparseComplex::InnerIterator it(h, col); it; ++it) {
      if (it.row() < it.col()) continue;
      std::snprintf(buf, sizeof buf, "%ld %ld %.17g %.17g\n", static_cast<long>(it.row() + 1), static_cast<long>(it.col() + 1),
                    it.value().real(), it.value().imag());
      body += buf;
      ++count;
    }
  std::string out = "%%MatrixMarket matrix coordinate complex hermitian\n";
  for (std::size_t start = 0; start <= comment.size();) {
    std::size_t end = comment.find('\n', start);
    if (end == std::string::npos) end = comment.size();
    out += "% " + comment.substr(start, end - start) + "\n";
    start = end + 1;
  }
  out += std::to_string(h.rows()) + " " + std::to_string(h.cols()) + " " + std::to_string(count) + "\n";
  return out + body;
}



std::string hamiltonian_phase_table(const GaugeField& f) {
  const CubeLattice& l = *f.lattice;
  std::string out =
      "# H_row,col = -(N_d-1)^2 exp(-i pi theta_over_pi) for neighbours; H_ii = (N_d-1)^2 deg(i); 1-based, row > col\n"
      "row,col,theta_over_pi\n";
  for (std::size_t e = 0; e < l.links.size(); ++e) {
    int i = l.links[e][0], j = l.links[e][1];  // i < j always (links point along +axis)
    // Entry (row = j, col = i) carries theta_ji = -theta_ij.
    out += std::to_string(j + 1) + "," + std::to_string(i + 1) + "," +
           to_string(f.phase_over_pi(reduce_phase(-f.theta[e], f.D))) + "\n";
  }
  return out;
}

}  // namespace cubemono
