#pragma once
/// \file spectrum.h
/// The double-precision spectrum of the lattice Hamiltonians, grouped into manifolds and labelled
/// by irreps of O (M even) or 2O (M odd) through the traces of the exact gauge-modified
/// rotations restricted to each manifold (paper Secs. IV-VI).
///
/// Manifolds: consecutive computed eigenvalues that differ by at most the sum of their residuals
/// (plus 100 eps ||H|| for the rounding of the residuals themselves) form one manifold: each value
/// lies within its residual of an exact eigenvalue (Weyl), so two values of one exact eigenvalue can
/// differ by no more, and neighbours farther apart are resolved, whatever ||H|| (M = 4 at N_d = 160:
/// T2 and E, 1.3e-5 apart, residuals about 4e-11). Splittings below that are reported merged,
/// with a compound label.
///
/// Labels: see labels.h.
#include <complex>
#include <string>
#include <vector>

#include "cubemono/core/verdict.h"
#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/spectrum/labels.h"
#include "cubemono/spectrum/sectors.h"

namespace cubemono {

/// Sectors: the eigenspaces of C4 split by U_x (the cube; a vertex rotation on a surface), the
/// fastest for the sparse solves; Rows: one row of each irrep (fewer states, denser factors);
/// Full: the whole matrix.
enum class SolverMethod { Sectors, Rows, Full };

struct SpectrumOptions {
  HamiltonianKind kind = HamiltonianKind::Continuum;
  SolverMethod method = SolverMethod::Sectors;  // per symmetry sector (default), per irrep row or the full matrix
  EigenOptions eigen;                            // tolerances and block size of the Lanczos runs
  double near_degenerate = 1e-3;                 // relative gap below which neighbours are flagged
  bool keep_vectors = true;                      // false: drop solver.vectors once the labels are made
                                                 // (tables of many M need only energies and labels)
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

/// The lowest `count` manifolds of the N_d lattice Hamiltonian of a monopole M, each labelled by
/// an irrep content of O or 2O with a bound on its error. Asks the solver for more states until
/// `count` complete manifolds are known.
/// \param nd lattice points per cube edge (2 <= nd).
/// \param M the monopole number (0 <= M).
/// \param count manifolds wanted (>= 1).
/// \param options the Hamiltonian kind, the solver method, and whether to keep eigenvectors.
/// \returns the manifolds in ascending energy and the solver's report; check solver.status
///          before trusting them (a solver that did not converge says so, it does not throw).
/// \pre nd, M, count in range and the problem fits in memory (estimated before allocating
///      anything large; not with an external solver, options.eigen.external, whose factors are
///      laid out over its own processes); std::invalid_argument otherwise.
/// Example: examples/spectrum.cpp.
SpectrumResult lowest_manifolds(long M, int nd, std::size_t count, const SpectrumOptions& options = {});
/// lowest_manifolds for each M in Ms at one N_d (a table such as the paper's Table III), the M
/// values solved concurrently, one per core (fewer if that many would not fit in memory), each on
/// one thread; results in the order of Ms and identical to separate lowest_manifolds calls. All
/// requests are checked before any is solved.
std::vector<SpectrumResult> lowest_manifolds_for_each(int nd, const std::vector<long>& Ms, std::size_t count,
                                                      const SpectrumOptions& options = {});
/// The manifolds of a converged solve as [begin, end) ranges of its eigenpairs, by the residual
/// rule above (shared by the cube's and the surfaces' spectra).
std::vector<std::pair<std::size_t, std::size_t>> manifold_ranges(const EigenResult& r);
/// The paper's Table III: N_d = 18, M = 0..9, the ten lowest manifolds of each.
constexpr int kTableThreeNd = 18;
constexpr long kTableThreeMmax = 9;
constexpr std::size_t kTableThreeManifolds = 10;
/// The ten columns of Table III (lowest_manifolds_for_each; no eigenvectors kept).
std::vector<SpectrumResult> table_three_spectra();
/// Holds when every spectrum's solver converged; else inconclusive, naming the first M that did
/// not and the solver's message (non-convergence is a status, never an exception).
Check spectra_converged(const std::vector<SpectrumResult>& spectra);

/// The argument and memory checks of lowest_manifolds alone (throws std::invalid_argument).
void check_spectrum_request(int nd, std::size_t count, const SpectrumOptions& options = {});


}  // namespace cubemono
