#include "cubemono/analysis/surface_landau_level.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "cubemono/core/lll_rule.h"
#include "cubemono/spectrum/surface_spectrum.h"
#include "cubemono/surface/surface_hamiltonian.h"

namespace cubemono {

namespace {

double area_of(const std::string& surface) { return surface_area(*cached_platonic_solid(surface)); }

}  // namespace

int surface_rule_nd(const std::string& surface, long M) {
  const double b = 2 * M_PI * static_cast<double>(M) / area_of(surface);
  int nd = kMinRuleNd;
  while ((nd - 1) * (nd - 1) < kMinLengthRatio * kMinLengthRatio * b) ++nd;
  return nd;
}

std::vector<SurfaceLevelCheck> verify_surface_landau_levels(const std::string& surface, long Mmax,
                                                            const std::function<void(std::size_t, std::size_t)>& progress) {
  if (Mmax < 0 || Mmax > 60) throw std::invalid_argument("Mmax = " + std::to_string(Mmax) + " is outside 0..60 for the surface lattice check");
  std::vector<SurfaceLevelCheck> out;
  const double b_ref = 2 * M_PI / area_of(surface);
  for (long M = 0; M <= Mmax; ++M) {
    SurfaceLevelCheck c;
    c.M = M;
    c.nd = surface_rule_nd(surface, M);
    c.expected = surface_branching(surface, M);
    // M + 1 states need at most M + 1 manifolds and one more to see the gap above; ask for few
    // first, since a manifold can be a whole Landau level (the tetrahedron's are exactly
    // degenerate), and for more only while the level is not yet covered.
    SurfaceSpectrum s;
    for (std::size_t count = 2;; count = std::min<std::size_t>(2 * count, static_cast<std::size_t>(M + 2))) {
      s = surface_spectrum(surface, M, c.nd, count);
      const auto covered = manifolds_covering(s.manifolds, static_cast<std::size_t>(M + 1));
      std::size_t states = 0;
      for (const Manifold& m : s.manifolds) states += m.degeneracy;
      // A Sylvester count undecided at a shift inside the level (near-degenerate manifolds there)
      // is retried with more manifolds, which moves the shift up.
      const bool undecided_inside = s.solver.status == SolverStatus::InertiaUndecided && states <= static_cast<std::size_t>(M + 1);
      if (count >= static_cast<std::size_t>(M + 2) ||
          (!undecided_inside && (s.solver.status != SolverStatus::Converged || (covered && *covered < s.manifolds.size()) ||
                                 states > static_cast<std::size_t>(M + 1))))
        break;
    }
    c.field_strength = s.field_strength;
    c.length_ratio = M == 0 ? std::numeric_limits<double>::infinity() : (c.nd - 1) / std::sqrt(s.field_strength);
    c.group = s.group;
    c.irrep_names = s.irrep_names;
    c.sylvester_count = s.solver.inertia_count;
    const double ref = M == 0 ? b_ref : s.field_strength;
    if (s.solver.status != SolverStatus::Converged) {
      c.detail = "the solver: " + solver_status_name(s.solver.status);
    } else if (!s.checks.holds()) {
      c.verdict = Verdict::Fails;
      for (const Check& k : s.checks.checks())
        if (!k.holds()) { c.detail = k.name + ": " + k.detail; break; }
    } else if (const auto level = manifolds_covering(s.manifolds, static_cast<std::size_t>(M + 1)); !level || *level >= s.manifolds.size()) {
      c.detail = "the lowest M + 1 states end inside a manifold";
    } else {
      c.manifolds = *level;
      double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0;
      for (std::size_t k = 0; k < *level; ++k) {
        const Manifold& m = s.manifolds[k];
        c.labels.push_back(label_text(m.label));
        c.label_bound = std::max(c.label_bound, m.label_bound);
        lo = std::min(lo, m.energy - m.spread / 2);
        hi = std::max(hi, m.energy + m.spread / 2);
        sum += m.energy * static_cast<double>(m.degeneracy);
      }
      c.mean = sum / static_cast<double>(M + 1);
      c.width = hi - lo;
      c.gap_above = s.manifolds[*level].energy - hi;
      const bool landau = std::abs(c.mean - (M == 0 ? 0.0 : s.field_strength)) <= kMeanTolerance * ref && c.width < kWidthTolerance * ref &&
                          c.gap_above >= kMinGapOverB * ref;
      // The level's content from its whole subspace: the traces add over its manifolds, and the
      // Davis-Kahan gap of the level is the gap above it (nothing below), so near-degenerate
      // manifolds inside the level (corner states split by tunnelling) do not weaken it.
      std::vector<std::complex<double>> traces(s.manifolds.front().traces.size(), 0.0);
      for (std::size_t k = 0; k < *level; ++k)
        for (std::size_t i = 0; i < traces.size(); ++i) traces[i] += s.manifolds[k].traces[i];
      const Eigen::Index states = static_cast<Eigen::Index>(M + 1);
      const Manifold whole = label_from_traces(surface_label_table(surface, M), M, traces, s.solver.values.head(states),
                                               s.solver.residuals.head(states), s.sites, std::numeric_limits<double>::infinity(),
                                               s.manifolds[*level].energy - s.manifolds[*level].spread / 2 - hi, s.solver.residual_tolerance);
      c.level_bound = whole.label_bound;
      const std::optional<std::vector<long>> content =
          whole.label ? std::optional<std::vector<long>>(whole.multiplicity) : std::nullopt;
      if (content) c.content = *content;
      if (!landau) c.detail = "not a separated Landau level by the rule's criteria";
      else if (!content) c.detail = "the level's traces do not decide its content: " + whole.detail;
      else if (*content != c.expected) {
        c.verdict = Verdict::Fails;
        c.detail = "the level's content differs from the branching";
      } else {
        c.verdict = Verdict::Holds;
      }
    }
    out.push_back(std::move(c));
    if (progress) progress(out.size(), static_cast<std::size_t>(Mmax + 1));
  }
  return out;
}

}  // namespace cubemono
