#include <cmath>
#include <fstream>
#include <sstream>

#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/output/lattice_report.h"
#include "test_support.h"

using namespace cubemono;

namespace {

// An independent double-precision construction of H = (N_d-1)^2 (D - A_U) straight from the
// paper's formulas: sites from physical coordinates, neighbours by distance, link integrals of
// A_I / A_II by the midpoint rule (exact: A is at most linear along a link), the transition
// Lambda = 3Bs/2 at the far site, s in [0, 4) with the seam at x = y = -1/2.
Eigen::MatrixXcd independent_hamiltonian(const CubeLattice& l, double M) {
  const double B = M * M_PI / 3.0, h = 1.0 / l.n;
  const std::size_t N = l.sites.size();
  std::vector<std::array<double, 3>> r(N);
  for (std::size_t i = 0; i < N; ++i)
    for (int a = 0; a < 3; ++a) r[i][a] = l.sites[i][a] * h - 0.5;
  auto near = [](double a, double b) { return std::abs(a - b) < 1e-12; };
  auto s_of = [&](const std::array<double, 3>& p) {
    if (near(p[1], -0.5)) return p[0] + 0.5;
    if (near(p[0], 0.5)) return 1.5 + p[1];
    if (near(p[1], 0.5)) return 2.5 - p[0];
    return 3.5 - p[1];
  };
  auto potential = [&](const std::array<double, 3>& p, bool gauge_one) -> std::array<double, 3> {
    if (gauge_one && near(p[2], 0.5)) return {-B * p[1] / 2, B * p[0] / 2, 0};
    if (!gauge_one && near(p[2], -0.5)) return {B * p[1] / 2, -B * p[0] / 2, 0};
    double a = gauge_one ? (0.5 - p[2]) * B + B / 4 : -((p[2] + 0.5) * B + B / 4);
    std::array<double, 3> shat = near(p[1], -0.5) ? std::array<double, 3>{1, 0, 0}
                                 : near(p[0], 0.5) ? std::array<double, 3>{0, 1, 0}
                                 : near(p[1], 0.5) ? std::array<double, 3>{-1, 0, 0}
                                                   : std::array<double, 3>{0, -1, 0};
    return {a * shat[0], a * shat[1], a * shat[2]};
  };
  Eigen::MatrixXcd H = Eigen::MatrixXcd::Zero(N, N);
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) {
      double d = 0;
      for (int a = 0; a < 3; ++a) d += std::abs(r[i][a] - r[j][a]);
      if (!near(d, h)) continue;
      bool gi = r[i][2] >= -1e-12, gj = r[j][2] >= -1e-12;
      std::array<double, 3> mid;
      for (int a = 0; a < 3; ++a) mid[a] = (r[i][a] + r[j][a]) / 2;
      // A horizontal link on the top or bottom edge is evaluated on the top/bottom face.
      if (near(r[i][2], r[j][2])) mid[2] = r[i][2];
      std::array<double, 3> A = potential(mid, gi);
      double theta = 0;
      for (int a = 0; a < 3; ++a) theta += A[a] * (r[j][a] - r[i][a]);
      if (gi && !gj) theta -= 1.5 * B * s_of(r[j]);
      if (!gi && gj) theta += 1.5 * B * s_of(r[j]);
      H(i, j) = -static_cast<double>(l.n * l.n) * std::exp(std::complex<double>(0, -theta));
      H(i, i) += static_cast<double>(l.n * l.n);
    }
  return H;
}

// Reads a "coordinate complex hermitian" Matrix Market stream (lower triangle) into a dense matrix.
Eigen::MatrixXcd read_matrix_market(std::istream& in, long* stored = nullptr) {
  std::string line;
  std::getline(in, line);
  REQUIRE(line == "%%MatrixMarket matrix coordinate complex hermitian");
  while (in.peek() == '%') std::getline(in, line);
  long rows, cols, nnz;
  in >> rows >> cols >> nnz;
  Eigen::MatrixXcd m = Eigen::MatrixXcd::Zero(rows, cols);
  for (long k = 0; k < nnz; ++k) {
    long i, j;
    double re, im;
    in >> i >> j >> re >> im;
    CHECK(i >= j);
    m(i - 1, j - 1) = {re, im};
    if (i != j) m(j - 1, i - 1) = {re, -im};
  }
  if (stored) *stored = nnz;
  return m;
}

}  // namespace

