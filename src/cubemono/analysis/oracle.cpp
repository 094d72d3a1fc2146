#include "cubemono/analysis/oracle.h"

#include "cubemono/numeric/eigensolver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "cubemono/spectrum/surface_spectrum.h"
#include "cubemono/surface/surface_gauge_field.h"
#include "cubemono/surface/surface_hamiltonian.h"
#include "cubemono/surface/surface_mesh.h"

namespace cubemono {

namespace {

void check_values(const std::vector<double>& values) {
  if (values.empty()) throw std::invalid_argument("oracle: no eigenvalues to compare");
  for (double v : values)
    if (!std::isfinite(v)) throw std::invalid_argument("oracle: an eigenvalue is not a finite number");
}

// The values that lie within the Gershgorin bound (plus the matching tolerance) and the largest of
// them: a value beyond it matches nothing and is answered as a stray without solving that far (a
// value of 1e6 once made the oracle solve the whole spectrum).
std::pair<std::size_t, double> values_inside(const std::vector<double>& values, double reach) {
  std::size_t inside = 0;
  double top = -INFINITY;
  for (double v : values)
    if (std::abs(v) <= reach) {
      ++inside;
      top = std::max(top, v);
    }
  return {inside, top};
}

// Each value to the nearest manifold of `range` (the certified ones through the largest value)
// within the tolerance, then each manifold complete, missing, extra or cut.
void match_values(OracleReport& r, const std::vector<double>& values, const std::vector<const Manifold*>& range) {
  for (std::size_t k = 0; k + 1 < range.size(); ++k) {
    const double gap = range[k + 1]->energy - range[k]->energy;
    if (2 * r.tolerance >= gap) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "oracle: tolerance %.3g is not below half the gap %.3g between manifolds %zu and %zu: matching would be ambiguous",
                    r.tolerance, gap, k + 1, k + 2);
      throw std::invalid_argument(text);
    }
  }
  r.manifolds.resize(range.size());
  for (std::size_t k = 0; k < range.size(); ++k) {
    r.manifolds[k].energy = range[k]->energy;
    r.manifolds[k].degeneracy = range[k]->degeneracy;
    r.manifolds[k].label = range[k]->label;
  }
  for (double v : values) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < range.size(); ++k)
      if (std::abs(v - range[k]->energy) < std::abs(v - range[best]->energy)) best = k;
    const double deviation = range.empty() ? INFINITY : std::abs(v - range[best]->energy);
    if (range.empty() || deviation > r.tolerance + range[best]->spread) {
      r.unmatched.push_back(v);
      continue;
    }
    ++r.manifolds[best].found;
    r.manifolds[best].max_deviation = std::max(r.manifolds[best].max_deviation, deviation);
    r.max_deviation = std::max(r.max_deviation, deviation);
  }
  for (std::size_t k = 0; k < r.manifolds.size(); ++k) {
    OracleManifold& m = r.manifolds[k];
    const bool top = k + 1 == r.manifolds.size();
    if (m.found == m.degeneracy) {
      m.match = Match::Complete;
    } else if (m.found > m.degeneracy) {
      m.match = Match::Extra;
      r.extra += m.found - m.degeneracy;
    } else if (top && m.found > 0) {
      m.match = Match::Cut;
      r.cut = true;
    } else {
      m.match = Match::Missing;
      r.missing += m.degeneracy - m.found;
    }
  }
}

}  // namespace

SpectrumResult spectrum_through(long M, int nd, HamiltonianKind kind, double top, std::size_t at_least, double tolerance,
                                double& used_tolerance) {
  SpectrumOptions options;
  options.kind = kind;
  options.keep_vectors = false;
  const std::size_t n = cube_site_count(nd);
  std::size_t count = std::min(n, std::max<std::size_t>(at_least, 1));
  SpectrumResult s;
  while (true) {
    s = lowest_manifolds(M, nd, count, options);
    // Not converged: a status for the caller to answer as undecided, never an exception.
    if (s.solver.status != SolverStatus::Converged) return s;
    used_tolerance = tolerance > 0 ? tolerance : 1e-8 * s.solver.norm_bound;
    std::size_t states = 0;
    for (const Manifold& m : s.manifolds) states += m.degeneracy;
    if (s.manifolds.back().energy > top + used_tolerance || states >= n || count >= n) return s;
    count = std::min(n, 2 * count);
  }
}

