#pragma once
/// \file surface_figure_studies.h
/// The computations behind the surfaces' figures (output/figure_data.h renders them): the
/// Landau-level fan of each Platonic surface with its vertex states counted, and the gallery of
/// its lowest manifolds. Nothing here formats.
///
/// Units. Every solid has unit edge and area A; the monopole's field is b = 2 pi M / A, and the
/// continuum Landau levels of a sphere-like surface of that area sit near E_n = (2n + 1) b. The
/// fan is drawn in units of 2 pi / A, E A / (2 pi), so that E_n = (2n + 1) M on every solid and
/// the solids can be set side by side (the cube: A = 6, E_n = (pi/3)(2n + 1) M, the paper's lines).
///
/// Vertex states. The cone points of a solid (its 4, 8, 6 or 12 vertices, 3, 3, 4 or 5 faces
/// meeting, angle deficit pi, pi/2, 2 pi/3, pi/3) are where the surface is curved; the cube binds
/// an octet of corner states in the gap between the n = 1 and n = 2 levels (Sec. VI, the
/// landau_levels figure). A state's vertex weight is its probability within graph distance r of a
/// solid vertex, r = default_corner_radius(N_d) (the cube's corner rule); a state is vertex-
/// localized when that weight is at least `enrichment` (2) times the share of sites there, what a
/// state spread evenly would have. The in-gap states are those a quarter spacing (M/2 in these
/// units) or more away from both the n = 1 and the n = 2 lines, between them: the cube's count.
/// These are numerical observations (double precision, dense eigensolver), not proofs.
///
/// The prediction they are compared with, exact: near a vertex the surface is a cone of angle
/// alpha = (valence) x (the face's angle), alpha = 2 pi / nu. In polar coordinates (r, phi),
/// phi in [0, alpha), with A_phi = b r^2 / 2, a state e^{i l phi} needs l = nu m, m integer, and the
/// plane's radial problem with |m| -> nu |m| gives E = b (2 n_r + 1 + nu (|m| - m)): the states
/// with m >= 0 are the Landau levels (as in the plane), those with m < 0 are shifted to
/// E = b (2 n_r + 1 + 2 nu |m|), one per vertex, with density r^{2 nu |m|} e^{-b r^2/2}: a ring of
/// radius sqrt(2 nu |m|) l_B about the vertex, zero at the vertex itself. The first, m = -1, n_r = 0,
/// sits at E = (1 + 2 nu) b: nu = 2 (tetrahedron) puts it on n = 2, so the tetrahedron has no
/// states between levels (its mesh levels are exactly degenerate); nu = 4/3 (cube) puts it at 11/3,
/// nu = 3/2 (octahedron) at 4, both inside the counted window (7/2, 9/2), one state per vertex;
/// nu = 6/5 (icosahedron) at 17/5, within a quarter spacing of n = 1, not counted.
#include <complex>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "cubemono/analysis/figure_studies.h"
#include "cubemono/exact/rational.h"
#include "cubemono/lattice/cube_lattice.h"
#include "cubemono/spectrum/surface_spectrum.h"
#include "cubemono/surface/surface_mesh.h"

