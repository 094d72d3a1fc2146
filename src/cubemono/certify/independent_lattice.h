#pragma once
/// \file independent_lattice.h
/// The checker's own construction of the lattice problem of a lowest-Landau-level certificate,
/// from the paper's definitions and nothing of the generator (lattice/ is never included):
///
///   - sites: the integer points (X, Y, Z) in {0..n}^3, n = N_d - 1, with a coordinate 0 or n, in
///     lexicographic (X, Y, Z) order (not the generator's order);
///   - plaquettes: the unit squares of the six faces, counterclockwise about the outward normal;
///     links: their sides;
///   - a gauge field with flux B/n^2 = M pi / (3 n^2) through every plaquette, built without any
///     vector potential: phase 0 on a breadth-first spanning tree of the sites, and the other
///     links solved one at a time from plaquettes that have a single unknown side (the co-tree
///     links form a tree of the dual graph, so this reaches every link); the last plaquette then
///     closes with the right flux exactly when 6 B is a multiple of 2 pi (Dirac), which is checked;
///   - H_ij = -n^2 exp(-i theta_ij) on links, H_ii = n^2 deg(i): the continuum lattice Hamiltonian;
///   - the gauge-modified rotations U (U psi)(R r) = exp(i pi chi(R r)) psi(r) for the rotation of
///     each quaternion q (v -> q v q^*, computed by its action), with chi solved link by link
///     from theta_{R i, R j} = theta_ij + pi chi(R j) - pi chi(R i) and checked on every link.
///
/// The spectrum and the traces of the U on eigenspaces do not depend on the gauge; the one free
/// constant of each U does, and is fixed by the generator's convention stated gauge-invariantly.
/// The generator fixes C4 = U(q4), q4 = (1 + k)/sqrt2, by "chi = M/4 on the top face" in the
/// symmetric gauge A = (B/2)(x yhat - y xhat) of that face. The phase of U at a site that the
/// rotation fixes is gauge invariant, and so is pi chi(R r) - theta_{r -> R r} for a site r next
/// to its image. Hence: for odd N_d, chi = M/4 at the centre site of the top face; for even N_d,
/// pi chi(R r) - theta_{r -> R r} = pi M/4 - Phi/4 for a corner r of the central plaquette of the
/// top face (in the symmetric gauge theta along each side of that plaquette is Phi/4, Phi = B/n^2).
/// C3 = U(q3), q3 = (1 + i + j + k)/2, has its constant from the relations C3^3 = (C4 C3)^2 =
/// (-1)^M, which leave exactly one choice; the other 46 operators are products of these two.
/// Phases are numerators over D = 12 n^2 (so that Phi = 4M / D and every constant above is an
/// integer over D).
#include <string>
#include <vector>

#include "cubemono/ball/hermitian.h"
#include "cubemono/exact/quaternion.h"
#include "cubemono/exact/qsqrt2.h"

namespace cubemono::checker {

struct IndependentLattice {
  int nd = 0, n = 0;
  long M = 0;
  long long D = 1;                                 // phases are k pi / D
  std::vector<std::array<int, 3>> sites;
  std::vector<std::array<int, 2>> links;           // i < j
  std::vector<long long> theta;                    // of link i -> j, over D in [0, 2D)
  std::vector<std::vector<std::pair<int, int>>> neighbours;  // (j, +-(link + 1)) per site

  /// Index of (X, Y, Z), or -1.
  int site(int X, int Y, int Z) const;
  /// theta of the oriented link a -> b over D; std::logic_error if not neighbours.
  long long theta_along(int a, int b) const;
};

/// The lattice and its gauge field at N_d for integer M >= 0. Throws std::invalid_argument for N_d
/// outside 2..kIndependentNdMax and std::logic_error if the flux does not close (it always does for
/// integer M: that is the Dirac condition, and the check that the construction is right).
IndependentLattice independent_lattice(long M, int nd);
constexpr int kIndependentNdMax = 64;

/// H of the lattice as balls (ball::kProofPrecision), with the phase table it used.
ball::HermitianBallMatrix independent_hamiltonian(const IndependentLattice& l, ball::PhaseTable& phases);

/// One gauge-modified operator, with the quaternion it represents.
struct IndependentOperator {
  Quaternion<QSqrt2> q;
  ball::PhasePermutation u;
};

/// The 48 operators of 2O on the lattice (for even M, q and -q act alike), built from the two
/// generators as stated above. Throws std::logic_error if a rotation does not map the lattice to
/// itself, does not commute with H on some link, or the relations fail (a construction error).
std::vector<IndependentOperator> independent_operators(const IndependentLattice& l);

}  // namespace cubemono::checker
