#pragma once
/// \file claims.h
/// The oracle for labelled claims: another solver's manifolds (energy, degeneracy, irrep label,
/// optionally its eigenvectors) judged one by one against cubemono's certified spectrum of the same
/// Hamiltonian. Per claim: the energy within the tolerance of a certified manifold; the degeneracy
/// the sum of the label's irrep dimensions and equal to cubemono's; the label confirmed or refuted
/// by cubemono's certified one; with eigenvectors, the label recomputed from them with the exact
/// operators (traces of the gauge-modified rotations on their span, Davis-Kahan bound from
/// cubemono's H and gaps). Over all claims: cubemono's manifolds below the highest claim that no
/// claim matches (partners missing), manifolds claimed twice, and, when the claims reach the
/// lowest Landau level, whether their content there equals the branching rule.
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "cubemono/core/verdict.h"
#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/spectrum/labels.h"

namespace cubemono {

struct Claim {
  double energy = 0;
  std::size_t degeneracy = 0;
  std::string label;                       // "T1", "E+T2", "2H"
  std::optional<Eigen::MatrixXcd> vectors; // N x degeneracy, in the documented site order
};

struct ClaimSet {
  std::string surface = "cube";  // or a triangle-faced solid: tetrahedron, octahedron, icosahedron
  long M = 0;
  int nd = 0;
  HamiltonianKind kind = HamiltonianKind::Continuum;
  std::vector<Claim> claims;
};

struct ClaimFinding {
  std::optional<std::size_t> manifold;     // cubemono's manifold it matches (index), if any
  double deviation = 0;                    // |claimed energy - cubemono's|
  std::size_t cubemono_degeneracy = 0;
  std::optional<std::string> cubemono_label;
  Verdict energy = Verdict::Fails;         // within tolerance of a certified manifold
  Verdict degeneracy = Verdict::Fails;     // = sum of the label's dimensions and = cubemono's
  Verdict label = Verdict::Inconclusive;   // against cubemono's certified label
  std::optional<std::string> vector_label; // recomputed from the claimed vectors (if given)
  double vector_bound = 0;                 // its bound
  std::optional<Verdict> vectors;          // the claimed label against vector_label (if given)
  Verdict verdict() const;
};

struct ClaimsReport {
  ClaimSet claims;                          // what was judged (vectors dropped)
  double tolerance = 0;
  std::vector<ClaimFinding> findings;       // one per claim, in the claims' order
  std::vector<std::size_t> unclaimed;       // cubemono manifolds at or below the top claim, unmatched
  std::vector<std::size_t> claimed_twice;   // cubemono manifolds matched by more than one claim
  std::vector<double> manifold_energies;    // cubemono's manifolds in range, for the report
  std::optional<Verdict> lowest_landau_level;  // claimed content there vs the branching rule
  std::string undecided;                    // why nothing was judged (the solver did not converge); empty when judged
  Verdict verdict() const;                  // Inconclusive when undecided; else holds only if every check
                                            // holds and nothing is missing
};

/// The irrep multiplicities of a label such as "E+2T2" in the character-table order of the group of
/// M. Throws std::invalid_argument naming an unknown or malformed part.
std::vector<long> parse_label(long M, const std::string& label);
/// The same on `surface` (its group's table, surface_label_table): a multiplicity before a name
/// that begins with a digit is set off by a space ("2 1E+T", as the labels are printed).
std::vector<long> parse_label(const std::string& surface, long M, const std::string& label);

/// The number of sites of the claims' lattice (the cube's or the surface's mesh at N_d).
std::size_t claim_site_count(const std::string& surface, int nd);

/// The checks judge_claims makes before any work: a known surface (the continuum Hamiltonian only
/// on the triangle meshes, N_d up to kMaxSurfaceNd there), at least one claim, finite energies,
/// degeneracies >= 1, labels of irreps of the group of M, vectors N x degeneracy and finite. Throws
/// std::invalid_argument naming the claim ("claims: manifolds[2].label: ...").
void check_claims(const ClaimSet& claims);

/// The lattice part of check_claims (surface, kind, N_d, M), for a request with no claims.
void check_claim_lattice(const ClaimSet& where);

/// Vectors labelled without a claim (Python's label(), `cubemono label`): their span,
/// orthonormalized, under cubemono's H and exact operators.
struct VectorLabelReport {
  ClaimSet where;                       // surface, M, N_d, kind (no claims)
  std::size_t dimension = 0;            // of the span: the vectors' columns
  Eigen::VectorXd ritz_values;          // eigenvalues of Q^H H Q, ascending
  Eigen::VectorXd residuals;            // ||H q_i - theta_i q_i|| of each Ritz vector
  double tolerance = 0;                 // energy tolerance of the match (1e-8 ||H|| by default)
  std::optional<std::size_t> manifold;  // cubemono's manifold (0-based) the Ritz values lie in, within tolerance + its spread
  Manifold nearest;                     // the certified manifold nearest the Ritz mean (its energy, label, gaps)
  Manifold own;                         // the span's own label by labels.h's rule, with the gaps of `nearest`
                                        // less the Ritz offset: own.label empty when undecided, own.label_bound its bound
  std::string rotation;                 // the rotation compressed below: C4 about +z on the cube, C_k about solid vertex 0
  std::vector<std::complex<double>> rotation_eigenvalues;  // of Q^H U Q, by argument: on an invariant span the
                                        // rotation's eigenvalues there, lambda^k = (-1)^M
  double rotation_invariance = 0;       // ||U Q - Q (Q^H U Q)||_F: 0 for a span the rotation maps to itself
  std::string undecided;                // cubemono's solver did not converge (nothing labelled)
};
/// \param tolerance absolute energy tolerance; <= 0: 1e-8 ||H||.
/// \throws std::invalid_argument for a bad lattice (check_claim_lattice), vectors not N x d with
///         d >= 1, non-finite entries, or linearly dependent columns.
VectorLabelReport label_vectors(const ClaimSet& where, const Eigen::MatrixXcd& vectors, double tolerance);

/// Judges the claims, on the cube or a triangle-faced surface (claims.surface).
/// \param claims as read by read_claims (io/claims_file.h) or built in code.
/// \param tolerance absolute energy tolerance; <= 0: 1e-8 ||H||.
/// \returns one finding per claim and the findings over all claims; verdict() is the oracle's answer.
/// \pre at least one claim, finite energies, degeneracies >= 1, labels of irreps of the group of M,
///      vectors N x degeneracy; (M, nd) valid; std::invalid_argument otherwise, naming the claim.
ClaimsReport judge_claims(const ClaimSet& claims, double tolerance);

}  // namespace cubemono