namespace cubemono {

/// Per site, the graph distance (number of links) to the nearest solid vertex of `m`.
std::vector<int> vertex_distances(const SurfaceMesh& m);
/// The same on the cube's lattice: the distance to the nearest corner (a site with three links).
std::vector<int> corner_distances(const CubeLattice& l);
/// The sites within graph distance `radius` of a solid vertex, ascending.
std::vector<int> vertex_region(const SurfaceMesh& m, int radius);

/// Per column of `vectors`, its probability on `region` (the sum of |psi_i|^2 over i in region).
std::vector<double> region_weights(const Eigen::MatrixXcd& vectors, const std::vector<int>& region);

/// nu = 2 pi / alpha for the solid's vertices, exactly: 2k / (valence (k - 2)) for k-gon faces.
Rational cone_nu(const Polyhedron& solid);
/// A cone state's energy over b: 2 n_r + 1 + nu (|m| - m).
Rational cone_level(const Rational& nu, long n_r, long m);

struct FanColumn {
  long M = 0;
  std::vector<double> energies;       // the whole spectrum, ascending, in units of 2 pi / A
  std::vector<double> vertex_weight;  // per state
  long lll_states = 0;                // below 2M, the midpoint of the n = 0 and n = 1 lines (+ a rounding margin at M = 0)
  long in_gap = 0;                    // between 3M + M/2 and 5M - M/2
  long in_gap_at_vertices = 0;        // of those, the vertex-localized ones
  double in_gap_mean = 0;             // their mean energy over M (in these units), 0 without any
  // Where the in-gap states are: per graph distance d from the nearest vertex, their mean
  // probability on the sites at distance d over the fraction of sites there (1 everywhere for an
  // even spread; > 1 where they concentrate). Empty without in-gap states.
  std::vector<double> in_gap_profile;
};

struct LandauFan {
  std::string surface;                // cube, tetrahedron, octahedron or icosahedron
  int nd = 0;
  std::size_t sites = 0, vertices = 0;
  int valence = 0;                    // faces meeting at a vertex
  double area = 0;                    // unit edge
  int radius = 0;                     // of the vertex region
  double even_share = 0;              // fraction of sites in the vertex region
  double enrichment = 2.0;
  Rational nu;                        // cone_nu of the solid
  Rational first_cone_level;          // cone_level(nu, 0, -1) = 1 + 2 nu
  long predicted_in_gap = 0;          // vertices if 7/2 < 1 + 2 nu < 9/2 (the counted window), else 0
  std::vector<double> distance_share; // per graph distance d from the nearest vertex, the fraction of sites there
  std::vector<FanColumn> columns;     // M = 0..Mmax
};

/// The whole spectra of `surface` at N_d for M = 0..Mmax (dense, the columns concurrently), with
/// every state's vertex weight. The cube is the paper's continuum operator (N_d - 1)^2 (D - A_U),
/// the other solids the cotangent Laplacian of surface_hamiltonian.h.
/// \throws std::invalid_argument for an unknown surface, N_d outside 2..kMaxSurfaceNd or Mmax
///         outside 0..1000; StudyNotComputed if a dense solve fails.
LandauFan landau_fan(const std::string& surface, int nd, long mmax, const StudyProgress& progress = {});
/// The same for M = mmin..mmax only (columns in that order).
LandauFan landau_fan(const std::string& surface, int nd, long mmin, long mmax, const StudyProgress& progress);

/// What `corners --surface S` computes at one (N_d, M): the fan's column (the whole spectrum, the
/// in-gap states between n = 1 and n = 2 and where they sit) against the cone prediction, and the
/// lowest `count` manifolds labelled, those in the counted window (7/2, 9/2) M marked.
struct VertexStateStudy {
  LandauFan fan;                              // one column, M
  SurfaceSpectrum spectrum;                   // the lowest count manifolds (vectors dropped)
  std::vector<std::size_t> in_gap_manifolds;  // indices into spectrum.manifolds inside the window
  Verdict verdict = Verdict::Inconclusive;    // Holds: the in-gap count is the prediction; Inconclusive
                                              // otherwise (the prediction is for resolved levels, large M)
  std::string detail;
};
/// 	hrows as landau_fan and surface_spectrum; std::invalid_argument above 4000 sites (dense).
VertexStateStudy vertex_state_study(const std::string& surface, long M, int nd, std::size_t count);

/// The smallest M of the fan from which in_gap equals `count` for every M up to the last, or -1
/// (for the cube, count 8: the paper's octet; predicted_in_gap for each solid).
long in_gap_count_from(const LandauFan& fan, long count);

struct SurfaceGalleryState {
  double energy = 0;
  std::complex<double> lambda;      // eigenvalue of the generator at solid vertex 0
  double vertex_weight = 0;
  Eigen::VectorXcd psi;             // normalized, per site
};
struct SurfaceGalleryManifold {
  Manifold manifold;
  std::vector<SurfaceGalleryState> states;
};
struct SurfaceGalleryStudy {
  SurfaceSpectrum spectrum;         // vectors dropped
  std::shared_ptr<const SurfaceMesh> mesh;
  int generator_valence = 0;        // the order k of the rotation about vertex 0 (its lift has order 2k for odd M)
  std::vector<SurfaceGalleryManifold> manifolds;
};
/// The lowest manifolds of `surface` (triangle-faced) at (N_d, M) holding at least `states`
/// states, each in the eigenbasis of the gauge-modified rotation by 2 pi/k about solid vertex 0
/// (k its valence), with each state's vertex weight.
/// \throws as surface_spectrum; StudyNotComputed if the solver did not converge.
SurfaceGalleryStudy surface_gallery_study(const std::string& surface, long M, int nd, std::size_t states);

}  // namespace cubemono
