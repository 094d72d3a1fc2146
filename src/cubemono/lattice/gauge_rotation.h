#pragma once
/// \file gauge_rotation.h
/// GaugeRotation: the paper's gauge-modified rotation operators on the lattice (Secs. III, IV),
/// (U psi)(r) = exp(i pi chi(r)) psi(R^-1 r): a site permutation (the cube rotation R) followed by
/// a site-diagonal gauge phase, one operator per element of 2O.
///
/// Commutation with H, checked link by link: for every link i -> j,
///   theta_{R(i) R(j)} = theta_ij + pi chi(R(j)) - pi chi(R(i))   (mod 2 pi),
/// together with deg(R(i)) = deg(i). Given R, this fixes chi up to one constant (the lattice is
/// connected; a spanning-tree walk solves it, and every other link is then checked).
///
/// The constants. The presentation C4^4 = C3^3 = (C4 C3)^2 = z, z = (-1)^M, leaves exactly one sign
/// free (C4 -> -C4, i.e. tensoring with A2, which swaps A1/A2, T1/T2, G1/G2). It is fixed from the
/// continuum: near the centre of a face whose patch is rotation-symmetric about it (the top face in
/// gauge I is the symmetric gauge), the rotation by alpha about the outward normal n acts as
/// exp(-i alpha J_n) with J_n = L_n - M/2 (the monopole shift of J in that patch: the lowest Landau
/// level z^m e^{-B|z|^2/4} has L_n = m >= 0 and J_n = m - M/2 >= -j). Hence the lift
/// q = cos(alpha/2) + sin(alpha/2) n acts there as exp(i alpha M/2) times the plain rotation; for
/// C4 (q4, alpha = pi/2 about +z) chi = M/4 on the whole top face. C3's constant then follows from
/// (C4 C3)^2 = z and C3^3 = z, which leave no choice.
#include <string>
#include <vector>

#include "cubemono/lattice/gauge_field.h"
#include "cubemono/group/cube_groups.h"

#include "cubemono/core/verdict.h"

namespace cubemono {

struct GaugeRotation {
  Quat element;                    // the 2O element this operator represents
  std::string class_name;          // its class (E, Ebar, 8C3, ...)
  std::vector<int> image;          // image[i] = index of R(site i)
  std::vector<long long> phase;    // chi(r) over the field's D, in [0, 2D), indexed by target site r
};

/// The site permutation of a rotation about the cube centre. Throws std::logic_error if a site
/// is not mapped onto a site.
std::vector<int> rotate_sites(const CubeLattice& l, const RotationMatrix& r);

/// The operator of rotation r with the phase chi solving the link equation, up to the constant:
/// chi is fixed so that chi(anchor) = anchor_phase.
GaugeRotation solve_gauge_rotation(const GaugeField& f, const RotationMatrix& r, int anchor, long long anchor_phase);

/// The site action of U_a U_b for any operator type with `image` and `phase` (the cube's and
/// every surface's): image = image_a o image_b, chi(r) = chi_a(r) + chi_b(R_a^-1 r) in [0, 2D),
/// written at r = R_a(i) so that no inverse is needed. Other members are left default.
template <class Op>
Op compose_site_action(const Op& a, const Op& b, long long D) {
  Op c;
  const std::size_t n = a.image.size();
  c.image.resize(n);
  c.phase.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    c.image[i] = a.image[static_cast<std::size_t>(b.image[i])];
    const int r = a.image[i];
    const long long v = a.phase[static_cast<std::size_t>(r)] + b.phase[i];  // both in [0, 2D)
    c.phase[static_cast<std::size_t>(r)] = v >= 2 * D ? v - 2 * D : v;
  }
  return c;
}

/// U_a U_b: image = image_a o image_b, chi(r) = chi_a(r) + chi_b(R_a^-1 r).
GaugeRotation compose(const GaugeRotation& a, const GaugeRotation& b, long long D);
/// Whether two operators are equal as matrices.
bool same_operator(const GaugeRotation& a, const GaugeRotation& b);
/// exp(i pi k/D) times the identity on n sites.
GaugeRotation scalar_operator(std::size_t n, long long k);

/// The generators C4 (q4, about +z) and C3 (q3, about (1,1,1)) with their constants fixed as
/// described above. `flip_sign` multiplies C4 by -1 (the other solution of the relations, kept
/// for tests that show it swaps A1/A2). \pre M is an integer (std::invalid_argument otherwise).
std::pair<GaugeRotation, GaugeRotation> gauge_generators(const GaugeField& f, bool flip_sign = false);

/// All 48 gauge-modified rotations U(g) = G_g R_g, indexed like cached_binary_octahedral(), each
/// the product of the generators along a word for its element; every one commutes with the
/// Hamiltonian and together they form a representation of 2O (of O when M is even).
/// \param f the gauge field.
/// \param flip_sign multiply C4 by -1 (the other solution of the relations; for tests only).
/// \returns per element a site permutation R(i) and exact phases exp(i pi k / D) at the images.
/// \pre f.M an integer (the Dirac condition); std::invalid_argument otherwise.
/// Example: examples/gauge_rotations.cpp.
std::vector<GaugeRotation> gauge_rotations(const GaugeField& f, bool flip_sign = false);

/// Only the operators of `elements` (indices into cached_binary_octahedral()), built along the same
/// words as gauge_rotations(f), so each is identical to its entry there; the other entries are left
/// empty (no sites), so that indices still follow 2O. For a caller that needs a few operators of
/// a large lattice: each holds 12 bytes per site. std::invalid_argument for an index outside 0..47.
std::vector<GaugeRotation> gauge_rotations(const GaugeField& f, const std::vector<int>& elements, bool flip_sign = false);
/// The same from generators already solved (gauge_generators(f, flip_sign)), for a caller that
/// builds two sets of operators of one field.
std::vector<GaugeRotation> gauge_rotations(const GaugeField& f, const std::pair<GaugeRotation, GaugeRotation>& generators,
                                           const std::vector<int>& elements);

/// For each conjugacy class of g (O or 2O), the index in gauge_rotations(f) of an operator acting
/// as its representative: what the traces of a class function are taken with.
std::vector<int> class_operator_indices(const CubeGroup& g);

/// "" or the first link where the commutation equation (or degree preservation) fails.
Check check_commutes_with_hamiltonian(const GaugeField& f, const GaugeRotation& u);

/// Checks on the full set: commutation for all, the relations, the group law
/// U(a) U(b) = U(ab) for all 48^2 pairs, U(-1) = (-1)^M, and the fixed-point rule on the top and
/// bottom faces. One line per check.
CheckList gauge_rotation_checks(const GaugeField& f, const std::vector<GaugeRotation>& ops);

}  // namespace cubemono
