#pragma once
/// \file labels.h
/// Manifolds of the spectrum and their irrep labels of O (M even) or 2O (M odd).
///
/// Manifolds: see spectrum.h (consecutive eigenvalues whose residual intervals overlap form one).
///
/// Labels: chi(C) = tr(W^* U_C W) on the manifold's orthonormal basis W, n_Gamma = (1/|G|)
/// sum_C |C| chi_Gamma(C) chi(C). The bound on |chi - chi_exact| is 2 d sin(Theta) plus rounding,
/// sin(Theta) <= ||H W - W Lambda||_F / gap (Davis-Kahan; gap: to the computed neighbours less their
/// residuals), and |n_Gamma error| <= that bound
/// (Cauchy-Schwarz: (1/|G|) sum |chi_Gamma| <= 1). A manifold is labelled only if every n_Gamma
/// is within the bound of a non-negative integer, the dimensions add up and the irreps have the
/// parity of M; otherwise it has no label (an empty optional), only its traces and a note. Accepting means: each computed
/// n_Gamma lies within the bound of an integer, and the bound is below 1/2, so that integer is the
/// exact multiplicity.
/// Near-degenerate neighbours (gap < 1e-3 max(1, |E|), e.g. M = 4 at N_d = 18: T2 at 4.175 and E
/// at 4.176) are still separate manifolds when the gap exceeds their residuals: each gets
/// its own label, certified by its bound, and is flagged near_degenerate with the gap.
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "cubemono/group/cube_groups.h"
#include "cubemono/lattice/gauge_rotation.h"

