#pragma once
/// \file oracle.h
/// cubemono as a test oracle: another solver's eigenvalues (a SciPy script, a new
/// discretization of the same lattice Hamiltonian) against cubemono's certified spectrum, manifold
/// by manifold, naming the failures that trace-labelling codes are prone to: partners of a
/// multiplet dropped, a multiplet cut by the requested count, ghost copies of an eigenvalue (loss of
/// orthogonality in Lanczos), and values that are no eigenvalue at all.
#include <optional>
#include <string>
#include <vector>

#include "cubemono/core/verdict.h"
#include "cubemono/spectrum/spectrum.h"

namespace cubemono {

/// How the external values matched to one manifold compare with its degeneracy.
enum class Match {
  Complete,  // found == degeneracy
  Missing,   // fewer, below the top manifold: partners dropped
  Extra,     // more: ghost copies
  Cut,       // fewer, in the top manifold: the list ends inside the multiplet
};

struct OracleManifold {
  double energy = 0;            // cubemono's mean eigenvalue
  std::size_t degeneracy = 0;   // cubemono's (certified by Sylvester's count)
  std::optional<std::string> label;  // cubemono's irrep label (empty if undecided)
  std::size_t found = 0;        // external values matched to it
  double max_deviation = 0;     // largest |value - energy| among them
  Match match = Match::Complete;
};

struct OracleReport {
  std::string surface = "cube";           // the problem compared with: the cube's lattice, or a triangle mesh
  int nd = 0;
  long M = 0;
  HamiltonianKind kind = HamiltonianKind::Continuum;
  std::size_t values = 0;                 // external values given
  std::vector<OracleManifold> manifolds;  // those at or below the largest external value
  std::vector<double> unmatched;          // external values within no manifold's tolerance
  std::size_t missing = 0;                // partners absent below the top manifold
  std::size_t extra = 0;                  // values beyond a manifold's degeneracy (ghosts)
  bool cut = false;                       // the list ends inside the top manifold
  double tolerance = 0;                   // absolute, used for matching
  double max_deviation = 0;               // over all matched values
  std::string undecided;                  // why no comparison was made (cubemono's solver did not
                                          // converge); empty when it was made
  /// Inconclusive when undecided; else holds: nothing missing, extra, cut or unmatched; else fails.
  Verdict verdict() const {
    if (!undecided.empty()) return Verdict::Inconclusive;
    return missing == 0 && extra == 0 && !cut && unmatched.empty() ? Verdict::Holds : Verdict::Fails;
  }
  bool consistent() const { return verdict() == Verdict::Holds; }
};

/// Judges another solver's eigenvalues against cubemono's certified spectrum. Each value goes to
/// the nearest manifold if within tolerance of it; every manifold up to the largest value must
/// then be complete.
/// \param values the lowest eigenvalues as the other solver found them, in any order.
/// \param nd, M, kind the Hamiltonian they belong to.
/// \param tolerance absolute matching tolerance; <= 0 means 1e-8 ||H|| (the Gershgorin bound).
/// \returns per manifold the values found and how they match; verdict() Holds only if nothing is
///          missing, extra, cut or unmatched.
/// \pre values non-empty and finite, (M, nd) valid, and the tolerance below half of every gap
///      between manifolds in range (matching would be ambiguous); std::invalid_argument otherwise.
/// Example: examples/oracle.cpp.
OracleReport compare_with_spectrum(std::vector<double> values, long M, int nd, HamiltonianKind kind, double tolerance);

/// The same against a triangle-faced surface's certified spectrum (spectrum/surface_spectrum.h:
/// its cotangent Laplacian at N_d for monopole M); tolerance <= 0 means 1e-8 ||H||.
/// \pre as above, surface one of tetrahedron, octahedron, icosahedron and N_d in 2..kMaxSurfaceNd.
OracleReport compare_with_surface_spectrum(std::vector<double> values, const std::string& surface, long M, int nd, double tolerance);

/// cubemono's certified spectrum far enough to pass `top` (or the whole spectrum), and the matching
/// tolerance (tolerance <= 0: 1e-8 ||H||) through `used_tolerance`. Shared by the two oracles.
/// A solver that does not converge is returned as it stands (its status says so), for the caller
/// to answer as undecided.
SpectrumResult spectrum_through(long M, int nd, HamiltonianKind kind, double top, std::size_t at_least, double tolerance,
                                double& used_tolerance);
/// The same on a triangle-faced surface (its continuum Hamiltonian): the matching tolerance is
/// 1e-8 times H's Gershgorin bound (at least 1) when tolerance <= 0, decided before the solve, so
/// that `top` may be any value. \pre surface, N_d and M as for compare_with_surface_spectrum.
SpectrumResult surface_spectrum_through(const std::string& surface, long M, int nd, double top, std::size_t at_least,
                                        double tolerance, double& used_tolerance);


}  // namespace cubemono
