#pragma once
/// \file c4_eigenbasis.h
/// A manifold's basis rotated into eigenvectors of the gauge-modified C4 (the rotation by pi/2
/// about +z): W Q with Q from the Schur form of C = W^* U_4 W. C is unitary (W spans an invariant
/// subspace of U_4 to the solver's accuracy), hence normal, so its Schur form is diagonal up to
/// that accuracy and Q is unitary even where eigenvalues repeat (a merged manifold).
#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "cubemono/lattice/gauge_rotation.h"

namespace cubemono {

struct C4Eigenbasis {
  Eigen::MatrixXcd basis;                   // N x d, orthonormal columns, each a C4 eigenvector
  std::vector<std::complex<double>> lambda; // the C4 eigenvalue of each column
  double off_diagonal = 0;                  // ||strict upper part of the Schur form||_F: how far from exact
};

/// \pre w has orthonormal columns spanning a C4-invariant subspace (a manifold's basis), and c4 is
/// gauge_generators(f).first.
C4Eigenbasis c4_eigenbasis(const GaugeField& f, const GaugeRotation& c4, const Eigen::MatrixXcd& w);

/// The same for any unitary U given by its action uw = U w on the basis (a surface's rotations):
/// the eigenbasis of C = W^* U W, by the same Schur form.
C4Eigenbasis rotation_eigenbasis(const Eigen::MatrixXcd& w, const Eigen::MatrixXcd& uw);

}  // namespace cubemono
