// cubemono as a test oracle (analysis/oracle.h): a small dense solver of its own finds the lowest
// eigenvalues of the N_d = 4, M = 2 Hamiltonian; the oracle accepts them, and catches a dropped
// partner of a multiplet.
#include <iostream>
#include <memory>

#include <Eigen/Dense>

#include "cubemono/analysis/oracle.h"

int main() {
  using namespace cubemono;
  const int nd = 4;
  const long M = 2;
  const GaugeField f = gauge_field(Rational(M), nd);
  const Eigen::MatrixXcd h = Eigen::MatrixXcd(build_hamiltonian(f));
  const Eigen::VectorXd all = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(h, Eigen::EigenvaluesOnly).eigenvalues();
  // The two lowest multiplets, as the solver sees them: eigenvalues closer than 1e-6 are partners
  // (||H|| ~ 100 here: far above the dense solver's rounding, about 1e-13, and far below the gaps).
  std::vector<double> lowest;
  int multiplets = 0;
  for (Eigen::Index i = 0; i < all.size(); ++i) {
    if (i == 0 || all[i] - all[i - 1] > 1e-6) ++multiplets;
    if (multiplets > 2) break;
    lowest.push_back(all[i]);
  }
  const OracleReport good = compare_with_spectrum(lowest, M, nd, HamiltonianKind::Continuum, 0);
  std::vector<double> dropped = lowest;
  dropped.erase(dropped.begin() + 1);  // a partner of the lowest T1
  const OracleReport bad = compare_with_spectrum(dropped, M, nd, HamiltonianKind::Continuum, 0);
  std::cout << "dense solver: " << verdict_name(good.verdict()) << "; with a partner dropped: "
            << verdict_name(bad.verdict()) << " (" << bad.missing << " missing)\n";
  return good.consistent() && !bad.consistent() && bad.missing == 1 ? 0 : 1;
}