SpectrumResult surface_spectrum_through(const std::string& surface, long M, int nd, double top, std::size_t at_least,
                                        double tolerance, double& used_tolerance) {
  const std::size_t n = surface_mesh_site_count(*cached_platonic_solid(surface), nd);
  // Manifolds through `top`: at least at_least, doubled until passed.
  std::size_t count = std::min(n, std::max<std::size_t>(at_least, 1));
  while (true) {
    const SurfaceSpectrum s = surface_spectrum(surface, M, nd, count);
    if (s.solver.status != SolverStatus::Converged) return as_spectrum_result(s);
    // The default tolerance from the solver's own bound on ||H||, as spectrum_through does.
    used_tolerance = tolerance > 0 ? tolerance : 1e-8 * std::max(s.solver.norm_bound, 1.0);
    std::size_t states = 0;
    for (const Manifold& m : s.manifolds) states += m.degeneracy;
    if (s.manifolds.back().energy > top + used_tolerance || states >= n || count >= n) return as_spectrum_result(s);
    count = std::min(n, 2 * count);
  }
}

OracleReport compare_with_spectrum(std::vector<double> values, long M, int nd, HamiltonianKind kind, double tolerance) {
  check_values(values);
  std::sort(values.begin(), values.end());
  SpectrumOptions options;
  options.kind = kind;
  options.keep_vectors = false;
  check_spectrum_request(nd, 1, options);
  const std::size_t n = cube_site_count(nd);
  if (values.size() > n)
    throw std::invalid_argument("oracle: " + std::to_string(values.size()) + " eigenvalues, but the N_d = " +
                                std::to_string(nd) + " matrix has only " + std::to_string(n));
  OracleReport r;
  r.nd = nd;
  r.M = M;
  r.kind = kind;
  r.values = values.size();
  // Every eigenvalue lies within the Gershgorin bound |lambda| <= max_i sum_j |H_ij|.
  const double bound =
      std::max(gershgorin_norm(build_hamiltonian(gauge_field(Rational(M), nd), kind)), 1.0);
  const double matching = tolerance > 0 ? tolerance : 1e-8 * bound;  // the solver's default, from the same bound
  const auto [inside, top] = values_inside(values, bound + matching);
  std::vector<const Manifold*> range;
  SpectrumResult s;
  if (inside > 0) {
    s = spectrum_through(M, nd, kind, top, inside + 1, tolerance, r.tolerance);
    if (s.solver.status != SolverStatus::Converged) {
      r.undecided = "cubemono's solver did not converge: " + s.solver.detail;
      return r;
    }
    for (const Manifold& m : s.manifolds)
      if (m.energy - m.spread <= top + r.tolerance) range.push_back(&m);
  } else {
    r.tolerance = matching;
  }
  match_values(r, values, range);
  return r;
}

OracleReport compare_with_surface_spectrum(std::vector<double> values, const std::string& surface, long M, int nd, double tolerance) {
  check_values(values);
  std::sort(values.begin(), values.end());
  if (surface == "cube") throw std::invalid_argument("oracle: the cube's lattice is compare_with_spectrum's");
  const auto solid = cached_platonic_solid(surface);  // refuses an unknown name
  if (nd < 2 || nd > kMaxSurfaceNd) throw std::invalid_argument("oracle: N_d = " + std::to_string(nd) + " is outside 2.." + std::to_string(kMaxSurfaceNd));
  if (M < 0 || M > kMaxLatticeM) throw std::invalid_argument("oracle: M: " + range_message(0, kMaxLatticeM, std::to_string(M)));
  const std::size_t n = surface_mesh_site_count(*solid, nd);
  if (values.size() > n)
    throw std::invalid_argument("oracle: " + std::to_string(values.size()) + " eigenvalues, but the N_d = " + std::to_string(nd) + " " +
                                surface + " matrix has only " + std::to_string(n));
  OracleReport r;
  r.surface = surface;
  r.nd = nd;
  r.M = M;
  r.values = values.size();
  const auto mesh = std::make_shared<const SurfaceMesh>(surface_mesh(solid, nd));
  const double bound = std::max(gershgorin_norm(build_surface_hamiltonian(surface_gauge_field(mesh, make_rational(M)))), 1.0);
  r.tolerance = tolerance > 0 ? tolerance : 1e-8 * bound;
  const auto [inside, top] = values_inside(values, bound + r.tolerance);
  std::vector<const Manifold*> range;
  SpectrumResult s;
  if (inside > 0) {
    s = surface_spectrum_through(surface, M, nd, top, inside + 1, r.tolerance, r.tolerance);  // the tolerance is decided
    if (s.solver.status != SolverStatus::Converged) {
      r.undecided = "cubemono's solver did not converge: " + s.solver.detail;
      return r;
    }
    for (const Manifold& m : s.manifolds)
      if (m.energy - m.spread <= top + r.tolerance) range.push_back(&m);
  }
  match_values(r, values, range);
  return r;
}

}  // namespace cubemono
