#pragma once
/// \file hamiltonian.h
/// The lattice Hamiltonians of the paper as sparse complex Hermitian matrices (Eigen), built from
/// the exact gauge field so that they inherit its proofs. With A_U the magnetic adjacency,
/// (A_U)_ij = exp(-i theta_ij) for neighbours (see gauge_field.h) and D the degree:
///   Continuum:  H = (N_d-1)^2 (D - A_U)   the finite-difference -(grad - iA)^2 (Secs. IV, V)
///   Hofstadter: H = -A_U                  the pure magnetic hopping matrix (Sec. VI)
///   Onsite:     H = D - A_U               hopping with the onsite terms 4 (3 at corners) restored
/// The double-precision entries are cos/sin of exact rational multiples of pi, each rounded once.
#include <complex>
#include <string>

#include <Eigen/SparseCore>

#include "cubemono/lattice/gauge_field.h"
#include "cubemono/lattice/gauge_rotation.h"

namespace cubemono {

enum class HamiltonianKind { Continuum, Hofstadter, Onsite };

using SparseComplex = Eigen::SparseMatrix<std::complex<double>>;

/// exp(i pi k / D) in double precision, with k reduced first so the argument lies in [0, 2pi).
std::complex<double> unit_phase(long long k, long long D);

/// unit_phase of every entry: a gauge-modified operator's site phases exp(i pi chi(r) / D).
std::vector<std::complex<double>> unit_phases(const std::vector<long long>& k, long long D);

/// The entry rule of `kind`, shared by every builder of H (double precision here, MPFR in the
/// cross-check): the diagonal is scale * degree when `diagonal`, the entry (i, j) of a link i -> j
/// is -scale exp(-i pi theta_ij / D) and (j, i) its conjugate.
struct HamiltonianRule {
  long scale = 1;         // (N_d - 1)^2 for the continuum H, 1 for the hopping matrices
  bool diagonal = true;   // false for the pure hopping (Hofstadter) matrix
};
HamiltonianRule hamiltonian_rule(const CubeLattice& l, HamiltonianKind kind);

/// "continuum", "hofstadter" or "onsite" (the names the reports and the command line use).
std::string hamiltonian_kind_name(HamiltonianKind k);
/// The kind of that name (the inverse of hamiltonian_kind_name).
/// \throws std::invalid_argument "'<name>' is not continuum, hofstadter or onsite".
HamiltonianKind parse_hamiltonian_kind(const std::string& name);

SparseComplex build_hamiltonian(const GaugeField& f, HamiltonianKind kind = HamiltonianKind::Continuum);

/// A gauge-modified rotation as a sparse N x N unitary in double precision:
/// U[R(i), i] = exp(i pi phase[R(i)] / D), i.e. (U psi)(R(i)) = exp(i pi chi(R(i))) psi(i).
SparseComplex operator_matrix(const GaugeField& f, const GaugeRotation& u);
/// The same from the permutation and phases alone (chi(r) = phase[r] / D at the target site r),
/// for operators on any mesh (the surfaces' SurfaceRotation).
SparseComplex phased_permutation_matrix(const std::vector<int>& image, const std::vector<long long>& phase, long long D);


}  // namespace cubemono
