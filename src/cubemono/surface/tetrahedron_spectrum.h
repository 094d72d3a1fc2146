#pragma once
/// \file tetrahedron_spectrum.h
/// The M = 0 spectrum of the regular tetrahedron's surface in closed form, in the continuum and on
/// the mesh: the independent reference the surface Laplacian is tested against.
///
/// The surface of the unit-edge tetrahedron is flat with four cone points of angle pi: it is the
/// torus C / Lambda, Lambda = 2 (Z + Z e^{i pi/3}), folded by z -> -z, the cone points being the
/// four half periods (Belin et al. 2019, cited in the paper). Its Laplace eigenfunctions are the
/// even ones on the torus, cos(2 pi k.x) with k in Lambda*, so
///   E = (4 pi^2 / 3) (m1^2 - m1 m2 + m2^2),   (m1, m2) in Z^2 modulo +-,
/// each pair {m, -m} once: the Loeschian norms 0, 1, 3, 4, 7, ... with multiplicity 1 for 0 and
/// half the number of lattice vectors of that norm otherwise (3 or 6 below 49).
/// The mesh with spacing h = 1/n is the quotient of the torus's triangular lattice of 2n x 2n
/// points by the same fold (a cone point's six torus neighbours pair into its three), and the
/// cotangent Laplacian (surface_hamiltonian.h) is the torus's six-point Laplacian restricted to
/// even functions, so exactly
///   E = (2 n^2 / 3) (6 - 2 cos(pi m1 / n) - 2 cos(pi m2 / n) - 2 cos(pi (m1 - m2) / n)),
/// (m1, m2) in (Z / 2n)^2 modulo +-, which is 2 n^2 + 2 values, one per site.
#include <vector>

namespace cubemono {

/// A level of the continuum: E = (4 pi^2 / 3) norm with the multiplicity above.
struct TetrahedronLevel {
  long norm = 0;          // m1^2 - m1 m2 + m2^2
  int multiplicity = 0;
  double energy = 0;
};

/// The lowest `count` distinct continuum levels of the unit-edge tetrahedron at M = 0.
std::vector<TetrahedronLevel> tetrahedron_continuum_levels(int count);

/// All 2 n^2 + 2 eigenvalues of the mesh Laplacian at spacing 1/n, ascending, with multiplicity.
std::vector<double> tetrahedron_mesh_eigenvalues(int n);

}  // namespace cubemono