namespace cubemono {

/// A label as printed: the label, or "unresolved" where the library could not decide one.
inline std::string label_text(const std::optional<std::string>& label) { return label ? *label : "unresolved"; }

struct Manifold {
  double energy = 0;                              // mean eigenvalue
  double spread = 0;                              // max - min eigenvalue inside the manifold
  std::size_t degeneracy = 0;                     // number of states
  std::optional<std::string> label;               // "T1", "E+T2", "2H"; empty if undecided
  std::vector<long> multiplicity;                 // per irrep of the table (empty if unresolved)
  std::vector<std::complex<double>> traces;       // per class of the table
  double label_bound = 0;                   // bound on the trace and multiplicity errors
  double max_residual = 0;                        // largest ||H v - E v|| in the manifold
  double gap_below = 0, gap_above = 0;            // to the neighbouring eigenvalues (inf at ends)
  bool near_degenerate = false;                   // a neighbour closer than near_degenerate
  std::string detail;                               // why a label is unresolved, if it is
};

/// How many of the lowest manifolds (ascending, as a spectrum lists them) hold exactly `states`
/// states; nullopt if that count ends inside a manifold or the list holds fewer. The lowest Landau
/// level of monopole M is the first manifolds_covering(ms, M + 1) manifolds.
std::optional<std::size_t> manifolds_covering(const std::vector<Manifold>& ms, std::size_t states);
/// The decomposition of the lowest `states` states: the sum of the decompositions (multiplicity)
/// of the first manifolds_covering(ms, states) manifolds; for states = M + 1, the lowest Landau
/// level's, to compare with the branching rule. nullopt if no whole manifolds hold exactly that many
/// states or one of them is unlabelled.
std::optional<std::vector<long>> level_decomposition(const std::vector<Manifold>& ms, std::size_t states);

/// The class representatives as (image, exp(i pi phase)) pairs, the phases evaluated once, so that
/// the manifolds of one spectrum share them.
struct ClassAction {
  std::vector<int> image;                    // R(i) per site i
  std::vector<std::complex<double>> phase;   // exp(i pi chi) at the target site
};
/// One ClassAction per class of g, in the character table's class order, on up to `threads`
/// threads (0: one per core). \pre ops indexed like 2O with at least class_operator_indices(g)
/// built (std::invalid_argument otherwise).
std::vector<ClassAction> class_actions(const GaugeField& f, const std::vector<GaugeRotation>& ops, const CubeGroup& g,
                                       unsigned threads = 1);

/// The labelling rule, shared by the double-precision labels and the MPFR cross-check: given per
/// irrep of the group of M the integer nearest the computed n_Gamma and the distance to it, the
/// label is accepted only if the bound is below 1/2, every distance is within bound + slack (slack:
/// the rounding of the sum itself), no integer is negative, the irreps have the parity of M and
/// their dimensions add up to `degeneracy`; otherwise there is no label, and a note says why.
struct LabelDecision {
  std::optional<std::string> label;  // "T1", "E+T2", ...; empty if undecided
  std::vector<long> multiplicity;  // per irrep (empty if unresolved)
  std::string detail;                // why unresolved
};
LabelDecision decide_label(long M, const std::vector<long>& nearest, const std::vector<double>& distance, double bound,
                           double slack, std::size_t degeneracy);

/// A character table as the labelling rule reads it, whichever exact table it comes from (O, 2O,
/// 2T, 2I): per irrep its name, dimension, whether it is spinorial (chi(-1) = -chi(1); never for
/// a table of a rotation group) and its values per class in double precision, with the class
/// sizes and the group order of the scalar product.
struct LabelTable {
  std::string group;
  std::vector<std::string> irrep_names;
  std::vector<long> dimensions;
  std::vector<char> spinorial;
  std::vector<long> class_sizes;
  long order = 0;
  std::vector<std::vector<std::complex<double>>> values;  // [irrep][class]
};
/// The cube's table for monopole M: O for even M, 2O for odd M (built once each).
const LabelTable& cube_label_table(long M);
/// The rule above against any table (decide_label(M, ...) is this with cube_label_table(M)).
LabelDecision decide_label(const LabelTable& t, long M, const std::vector<long>& nearest, const std::vector<double>& distance,
                           double bound, double slack, std::size_t degeneracy);
/// The label of these multiplicities: "E+T2", "2H"; a multiplicity before a name that begins with
/// a digit is set off by a space ("2 1E").
std::string irrep_label(const LabelTable& t, const std::vector<long>& multiplicity);
/// The same from the irrep names alone ("" when every multiplicity is 0).
std::string irrep_label(const std::vector<std::string>& names, const std::vector<long>& multiplicity);
/// A manifold's label from its traces per class of t (tr(W^* U_C W), computed by the caller), its
/// Ritz values, residuals, the number of sites (for the rounding term) and the neighbour gaps, by
/// the bound and rule above.
Manifold label_from_traces(const LabelTable& t, long M, std::vector<std::complex<double>> traces, const Eigen::VectorXd& values,
                           const Eigen::VectorXd& residuals, std::size_t sites, double gap_below, double gap_above,
                           double neighbour_error);
/// tr(W^* U W) for a site action (image, phase at the target), without forming U W.
std::complex<double> restricted_trace(const std::vector<int>& image, const std::vector<std::complex<double>>& phase,
                                      const Eigen::MatrixXcd& w);
/// The irreps of the group of M with these multiplicities (table order) as a label: "T1", "E+T2", "2H".
std::string irrep_label(long M, const std::vector<long>& multiplicity);

/// Labels one manifold given its orthonormal basis and its neighbours' distances. gap_below and
/// gap_above are the raw distances to the computed neighbours; neighbour_error bounds how far each
/// computed neighbour may lie from an exact eigenvalue (its residual, Weyl), so that the
/// Davis-Kahan gap is min(gap_below, gap_above) - neighbour_error, the distance from the
/// manifold's Ritz values to the exact rest of the spectrum (given Sylvester's completeness).
Manifold label_manifold(const GaugeField& f, const std::vector<GaugeRotation>& ops, const Eigen::MatrixXcd& basis,
                        const Eigen::VectorXd& values, const Eigen::VectorXd& residuals, double gap_below,
                        double gap_above, double neighbour_error);

/// label_manifold with the class operators prepared once.
Manifold label_manifold(const GaugeField& f, const std::vector<ClassAction>& actions, const Eigen::MatrixXcd& basis,
                        const Eigen::VectorXd& values, const Eigen::VectorXd& residuals, double gap_below,
                        double gap_above, double neighbour_error);

}  // namespace cubemono
