#pragma once
/// \file cube_lattice.h
/// CubeLattice: the paper's discretization of the cube surface (Sec. IV). Each face carries an
/// N_d x N_d grid; sites on shared edges and corners are identified. Sites are held in integer
/// coordinates (X, Y, Z) in 0..n, n = N_d - 1, for the physical point
/// (x, y, z) = (X/n - 1/2, Y/n - 1/2, Z/n - 1/2) on the cube with corners at (+-1/2, +-1/2, +-1/2).
///
/// Canonical site order (so another solver can reproduce it): lexicographic in (Z, Y, X), i.e.
/// the bottom face z = -1/2 row by row (Y then X), then each intermediate height Z = 1..n-1 as a
/// ring ordered by (Y, X), then the top face. site_index() computes the index in O(1).
/// Faces are numbered 0: z = +1/2 (top), 1: z = -1/2 (bottom), 2: y = -1/2, 3: x = +1/2,
/// 4: y = +1/2, 5: x = -1/2 (the side faces in the order of the perimeter coordinate s); a site's
/// home face is the lowest-numbered face that contains it.
/// Links are oriented along +x, +y or +z; plaquettes list their corners counterclockwise seen
/// from outside (orientation by the outward normal).
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "cubemono/core/verdict.h"

namespace cubemono {

/// Largest N_d accepted by the lattice commands (memory grows as 6 N_d^2 sites).
constexpr int kMaxNd = 1024;
/// The monopole numbers every front end takes on the cube's lattice (--M, Python's M=).
constexpr long kMaxLatticeM = 1000;
/// The largest number of manifolds a request may ask for (--manifolds, Python's manifolds=).
constexpr long kMaxManifolds = 1000000;

/// "must be in lo..hi, got <got>": the one message for an integer out of its range, used by the
/// command line's validators and the Python module alike.
std::string range_message(long lo, long hi, const std::string& got);
/// The command line's ranges for a lattice request, as the library's own check: M in
/// 0..kMaxLatticeM, N_d in 2..kMaxNd and (when asked) manifolds in 1..kMaxManifolds.
/// \throws std::invalid_argument "M: must be in 0..1000, got -1" (the name without the dashes of
///         the option it is on the command line).
void check_lattice_request(long M, long nd, long manifolds = 1);

struct CubeLattice {
  int nd = 0;                                  // N_d, grid points per face edge
  int n = 0;                                   // N_d - 1, lattice spacing 1/n
  std::vector<std::array<int, 3>> sites;       // integer coordinates (X, Y, Z), canonical order
  std::vector<int> home_face;                  // lowest-numbered face containing the site
  std::vector<std::array<int, 2>> links;       // (i, j) with j = i + one unit along +x, +y or +z
  std::vector<int> link_axis;                  // 0, 1, 2 for x, y, z
  std::vector<std::array<int, 4>> plaquettes;  // corners counterclockwise about the outward normal
  std::vector<int> plaquette_face;             // face of each plaquette

  std::size_t site_count() const { return sites.size(); }
  /// Index of the surface site (X, Y, Z); -1 if the point is not a surface site of the grid.
  int site_index(int X, int Y, int Z) const;
};

/// 6 N_d^2 - 12 N_d + 8, the number of sites, without building the lattice.
std::size_t cube_site_count(int nd);

/// The lattice for N_d >= 2. Throws std::invalid_argument naming N_d when it is out of 2..kMaxNd.
CubeLattice cube_lattice(int nd);

/// The links at each site: answers "which link joins a and b, and which way is it stored".
struct LinkIndex {
  /// The entries (neighbour j, signed_link(i, j)) of one site, contiguous.
  struct Range {
    const std::pair<int, int>* first;
    const std::pair<int, int>* last;
    const std::pair<int, int>* begin() const { return first; }
    const std::pair<int, int>* end() const { return last; }
    std::size_t size() const { return static_cast<std::size_t>(last - first); }
  };

  explicit LinkIndex(const CubeLattice& l);
  std::size_t site_count() const { return offset.size() - 1; }
  Range neighbours(int i) const { return {entries.data() + offset[i], entries.data() + offset[i + 1]}; }
  /// e + 1 if link e is stored a -> b, -(e + 1) if stored b -> a, 0 if a and b are not neighbours.
  int signed_link(int a, int b) const;

 private:
  // One flat array in site order (compressed rows): built with two allocations instead of one
  // per site, and read contiguously.
  std::vector<int> offset;                     // entries of site i: [offset[i], offset[i + 1])
  std::vector<std::pair<int, int>> entries;
};

/// sum over the edges a -> b of plaquette p of value[e] read along the edge (+value where the
/// link is stored a -> b, -value where it is stored b -> a). Throws std::logic_error if an edge is
/// not a link.
template <class T>
T oriented_plaquette_sum(const CubeLattice& l, const LinkIndex& links, const std::vector<T>& value, int p) {
  T sum(0);
  for (int k = 0; k < 4; ++k) {
    int s = links.signed_link(l.plaquettes[p][k], l.plaquettes[p][(k + 1) % 4]);
    if (s == 0) throw std::logic_error("oriented_plaquette_sum: a plaquette edge is not a link");
    if (s > 0) sum += value[s - 1];
    else sum -= value[-s - 1];
  }
  return sum;
}

/// Whether (X, Y, Z) lies on face f.
bool on_face(const CubeLattice& l, const std::array<int, 3>& s, int face);
/// Number of links at each site.
std::vector<int> coordination(const CubeLattice& l);

/// Structural checks, one line each ("ok ..." or "FAIL ..."): site, link and plaquette counts,
/// V - E + F = 2, coordination 4 except 3 at the 8 corners, unit links, outward plaquettes.
CheckList lattice_structure_checks(const CubeLattice& l);


}  // namespace cubemono
