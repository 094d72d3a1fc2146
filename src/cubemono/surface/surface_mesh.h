#pragma once
/// \file surface_mesh.h
/// SurfaceMesh: a Platonic solid meshed with N_d points per edge, n = N_d - 1, spacing h = 1/n (the
/// solid has edge 1). Every solid is an instance, the cube included: triangle faces are subdivided
/// into n^2 equilateral triangles, square faces into n^2 squares (the cube's N_d x N_d grid of
/// the paper, as cube_lattice.h builds it on its own path for the paper's field and tables).
///
/// A site is a point of a face with integer weights on the face's vertices, W in total:
///   triangle (V0, V1, V2):      (a V0 + b V1 + c V2) / n,  a + b + c = n,  W = n;
///   square (V0, V1, V2, V3):    the bilinear point with weights ((n-i)(n-j), i(n-j), ij, (n-i)j),
///                               i along V0 -> V1, j along V0 -> V3, W = n^2.
/// Its identity is the point as a combination of solid vertices, {(vertex, weight > 0)} sorted by
/// vertex: two faces' descriptions of a point on their common edge or vertex are the same key (on
/// an edge both rules weigh the two end vertices by their distances), so sites are shared along
/// edges and at vertices without any coordinate comparison.
/// Canonical order (so another solver can reproduce it): faces in the solid's order, within a
/// triangle (b, c) lexicographically (b = 0..n, c = 0..n-b), within a square (j, i) (j = 0..n,
/// i = 0..n); a site takes the index of its first appearance. Plaquettes are the small polygons,
/// counterclockwise about the outward normal: per triangle face first the n(n+1)/2 upward ones at
/// (a, b, c) + e_k, a + b + c = n - 1, then the n(n-1)/2 downward ones; per square face the n^2
/// squares (i, j) -> (i+1, j) -> (i+1, j+1) -> (i, j+1), j outer. Links are the polygons' edges,
/// stored (i, j) with i < j.
///
/// The rotation group acts by exact site permutations: g maps the key {(v, w)} to {(perm_g(v), w)}
/// (rotations are linear and permute the vertices, and both weight rules are intrinsic to the
/// face), so site_permutations inherit the vertex permutations' homomorphism, which mesh_checks
/// verifies again on sites.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "cubemono/core/verdict.h"
#include "cubemono/surface/polyhedron.h"

namespace cubemono {

struct SurfaceMesh {
  std::shared_ptr<const Polyhedron> solid;
  int nd = 0;                                     // N_d, points per solid edge
  int n = 0;                                      // N_d - 1; the spacing is h = 1/n
  std::vector<std::vector<std::pair<int, int>>> keys;  // per site: (solid vertex, weight) sorted, weights sum to n
  std::vector<int> home_face;                     // the first face containing the site
  std::vector<std::array<int, 2>> links;          // (i, j), i < j
  int plaquette_size = 3;                         // corners of a plaquette: 3 (triangles) or 4 (squares), the solid's face size
  std::vector<std::array<int, 4>> plaquettes;     // the first plaquette_size entries, counterclockwise about the outward normal (-1 after)
  std::vector<int> plaquette_face;
  std::vector<int> plaquettes_at;                 // plaquettes at each site: 6 (triangles) or 4 (squares) off the solid's vertices, the valence at one
  std::vector<std::vector<int>> site_permutations;  // [g][i]: the site rotation g of the solid's group maps i to
  std::vector<int> sites_by_key;                  // the sites sorted by key (for site_of)

  std::size_t site_count() const { return keys.size(); }
  /// W, the total weight of every key: n for triangle faces, n^2 for square ones.
  int weight_total() const { return plaquette_size == 3 ? n : n * n; }
  /// The site of solid vertex v (its key {(v, W)}).
  int vertex_site(int v) const { return site_of({{v, weight_total()}}); }
  /// The index of a key, -1 if no site has it (binary search).
  int site_of(const std::vector<std::pair<int, int>>& key) const;
  /// The site permutation induced by a permutation of the solid's vertices (image[i] = the site
  /// that site i goes to). \throws std::logic_error if a site's image is not a site.
  std::vector<int> permute_sites(const std::vector<int>& vertex_permutation) const;
  /// The link joining a and b and the sign of reading it a -> b: (e, +1) if stored (a, b),
  /// (e, -1) if stored (b, a), (-1, 0) if a and b are not neighbours (binary search).
  std::pair<int, int> link_of(int a, int b) const;
  /// Per site its (neighbour, link index) pairs, from `links` (the walks of the field and the
  /// rotations read it).
  std::vector<std::vector<std::pair<int, int>>> neighbours() const;
  /// The site's position on the solid scaled to edge 1, in double precision (for export and plots).
  std::array<double, 3> position(int site) const;
};

/// The largest N_d the surface commands accept (sites grow as F N_d^2 / 2 on triangles).
constexpr int kMaxSurfaceNd = 256;

/// The site count without building the mesh, from Euler's V - E + F = 2 with F n^2 plaquettes of
/// s corners and E = s F n^2 / 2 links: F n^2 / 2 + 2 on triangles, F n^2 + 2 on squares.
std::size_t surface_mesh_site_count(const Polyhedron& solid, int nd);

/// The mesh of the solid at N_d.
/// \throws std::invalid_argument naming N_d outside 2..kMaxSurfaceNd.
SurfaceMesh surface_mesh(std::shared_ptr<const Polyhedron> solid, int nd);

/// One line per check: V - E + F = 2, the site, link and plaquette counts of the closed forms,
/// each site's neighbour count equal to its plaquette count (6 on triangles, 4 on squares, or the
/// valence at the solid's vertices, which are the only sites that differ), every link in exactly two plaquettes with
/// opposite orientations, and the site permutations a homomorphism of the group (all pairs).
CheckList mesh_checks(const SurfaceMesh& m);

}  // namespace cubemono
