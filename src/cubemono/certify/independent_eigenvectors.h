#pragma once
/// \file independent_eigenvectors.h
/// The checker's own approximate eigenvectors of the lowest states of its own H
/// (independent_lattice.h): a plain shift-invert subspace iteration, X <- (H + I)^{-1} X with a
/// sparse LDL^T of H + I (H is positive semi-definite), orthonormalized, with a Rayleigh-Ritz step
/// each time, until the wanted Ritz pairs' residuals stop falling (the floor of double precision). It
/// shares nothing with the generator's sector solver; its results are only hints for the proof in
/// ball arithmetic (ball/level_proof.h), which trusts none of it: a poor vector gives a wide ball.
///
/// Manifolds: consecutive Ritz values closer than the sum of their residuals plus 100 eps ||H||
/// are one manifold (Weyl: two computed values of one exact eigenvalue differ by no more).
#include <vector>

#include <Eigen/Dense>

#include "cubemono/certify/independent_lattice.h"

namespace cubemono::checker {

struct IndependentSpectrum {
  Eigen::VectorXd values;                   // the lowest `wanted` Ritz values, ascending
  Eigen::VectorXd residuals;                // ||H x - theta x|| of each
  std::vector<Eigen::MatrixXcd> manifolds;  // bases of the consecutive manifolds that hold them
  std::vector<int> degeneracies;
  bool converged = false;
  int iterations = 0;
};

/// The lowest `wanted` eigenpairs of the lattice's H, grouped into manifolds (the last manifold is
/// completed if `wanted` cuts it, so the degeneracies may add up to more).
IndependentSpectrum independent_lowest_states(const IndependentLattice& l, int wanted);

}  // namespace cubemono::checker
