#pragma once
/// \file spectrum.h
/// The double-precision spectrum of the lattice Hamiltonians, grouped into manifolds and labelled
/// by irreps of O (M even) or 2O (M odd) through the traces of the exact gauge-modified
/// rotations restricted to each manifold (paper Secs. IV-VI).
///
/// Manifolds: consecutive eigenvalues closer than the solver's cluster tolerance
/// (1e-10 ||H||, a hundred times the residual target: degenerate partners agree to within two
/// residuals, Hermitian perturbation theory) form one manifold. Splittings below it are beyond
/// double precision at this matrix scale and are reported merged, with a compound label.
///
/// Labels: chi(C) = tr(W^* U_C W) on the manifold's orthonormal basis W, n_Gamma = (1/|G|)
/// sum_C |C| chi_Gamma(C) chi(C). The bound on |chi - chi_exact| is 2 d sin(Theta) plus rounding,
/// sin(Theta) <= ||H W - W Lambda||_F / gap (Davis-Kahan), and |n_Gamma error| <= that bound
/// (Cauchy-Schwarz: (1/|G|) sum |chi_Gamma| <= 1). A manifold is labelled only if every n_Gamma
/// is within the bound of a non-negative integer, the dimensions add up and the irreps have the
/// parity of M; otherwise it is "unresolved", with its traces. Accepting means: each computed
/// n_Gamma lies within the bound of an integer, and the bound is below 1/2, so that integer is the
/// exact multiplicity.
/// Near-degenerate neighbours (gap < 1e-3 max(1, |E|), e.g. M = 4 at N_d = 18: T2 at 4.175 and E
/// at 4.176) are still separate manifolds when the gap exceeds the cluster tolerance: each gets
/// its own label, certified by its bound, and is flagged near_degenerate with the gap.
#include <complex>
#include <string>
#include <vector>

#include "eigensolver/eigensolver.h"
#include "gauge_rotation/gauge_rotation.h"
#include "hamiltonian/hamiltonian.h"

namespace cubemono {

enum class SolverMethod { Sectors, Full };

struct SpectrumOptions {
  HamiltonianKind kind = HamiltonianKind::Continuum;
  SolverMethod method = SolverMethod::Sectors;  // per C4 sector (default) or the full matrix
  EigenOptions eigen;                            // tolerances and block size of the Lanczos runs
  double near_degenerate = 1e-3;                 // relative gap below which neighbours are flagged
};

struct Manifold {
  double energy = 0;                              // mean eigenvalue
  double spread = 0;                              // max - min eigenvalue inside the manifold
  std::size_t degeneracy = 0;                     // number of states
  std::string label;                              // "T1", "E+T2", "2H" or "unresolved"
  std::vector<long> multiplicity;                 // per irrep of the table (empty if unresolved)
  std::vector<std::complex<double>> traces;       // per class of the table
  double label_error_bound = 0;                   // bound on the trace and multiplicity errors
  double max_residual = 0;                        // largest ||H v - E v|| in the manifold
  double gap_below = 0, gap_above = 0;            // to the neighbouring eigenvalues (inf at ends)
  bool near_degenerate = false;                   // a neighbour closer than near_degenerate
  std::string note;                               // why a label is unresolved, if it is
};

struct SpectrumResult {
  int nd = 0;
  long M = 0;
  std::string group;                 // "O" or "2O"
  HamiltonianKind kind = HamiltonianKind::Continuum;
  std::vector<Manifold> manifolds;   // ascending
  EigenResult solver;                // the merged eigenpairs and the solver's report
  std::vector<std::string> irrep_names;
  std::vector<std::string> class_names;
};

/// The four eigenspaces of the gauge-modified C4 (eigenvalues exp(i pi (M/4 + s/2))), each with an
/// orthonormal basis of orbit vectors; sites on the C4 axis form their own one-site orbits.
std::vector<Sector> c4_sectors(const GaugeField& f, const GaugeRotation& c4);

/// The rotation by pi about x conjugates C4 (U_x U_4 U_x^-1 = U_4^-1), so it maps the sector of
/// lambda onto that of conj(lambda) and both have the same spectrum: each such pair is solved
/// once (two of four sectors for odd M, three for even M), the mirror image supplying the
/// partner eigenvectors. Marks the mirrored sectors.
void mirror_conjugate_sectors(const GaugeField& f, const std::vector<GaugeRotation>& ops, std::vector<Sector>& sectors);

/// The C4 sectors of the field, the conjugate pairs marked as mirrors: what the sector solver takes.
/// \pre ops as from gauge_rotations (indexed like 2O).
std::vector<Sector> symmetry_sectors(const GaugeField& f, const std::vector<GaugeRotation>& ops);

/// The lowest `count` manifolds. Asks the solver for more states until `count` complete
/// manifolds are known. \pre M integer. Throws std::invalid_argument for bad arguments, including
/// a problem that would not fit in memory (estimated before allocating anything large).
SpectrumResult lowest_manifolds(int nd, long M, std::size_t count, const SpectrumOptions& options = {});
/// The argument and memory checks of lowest_manifolds alone (throws std::invalid_argument).
void check_spectrum_request(int nd, std::size_t count, const SpectrumOptions& options = {});

/// Labels one manifold given its orthonormal basis and its neighbours' distances.
Manifold label_manifold(const GaugeField& f, const std::vector<GaugeRotation>& ops, const Eigen::MatrixXcd& basis,
                        const Eigen::VectorXd& values, const Eigen::VectorXd& residuals, double gap_below,
                        double gap_above);

std::string hamiltonian_kind_name(HamiltonianKind k);

}  // namespace cubemono
