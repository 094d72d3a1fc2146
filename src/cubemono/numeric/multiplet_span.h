#pragma once
/// \file multiplet_span.h
/// A multiplet from one of its vectors: for v in one row of a d-dimensional irrep of a group
/// acting unitarily (and commuting with H), span{U(g) v : g in G} is the whole multiplet and has
/// dimension d exactly (Schur: the map row -> row is the same intertwiner for every copy), so an
/// orthonormal basis of the span of a few words in the generators applied to v gives the d
/// partner states without building any other row.
#include <complex>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

namespace cubemono {

/// An orthonormal N x d basis of span{w v : w a word in `generators`}. The span grows a word
/// length at a time: the candidates [Q, W_1 Q, W_2 Q, ...] are reduced to the eigenvectors of
/// their Gram matrix whose eigenvalues exceed 1e-8 of the largest (a nearly dependent candidate
/// adds nothing, so no direction is amplified by more than 10^4), until there are d; one more
/// step then checks the span is invariant: its (d+1)-th Gram eigenvalue must be below 1e-12 of
/// the largest. Since v lies exactly in the row (the sector basis is exact), what leaves the
/// multiplet is rounding, not the solver's residual. \throws std::logic_error if d directions
/// are not reached within 8 steps or the span is not invariant (v is then in no such row).
Eigen::MatrixXcd multiplet_span(const Eigen::VectorXcd& v, const std::vector<Eigen::SparseMatrix<std::complex<double>>>& generators,
                                int d);

}  // namespace cubemono
