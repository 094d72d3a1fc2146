#pragma once
/// \file hermitian.h
/// Exact lattice operators as balls: a sparse Hermitian matrix whose entries are integers times
/// exp(i pi k / D) (the magnetic Hamiltonians: every link phase is an exact rational multiple of
/// pi), and the gauge-modified rotations (U x)(R(i)) = exp(i pi chi(R(i)) / D) x(i). Each phase is
/// evaluated once as a ball by Arb (arb_sin_cos_pi_fmpq: sin and cos of a rational multiple of pi,
/// enclosed to the working precision), so the matrices are known to 2^-prec, and every product
/// with them is a ball that contains the exact product.
#include <complex>
#include <map>
#include <vector>

#include <Eigen/Dense>

#include "cubemono/ball/arb.h"

namespace cubemono::ball {

/// exp(i pi k / D) for integers k, each computed once.
class PhaseTable {
 public:
  PhaseTable(long long D, slong prec);
  long long denominator() const { return D_; }
  slong precision() const { return prec_; }
  /// exp(i pi k / D) (k reduced mod 2D).
  const Acb& operator()(long long k);

 private:
  long long D_;
  slong prec_;
  std::map<long long, Acb> cache_;
};

/// A Hermitian matrix in compressed rows (both triangles stored), entries as balls.
class HermitianBallMatrix {
 public:
  /// An n x n matrix with no entries yet.
  HermitianBallMatrix(int n, slong prec);
  int size() const { return n_; }
  slong precision() const { return prec_; }
  /// Adds a real diagonal entry (an integer).
  void add_diagonal(int i, long value);
  /// Adds H_ij = c exp(i pi k / D) and its mirror H_ji = conj(H_ij) (i != j).
  void add_pair(int i, int j, long c, long long k, PhaseTable& phases);
  /// The same with a real coefficient given as a ball (a surface's -4 n^2 / sqrt(k_i k_j)).
  void add_pair(int i, int j, const Arb& c, long long k, PhaseTable& phases);
  /// Freezes the rows (sorted by column); no entries can be added after.
  void finish();

  /// y = H x for a double matrix x (N x m): a ball for every entry.
  void multiply(const Eigen::MatrixXcd& x, AcbVector& y) const;
  /// The entries of row i: columns and values, in increasing column order (after finish()).
  const std::vector<int>& columns(int i) const { return columns_[static_cast<std::size_t>(i)]; }
  const std::vector<Acb>& values(int i) const { return values_[static_cast<std::size_t>(i)]; }
  /// Gershgorin's bound on |lambda| for every eigenvalue (an upper bound).
  double norm_bound() const;

 private:
  void add_entry_pair(int i, int j, Acb z);  // H_ij = z, H_ji = conj(z)
  int n_;
  slong prec_;
  bool finished_ = false;
  std::vector<std::vector<int>> columns_;
  std::vector<std::vector<Acb>> values_;
};

/// A gauge-modified rotation as a matrix of balls: U e_i = exp(i pi phase[image[i]] / D) e_image[i].
struct PhasePermutation {
  std::vector<int> image;               // R(i)
  std::vector<long long> phase;         // chi(R(i)) over D, indexed by the target site
};

}  // namespace cubemono::ball