TEST_CASE("H equals an independent construction from the continuum formulas", "[hamiltonian]") {
  for (int nd : {2, 3, 6, 9}) {
    CubeLattice l = cube_lattice(nd);
    for (long M : {0L, 1L, 4L, 13L}) {
      GaugeField f = gauge_field(l, Rational(M));
      Eigen::MatrixXcd exact = Eigen::MatrixXcd(build_hamiltonian(f));
      Eigen::MatrixXcd independent = independent_hamiltonian(l, static_cast<double>(M));
      // Both round each phase once; entries are of size (N_d-1)^2, so 1e-12 relative is ample.
      double err = (exact - independent).cwiseAbs().maxCoeff() / (l.n * l.n);
      INFO("N_d = " << nd << ", M = " << M << ", max relative entry error " << err);
      CHECK(err < 1e-12);
    }
  }
}

TEST_CASE("H is Hermitian, and the Hofstadter and onsite variants differ by the diagonal", "[hamiltonian]") {
  CubeLattice l = cube_lattice(5);
  GaugeField f = gauge_field(l, Rational(3));
  SparseComplex h = build_hamiltonian(f);
  CHECK((Eigen::MatrixXcd(h) - Eigen::MatrixXcd(h).adjoint()).cwiseAbs().maxCoeff() == 0.0);
  Eigen::MatrixXcd hop = Eigen::MatrixXcd(build_hamiltonian(f, HamiltonianKind::Hofstadter));
  Eigen::MatrixXcd onsite = Eigen::MatrixXcd(build_hamiltonian(f, HamiltonianKind::Onsite));
  CHECK((Eigen::MatrixXcd(h) / 16.0 - onsite).cwiseAbs().maxCoeff() < 1e-15);
  Eigen::MatrixXcd diag = onsite - hop;
  std::vector<int> deg = coordination(l);
  for (std::size_t i = 0; i < deg.size(); ++i) CHECK(diag(i, i) == std::complex<double>(deg[i], 0));
  CHECK(hop.diagonal().cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("exact cardinal phases come out exactly", "[hamiltonian]") {
  CHECK(unit_phase(0, 7) == std::complex<double>(1, 0));
  CHECK(unit_phase(7, 7) == std::complex<double>(-1, 0));
  CHECK(unit_phase(-7, 14) == std::complex<double>(0, -1));
  CHECK(std::abs(unit_phase(1, 3) - std::complex<double>(0.5, std::sqrt(3.0) / 2)) < 1e-15);
}

TEST_CASE("Matrix Market text parses back to the same matrix", "[hamiltonian]") {
  CubeLattice l = cube_lattice(4);
  GaugeField f = gauge_field(l, Rational(2));
  SparseComplex h = build_hamiltonian(f);
  std::istringstream in(matrix_market(h, "test\nsecond line"));
  Eigen::MatrixXcd back = read_matrix_market(in);
  CHECK((back - Eigen::MatrixXcd(h)).cwiseAbs().maxCoeff() == 0.0);  // %.17g round-trips doubles
}

TEST_CASE("the exported hamiltonian.mtx matches the independent construction", "[hamiltonian][tools]") {
  const std::string dir = "/tmp/cubemono_export_test_" + std::to_string(Catch::rngSeed());
  const std::string cmd = std::string(CUBEMONO_BIN_DIR) + "/cubemono lattice --Nd 6 --M 5 --export " + dir + " > /dev/null";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(dir + "/hamiltonian.mtx");
  long nnz = 0;
  Eigen::MatrixXcd back = read_matrix_market(in, &nnz);
  CubeLattice l = cube_lattice(6);
  double err = (back - independent_hamiltonian(l, 5.0)).cwiseAbs().maxCoeff() / 25.0;
  INFO("max relative entry error " << err);
  CHECK(err < 1e-12);
  // The sidecar has one exact phase per off-diagonal stored entry.
  std::string phases = test::read_file(dir + "/hamiltonian_phases.csv");
  CHECK(static_cast<long>(std::count(phases.begin(), phases.end(), '\n')) == 2 + static_cast<long>(l.links.size()));
  CHECK(nnz == static_cast<long>(l.links.size() + l.sites.size()));
  std::system(("rm -rf " + dir).c_str());
}
