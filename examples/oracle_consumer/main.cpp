// Another solver (here: a small dense one) checked by cubemono's oracle: its complete list passes,
// and the same list with one partner of a multiplet dropped is caught.
#include <iostream>
#include <memory>
#include <Eigen/Dense>
#include "cubemono/analysis/oracle.h"

int main() {
  using namespace cubemono;
  const GaugeField f = gauge_field(Rational(4), 6);
  const Eigen::MatrixXcd h(build_hamiltonian(f));
  const Eigen::VectorXd w = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(h, Eigen::EigenvaluesOnly).eigenvalues();
  std::vector<double> mine(w.data(), w.data() + 5);  // the lowest Landau level: T2 (3) + E (2)
  const OracleReport complete = compare_with_spectrum(mine, 4, 6, HamiltonianKind::Continuum, 0);
  mine.erase(mine.begin() + 1);  // a partner dropped
  const OracleReport dropped = compare_with_spectrum(mine, 4, 6, HamiltonianKind::Continuum, 0);
  std::cout << "complete: " << complete.consistent() << ", dropped partner caught: " << !dropped.consistent() << "\n";
  return complete.consistent() && dropped.missing == 1 ? 0 : 1;
}
