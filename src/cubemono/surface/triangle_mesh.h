#pragma once
/// \file triangle_mesh.h
/// TriangleMesh: a triangle-faced Platonic solid (tetrahedron, octahedron, icosahedron) meshed with
/// N_d points per edge, each face subdivided into (N_d - 1)^2 equilateral triangles of side
/// h = 1/n, n = N_d - 1 (the solid has edge 1).
///
/// A site is a point (a V0 + b V1 + c V2)/n of a face (V0, V1, V2) with integers a + b + c = n.
/// Its identity is the point as a combination of solid vertices, {(vertex, weight > 0)} sorted by
/// vertex: two faces' descriptions of a point on their common edge or vertex are the same key, so
/// sites are shared along edges and at vertices without any coordinate comparison.
/// Canonical order (so another solver can reproduce it): faces in the solid's order, within a
/// face (b, c) lexicographically (b = 0..n, c = 0..n-b); a site takes the index of its first
/// appearance. Plaquettes are the small triangles, counterclockwise about the outward normal:
/// per face first the n(n+1)/2 upward ones at (a, b, c) + e_k, a + b + c = n - 1, then the
/// n(n-1)/2 downward ones. Links are the triangles' edges, stored (i, j) with i < j.
///
/// The rotation group acts by exact site permutations: g maps the key {(v, w)} to {(perm_g(v), w)}
/// (rotations are linear and permute the vertices), so site_permutations inherit the vertex
/// permutations' homomorphism, which mesh_checks verifies again on sites.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "cubemono/core/verdict.h"
#include "cubemono/surface/polyhedron.h"

namespace cubemono {

struct TriangleMesh {
  std::shared_ptr<const Polyhedron> solid;
  int nd = 0;                                     // N_d, points per solid edge
  int n = 0;                                      // N_d - 1; the spacing is h = 1/n
  std::vector<std::vector<std::pair<int, int>>> keys;  // per site: (solid vertex, weight) sorted, weights sum to n
  std::vector<int> home_face;                     // the first face containing the site
  std::vector<std::array<int, 2>> links;          // (i, j), i < j
  std::vector<std::array<int, 3>> plaquettes;     // counterclockwise about the outward normal
  std::vector<int> plaquette_face;
  std::vector<int> triangles_at;                  // small triangles at each site: 6 in a face or on an edge, the valence at a vertex
  std::vector<std::vector<int>> site_permutations;  // [g][i]: the site rotation g of the solid's group maps i to
  std::vector<int> sites_by_key;                  // the sites sorted by key (for site_of)

  std::size_t site_count() const { return keys.size(); }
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

/// The largest N_d the surface commands accept (sites grow as F N_d^2 / 2).
constexpr int kMaxSurfaceNd = 256;

/// F n^2 / 2 + 2 sites (Euler: V - E + F = 2 with E = 3/2 F n^2), without building the mesh.
std::size_t triangle_mesh_site_count(const Polyhedron& solid, int nd);

/// The mesh of a triangle-faced solid at N_d.
/// \throws std::invalid_argument naming N_d outside 2..kMaxSurfaceNd, or the solid when its faces
///         are not triangles (the cube's lattice is cube_lattice.h).
TriangleMesh triangle_mesh(std::shared_ptr<const Polyhedron> solid, int nd);

/// One line per check: V - E + F = 2, the site, link and plaquette counts of the closed forms,
/// each site's neighbour count equal to its triangle count (6, or the valence at the solid's
/// vertices, which are the only sites that differ), every link in exactly two plaquettes with
/// opposite orientations, and the site permutations a homomorphism of the group (all pairs).
CheckList mesh_checks(const TriangleMesh& m);

}  // namespace cubemono
