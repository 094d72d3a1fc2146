#include "cubemono/analysis/lowest_landau_level.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "cubemono/group/branching.h"
#include "cubemono/numeric/parallel_for.h"
#include "cubemono/spectrum/cross_check.h"

namespace cubemono {

namespace {

// The double-precision half at one N_d: the spectrum far enough to see the state above the level.
struct Level {
  SpectrumResult s;
  double seconds = 0;         // spent finding it
  std::size_t manifolds = 0;  // how many manifolds make up the level (0: the count cuts one)
  double width = 0, certified_gap = 0;
  bool separated = false, labelled = false;
  std::string note;
};

Level examine(int nd, long M, HamiltonianKind kind) {
  Level out;
  const std::size_t states = static_cast<std::size_t>(M) + 1, n = cube_site_count(nd);
  if (states + 1 > n) {
    out.note = "N_d = " + std::to_string(nd) + " has only " + std::to_string(n) + " states";
    return out;
  }
  SpectrumOptions options;
  options.kind = kind;
  options.keep_vectors = true;
  options.eigen.threads = 1;  // the M values run concurrently instead
  // Manifolds have one to a few states: ask for a third of the states wanted, more if that is short.
  std::size_t count = std::min(n, std::max<std::size_t>(2, (states + 1) / 3 + 2));
  while (true) {
    out.s = lowest_manifolds(nd, M, count, options);
    if (out.s.solver.status != SolverStatus::Converged) {
      out.note = "the solver did not converge at N_d = " + std::to_string(nd) + ": " + out.s.solver.message;
      return out;
    }
    // Enough when the manifolds reach past the level (the next manifold is needed for its gap).
    std::size_t reached = 0;
    for (const Manifold& m : out.s.manifolds) reached += m.degeneracy;
    if (reached >= states + 1 || count == n) break;
    count = std::min(n, 2 * count);
  }
  const EigenResult& r = out.s.solver;
  if (static_cast<std::size_t>(r.values.size()) < states + 1) {
    out.note = "fewer than M + 2 states at N_d = " + std::to_string(nd);
    return out;
  }
  const auto covering = manifolds_covering(out.s.manifolds, states);
  if (!covering) {
    out.note = "the lowest M + 1 states end inside a multiplet at N_d = " + std::to_string(nd);
    return out;
  }
  out.manifolds = *covering;
  const auto top = static_cast<Eigen::Index>(states - 1);
  out.width = r.values[top] - r.values[0];
  out.certified_gap = r.values[top + 1] - r.values[top] - r.residuals[top] - r.residuals[top + 1];
  out.separated = out.certified_gap > out.width;
  out.labelled = std::all_of(out.s.manifolds.begin(), out.s.manifolds.begin() + static_cast<long>(out.manifolds),
                             [](const Manifold& m) { return m.label.has_value(); });
  if (!out.separated) {
    char text[160];
    std::snprintf(text, sizeof text, "at N_d = %d the gap above the lowest M + 1 states (%.3g, certified) is not above their width (%.3g)",
                  nd, out.certified_gap, out.width);
    out.note = text;
  } else if (!out.labelled) {
    out.note = "a manifold of the level has no double-precision label at N_d = " + std::to_string(nd);
  }
  return out;
}

// The double-precision half: the N_d of the rule (or the one given) and its level.
double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Level choose_level_untimed(long M, const LllOptions& options, std::vector<int>& tried) {
  if (options.nd) {
    tried.push_back(*options.nd);
    return examine(*options.nd, M, options.kind);
  }
  Level last;
  for (int nd = kLadderNdMin; nd <= kLadderNdMax; ++nd) {
    tried.push_back(nd);
    last = examine(nd, M, options.kind);
    if (last.separated && last.labelled) return last;
  }
  last.note = "no N_d in " + std::to_string(kLadderNdMin) + ".." + std::to_string(kLadderNdMax) +
              " separates and labels the level (last: " + last.note + ")";
  return last;
}

Level choose_level(long M, const LllOptions& options, std::vector<int>& tried) {
  const auto start = std::chrono::steady_clock::now();
  Level level = choose_level_untimed(M, options, tried);
  level.seconds = seconds_since(start);
  return level;
}

// The high-precision half and the comparison.
LllVerification confirm(long M, Level level, std::vector<int> tried, const LllOptions& options) {
  LllVerification out;
  out.M = M;
  out.tried = std::move(tried);
  out.expected = branching(M).multiplicity;
  out.note = level.note;
  out.solve_seconds = level.seconds;
  if (level.manifolds == 0) return out;
  out.nd = level.s.nd;
  out.width = level.width;
  out.certified_gap = level.certified_gap;
  SpectrumResult& s = level.s;
  s.manifolds.resize(level.manifolds);
  out.residual_tolerance = s.solver.residual_tolerance;
  out.sylvester_shift = s.solver.inertia_shift;
  out.sylvester_count = s.solver.inertia_count;
  out.sylvester_backward_error = s.solver.inertia_backward_error;
  out.sylvester_clearance = s.solver.inertia_clearance;
  Eigen::Index offset = 0;
  for (const Manifold& m : s.manifolds) {
    LllManifold lm;
    lm.energy = m.energy;
    lm.degeneracy = m.degeneracy;
    lm.label = m.label;
    lm.bound = m.label_error_bound;
    lm.traces = m.traces;
    lm.gap_below = m.gap_below;
    lm.gap_above = m.gap_above;
    for (std::size_t i = 0; i < m.degeneracy; ++i, ++offset) {
      lm.eigenvalues.push_back(s.solver.values[offset]);
      lm.residuals.push_back(s.solver.residuals[offset]);
    }
    out.manifolds.push_back(lm);
  }
  if (!level.separated || !level.labelled) return out;

  const GaugeField f = gauge_field(std::make_shared<const CubeLattice>(cube_lattice(out.nd)), Rational(M));
  CrossCheckOptions cc;
  cc.bits = options.bits;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<CrossCheck> checks = cross_check_labels(s, f, gauge_rotations(f), options.kind, cc);
  out.cross_check_seconds = seconds_since(start);
  bool all = true;
  std::vector<long> content(out.expected.size(), 0);
  for (std::size_t i = 0; i < checks.size(); ++i) {
    LllManifold& lm = out.manifolds[i];
    lm.cross_checked = true;
    lm.hp_label = checks[i].label;
    lm.hp_bound = checks[i].bound;
    lm.hp_energy = checks[i].energy;
    if (checks[i].agreement == Verdict::Holds && checks[i].bound < 0.5) {
      lm.multiplicity = checks[i].multiplicity;
      for (std::size_t g = 0; g < content.size(); ++g) content[g] += lm.multiplicity[g];
    } else {
      all = false;
      if (out.note.empty())
        out.note = "manifold " + std::to_string(i + 1) + " is not certified: " +
                   (checks[i].note.empty() ? std::string("the cross-check does not reproduce its label") : checks[i].note);
    }
  }
  if (!all) return out;
  out.content = content;
  out.verdict = content == out.expected ? Verdict::Holds : Verdict::Fails;
  if (out.verdict == Verdict::Fails) out.note = "the certified content differs from the branching rule";
  return out;
}

void check_options(long M, const LllOptions& options) {
  if (M < 0 || M > kMaxMonopole) throw std::invalid_argument("lowest Landau level: M = " + std::to_string(M) + " is out of range");
  if (options.nd && (*options.nd < 2 || *options.nd > kMaxNd))
    throw std::invalid_argument("lowest Landau level: N_d = " + std::to_string(*options.nd) + " is outside 2.." + std::to_string(kMaxNd));
}

}  // namespace

double LllVerification::margin() const {
  double largest = -1;
  for (const LllManifold& m : manifolds) {
    if (m.label) largest = std::max(largest, m.bound);
    if (m.hp_label) largest = std::max(largest, m.hp_bound);
  }
  return largest < 0 ? std::numeric_limits<double>::quiet_NaN() : 0.5 - largest;
}

Verdict combined_verdict(const std::vector<LllVerification>& levels) {
  Verdict v = Verdict::Holds;
  for (const LllVerification& l : levels) v = combine(v, l.verdict);
  return v;
}

LllVerification verify_lowest_landau_level(long M, const LllOptions& options) {
  check_options(M, options);
  std::vector<int> tried;
  Level level = choose_level(M, options, tried);
  return confirm(M, std::move(level), std::move(tried), options);
}

std::vector<LllVerification> verify_lowest_landau_levels(long Mmax, const LllOptions& options,
                                                         const std::function<void(std::size_t, std::size_t)>& progress) {
  check_options(Mmax, options);
  const std::size_t n = static_cast<std::size_t>(Mmax) + 1;
  std::vector<Level> levels(n);
  std::vector<std::vector<int>> tried(n);
  // The largest M first: they take longest, so the cores stay busy to the end.
  parallel_for(n, 0, [&](std::size_t i) {
    const std::size_t M = n - 1 - i;
    levels[M] = choose_level(static_cast<long>(M), options, tried[M]);
  });
  std::vector<LllVerification> out;
  for (std::size_t M = 0; M < n; ++M) {
    out.push_back(confirm(static_cast<long>(M), std::move(levels[M]), std::move(tried[M]), options));
    if (progress) progress(M + 1, n);
  }
  return out;
}

}  // namespace cubemono
