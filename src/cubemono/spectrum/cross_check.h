#pragma once
/// \file cross_check.h
/// The high-precision cross-check of the double-precision irrep labels (MPFR): each manifold's
/// eigenspace is refined in multiple precision and its characters are projected there, with an
/// error bound that says how sure the label is.
///
/// Refinement: subspace inverse iteration with sigma = E - delta just below the manifold (delta =
/// 10^-5 of the gap to its neighbours, at least 10^-13 ||H||), in the correction form X <- X -
/// (H - sigma)^-1 R with R = H X - X G and G = X^* H X, which is (H - sigma)^-1 X (G - sigma): the
/// same subspace, so every step shrinks the components outside the manifold by delta/(gap +
/// delta). R is formed in MPFR from the exact phases; the correction comes from one double sparse
/// LU solve per column, whose relative error (about the condition number of H - sigma times the
/// double rounding unit) lies mostly along the manifold itself, where it does no harm. The basis
/// is orthonormalized by Gram-Schmidt in MPFR. The iteration stops when ||R||_F is below
/// 2^(32-bits) ||H|| or stops falling.
///
/// Bound: the eigenvalues of G lie within `spread` of its mean (||G - mean I||_F). With R = H X -
/// X G and gap' = the double-precision distance to the neighbouring eigenvalues, less spread and
/// the neighbours' own error (Sylvester's counts in the solver exclude anything closer), the
/// Davis-Kahan theorem gives sin Theta <= ||R||_F / gap', so every character and every n_Gamma is
/// within 2 d sin Theta of its exact value, plus an allowance d N 2^(40-bits) for the MPFR rounding
/// (a rule of thumb, 2^39 times the a-priori bound of the trace sums for an exactly orthonormal
/// basis; not a proof: the basis is orthonormal only to working precision). The label
/// is accepted exactly as in double precision (every n_Gamma within the bound of a non-negative
/// integer, the bound below 1/2, the dimensions adding up, irreps of the parity of M).
///
/// A degenerate manifold refines to spread ~ 2^-bits: the degeneracy that group theory predicts is
/// confirmed to that precision. A spread well above it reveals a splitting that double precision
/// merged into one manifold.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cubemono/core/verdict.h"
#include "cubemono/spectrum/spectrum.h"
#include "cubemono/spectrum/surface_spectrum.h"

