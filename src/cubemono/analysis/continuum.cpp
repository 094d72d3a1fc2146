#include "cubemono/analysis/continuum.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

#include "cubemono/core/decimal.h"
#include "cubemono/group/branching.h"
#include "cubemono/spectrum/spectrum.h"
#include "cubemono/spectrum/surface_spectrum.h"
#include "cubemono/surface/surface_mesh.h"

namespace cubemono {
namespace {

constexpr long kMaxContinuumM = 1000;
// Levels beyond those reported that are solved too, so that a level that moves past its
// neighbour between two N_d is still among the manifolds found.
constexpr std::size_t kSpareManifolds = 2;
// The default number of levels beyond the lowest Landau level's manifolds.
constexpr std::size_t kLevelsAboveLll = 4;

// A manifold's name across N_d: its label and which occurrence of it, counted in ascending energy.
using LevelKey = std::pair<std::string, std::size_t>;

// The key of each manifold of one spectrum (unlabelled manifolds get none: they cannot be matched).
std::vector<std::optional<LevelKey>> level_keys(const std::vector<Manifold>& ms) {
  std::map<std::string, std::size_t> seen;
  std::vector<std::optional<LevelKey>> keys;
  for (const Manifold& m : ms) {
    if (!m.label) {
      keys.emplace_back();
      continue;
    }
    keys.emplace_back(LevelKey{*m.label, ++seen[*m.label]});
  }
  return keys;
}

// Index of the manifold with this key, if any.
std::optional<std::size_t> find_level(const std::vector<std::optional<LevelKey>>& keys, const LevelKey& key) {
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i] && *keys[i] == key) return i;
  return std::nullopt;
}

// The points of a per-N_d series that exist, as (h, value, bound) columns for the fit.
Extrapolation fit_series(const std::vector<double>& h, const std::vector<std::optional<double>>& v,
                         const std::vector<double>& value_error) {
  std::vector<double> hs, vs, errors;
  for (std::size_t i = 0; i < h.size(); ++i)
    if (v[i]) {
      hs.push_back(h[i]);
      vs.push_back(*v[i]);
      errors.push_back(value_error[i]);
    }
  return extrapolate_to_zero(hs, vs, errors);
}

std::string format_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", x);
  return buf;
}

// `unlabelled`: a manifold of the level has no label at the finest N_d, so not every splitting
// could be followed.
void judge_lll(ContinuumLll& lll, bool unlabelled) {
  if (unlabelled) {
    lll.conclusion = ContinuumConclusion::Undecided;
    lll.detail = "a manifold of the lowest Landau level has no label at the finest N_d";
    return;
  }
  if (lll.manifolds == 1) {
    lll.conclusion = ContinuumConclusion::Degenerate;
    lll.detail = "one irrep: degenerate by symmetry";
    return;
  }
  if (lll.splittings.empty()) {
    lll.conclusion = ContinuumConclusion::Undecided;
    lll.detail = "the lowest M + 1 states cut a multiplet at the finest N_d";
    return;
  }
  bool all_small = true;
  for (const LllSplitting& s : lll.splittings) {
    if (!s.fit.ok) {
      lll.conclusion = ContinuumConclusion::Undecided;
      lll.detail = s.upper + " - " + s.lower + ": " + s.fit.detail;
      return;
    }
    if (s.fit.zero_to_rounding) continue;  // degenerate at every N_d, to rounding
    if (std::abs(s.fit.value) > kSplitSigma * s.fit.error) {
      // A fit with few degrees of freedom cannot resolve a splitting from its model's error:
      // undecided, never split (the pair named as in the table: upper - lower).
      if (s.fit.degrees_of_freedom < kMinSplitDegrees) {
        lll.conclusion = ContinuumConclusion::Undecided;
        lll.detail = s.upper + " - " + s.lower + " = " + format_number(s.fit.value) + " +- " + format_number(s.fit.error) +
                   " in the continuum, from a fit with " + std::to_string(s.fit.degrees_of_freedom) +
                   " degrees of freedom (a split needs " + std::to_string(kMinSplitDegrees) + "): the ladder is too short to decide";
        return;
      }
      lll.conclusion = ContinuumConclusion::Split;
      lll.detail = s.upper + " - " + s.lower + " = " + format_number(s.fit.value) + " +- " + format_number(s.fit.error) +
                 " in the continuum";
      return;
    }
    const double finest = std::abs(finest_value(s.values).value_or(0.0));
    if (!(std::abs(s.fit.value) <= kDegenerateSigma * s.fit.error && s.fit.error <= kResolvedFraction * finest))
      all_small = false;
  }
  lll.conclusion = all_small ? ContinuumConclusion::Degenerate : ContinuumConclusion::Undecided;
  lll.detail = all_small ? "every splitting extrapolates to 0 within its error bar, far below its value at the finest N_d"
                       : "a splitting is neither resolved from 0 nor shown to vanish";
}

}  // namespace

