#pragma once
/// \file irrep_sectors.h
/// Full-group symmetry sectors: one row of each irrep of the surface's (double) group G, so that
/// the solver works in subspaces of about d_Gamma N / |G| states instead of the eigenspaces of one
/// rotation. The row of Gamma is picked by an element c of G (the cube's C4, a surface's vertex
/// rotation): it is the image of
///
///   P_{Gamma,lambda} = P^Gamma P_lambda,  P^Gamma = (d/|G|) sum_g chi_Gamma(g)^* U(g),
///   P_lambda = (1/k) sum_j lambda^-j U(c)^j   (k the order of c, lambda^k = 1),
///
/// with lambda an eigenvalue of U(c) of multiplicity one in Gamma restricted to <c> (that
/// multiplicity, (1/k) sum_j chi_Gamma(c^j) lambda^-j, comes from the characters). Then every
/// Gamma multiplet of H has exactly one vector in the row, and the G-span of that vector is the
/// multiplet (Schur): the sector solver returns each sector eigenvalue d_Gamma times, its partners
/// spanned by words in the generators (multiplet_span).
///
/// The U(g) are never stored: for each orbit of sites, U(g) e_r is followed from U(1) e_r = e_r
/// along the Cayley graph of the generators, U(a g) e_r = U(a) U(g) e_r, in exact integer phases
/// (multiples of pi/D); an element reached twice must give the same site and phase, which checks
/// that the generators' operators form a representation of G. On the orbit's span P e_t (t = the
/// site of U(h) e_r, reached with phase c_h) is (1/c_h) sum_g w(g) c_{gh} e_{t_gh}, with
/// w(g) = (d/(|G| k)) sum_j chi_Gamma(g c^-j)^* lambda^-j; its rank is its trace, and its range
/// gets an orthonormal basis by pivoted Gram-Schmidt, supported on the orbit.
#include <complex>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "cubemono/exact/qsqrt2.h"
#include "cubemono/group/finite_group.h"
#include "cubemono/lattice/gauge_rotation.h"
#include "cubemono/numeric/sector_solver.h"

namespace cubemono {

/// One generator's site action: U e_i = exp(i pi phase[R i] / D) e_{R i}, and its element.
struct SiteAction {
  int element = -1;                     // index in the group's table
  const std::vector<int>* image = nullptr;
  const std::vector<long long>* phase = nullptr;
};

/// What the irrep rows need to know of the group: its table, the characters (per irrep, per
/// element, as complex doubles of the exact values) with the irreps' names, and the element c
/// that picks the rows.
struct IrrepRowGroup {
  const FiniteGroup* table = nullptr;
  std::vector<std::string> irrep_names;
  std::vector<std::vector<std::complex<double>>> characters;  // [irrep][element]
  int row_element = -1;
  int central = -1;        // the element -1 of the double group (-1: none)
  int central_sign = 1;    // how it acts, U(-1) = (-1)^M: the irreps with chi(-1) = -d for +1 do not occur
};

/// The generators' operators as sparse N x N matrices: the words whose images of a row vector
/// span its multiplet (Sector::partners).
using RowPartners = std::shared_ptr<const std::vector<Eigen::SparseMatrix<std::complex<double>, Eigen::RowMajor>>>;
RowPartners row_partners(const std::vector<SiteAction>& generators, long long D);

/// Which rows irrep_row_sectors builds, and with what.
struct IrrepRowOptions {
  std::vector<std::string> except;  // irreps left out (solved elsewhere)
  RowPartners partners;             // the generators' matrices if the caller has them (else built)
  unsigned threads = 0;             // for the orbits (0: one per core)
};

/// The rows: for each irrep Gamma that occurs (and is not in options.except), one Sector with
/// `multiplicity` = d_Gamma, `irrep` its name, `eigenvalue` the lambda of c, and `partners` the
/// generators' operator matrices (row_partners). Sectors of no states are left out.
/// \throws std::logic_error if the generators do not act as a representation of the table, if
/// some Gamma has no eigenvalue of multiplicity one under c, or a projector's range is not
/// numerically clean (eigenvalues of P on an orbit not near 0 or 1).
std::vector<Sector> irrep_row_sectors(std::size_t sites, const std::vector<SiteAction>& generators, long long D,
                                      const IrrepRowGroup& group, const IrrepRowOptions& options = {});

/// d_Gamma = chi_Gamma(1) of the group's irrep `irrep` (an index into its irrep_names).
int irrep_dimension(const IrrepRowGroup& group, std::size_t irrep);

/// Which irreps a joint eigenspace of symmetry operators holds: for elements a_i of G with
/// U(a_i) = alpha_i on the space (a one-dimensional character psi of the subgroup H they generate,
/// psi(a_i) = alpha_i, extended along words in the a_i), each Gamma's multiplicity of psi in
/// Gamma restricted to H, (1/|H|) sum_{h in H} chi_Gamma(h) psi(h)^*: the number of vectors per
/// Gamma multiplet of H that lie in the eigenspace. Per irrep, in the group's order.
/// \throws std::logic_error if the alpha_i are not the values of a character of H (they would
///         then have no common eigenvector) or a multiplicity is not an integer.
std::vector<int> eigenspace_irrep_content(const IrrepRowGroup& group, const std::vector<std::pair<int, std::complex<double>>>& eigen);

/// Sets out.irrep_names and out.characters from a character table (the cube's, with QSqrt2 values,
/// or a polyhedral one, with cyclotomic values), each irrep's class function expanded to every
/// element through class_of.
template <class Table>
void set_irrep_characters(IrrepRowGroup& out, const Table& table, const std::vector<int>& class_of) {
  out.irrep_names = table.irrep_names;
  out.characters.clear();
  for (const auto& chi : table.irr) {
    std::vector<std::complex<double>> per_element(class_of.size());
    for (std::size_t e = 0; e < per_element.size(); ++e) {
      const auto& value = chi[static_cast<std::size_t>(class_of[e])];
      if constexpr (std::is_same_v<std::decay_t<decltype(value)>, QSqrt2>) per_element[e] = value.to_double();
      else per_element[e] = value.to_complex();
    }
    out.characters.push_back(std::move(per_element));
  }
}

}  // namespace cubemono
