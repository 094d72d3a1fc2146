#pragma once
/// \file gauge_field.h
/// GaugeField: the exact magnetic link phases of the paper's two-patch (Wu-Yang) gauge on the
/// cube lattice, for a monopole number M (B = M pi/3 per face).
///
/// Gauge I (sites with z >= 0): A = (B/2)(x yhat - y xhat) on the top face and
/// A = [(1/2 - z) B + B/4] shat on the side faces. Gauge II (sites with z < 0):
/// A = -(B/2)(x yhat - y xhat) on the bottom face and A = -[(z + 1/2) B + B/4] shat on the sides.
/// The transition is Lambda = 3Bs/2 (A_II = A_I - grad Lambda, psi_II = e^{-i Lambda} psi_I), with
/// the perimeter coordinate s in [0, 4): s = 0 on the vertical edge x = y = -1/2, the seam of Lambda.
/// Convention for N_d odd: sites on the cut z = 0 belong to gauge I.
///
/// The phase of link i -> j is theta_ij = int_i^j A.dl in the gauge of site i, minus Lambda(j) when
/// j is in gauge II and i in gauge I (plus Lambda(j) the other way): the equation at site i is
/// written in i's gauge and the neighbour is converted by the transition function. The lattice
/// Hamiltonian is H_ij = -(N_d-1)^2 exp(-i theta_ij) for neighbours and H_ii = (N_d-1)^2 deg(i),
/// the gauge-covariant discretization of -(grad - iA)^2 (so theta_ji = -theta_ij makes H Hermitian).
///
/// Every theta_ij is an exact rational multiple of B: theta_ij = c_ij B with c_ij in Z/(4 n^2).
/// With B = M pi/3 and M = p/q, theta_ij / pi is a multiple of 1/D, D = 24 n^2 q; phases are held
/// as integer numerators over D reduced to [0, 2D) (exact: all arithmetic is integer).
#include <memory>
#include <string>
#include <vector>

#include "cubemono/lattice/cube_lattice.h"
#include "cubemono/exact/rational.h"

#include "cubemono/core/verdict.h"

namespace cubemono {

/// c_ij for every link, exactly: theta_ij = c_ij B, as integers C_ij = 4 n^2 c_ij.
std::vector<long long> link_flux_coefficients(const CubeLattice& l);
/// The same coefficients computed a second way, with GMP rationals straight from the vector
/// potential formulas and physical coordinates (for tests and the Dirac derivation).
std::vector<Rational> link_flux_coefficients_rational(const CubeLattice& l);
/// 0 for gauge I (z >= 0), 1 for gauge II.
int site_gauge(const CubeLattice& l, int site);
/// The perimeter coordinate s of a side-face site, times n (an integer in 0..4n-1).
int perimeter_coordinate(const CubeLattice& l, int site);

struct GaugeField {
  std::shared_ptr<const CubeLattice> lattice;  // the lattice (shared: fields at many M reuse one)
  Rational M;                            // monopole number, B = M pi / 3
  long long D = 1;                       // phases are k pi / D
  std::vector<long long> theta;          // theta_ij over D in [0, 2D), per link i -> j

  long long flux_per_plaquette() const;  ///< B/(N_d-1)^2 over D, in [0, 2D)
  Rational phase_over_pi(long long numerator) const { return make_rational(numerator, D); }
};

/// The two-patch Wu-Yang gauge field of a monopole of flux B = M pi / 3 per face on the lattice l.
/// \param l the lattice (shared, so that fields of several M can use one).
/// \param M the monopole number; non-integer M is allowed so that the Dirac condition can be
///          seen to fail (the seam plaquettes then carry a flux off by a non-multiple of 2 pi).
/// \returns link phases theta_ij pi / D, exact rationals multiples of pi, one per directed link.
/// \pre l non-null (std::invalid_argument otherwise).
/// Example: examples/gauge_field.cpp.
GaugeField gauge_field(std::shared_ptr<const CubeLattice> l, const Rational& M);
/// Convenience form that copies the lattice.
GaugeField gauge_field(const CubeLattice& l, const Rational& M);
/// The field on a fresh cube_lattice(nd): what most callers want.
GaugeField gauge_field(const Rational& M, int nd);

/// "0", "pi", "pi/6", "7pi/3", "-2pi/3": r pi as text.
std::string pi_multiple_text(const Rational& r);

/// theta of the oriented link a -> b (theta_ba = -theta_ab), unreduced sign; throws
/// std::logic_error if a and b are not neighbours.
long long oriented_theta(const GaugeField& f, const LinkIndex& links, int a, int b);
/// theta read along a signed link as LinkIndex gives it (+(e+1): as stored, -(e+1): reversed).
inline long long theta_along(const GaugeField& f, int signed_link) {
  return signed_link > 0 ? f.theta[signed_link - 1] : -f.theta[-signed_link - 1];
}

/// Reduces a numerator to [0, 2D).
long long reduce_phase(long long k, long long D);

/// One line per check: every oriented plaquette sum equals B/(N_d-1)^2 mod 2 pi (naming the
/// plaquettes where it fails), theta_ji = -theta_ij, and the total flux 6B.
CheckList flux_checks(const GaugeField& f);
/// Indices of the plaquettes whose oriented phase sum differs from B/(N_d-1)^2 mod 2 pi.
std::vector<int> failing_plaquettes(const GaugeField& f);
/// "plaquette 123 on face x=-1/2 at (X,Y,Z)=(0,3,4)": a readable name for a plaquette.
std::string plaquette_description(const CubeLattice& l, int p);

/// The Dirac quantization derived from the lattice: with B free, plaquette p is right iff
/// d_p B is in 2 pi Z, where d_p = (sum of c over p) - 1/n^2; and the transition function is
/// single-valued around the belt iff 6B is in 2 pi Z. The allowed set is B in (2 pi / G) Z with G
/// the rational gcd of the non-zero d_p and 6.
struct DiracCondition {
  Rational quantum_over_pi;                   // the allowed B are multiples of this times pi
  std::vector<int> constraining_plaquettes;   // plaquettes with d_p != 0
  std::vector<Rational> constraints;          // their d_p (B-coefficients of the mismatch)
  Rational belt_winding;                      // Lambda(s=4) - Lambda(s=0) in units of B (= 6)
};
DiracCondition derive_dirac_condition(const CubeLattice& l);
/// Bytes that cube_lattice(nd) and derive_dirac_condition take together (the lattice and one
/// exact rational per plaquette): measured peak resident sizes of `cubemono dirac` were 17, 42,
/// 139 and 278 MB at N_d = 64, 128, 256, 384 (314-344 bytes per site); this allows 400 per site
/// and 16 MB for the process, so that a request can be refused before the lattice is built.
double estimated_dirac_bytes(int nd);

}  // namespace cubemono
