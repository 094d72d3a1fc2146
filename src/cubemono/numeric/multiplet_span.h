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

/// An orthonormal N x d basis of span{w v : w a word in `generators`}, breadth first: each basis
/// vector found so far times each generator, its part outside the span so far (Gram-Schmidt,
/// twice) a new direction when its squared norm exceeds 1e-8 of the image's (no direction is
/// amplified by more than 10^4), in the span when below 1e-12 of it. Once every basis vector has
/// been taken times every generator the span is invariant. Since v lies exactly in the row (the
/// sector basis is exact), what leaves the multiplet is rounding, not the solver's residual.
/// Work: d x (number of generators) sparse products (row-major generators: each a gather) and projections of length N, no Gram
/// matrix of all the candidates. \throws std::logic_error if the images span fewer or more than
/// d directions, or an image is neither in the span nor clearly out of it (v is then in no such
/// row).
Eigen::MatrixXcd multiplet_span(const Eigen::VectorXcd& v, const std::vector<Eigen::SparseMatrix<std::complex<double>, Eigen::RowMajor>>& generators,
                                int d);

}  // namespace cubemono