namespace cubemono {

/// The MPFR precisions the cross-check takes, in bits (every command that offers it checks these).
constexpr int kMinCrossCheckBits = 64;
constexpr int kMaxCrossCheckBits = 4096;

struct CrossCheck {
  std::optional<std::string> label;   // the high-precision label; empty if undecided
  std::vector<long> multiplicity;     // per irrep (empty if undecided)
  double bound = 0;                   // on every character and n_Gamma
  double residual = 0;                // ||H X - X G||_F reached
  std::string energy;                 // mean eigenvalue, 30 significant digits
  double spread = 0;                  // bound on |eigenvalue - mean| inside the manifold
  double integer_distance = 0;        // largest |n_Gamma - nearest integer|
  int iterations = 0;                 // subspace iterations
  int bits = 0;                       // the precision used: CrossCheckOptions::bits exactly
  Verdict agreement = Verdict::Inconclusive;  // against the double-precision label: Holds if the same,
                                             // Fails if another, Inconclusive if either is undecided
  std::string detail;                   // why undecided or why the refinement stopped
};

struct CrossCheckOptions {
  int bits = 256;                     // MPFR precision (kMinCrossCheckBits..kMaxCrossCheckBits)
  int max_iterations = 60;            // subspace iterations per manifold
  unsigned threads = 0;               // manifolds refined at once (0: one per core)
};

/// Cross-checks the labels of `s` in high precision. The manifolds are refined concurrently (one
/// per core).
/// \param s from lowest_manifolds with keep_vectors = true.
/// \param f, ops, kind the gauge field, gauge_rotations(f) and Hamiltonian kind that s was solved for.
/// \param options the precision (64..4096 bits) and the iteration limit.
/// \param progress if given, called after each manifold as progress(done, total), never concurrently.
/// \returns one CrossCheck per manifold of s: the high-precision label (or none), its bound, and
///          its agreement with the double-precision label.
/// \pre s carries eigenvectors and bits is in range (std::invalid_argument otherwise).
/// Concurrent calls are safe: every number carries its own precision (MpfrReal).
/// Example: examples/cross_check.cpp.
std::vector<CrossCheck> cross_check_labels(const SpectrumResult& s, const GaugeField& f,
                                           const std::vector<GaugeRotation>& ops, HamiltonianKind kind,
                                           const CrossCheckOptions& options = {},
                                           const std::function<void(std::size_t, std::size_t)>& progress = {});

/// The same on a triangle-faced surface (spectrum/surface_spectrum.h): H in MPFR is the symmetric
/// cotangent Laplacian, -4 n^2 (S Z S - I) with S = diag(1/sqrt(k_i)) rounded once per site, the
/// operators are the surface's gauge-modified rotations (one per class of the label table: T/2T,
/// O/2O or I/2I) and the multiplicities n = sum conj(chi) |C| tr / |G| use the exact tables
/// (Q(zeta_3) for T, Q(zeta_5) for I) rounded once. The bound and the rule are the cube's.
/// \param s from surface_spectrum(..., keep_vectors = true).
std::vector<CrossCheck> cross_check_surface_labels(const SurfaceSpectrum& s, const CrossCheckOptions& options = {},
                                                   const std::function<void(std::size_t, std::size_t)>& progress = {});

/// What `cubemono spectrum` computes: the lowest manifolds and, at `bits` > 0 and only if the
/// solver converged, each manifold's cross-check.
struct CheckedSpectrum {
  SpectrumResult spectrum;
  std::vector<CrossCheck> cross_checks;  // one per manifold, or none
  int bits = 0;                           // 0: not cross-checked
  /// Holds: the solver converged and every cross-checked label agrees with its double-precision
  /// one. Fails otherwise; the detail names the solver's status or the first manifold (1-based)
  /// whose labels disagree or could not be compared.
  Check outcome() const;
};

/// lowest_manifolds(M, nd, count, options) and, for bits > 0, cross_check_labels at that
/// precision on the field and operators of (M, nd). options.keep_vectors is set when bits > 0.
/// \param progress as for cross_check_labels.
CheckedSpectrum cross_checked_spectrum(long M, int nd, std::size_t count, SpectrumOptions options, int bits,
                                       const std::function<void(std::size_t, std::size_t)>& progress = {});

/// What `cubemono spectrum --surface S` computes: surface_spectrum and, at `bits` > 0 and only if
/// the solver converged, cross_check_surface_labels at that precision.
struct CheckedSurfaceSpectrum {
  SurfaceSpectrum spectrum;               // vectors dropped
  std::vector<CrossCheck> cross_checks;  // one per manifold, or none
  int bits = 0;
  /// CheckedSpectrum::outcome's rule, and the surface's mesh, flux and operator checks pass.
  Check outcome() const;
};
CheckedSurfaceSpectrum cross_checked_surface_spectrum(const std::string& surface, long M, int nd, std::size_t count, int bits,
                                                      const std::function<void(std::size_t, std::size_t)>& progress = {},
                                                      SolverMethod method = SolverMethod::Sectors);

/// Refines one manifold from its double-precision basis w (N x d, orthonormal columns) and labels
/// it. energy: its double-precision mean eigenvalue; gap: distance to the nearest other
/// eigenvalue; neighbour_error: how far the neighbours' computed eigenvalues may be off.
CrossCheck cross_check_manifold(const GaugeField& f, const std::vector<GaugeRotation>& ops, HamiltonianKind kind,
                                const Eigen::MatrixXcd& w, double energy, double gap, double neighbour_error,
                                const std::optional<std::string>& double_label, const CrossCheckOptions& options = {});

}  // namespace cubemono
