#pragma once
/// \file surface_gauge_field.h
/// SurfaceGaugeField: exact link phases of a monopole of charge M on the mesh of a Platonic solid
/// (surface_mesh.h), by a construction that needs no coordinates and no patches.
///
/// The flux 2 pi M is spread evenly: each of the P = F n^2 small plaquettes carries
/// Phi = 2 pi M / P (B = 2 pi M / F per solid face: pi M/2 tetrahedron, pi M/3 cube, pi M/4
/// octahedron, pi M/10 icosahedron; a field strength b = B / (face area) on the unit-edge solid).
/// On the cube this is a second field beside the paper's Wu-Yang patches (gauge_field.h), with the
/// same flux through every plaquette, hence gauge-equivalent to it.
/// Construction (tree / co-tree): the links of a breadth-first spanning tree from site 0 get
/// theta = 0. The other links (E - V + 1 = P - 1 of them on a sphere) are the edges of a spanning
/// tree of the dual graph; peeling that tree from its leaves, each plaquette but the last has one
/// unknown link when it is reached, which is solved so that the plaquette's counterclockwise
/// sum is Phi. The last plaquette (the root) then carries Phi - 2 pi M, because the oriented sums
/// of all plaquettes add up to 0 for any phases (each link appears twice, oppositely): the Dirac
/// condition M in Z is derived there, and a non-integer M fails at that named plaquette only.
/// Any two fields with the same plaquette fluxes differ by a gauge transformation on a sphere, so
/// the spectrum does not depend on the tree.
///
/// Phases are exact: theta_ij / pi = k / D with D = q P L for M = p/q, L the least common
/// multiple of the vertex valence v (3, 4, 5) and the face size s (3, 4), held as k in [0, 2D): L
/// makes the rotation operators' phases M/v at the solid's vertices and M/s, Phi/(s pi) at its
/// face centres (surface_rotation.h) numerators over the same D. (A multiple of D changes no
/// value: unit_phase divides the same real numbers.)
#include <memory>
#include <string>
#include <vector>

#include "cubemono/core/verdict.h"
#include "cubemono/exact/rational.h"
#include "cubemono/surface/surface_mesh.h"

namespace cubemono {

/// L = lcm(vertex valence, face size): 3 tetrahedron, 12 cube and octahedron, 15 icosahedron.
long long phase_lcm(const Polyhedron& solid);

struct SurfaceGaugeField {
  std::shared_ptr<const SurfaceMesh> mesh;
  Rational M;
  long long D = 1;                       // phases are k pi / D
  std::vector<long long> theta;          // per link (i, j) as stored (i < j), read i -> j, in [0, 2D)
  std::vector<char> tree_link;           // 1 for the spanning tree's links (theta = 0)
  int root_plaquette = -1;               // the plaquette that absorbs Phi - 2 pi M

  long long flux_per_plaquette() const;  ///< Phi / pi as a numerator over D, in [0, 2D)
};

/// The field of charge M (any rational, so that the Dirac condition can be seen to fail).
SurfaceGaugeField surface_gauge_field(std::shared_ptr<const SurfaceMesh> mesh, const Rational& M);

/// theta of the oriented link a -> b (theta_ba = -theta_ab); std::logic_error if not neighbours.
long long oriented_surface_theta(const SurfaceGaugeField& f, int a, int b);
/// The oriented sum of theta around plaquette p (counterclockwise), a numerator over D, unreduced.
long long plaquette_phase(const SurfaceGaugeField& f, int p);
/// The plaquettes whose phase differs from Phi modulo 2 pi.
std::vector<int> failing_surface_plaquettes(const SurfaceGaugeField& f);
/// "plaquette 412 (upward) on face 3 at (a,b,c) = (2,5,4)": a readable name.
std::string surface_plaquette_description(const SurfaceMesh& m, int p);

/// The Dirac condition derived on the mesh: the coefficient of every link in the sum of all
/// oriented plaquette sums, computed (each must be 0, which makes P Phi = 2 pi M = 0 mod 2 pi
/// necessary), and the construction above showing it sufficient. quantum_over_pi is the allowed
/// step of B per solid face over pi (2 / F: M integral).
struct SurfaceDiracCondition {
  bool incidence_cancels = false;   // every link's coefficient in the total is 0
  Rational quantum_over_pi;         // B per solid face in multiples of this times pi
  long long plaquettes = 0;         // P
};
SurfaceDiracCondition derive_surface_dirac_condition(const SurfaceMesh& m);

/// One line per check: every plaquette's phase equal to Phi mod 2 pi (naming the first that is
/// not), the tree links at zero, and the total flux P Phi = 2 pi M.
CheckList surface_flux_checks(const SurfaceGaugeField& f);

}  // namespace cubemono
