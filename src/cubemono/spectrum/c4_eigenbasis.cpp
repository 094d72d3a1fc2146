#include "cubemono/spectrum/c4_eigenbasis.h"

#include <Eigen/Eigenvalues>

#include "cubemono/lattice/hamiltonian.h"

namespace cubemono {

C4Eigenbasis c4_eigenbasis(const GaugeField& f, const GaugeRotation& c4, const Eigen::MatrixXcd& w) {
  // U_4 W: (U psi)(R(i)) = exp(i pi phase[R(i)] / D) psi(i).
  Eigen::MatrixXcd uw = Eigen::MatrixXcd::Zero(w.rows(), w.cols());
  for (Eigen::Index i = 0; i < w.rows(); ++i) {
    const int r = c4.image[static_cast<std::size_t>(i)];
    uw.row(r) = unit_phase(c4.phase[static_cast<std::size_t>(r)], f.D) * w.row(i);
  }
  const Eigen::MatrixXcd c = w.adjoint() * uw;
  Eigen::ComplexSchur<Eigen::MatrixXcd> schur(c);
  C4Eigenbasis out;
  out.basis = w * schur.matrixU();
  const Eigen::MatrixXcd& t = schur.matrixT();
  for (Eigen::Index i = 0; i < t.rows(); ++i) out.lambda.push_back(t(i, i));
  out.off_diagonal = t.triangularView<Eigen::StrictlyUpper>().toDenseMatrix().norm();
  return out;
}

}  // namespace cubemono
