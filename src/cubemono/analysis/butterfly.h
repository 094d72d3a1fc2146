#pragma once
/// \file butterfly.h
/// The Hofstadter butterfly of the cube (Sec. VI): the whole spectrum of the pure hopping matrix
/// -A_U (or of D - A_U) as a function of the flux, M = 0, 1, 2, ... monopole units, i.e. a flux
/// per plaquette of M pi / (3 (N_d - 1)^2), periodic in M with period 6 (N_d - 1)^2.
///
/// Each spectrum is exact to double precision: the symmetry sectors of the spectrum solver
/// (C4, and U_x for the real C4 eigenvalues; mirror pairs solved once) are diagonalized densely,
/// so every eigenvalue appears with its multiplicity and the union is checked to have N values.
#include <array>
#include <functional>
#include <string>
#include <vector>


#include "cubemono/exact/rational.h"
#include "cubemono/lattice/hamiltonian.h"

#include "cubemono/core/verdict.h"

namespace cubemono {

struct ButterflyColumn {
  long M = 0;
  double flux = 0;                 // flux per plaquette over 2 pi: M / (6 (N_d - 1)^2)
  std::vector<double> energies;    // ascending, all N of them
};

/// Largest N_d for the butterfly: the dense sector solves grow like (N/4)^3.
constexpr int kMaxButterflyNd = 24;
/// Largest number of sites of a surface's butterfly (dense full-matrix solves, no sectors yet).
constexpr std::size_t kMaxSurfaceButterflySites = 2500;

/// The butterfly request every front end takes (the command line's --surface, --Nd, --Mmin,
/// --Mmax; Python's butterfly()): on the cube N_d in 2..kMaxButterflyNd, on a surface at most
/// kMaxSurfaceButterflySites sites; 0 <= Mmin <= Mmax <= one period, 6 (N_d - 1)^2 on the cube and
/// F (N_d - 1)^2 on a surface of F faces.
/// \throws std::invalid_argument "Mmax: must be in 0..726, got 800" (range_message), naming the value.
void check_butterfly_request(const std::string& surface, int nd, long Mmin, long Mmax);

/// The whole spectrum at one M. Throws std::invalid_argument for N_d outside 2..kMaxButterflyNd or
/// M outside 0..6 (N_d - 1)^2, or kind Continuum (the butterfly is of the hopping matrices).
ButterflyColumn full_spectrum(long M, int nd, HamiltonianKind kind);

/// Columns for M = Mmin..Mmax, computed concurrently (one M per core); `progress(done, total)` after
/// each (if given, never concurrently).
std::vector<ButterflyColumn> hofstadter_butterfly(int nd, long Mmin, long Mmax, HamiltonianKind kind,
                                                  const std::function<void(std::size_t, std::size_t)>& progress = {});


}  // namespace cubemono

namespace cubemono {

/// The square-lattice torus the paper compares with (Sec. VI: 22 x 33 = 726 plaquettes, as many as
/// the N_d = 12 cube): Lx x Ly sites, the same flux per plaquette for the same M, 2 pi M / (6 (N_d -
/// 1)^2) on the cube and 2 pi M / (Lx Ly) here. Landau gauge: hopping along y at column x carries
/// exp(i phi x), along x exp(-i phi Lx y) across the seam x = Lx - 1 -> 0 and 1 elsewhere; the
/// phases are exact rational multiples of pi and every plaquette is checked to carry phi.
struct TorusField {
  int lx = 0, ly = 0;
  long M = 0;
  std::vector<std::array<int, 2>> links;   // site index x + Lx y, from -> to
  std::vector<Rational> phase_over_pi;     // per link: the hopping -exp(i pi r) from -> to
};

/// The torus sides allowed: 3..kMaxTorusSide each.
constexpr int kMaxTorusSide = 200;
struct TorusSize {
  int lx = 0, ly = 0;
  long plaquettes() const { return static_cast<long>(lx) * ly; }  // one period of M
};
/// "22x33": two plain decimal integers in 3..kMaxTorusSide joined by 'x'.
/// \throws std::invalid_argument quoting the text.
TorusSize parse_torus_size(const std::string& text);

/// \pre 3 <= Lx, Ly <= 200 and 0 <= M <= Lx Ly (std::invalid_argument otherwise).
TorusField torus_field(int lx, int ly, long M);
/// "" or the first plaquette whose oriented phase sum is not 2 pi M / (Lx Ly) mod 2 pi.
Check check_torus_flux(const TorusField& t);
/// The whole spectrum of -A on the torus (dense), as a butterfly column (flux = M / (Lx Ly)).
ButterflyColumn torus_spectrum(int lx, int ly, long M);
/// Columns for M = Mmin..Mmax, concurrently.
/// Every eigenvalue of a triangle-faced surface's hopping matrix -A_U (surface_hamiltonian.h) for
/// M = Mmin..Mmax, flux per small triangle 2 pi M / P (ButterflyColumn::flux = M / P), dense.
/// \throws std::invalid_argument for a surface that is not triangle-faced, more than
///         kMaxSurfaceButterflySites sites, or M outside 0..P.
std::vector<ButterflyColumn> surface_butterfly(const std::string& surface, int nd, long Mmin, long Mmax,
                                               const std::function<void(std::size_t, std::size_t)>& progress = {});

std::vector<ButterflyColumn> torus_butterfly(int lx, int ly, long Mmin, long Mmax,
                                             const std::function<void(std::size_t, std::size_t)>& progress = {});

/// What a butterfly is of: a surface's mesh (its hopping -A_U), the torus, or the cube with its
/// Hamiltonian (Hofstadter or onsite); what `butterfly` asks for and a shard file records.
struct ButterflyRequest {
  std::string surface = "cube";  // or "tetrahedron", "octahedron", "icosahedron"
  TorusSize torus;               // lx = 0: not the torus
  int nd = 0;                    // the cube's or the surface's N_d
  HamiltonianKind kind = HamiltonianKind::Hofstadter;
  /// "hopping" on a surface, else the kind's name.
  std::string hamiltonian() const { return surface != "cube" ? "hopping" : hamiltonian_kind_name(kind); }
};
/// The request's columns M = Mmin..Mmax (surface_butterfly, torus_butterfly or hofstadter_butterfly).
std::vector<ButterflyColumn> butterfly_columns(const ButterflyRequest& r, long Mmin, long Mmax,
                                               const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace cubemono