std::optional<std::size_t> finest_index(const std::vector<std::optional<double>>& values) {
  for (std::size_t i = values.size(); i-- > 0;)
    if (values[i]) return i;
  return std::nullopt;
}

std::optional<double> finest_value(const std::vector<std::optional<double>>& values) {
  const auto i = finest_index(values);
  return i ? values[*i] : std::nullopt;
}

std::vector<int> default_continuum_ladder() { return {17, 21, 25, 33, 41, 49, 65, 81}; }

const char* continuum_conclusion_name(ContinuumConclusion v) {
  switch (v) {
    case ContinuumConclusion::Split: return "split";
    case ContinuumConclusion::Degenerate: return "degenerate";
    case ContinuumConclusion::Undecided: break;
  }
  return "undecided";
}

bool is_decided(const ContinuumStudy& s) {
  if (s.lll.conclusion == ContinuumConclusion::Undecided) return false;
  for (const ContinuumLevel& l : s.levels)
    if (!l.fit.ok) return false;
  return true;
}

std::vector<int> parse_nd_ladder(const std::string& list) {
  std::vector<int> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    const std::string item = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!is_plain_decimal(item, false, 9)) throw std::invalid_argument("each N_d must be an integer, got '" + item + "'");
    const int nd = std::stoi(item);
    if (nd < 3 || nd > kMaxNd)
      throw std::invalid_argument("each N_d must be in 3.." + std::to_string(kMaxNd) + ", got " + item);
    if (!out.empty() && nd <= out.back()) throw std::invalid_argument("the N_d must be strictly ascending, got '" + list + "'");
    out.push_back(nd);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.size() < kMinExtrapolationPoints)
    throw std::invalid_argument("at least " + std::to_string(kMinExtrapolationPoints) + " N_d are needed to extrapolate, got '" +
                                list + "'");
  return out;
}

std::string level_name(const std::optional<std::string>& label, std::size_t occurrence) {
  static const char* const kOrdinal[] = {"", "", "2nd ", "3rd "};
  const std::string name = label ? *label : std::string("unresolved");
  if (occurrence <= 1) return name;
  return (occurrence < 4 ? std::string(kOrdinal[occurrence]) : std::to_string(occurrence) + "th ") + name;
}

namespace {

// The lowest Landau level's manifolds (its irreps, counted with multiplicity).
std::size_t lll_manifold_count(long M) {
  const Branching row = branching(M);
  return static_cast<std::size_t>(std::accumulate(row.multiplicity.begin(), row.multiplicity.end(), 0L));
}

// The levels reported: as asked, or the lowest Landau level's and four more.
std::size_t wanted_levels(long M, const ContinuumOptions& options) {
  return options.manifolds > 0 ? options.manifolds : lll_manifold_count(M) + kLevelsAboveLll;
}

// The study's solves: its Hamiltonian, energies and labels only (no vectors).
SpectrumOptions spectrum_options(const ContinuumOptions& options) {
  SpectrumOptions so;
  so.kind = options.kind;
  so.keep_vectors = false;
  return so;
}

// The manifolds each N_d is solved for: the levels wanted, at least the lowest Landau level, and spares.
std::size_t solved_manifolds(long M, const ContinuumOptions& options) {
  return std::max(wanted_levels(M, options), lll_manifold_count(M)) + kSpareManifolds;
}

}  // namespace

void check_continuum_request(long M, const ContinuumOptions& options) {
  if (M < 0 || M > kMaxContinuumM)
    throw std::invalid_argument("continuum: M = " + std::to_string(M) + " outside 0.." + std::to_string(kMaxContinuumM));
  const std::vector<int>& ladder = options.ladder;
  if (ladder.empty()) throw std::invalid_argument("continuum: the N_d ladder is empty");
  for (std::size_t i = 0; i < ladder.size(); ++i) {
    if (ladder[i] < 3 || ladder[i] > kMaxNd)
      throw std::invalid_argument("continuum: N_d = " + std::to_string(ladder[i]) + " outside 3.." + std::to_string(kMaxNd));
    if (i > 0 && ladder[i] <= ladder[i - 1])
      throw std::invalid_argument("continuum: the N_d ladder must be strictly ascending (" + std::to_string(ladder[i - 1]) +
                                  " then " + std::to_string(ladder[i]) + ")");
  }
  const bool cube = options.surface == "cube";
  if (!cube) {
    cached_platonic_solid(options.surface);  // names a surface that is not one
    if (options.kind != HamiltonianKind::Continuum)
      throw std::invalid_argument("continuum: the " + options.surface + " has the continuum Hamiltonian only");
    if (ladder.back() > kMaxSurfaceNd)
      throw std::invalid_argument("continuum: N_d = " + std::to_string(ladder.back()) + " outside 3.." + std::to_string(kMaxSurfaceNd) + " on the " +
                                  options.surface);
  }
  if (cube) check_spectrum_request(ladder.back(), solved_manifolds(M, options), spectrum_options(options));
}

