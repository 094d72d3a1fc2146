// Benchmark: every exact lattice check for N_d = 32, M = 30 (structure, all plaquette fluxes,
// Hermiticity, total flux, the 48 gauge-modified rotations with commutation link by link, the
// relations, the 48^2 group law and the fixed-point rule), against the straightforward route
// for the flux part alone: link phases as GMP rationals from the vector potential and plaquette
// sums in GMP, timed side by side in one run.
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "cubemono/lattice/gauge_rotation.h"
#include "cubemono/lattice/lattice_checks.h"

#include "bench_support.h"

using namespace cubemono;

using bench::best_of;

int main(int argc, char** argv) {
  int nd = argc > 1 ? std::atoi(argv[1]) : 32;
  long M = argc > 2 ? std::atol(argv[2]) : 30;
  bool passed = false;
  double all = best_of(3, [&] { passed = lattice_checks(Rational(M), nd).holds(); });
  CubeLattice l = cube_lattice(nd);
  GaugeField f = gauge_field(l, Rational(M));
  double flux_int = best_of(3, [&] { failing_plaquettes(f); });
  double flux_gmp = best_of(3, [&] {
    std::vector<Rational> c = link_flux_coefficients_rational(l);
    // Plaquette sums with a rational phase per link (the same adjacency search).
    std::vector<std::vector<std::pair<int, int>>> adj(l.sites.size());
    for (std::size_t e = 0; e < l.links.size(); ++e) {
      adj[l.links[e][0]].push_back({l.links[e][1], static_cast<int>(e)});
      adj[l.links[e][1]].push_back({l.links[e][0], static_cast<int>(e)});
    }
    Rational B = Rational(M) / 3;
    for (const auto& p : l.plaquettes) {
      Rational sum = 0;
      for (int k = 0; k < 4; ++k)
        for (const auto& [nb, e] : adj[p[k]])
          if (nb == p[(k + 1) % 4]) sum += (l.links[e][0] == p[k] ? c[e] : Rational(-c[e])) * B;
    }
  });
  std::printf("lattice_checks N_d = %d, M = %ld: %.3f s (best of 3; %zu sites, %zu links, 48 operators, 2304 products; %s)\n",
              nd, M, all, l.sites.size(), l.links.size(), passed ? "all checks pass" : "A CHECK FAILED");
  std::printf("flux part: integer phases over a common denominator %.4f s; peer: GMP rationals %.4f s; ratio %.1fx\n",
              flux_int, flux_gmp, flux_gmp / flux_int);
  return passed ? 0 : 1;
}
