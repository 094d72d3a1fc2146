#pragma once
/// \file surface_hamiltonian.h
/// The gauge-covariant Laplacian -(grad - iA)^2 on a surface mesh (surface_mesh.h) in its
/// symmetric form, H = A^(-1/2) L_w A^(-1/2) with link weights w and site areas A_i:
///   H_ii = c t_i / a_i,   H_ij = -c exp(-i theta_ij) / sqrt(a_i a_j)  for links i - j,
/// t_i the plaquettes at site i and the integers c (stencil_scale) and a_i (area_weight) of the
/// face type:
/// - triangles: the cotangent (discrete exterior calculus) weights with barycentric vertex dual
///   areas. Every small triangle is equilateral with side h = 1/n, so every link, inside a face or
///   across a solid edge, has w = (cot 60 + cot 60)/2 = 1/sqrt3, and A_i = t_i sqrt3 h^2 / 12
///   (t_i = 6, or 3, 4, 5 at the cone points of the tetrahedron, octahedron, icosahedron). Then
///   L psi_i = (1/A_i) sum_j w (psi_i - U_ij psi_j) = 4/(t_i h^2) sum_j (psi_i - U_ij psi_j): the
///   six-point stencil 2/(3 h^2) sum in a face, 4/(3 h^2), 1/h^2, 4/(5 h^2) at the cone points;
///   c = 4 n^2, a_i = t_i.
/// - squares (the cube): the paper's operator, the five-point stencil 1/h^2 sum_j (psi_i - U_ij
///   psi_j) with w = 1 and the uniform site area h^2 (which at the solid's eight corners is 4/3 of
///   the dual area 3h^2/4: the paper's choice, kept so the cube's spectra are the paper's);
///   c = n^2, a_i = 1, i.e. H = n^2 (deg - A_U) exactly as hamiltonian.h builds it.
/// Hermitian with the spectrum of L. U_ij = exp(-i theta_ij) as for the cube (hamiltonian.h).
/// With M = 0 and the tetrahedron this is exactly the even part of the triangular-lattice
/// Laplacian on the torus that the tetrahedron folds from (tetrahedron_spectrum.h).
#include <vector>

#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/surface/surface_gauge_field.h"

namespace cubemono {

/// c of the stencil above: 4 n^2 on triangles, n^2 on squares.
long stencil_scale(const SurfaceMesh& m);
/// a_i of the stencil above: t_i on triangles, 1 on squares.
int area_weight(const SurfaceMesh& m, std::size_t site);

/// H as above, in double precision (each phase rounded once from its exact value).
SparseComplex build_surface_hamiltonian(const SurfaceGaugeField& f);
/// The pure hopping matrix -A_U of the mesh (Sec. VI's Hofstadter problem on the mesh's lattice):
/// (H)_ij = -exp(-i theta_ij) for neighbours, no diagonal, no weights. Flux 2 pi M / P per small
/// plaquette, so M = 0..P is one period.
SparseComplex build_surface_hopping(const SurfaceGaugeField& f);

/// The site areas A_i of the symmetric form above, in units of the solid's edge squared.
std::vector<double> dual_areas(const SurfaceMesh& m);
/// The field strength b = 2 pi M / (surface area) of the unit-edge solid, where the continuum's
/// lowest Landau level sits (E = b) with M + 1 states on a sphere.
double field_strength(const SurfaceGaugeField& f);
/// The surface area of the unit-edge solid: F sqrt3 / 4 for triangles, F k / (4 tan(pi/k)) for
/// regular k-gons (6 for the cube).
double surface_area(const Polyhedron& solid);

}  // namespace cubemono
