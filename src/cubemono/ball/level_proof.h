#pragma once
/// \file level_proof.h
/// A proof, in ball arithmetic, that the lowest eigenvalues of a Hermitian lattice Hamiltonian H
/// form a separated level made of given manifolds, with the irrep content of each proved.
///
/// Inputs: H as balls (exact entries), one approximate basis per manifold of the level (double
/// precision, from any solver), a shift tau above the level, and per conjugacy class of the
/// symmetry group one exact operator U_C commuting with H and the group's characters.
/// Steps (subspace.h and inertia.h state the theorems):
///   1. each basis X_k gives an interval E_k holding d_k eigenvalues (Kahan); intervals that
///      overlap are merged into one cluster (the cluster's content is then proved as a whole);
///   2. Sylvester's count at tau (inertia.h): at most neg(D) eigenvalues below tau - e; with
///      neg(D) = sum d_k and every E_k below tau - e, the E_k hold exactly d_k eigenvalues each and
///      nothing else lies below tau - e: the level is the lowest sum d_k eigenvalues, and the next
///      eigenvalue is at least tau - e;
///   3. for each E_k, every other eigenvalue lies in another E_j or at tau or above, which gives
///      delta_k and the Davis-Kahan bound ||P_k - Q_k|| <= rho_k / delta_k;
///   4. chi_k(C) = tr(U_C P_k) lies within 2 d_k rho_k / delta_k of tr(S^{-1} X^* U_C X), and
///      n_Gamma = (1/|G|) sum_C |C| chi_Gamma(C) chi_k(C) is a ball; the content is proved when each
///      n_Gamma ball holds exactly one integer, none negative, of the parity of M, with
///      sum n_Gamma dim Gamma = d_k (the exact n_Gamma is an integer inside its ball);
///   5. the level's mean lies in sum d_k E_k / sum d_k, its width below max E - min E, the gap above
///      it above tau - e - max E.
/// Nothing of the solver that found the bases is trusted: a poor basis gives wide balls and an
/// undecided step, never a wrong statement.
#include <optional>
#include <string>
#include <vector>

#include "cubemono/ball/inertia.h"
#include "cubemono/ball/subspace.h"
#include "cubemono/exact/qsqrt2.h"

namespace cubemono::ball {

/// What the labels need: the character table of the group (irreps by classes, exact) and one
/// operator per class.
struct ClassData {
  long order = 0;
  std::vector<long> class_sizes;
  std::vector<std::string> irrep_names;
  std::vector<long> dimensions;
  std::vector<bool> spinorial;
  std::vector<std::vector<QSqrt2>> characters;  // [irrep][class], real (O, 2O)
  // Or, when not empty (then `characters` is), the characters as balls of their exact values,
  // complex for T: n_Gamma = (1/|G|) sum_C |C| conj(chi_Gamma(C)) chi_k(C).
  std::vector<std::vector<Acb>> complex_characters;
  std::vector<PhasePermutation> operators;      // [class]
};

struct ManifoldProof {
  int degeneracy = 0;
  int first_basis = 0, bases = 1;        // which input bases it is made of (more than one: merged)
  Arb energy;                            // holds its degeneracy eigenvalues (Kahan)
  Arb ritz;                              // its Ritz values
  Mag residual;                          // rho
  double delta = 0;                      // distance from its Ritz values to the other eigenvalues
  Mag sin_theta;                         // rho / delta
  std::vector<Acb> multiplicity;         // n_Gamma balls, per irrep
  std::vector<long> decomposition;       // proved multiplicities (empty: not proved)
  std::string detail;                      // why not proved
  double label_radius() const;           // the largest n_Gamma radius (an upper bound)
};

struct LevelProof {
  std::vector<ManifoldProof> manifolds;  // ascending
  int states = 0;                        // sum of the degeneracies
  Arb tau;
  InertiaCount count;
  double tau_low = 0;                    // tau - e rounded down: no eigenvalue other than the level's below it
  bool separated = false;                // steps 1-3 hold: exactly `states` eigenvalues below tau
  bool labelled = false;                 // step 4 holds for every manifold
  std::vector<long> content;             // summed decompositions (when labelled)
  Arb mean;                              // the level's mean eigenvalue
  double width_upper = 0;                // >= max eigenvalue - min eigenvalue of the level
  double gap_lower = 0;                  // <= the next eigenvalue - the level's largest
  std::string detail;                      // the first step that did not hold
};

/// The proof above. M's parity says which irreps may occur (spinorial for odd M).
LevelProof prove_level(const HermitianBallMatrix& h, const std::vector<Eigen::MatrixXcd>& bases, const Arb& tau,
                       const ClassData& classes, long M, PhaseTable& phases);

/// Whether the proved level is a Landau level by the rule of core/lll_rule.h, decided in ball
/// arithmetic (B = pi M / 3 as a ball): mean within kMeanTolerance B_ref of B, width below
/// kWidthTolerance B_ref, gap at least kMinGapOverB B_ref. `why` says which fails (or the numbers).
bool is_landau_level(const LevelProof& p, long M, std::string& why);
/// The same rule for any field strength: b the level's place (0 for M = 0) and ref the scale of
/// the tolerances (b, or b at M = 1 for M = 0), as balls; ref_name names ref in `why`.
bool is_landau_level(const LevelProof& p, const Arb& b, const Arb& ref, const std::string& ref_name, std::string& why);

/// a + b sqrt2 as a ball.
Arb to_arb(const QSqrt2& x, slong prec = kProofPrecision);
/// A rational as a ball.
Arb rational_arb(const Rational& q, slong prec = kProofPrecision);

}  // namespace cubemono::ball
