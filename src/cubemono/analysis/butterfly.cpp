#include "cubemono/analysis/butterfly.h"

#include "cubemono/lattice/cube_lattice.h"
#include "cubemono/surface/surface_gauge_field.h"
#include "cubemono/surface/surface_hamiltonian.h"
#include "cubemono/surface/surface_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <thread>

#include <Eigen/Dense>

#include "cubemono/core/decimal.h"
#include "cubemono/numeric/dense_eigenvalues.h"
#include "cubemono/numeric/memory_estimate.h"
#include "cubemono/numeric/parallel_for.h"
#include "cubemono/spectrum/spectrum.h"

namespace cubemono {

void check_butterfly_request(const std::string& surface, int nd, long Mmin, long Mmax) {
  long period = 0;
  if (surface == "cube") {
    if (nd < 2 || nd > kMaxButterflyNd) throw std::invalid_argument("Nd: " + range_message(2, kMaxButterflyNd, std::to_string(nd)));
    period = 6L * (nd - 1) * (nd - 1);
  } else {
    const auto solid = cached_platonic_solid(surface);  // refuses an unknown name
    if (nd < 2 || nd > kMaxSurfaceNd) throw std::invalid_argument("Nd: " + range_message(2, kMaxSurfaceNd, std::to_string(nd)));
    const std::size_t sites = surface_mesh_site_count(*solid, nd);
    if (sites > kMaxSurfaceButterflySites)
      throw std::invalid_argument("Nd: the " + surface + " at N_d = " + std::to_string(nd) + " has " + std::to_string(sites) +
                                  " sites, above the " + std::to_string(kMaxSurfaceButterflySites) + " of the dense butterfly");
    period = static_cast<long>(solid->faces.size()) * (nd - 1) * (nd - 1);
  }
  if (Mmax < 0 || Mmax > period) throw std::invalid_argument("Mmax: " + range_message(0, period, std::to_string(Mmax)));
  if (Mmin < 0 || Mmin > Mmax) throw std::invalid_argument("Mmin: " + range_message(0, Mmax, std::to_string(Mmin)));
}

namespace {

// The dense solves in flight (one per core) and every eigenvalue kept, against the memory there is.
void require_butterfly_memory(std::size_t largest_matrix, std::size_t sites, long Mmin, long Mmax, const std::string& what) {
  const std::size_t columns = static_cast<std::size_t>(Mmax - Mmin + 1);
  const std::size_t concurrent = std::min<std::size_t>(columns, std::max(1u, std::thread::hardware_concurrency()));
  require_memory(estimated_dense_bytes(largest_matrix, concurrent, columns * sites), what);
}

// The columns M = Mmin..Mmax, one per core at a time.
template <class Column>
std::vector<ButterflyColumn> columns_for(long Mmin, long Mmax, const std::function<void(std::size_t, std::size_t)>& progress,
                                         Column column) {
  std::vector<ButterflyColumn> out(static_cast<std::size_t>(Mmax - Mmin + 1));
  parallel_for_with_progress(out.size(), 0, [&](std::size_t i) { out[i] = column(Mmin + static_cast<long>(i)); }, progress);
  return out;
}

}  // namespace

ButterflyColumn full_spectrum(long M, int nd, HamiltonianKind kind) {
  if (nd < 2 || nd > kMaxButterflyNd)
    throw std::invalid_argument("butterfly: N_d = " + std::to_string(nd) + " is outside 2.." + std::to_string(kMaxButterflyNd));
  const long period = 6L * (nd - 1) * (nd - 1);
  if (M < 0 || M > period)
    throw std::invalid_argument("butterfly: M = " + std::to_string(M) + " is outside 0.." + std::to_string(period) +
                                " (one period of the flux per plaquette at N_d = " + std::to_string(nd) + ")");
  if (kind == HamiltonianKind::Continuum)
    throw std::invalid_argument("butterfly: the butterfly is of the hopping matrices (Hofstadter or onsite)");
  auto lattice = std::make_shared<const CubeLattice>(cube_lattice(nd));
  GaugeField f = gauge_field(lattice, Rational(M));
  const std::vector<GaugeRotation> ops = gauge_rotations(f, irrep_sector_operator_indices());
  const SparseComplex h = build_hamiltonian(f, kind);
  // One row of each irrep: its values, each repeated over the irrep's dimension, are the whole
  // spectrum (a multiplet has one vector in the row).
  const std::vector<Sector> sectors = irrep_sectors(f, ops);
  ButterflyColumn c;
  c.M = M;
  c.flux = static_cast<double>(M) / static_cast<double>(period);
  for (const Sector& sector : sectors) {
    const Eigen::VectorXd values = hermitian_eigenvalues(Eigen::MatrixXcd(sector_hamiltonian(h, sector.basis)));
    for (Eigen::Index j = 0; j < values.size(); ++j) c.energies.insert(c.energies.end(), static_cast<std::size_t>(sector.multiplicity), values[j]);
  }
  if (c.energies.size() != lattice->sites.size()) throw std::logic_error("butterfly: the sectors do not give N eigenvalues");
  std::sort(c.energies.begin(), c.energies.end());
  return c;
}

std::vector<ButterflyColumn> hofstadter_butterfly(int nd, long Mmin, long Mmax, HamiltonianKind kind,
                                                  const std::function<void(std::size_t, std::size_t)>& progress) {
  if (Mmin > Mmax) throw std::invalid_argument("butterfly: Mmin = " + std::to_string(Mmin) + " exceeds Mmax = " + std::to_string(Mmax));
  full_spectrum(Mmax, nd, kind);  // the argument checks before the long part (and a column we redo: cheap)
  // The sectors are at most a quarter of the sites, but the whole-lattice bound is the safe side.
  const std::size_t sites = cube_site_count(nd);
  require_butterfly_memory(sites, sites, Mmin, Mmax, "butterfly: N_d = " + std::to_string(nd) + ", M = " + std::to_string(Mmin) + ".." + std::to_string(Mmax));
  return columns_for(Mmin, Mmax, progress, [&](long M) { return full_spectrum(M, nd, kind); });
}

TorusField torus_field(int lx, int ly, long M) {
  if (lx < 3 || ly < 3 || lx > 200 || ly > 200)
    throw std::invalid_argument("torus: " + std::to_string(lx) + " x " + std::to_string(ly) + " is outside 3..200 per side");
  const long plaquettes = static_cast<long>(lx) * ly;
  if (M < 0 || M > plaquettes)
    throw std::invalid_argument("torus: M = " + std::to_string(M) + " is outside 0.." + std::to_string(plaquettes));
  TorusField t;
  t.lx = lx;
  t.ly = ly;
  t.M = M;
  const Rational phi = make_rational(2 * M, plaquettes);  // flux per plaquette over pi
  auto site = [&](int x, int y) { return (x % lx) + lx * (y % ly); };
  for (int y = 0; y < ly; ++y)
    for (int x = 0; x < lx; ++x) {
      t.links.push_back({site(x, y), site(x + 1, y)});
      t.phase_over_pi.push_back(x == lx - 1 ? Rational(-phi * lx * y) : Rational(0));
      t.links.push_back({site(x, y), site(x, y + 1)});
      t.phase_over_pi.push_back(phi * x);
    }
  const Check flux = check_torus_flux(t);
  if (!flux.holds()) throw std::logic_error("torus_field: " + flux.detail);
  return t;
}

namespace {
std::string check_torus_flux_failure(const TorusField& t) {
  const Rational phi = make_rational(2 * t.M, static_cast<long>(t.lx) * t.ly);
  // Link (x, y) -> (x+1, y) is number 2 (x + Lx y), link (x, y) -> (x, y+1) is that plus one.
  auto along_x = [&](int x, int y) { return t.phase_over_pi[2 * (x + t.lx * y)]; };
  auto along_y = [&](int x, int y) { return t.phase_over_pi[2 * (x + t.lx * y) + 1]; };
  for (int y = 0; y < t.ly; ++y)
    for (int x = 0; x < t.lx; ++x) {
      // Counterclockwise: right, up, left, down.
      Rational sum = along_x(x, y) + along_y((x + 1) % t.lx, y) - along_x(x, (y + 1) % t.ly) - along_y(x, y);
      Rational turns = (sum - phi) / 2;
      turns.canonicalize();
      if (turns.get_den() != 1)
        return "plaquette at (" + std::to_string(x) + ", " + std::to_string(y) + ") carries " + to_string(sum) + " pi, not " + to_string(phi) + " pi";
    }
  return "";
}
}  // namespace

Check check_torus_flux(const TorusField& t) {
  return check_from_failure("every torus plaquette carries 2 pi M / (Lx Ly)", check_torus_flux_failure(t));
}

ButterflyColumn torus_spectrum(int lx, int ly, long M) {
  const TorusField t = torus_field(lx, ly, M);
  const int n = lx * ly;
  Eigen::MatrixXcd h = Eigen::MatrixXcd::Zero(n, n);
  for (std::size_t e = 0; e < t.links.size(); ++e) {
    const double r = t.phase_over_pi[e].get_d();
    const std::complex<double> hop = -std::polar(1.0, M_PI * r);
    h(t.links[e][1], t.links[e][0]) += hop;  // from -> to: the amplitude to hop onto `to`
    h(t.links[e][0], t.links[e][1]) += std::conj(hop);
  }
  const Eigen::VectorXd values = hermitian_eigenvalues(h);
  ButterflyColumn c;
  c.M = M;
  c.flux = static_cast<double>(M) / static_cast<double>(n);
  c.energies.assign(values.data(), values.data() + n);
  return c;
}

std::vector<ButterflyColumn> surface_butterfly(const std::string& surface, int nd, long Mmin, long Mmax,
                                               const std::function<void(std::size_t, std::size_t)>& progress) {
  if (surface == "cube") throw std::invalid_argument("butterfly: the cube's lattice is hofstadter_butterfly's");
  const auto solid = cached_platonic_solid(surface);
  if (nd < 2 || nd > kMaxSurfaceNd) throw std::invalid_argument("butterfly: N_d = " + std::to_string(nd) + " is outside 2.." + std::to_string(kMaxSurfaceNd));
  const std::size_t sites = surface_mesh_site_count(*solid, nd);
  if (sites > kMaxSurfaceButterflySites)
    throw std::invalid_argument("butterfly: the " + surface + " at N_d = " + std::to_string(nd) + " has " + std::to_string(sites) + " sites, above " +
                                std::to_string(kMaxSurfaceButterflySites) + " (dense solves)");
  const long period = static_cast<long>(solid->faces.size()) * (nd - 1) * (nd - 1);
  if (Mmin > Mmax) throw std::invalid_argument("butterfly: Mmin = " + std::to_string(Mmin) + " exceeds Mmax = " + std::to_string(Mmax));
  if (Mmin < 0 || Mmax > period)
    throw std::invalid_argument("butterfly: M = " + std::to_string(Mmin < 0 ? Mmin : Mmax) + " is outside 0.." + std::to_string(period) +
                                " (one period of the flux per small triangle)");
  require_butterfly_memory(sites, sites, Mmin, Mmax, "butterfly: the " + surface + " at N_d = " + std::to_string(nd));
  const auto mesh = std::make_shared<const SurfaceMesh>(surface_mesh(solid, nd));
  return columns_for(Mmin, Mmax, progress, [&](long M) {
    const SparseComplex h = build_surface_hopping(surface_gauge_field(mesh, make_rational(M)));
    const Eigen::VectorXd values = hermitian_eigenvalues(Eigen::MatrixXcd(h));
    ButterflyColumn c;
    c.M = M;
    c.flux = static_cast<double>(M) / static_cast<double>(period);
    c.energies.assign(values.data(), values.data() + values.size());
    return c;
  });
}

std::vector<ButterflyColumn> torus_butterfly(int lx, int ly, long Mmin, long Mmax,
                                             const std::function<void(std::size_t, std::size_t)>& progress) {
  if (Mmin > Mmax) throw std::invalid_argument("torus: Mmin = " + std::to_string(Mmin) + " exceeds Mmax = " + std::to_string(Mmax));
  torus_field(lx, ly, Mmax);  // the argument checks first
  const std::size_t sites = static_cast<std::size_t>(lx) * static_cast<std::size_t>(ly);
  require_butterfly_memory(sites, sites, Mmin, Mmax,
                           "torus: " + std::to_string(lx) + " x " + std::to_string(ly) + ", M = " + std::to_string(Mmin) + ".." + std::to_string(Mmax));
  return columns_for(Mmin, Mmax, progress, [&](long M) { return torus_spectrum(lx, ly, M); });
}

TorusSize parse_torus_size(const std::string& text) {
  const std::size_t x = text.find('x');
  auto side = [&](const std::string& t) {
    const int v = is_plain_decimal(t, false, 3) ? std::stoi(t) : 0;
    if (v < 3 || v > kMaxTorusSide)
      throw std::invalid_argument("the torus must be LXxLY with sides in 3.." + std::to_string(kMaxTorusSide) + ", got '" + text + "'");
    return v;
  };
  if (x == std::string::npos) side("");
  return {side(text.substr(0, x)), side(text.substr(x + 1))};
}

std::vector<ButterflyColumn> butterfly_columns(const ButterflyRequest& r, long Mmin, long Mmax,
                                               const std::function<void(std::size_t, std::size_t)>& progress) {
  if (r.surface != "cube") return surface_butterfly(r.surface, r.nd, Mmin, Mmax, progress);
  if (r.torus.lx) return torus_butterfly(r.torus.lx, r.torus.ly, Mmin, Mmax, progress);
  return hofstadter_butterfly(r.nd, Mmin, Mmax, r.kind, progress);
}

}  // namespace cubemono
