#pragma once
/// \file surface_hamiltonian.h
/// The gauge-covariant Laplacian -(grad - iA)^2 on a triangle mesh, by the cotangent (discrete
/// exterior calculus) weights with barycentric vertex dual areas, in its symmetric form.
///
/// Every small triangle is equilateral with side h = 1/n, so every link, inside a face or across a
/// solid edge, has the weight (cot 60 + cot 60)/2 = 1/sqrt3, and site i has the dual area
/// A_i = k_i sqrt3 h^2 / 12, k_i its triangles (6, or 3, 4, 5 at the cone points of the
/// tetrahedron, octahedron, icosahedron). The operator L psi_i = (1/A_i) sum_j w (psi_i - U_ij psi_j)
/// is 4/(k_i h^2) sum_j (psi_i - U_ij psi_j): the six-point stencil 2/(3 h^2) sum in a face,
/// 4/(3 h^2), 1/h^2, 4/(5 h^2) at the cone points. Its symmetric form A^(1/2) L A^(-1/2) is
///   H_ii = 4 n^2,   H_ij = -4 n^2 exp(-i theta_ij) / sqrt(k_i k_j)  for links i - j,
/// Hermitian with the spectrum of L. U_ij = exp(-i theta_ij) as for the cube (hamiltonian.h).
/// With M = 0 and the tetrahedron this is exactly the even part of the triangular-lattice
/// Laplacian on the torus that the tetrahedron folds from (tetrahedron_spectrum.h).
#include <vector>

#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/surface/surface_gauge_field.h"

namespace cubemono {

/// H as above, in double precision (each phase rounded once from its exact value).
SparseComplex build_surface_hamiltonian(const SurfaceGaugeField& f);
/// The pure hopping matrix -A_U of the mesh (Sec. VI's Hofstadter problem on the triangle lattice):
/// (H)_ij = -exp(-i theta_ij) for neighbours, no diagonal, no weights. Flux 2 pi M / P per small
/// triangle, so M = 0..P is one period.
SparseComplex build_surface_hopping(const SurfaceGaugeField& f);

/// The dual areas A_i of the sites, in units of the solid's edge squared.
std::vector<double> dual_areas(const TriangleMesh& m);
/// The field strength b = 2 pi M / (F sqrt3 / 4) of the unit-edge solid, where the continuum's
/// lowest Landau level sits (E = b) with M + 1 states on a sphere.
double field_strength(const SurfaceGaugeField& f);
/// The surface area of the unit-edge solid: F sqrt3 / 4 for triangles, F k / (4 tan(pi/k)) for
/// regular k-gons (6 for the cube).
double surface_area(const Polyhedron& solid);

}  // namespace cubemono
