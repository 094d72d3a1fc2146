#pragma once
/// \file supernodal_ldlt.h
/// Internal to the eigensolver (not installed): a supernodal LDL^H factorization without pivoting
/// of a sparse Hermitian matrix A - shift I, for shift-invert Lanczos (A - sigma positive definite)
/// and for Sylvester's count (A - tau indefinite), which needs the pivots' signs.
///
/// The maths. A = L D L^H with L unit lower triangular and D real diagonal, computed column block
/// by column block (left-looking): the columns of L that share one row pattern below their
/// diagonal block (a supernode) are stored as one dense column-major panel, so the updates
/// L_S -= L_{S,d} D_d L_{S,d}^H from each earlier supernode d are dense matrix products (Eigen's
/// blocked GEMM, BLAS-3 speed without an external BLAS) and the panel itself is factored by a
/// blocked dense LDL^H. Without pivoting, D's signs are the inertia of L D L^H by Sylvester's law,
/// and the rounding obeys the same componentwise bound as the simplicial algorithm (Higham,
/// Accuracy and Stability, Thm 10.3 and Sec. 11.1: every entry is a_ij minus one inner product,
/// whatever the order or blocking of its terms), with the inner product's length at most the
/// number of nonzeros in a row of L (zero terms are exact), which `max_row_count` returns.
///
/// The symbolic analysis takes A's pattern (both triangles stored) in a fill-reducing order made
/// by the caller, postorders its elimination tree (an equivalent order: the same fill), finds the
/// fundamental supernodes (a chain j -> j+1 of the tree whose column counts fall by one), and merges
/// a supernode into its parent while the explicit zeros this adds stay few (the relaxed
/// amalgamation rules of CHOLMOD's cholmod_super: 4/16/48 columns at 80%/10%/5% zeros).
#include <complex>
#include <cstddef>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

namespace cubemono::detail {

class SupernodalLDLT {
 public:
  using Complex = std::complex<double>;
  using Sparse = Eigen::SparseMatrix<Complex>;

  /// Symbolic analysis of a's pattern (a Hermitian, both triangles stored, square).
  void analyze(const Sparse& a);
  /// Numeric factorization of a - shift I (a with the analyzed pattern); false when a pivot is
  /// zero or not finite (the factor is then unusable).
  bool factorize(const Sparse& a, double shift);
  /// b <- (a - shift I)^{-1} b, in a's order, up to four columns per pass over L. Uses the object's
  /// workspace: one thread at a time per factor.
  void solve_in_place(Eigen::MatrixXcd& b) const;

  /// D, in the factor's (postordered) order; its signs are the inertia.
  const Eigen::VectorXd& d() const { return d_; }
  long negative_pivots() const;
  /// max_i (|L| |D| |L^H| 1)_i, the scale of the backward-error bound.
  double magnitude_row_max() const;
  /// The largest number of stored entries (diagonal included) in a row of L: the length of the
  /// longest inner product the factorization forms.
  std::size_t max_row_count() const { return max_row_count_; }
  /// Entries stored for L (amalgamation zeros and the diagonal blocks' unused upper part included).
  std::size_t stored_entries() const { return values_.size(); }
  std::size_t supernodes() const { return first_.empty() ? 0 : first_.size() - 1; }
  /// The factor's order relative to its input (the postorder): L D L^H = Q (a - shift) Q^T.
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> postorder() const;
  /// L (unit diagonal included, amalgamation zeros left out), in the factor's order: for checks.
  Sparse unit_lower() const;

 private:
  template <int m>
  void solve_columns(Eigen::MatrixXcd& b, Eigen::Index first) const;  // columns first .. first + m - 1

  Eigen::Index n_ = 0;
  std::vector<int> old_of_;             // new index -> a's index (the postorder)
  std::vector<int> first_;              // supernode s holds columns first_[s] .. first_[s+1]-1
  std::vector<std::size_t> row_start_;  // supernode s's rows are rows_[row_start_[s] ..]
  std::vector<int> rows_;               // sorted; each supernode's own columns come first
  std::vector<std::size_t> value_start_;  // s's panel (rows x columns, column-major) in values_
  std::vector<int> super_of_;           // column -> supernode
  std::vector<std::ptrdiff_t> scatter_; // a's stored entry k -> its place in values_ (-1: upper)
  std::vector<std::ptrdiff_t> diagonal_;  // column j -> its diagonal entry in values_
  // Aligned to Eigen's widest packet: Eigen's products peel their first entries by the address's
  // alignment, so an allocation aligned differently from run to run would round differently.
  std::vector<Complex, Eigen::aligned_allocator<Complex>> values_;
  Eigen::VectorXd d_;
  std::size_t max_row_count_ = 0;
  std::size_t max_rows_ = 0;              // the longest row pattern of a supernode
  mutable std::vector<Complex, Eigen::aligned_allocator<Complex>> work_, buffer_;  // the solve's workspace, kept across solves
};

}  // namespace cubemono::detail
