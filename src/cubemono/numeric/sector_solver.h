#pragma once
/// \file sector_solver.h
/// The lowest eigenpairs of H found per symmetry sector: each sector's block B_s^* H B_s is solved
/// by the certified solver of eigensolver.h (its own Sylvester count and deflated restarts), a
/// sector is asked for more pairs until its next eigenvalue lies above the k-th overall, and
/// sectors that are mirror images of one another are solved once.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cubemono/numeric/eigensolver.h"

namespace cubemono {

/// A symmetry sector: an orthonormal basis (N x N_s, sparse) of one eigenspace of a symmetry
/// operator that commutes with H, and that eigenvalue. A sector may be one row of a
/// d-dimensional irrep (multiplicity d): each of its eigenvalues is then a multiplet of d states
/// of H, the sector vector's span under words in `partners` (unitaries commuting with H).
struct Sector {
  Eigen::SparseMatrix<std::complex<double>> basis;  // orthonormal columns spanning the sector
  std::complex<double> eigenvalue;                   // of the symmetry operator on the sector
  double c2x_eigenvalue = 0;                         // of a second, commuting one (+-1), 0: none
  // Optional: a unitary W commuting with H that maps sector `mirror_of` onto this one, so that
  // this sector's spectrum is that sector's and its eigenvectors are W times those. -1: none.
  int mirror_of = -1;
  Eigen::SparseMatrix<std::complex<double>> mirror;  // W, N x N, used when mirror_of >= 0
  int multiplicity = 1;                              // states of H per sector eigenvalue
  std::string irrep;                                 // the irrep whose row this is ("": none)
  // Used when multiplicity > 1; row-major, so that an image W v is a gather (multiplet_span).
  std::shared_ptr<const std::vector<Eigen::SparseMatrix<std::complex<double>, Eigen::RowMajor>>> partners;

  Sector() = default;
  Sector(const Sector&) = default;
  Sector& operator=(const Sector&) = default;
  // Eigen 3.4's SparseMatrix has no move constructor, so the implicit move would copy `basis` and
  // the N x N `mirror` (tens of MB at N_d = 480) at every move and every reallocation of a
  // vector of sectors; these swap them instead.
  Sector(Sector&& other) noexcept { swap(other); }
  Sector& operator=(Sector&& other) noexcept {
    swap(other);
    return *this;
  }
  void swap(Sector& other) noexcept {
    basis.swap(other.basis);
    std::swap(eigenvalue, other.eigenvalue);
    std::swap(c2x_eigenvalue, other.c2x_eigenvalue);
    std::swap(mirror_of, other.mirror_of);
    mirror.swap(other.mirror);
    std::swap(multiplicity, other.multiplicity);
    irrep.swap(other.irrep);
    partners.swap(other.partners);
  }
};

/// The states of H a set of sectors stands for: the sum of dim x multiplicity (N when they span
/// the space), and the dimensions actually solved (mirrored sectors are not).
std::size_t represented_states(const std::vector<Sector>& sectors);
std::size_t solved_states(const std::vector<Sector>& sectors);

/// B^* H B for a basis B (N x N_s) with few entries per column: column b is B^* (H b_b), summed in
/// a dense accumulator over the rows it touches and written straight into compressed columns.
/// Equal to the sparse product B.adjoint() * H * B up to the order of the floating-point sums.
SparseHermitian sector_hamiltonian(const SparseHermitian& h, const SparseHermitian& basis);

/// At least the k lowest eigenpairs of h, found sector by sector: H_s = B_s^* H B_s is solved by
/// lowest_eigenpairs with `sector_block` as block size, each sector is asked for more pairs until
/// its next (unreturned, converged) eigenvalue lies above the k-th overall (cluster completed),
/// and the union is returned in ascending order with sector_of[i] naming the sector of pair i.
/// The sectors must be orthogonal and together span the space (checked by dimension, counting
/// each irrep row's multiplicity); a row's pairs come out as whole multiplets (multiplet_span).
struct SectorResult {
  EigenResult result;           // merged pairs (vectors in the full space), as from lowest_eigenpairs
  std::vector<int> sector_of;   // sector index of each returned pair
  std::vector<EigenResult> per_sector;  // what each sector returned (its own checks)
};
SectorResult lowest_eigenpairs_in_sectors(const SparseHermitian& h, const std::vector<Sector>& sectors, std::size_t k,
                                          const EigenOptions& options = {}, std::size_t sector_block = 1);

/// Every eigenpair of h, sector by sector: each sector's B^* H B densely, a mirrored sector's pairs
/// W times its source's. The sectors' dimensions are about N/k, so the dense solves cost about k^2
/// less than the whole matrix's. Values ascending, vectors those of the whole space (N x N), in the
/// same order; status NotConverged (with the sector named) if a dense solve fails.
/// \throws std::invalid_argument when the sectors' dimensions do not add up to N.
EigenResult all_eigenpairs_in_sectors(const SparseHermitian& h, const std::vector<Sector>& sectors);

}  // namespace cubemono