ContinuumPoint continuum_point(long M, int nd, const ContinuumOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const bool cube = options.surface == "cube";
  ContinuumPoint p;
  p.M = M;
  p.nd = nd;
  // Small N_d have fewer states than asked for: take what there is.
  const std::size_t sites = cube ? cube_site_count(nd) : surface_mesh_site_count(*cached_platonic_solid(options.surface), nd);
  const std::size_t wanted = std::min(solved_manifolds(M, options), sites / 2);
  if (cube) {
    p.spectrum = lowest_manifolds(M, nd, wanted, spectrum_options(options));
  } else {
    const SurfaceSpectrum ss = surface_spectrum(options.surface, M, nd, wanted);
    p.field_strength = ss.field_strength;
    p.spectrum = as_spectrum_result(ss);
  }
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return p;
}

ContinuumStudy continuum_limit(long M, const ContinuumOptions& options,
                               const std::function<void(std::size_t, std::size_t)>& progress) {
  check_continuum_request(M, options);
  std::vector<ContinuumPoint> points;
  for (std::size_t i = 0; i < options.ladder.size(); ++i) {
    points.push_back(continuum_point(M, options.ladder[i], options));
    if (points.back().spectrum.solver.status != SolverStatus::Converged) break;  // the study ends there
    if (progress) progress(i + 1, options.ladder.size());
  }
  return continuum_study(M, options, points);
}

