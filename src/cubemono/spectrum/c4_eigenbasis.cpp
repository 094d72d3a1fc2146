#include "cubemono/spectrum/c4_eigenbasis.h"

#include <Eigen/Eigenvalues>

#include "cubemono/lattice/hamiltonian.h"

namespace cubemono {

C4Eigenbasis c4_eigenbasis(const GaugeField& f, const GaugeRotation& c4, const Eigen::MatrixXcd& w) {
  return rotation_eigenbasis(w, operator_matrix(f, c4) * w);
}

C4Eigenbasis rotation_eigenbasis(const Eigen::MatrixXcd& w, const Eigen::MatrixXcd& uw) {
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