ContinuumStudy continuum_study(long M, const ContinuumOptions& options, const std::vector<ContinuumPoint>& points) {
  const std::vector<int>& ladder = options.ladder;
  const bool cube = options.surface == "cube";
  const std::size_t wanted = wanted_levels(M, options);

  ContinuumStudy study;
  study.M = M;
  study.kind = options.kind;
  study.surface = options.surface;
  study.ladder = ladder;
  std::vector<SpectrumResult> spectra;
  for (std::size_t i = 0; i < ladder.size(); ++i) {
    if (i >= points.size() || points[i].M != M || points[i].nd != ladder[i])
      throw std::invalid_argument("continuum: no solve of M = " + std::to_string(M) + " at N_d = " + std::to_string(ladder[i]) +
                                  " among the points given");
    study.h.push_back(1.0 / (ladder[i] - 1));
    study.seconds += points[i].seconds;
    if (!cube) study.field_strength = points[i].field_strength;
    spectra.push_back(points[i].spectrum);
    study.group = spectra.back().group;
    // Not converged: the study stops there, undecided with the reason (a status, not an exception).
    if (spectra.back().solver.status != SolverStatus::Converged) {
      study.lll.conclusion = ContinuumConclusion::Undecided;
      study.lll.detail = "the solver did not converge at N_d = " + std::to_string(ladder[i]) + ": " + spectra.back().solver.detail;
      return study;
    }
  }

  std::vector<std::vector<std::optional<LevelKey>>> keys;
  for (const SpectrumResult& s : spectra) keys.push_back(level_keys(s.manifolds));
  const std::vector<Manifold>& finest = spectra.back().manifolds;
  const auto& finest_keys = keys.back();
  const std::size_t n = ladder.size();

  // Each level's energy per N_d; its error bound is the manifold's largest residual (Weyl).
  auto follow = [&](const LevelKey& key, std::vector<std::optional<double>>& values, std::vector<double>& errors) {
    values.assign(n, std::nullopt);
    errors.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      if (auto j = find_level(keys[i], key)) {
        values[i] = spectra[i].manifolds[*j].energy;
        errors[i] = spectra[i].manifolds[*j].max_residual;
      }
  };
  const double B = cube ? M * M_PI / 3 : study.field_strength;
  study.field_strength = B;
  for (std::size_t l = 0; l < std::min(wanted, finest.size()); ++l) {
    ContinuumLevel level;
    level.label = finest[l].label;
    level.degeneracy = finest[l].degeneracy;
    std::vector<double> errors(n, 0.0);
    if (finest_keys[l]) {
      level.occurrence = finest_keys[l]->second;
      follow(*finest_keys[l], level.energies, errors);
    } else {
      level.energies.assign(n, std::nullopt);
      level.energies.back() = finest[l].energy;
    }
    level.fit = fit_series(study.h, level.energies, errors);
    level.energy_bounds = errors;
    if (M > 0 && level.fit.ok) {
      level.landau_n = std::max(0L, std::lround((level.fit.value / B - 1) / 2));
      level.landau_offset = level.fit.value - B * (2 * level.landau_n + 1);
    }
    study.levels.push_back(std::move(level));
  }

  // The lowest Landau level.
  ContinuumLll& lll = study.lll;
  const auto top = manifolds_covering(finest, static_cast<std::size_t>(M) + 1);
  lll.manifolds = top.value_or(0);
  lll.mean_minus_B.assign(n, std::nullopt);
  std::vector<double> mean_errors(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    if (auto c = manifolds_covering(spectra[i].manifolds, static_cast<std::size_t>(M) + 1)) {
      double sum = 0, err = 0;
      for (std::size_t j = 0; j < *c; ++j) {
        sum += spectra[i].manifolds[j].degeneracy * spectra[i].manifolds[j].energy;
        err = std::max(err, spectra[i].manifolds[j].max_residual);
      }
      lll.mean_minus_B[i] = sum / static_cast<double>(M + 1) - B;
      mean_errors[i] = err;
    }
  lll.mean_fit = fit_series(study.h, lll.mean_minus_B, mean_errors);
  lll.mean_bounds = mean_errors;
  bool unlabelled = false;
  if (top && *top > 1) {
    for (std::size_t j = 0; j + 1 < *top; ++j) {
      if (!finest_keys[j] || !finest_keys[j + 1]) {
        unlabelled = true;
        continue;
      }
      LllSplitting s;
      s.lower = level_name(finest_keys[j]->first, finest_keys[j]->second);
      s.upper = level_name(finest_keys[j + 1]->first, finest_keys[j + 1]->second);
      std::vector<std::optional<double>> lo, hi;
      std::vector<double> elo, ehi, errors(n, 0.0);
      follow(*finest_keys[j], lo, elo);
      follow(*finest_keys[j + 1], hi, ehi);
      s.values.assign(n, std::nullopt);
      for (std::size_t i = 0; i < n; ++i)
        if (lo[i] && hi[i]) {
          s.values[i] = *hi[i] - *lo[i];
          errors[i] = elo[i] + ehi[i];
        }
      s.fit = fit_series(study.h, s.values, errors);
      s.bounds = errors;
      lll.splittings.push_back(std::move(s));
    }
  }
  judge_lll(lll, unlabelled);
  if (lll.manifolds == 1 && lll.conclusion == ContinuumConclusion::Degenerate) {
    long irreps = 0;
    for (long m : finest.front().multiplicity) irreps += m;
    // Several irreps in one manifold (the tetrahedron's levels): degenerate on the lattice, not by symmetry.
    if (irreps > 1) lll.detail = "one manifold of " + std::to_string(irreps) + " irreps, degenerate to its residuals at every N_d";
  }
  return study;
}

std::vector<ContinuumStudy> continuum_limits(const std::vector<long>& Ms, const ContinuumOptions& options,
                                             const std::function<void(long, std::size_t, std::size_t)>& progress) {
  std::vector<ContinuumStudy> out;
  for (long M : Ms)
    out.push_back(continuum_limit(M, options, [&](std::size_t done, std::size_t total) {
      if (progress) progress(M, done, total);
    }));
  return out;
}

std::vector<std::pair<long, int>> continuum_shard_points(const std::vector<long>& Ms, const ContinuumOptions& options, Shard shard) {
  std::vector<std::pair<long, int>> points;
  std::vector<double> costs;
  for (long m : Ms) {
    check_continuum_request(m, options);
    for (int nd : options.ladder) {
      points.emplace_back(m, nd);
      costs.push_back(std::pow(static_cast<double>(nd), 2.6));
    }
  }
  std::vector<std::pair<long, int>> mine;
  for (std::size_t i : balanced_shard_items(costs, shard)) mine.push_back(points[i]);
  return mine;
}

bool all_decided(const std::vector<ContinuumStudy>& studies) {
  return std::all_of(studies.begin(), studies.end(), [](const ContinuumStudy& s) { return is_decided(s); });
}

}  // namespace cubemono
