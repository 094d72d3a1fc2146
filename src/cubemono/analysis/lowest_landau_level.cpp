#include "cubemono/analysis/lowest_landau_level.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "cubemono/ball/arb.h"
#include "cubemono/ball/level_proof.h"
#include "cubemono/core/lll_rule.h"
#include "cubemono/group/branching.h"
#include "cubemono/lattice/ball_operators.h"
#include "cubemono/numeric/parallel_for.h"
#include "cubemono/spectrum/cross_check.h"

namespace cubemono {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The solve and the proof of one M (everything but the cross-check), with what the cross-check needs.
struct Stage {
  LllVerification v;
  SpectrumResult s;  // the level's manifolds only, with their vectors
  bool cross_check = false;
};

// The shift of the Sylvester count: just below the first computed eigenvalue above the level, so
// that the proved gap (tau minus the level's top) is nearly the whole gap; 10^-3 of the gap below
// it keeps the LDL^H's pivots far from singular.
double shift_between(double top, double next) { return next - 1e-3 * (next - top); }

ball::ClassData class_data(long M, const std::vector<GaugeRotation>& ops) {
  const CubeGroup& g = group_for_monopole(M);
  ball::ClassData c = class_table_data(M);
  for (int k : class_operator_indices(g)) c.operators.push_back(ball_operator(ops.at(static_cast<std::size_t>(k))));
  return c;
}

Stage solve_and_prove(long M, const LllOptions& options) {
  Stage out;
  LllVerification& v = out.v;
  v.M = M;
  v.expected = branching(M).multiplicity;
  v.nd = options.nd ? *options.nd : rule_nd(M);
  v.rule = !options.nd || *options.nd == rule_nd(M);
  v.length_ratio = length_ratio(M, v.nd);
  v.flux_per_plaquette = M_PI * static_cast<double>(M) / 3.0 / ((v.nd - 1.0) * (v.nd - 1.0));
  const std::size_t states = static_cast<std::size_t>(M) + 1, n = cube_site_count(v.nd);
  if (states + 1 > n) {
    v.detail = "N_d = " + std::to_string(v.nd) + " has only " + std::to_string(n) + " states";
    return out;
  }

  // 1. The double-precision solve, far enough to see the state above the level.
  auto start = std::chrono::steady_clock::now();
  SpectrumOptions so;
  so.keep_vectors = true;
  so.eigen.threads = 1;  // the M values run concurrently instead
  std::size_t count = std::min(n, std::max<std::size_t>(2, (states + 1) / 3 + 2));
  SpectrumResult& s = out.s;
  while (true) {
    s = lowest_manifolds(M, v.nd, count, so);
    if (s.solver.status != SolverStatus::Converged) {
      v.detail = "the solver did not converge at N_d = " + std::to_string(v.nd) + ": " + s.solver.detail;
      return out;
    }
    std::size_t reached = 0;
    for (const Manifold& m : s.manifolds) reached += m.degeneracy;
    if (reached >= states + 1 || count == n) break;
    count = std::min(n, 2 * count);
  }
  v.solve_seconds = seconds_since(start);
  const auto covering = manifolds_covering(s.manifolds, states);
  if (!covering || static_cast<std::size_t>(s.solver.values.size()) < states + 1) {
    v.detail = "the lowest M + 1 computed states end inside a multiplet at N_d = " + std::to_string(v.nd);
    return out;
  }

  // 2. The proof in ball arithmetic, from the exact field.
  start = std::chrono::steady_clock::now();
  const GaugeField f = gauge_field(Rational(M), v.nd);
  const std::vector<GaugeRotation> ops = gauge_rotations(f);
  ball::PhaseTable phases(f.D, ball::kProofPrecision);
  const ball::HermitianBallMatrix h = ball_hamiltonian(f, HamiltonianKind::Continuum, phases);
  std::vector<Eigen::MatrixXcd> bases;
  Eigen::Index offset = 0;
  for (std::size_t k = 0; k < *covering; ++k) {
    const auto d = static_cast<Eigen::Index>(s.manifolds[k].degeneracy);
    bases.push_back(s.solver.vectors.middleCols(offset, d));
    offset += d;
  }
  const auto top = static_cast<Eigen::Index>(states - 1);
  v.shift = ball::decimal_down(shift_between(s.solver.values[top], s.solver.values[top + 1]), 12);
  const ball::LevelProof p = ball::prove_level(h, bases, ball::parse_decimal(v.shift), class_data(M, ops), M, phases);
  v.proof_seconds = seconds_since(start);
  if (p.count.below) v.below_shift = *p.count.below;
  v.separated = p.separated;
  v.mean = {ball::lower_bound(p.mean), ball::upper_bound(p.mean)};
  v.width_upper = p.width_upper;
  v.gap_lower = p.gap_lower;
  // The proved manifolds; where enclosures overlapped, merged ones (each then one cluster).
  for (const ball::ManifoldProof& m : p.manifolds) {
    LllManifold lm;
    lm.degeneracy = static_cast<std::size_t>(m.degeneracy);
    const Manifold& first = s.manifolds[static_cast<std::size_t>(m.first_basis)];
    lm.energy = first.energy;
    if (m.bases == 1) lm.label = first.label;
    lm.enclosure = {ball::lower_bound(m.energy), ball::upper_bound(m.energy)};
    lm.label_radius = m.label_radius();
    lm.multiplicity = m.decomposition;
    if (lm.proved()) lm.proved_label = irrep_label(M, lm.multiplicity);
    v.manifolds.push_back(std::move(lm));
  }
  if (!p.separated || !p.labelled) {
    v.detail = "not proved at N_d = " + std::to_string(v.nd) + ": " + p.detail;
    return out;
  }
  v.landau = ball::is_landau_level(p, M, v.criteria);
  v.content = p.content;
  if (v.content != v.expected) {
    v.verdict = Verdict::Fails;
    v.detail = "the proved content differs from the branching rule";
    return out;
  }
  if (!v.landau) {
    v.detail = "the proved level is not a Landau level by the rule: " + v.criteria;
    return out;
  }
  if (v.nd < rule_nd(M)) {
    v.detail = "N_d = " + std::to_string(v.nd) + " is below the rule's " + std::to_string(rule_nd(M)) + " (l_B/h < " +
             std::to_string(kMinLengthRatio) + ")";
    return out;
  }
  // The cross-check relabels the solver's manifolds, one per proved manifold (none merged).
  out.cross_check = options.bits > 0 && p.manifolds.size() == *covering;
  s.manifolds.resize(*covering);
  if (!out.cross_check) v.verdict = options.bits > 0 ? Verdict::Inconclusive : Verdict::Holds;
  if (options.bits > 0 && !out.cross_check) v.detail = "two manifolds' enclosures overlap, so the cross-check cannot relabel them one by one";
  return out;
}

// 4. The MPFR relabelling (its manifolds on `threads` threads, 0: one per core), and the verdict.
LllVerification cross_check(Stage stage, const LllOptions& options, unsigned threads) {
  LllVerification& v = stage.v;
  if (!stage.cross_check) return std::move(v);
  const GaugeField f = gauge_field(Rational(v.M), v.nd);
  CrossCheckOptions cc;
  cc.bits = options.bits;
  cc.threads = threads;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<CrossCheck> checks = cross_check_labels(stage.s, f, gauge_rotations(f), HamiltonianKind::Continuum, cc);
  v.cross_check_seconds = seconds_since(start);
  bool agree = true;
  for (std::size_t k = 0; k < checks.size(); ++k) {
    LllManifold& m = v.manifolds[k];
    m.cross_checked = true;
    m.cross_check_label = checks[k].label;
    m.cross_check_bound = checks[k].bound;
    m.cross_check_energy = checks[k].energy;
    if (!(checks[k].label && checks[k].multiplicity == m.multiplicity && checks[k].bound < 0.5) && agree) {
      agree = false;
      v.detail = "the MPFR cross-check does not reproduce the proved label of manifold " + std::to_string(k + 1) +
               (checks[k].detail.empty() ? std::string() : ": " + checks[k].detail);
    }
  }
  v.verdict = agree ? Verdict::Holds : Verdict::Inconclusive;
  return std::move(v);
}

void check_options(long M, const LllOptions& options) {
  if (M < 0 || M > kMaxMonopole) throw std::invalid_argument("lowest Landau level: M = " + std::to_string(M) + " is out of range");
  if (options.nd && (*options.nd < 3 || *options.nd > kMaxNd))
    throw std::invalid_argument("lowest Landau level: N_d = " + std::to_string(*options.nd) + " is outside 3.." + std::to_string(kMaxNd));
  if (options.bits != 0 && (options.bits < kMinCrossCheckBits || options.bits > kMaxCrossCheckBits))
    throw std::invalid_argument("lowest Landau level: " + std::to_string(options.bits) + " bits is outside " + std::to_string(kMinCrossCheckBits) + ".." +
                                std::to_string(kMaxCrossCheckBits) + " (or 0: no cross-check)");
}

}  // namespace

double LllVerification::margin() const {
  double largest = -1;
  for (const LllManifold& m : manifolds)
    if (m.proved()) largest = std::max(largest, m.label_radius);
  return largest < 0 ? std::numeric_limits<double>::quiet_NaN() : 0.5 - largest;
}

double LllVerification::mean_over_b() const { return 0.5 * (mean.lower + mean.upper) / reference_field(M); }
double LllVerification::gap_over_2b() const { return gap_lower / (2 * reference_field(M)); }

Verdict combined_verdict(const std::vector<LllVerification>& levels) {
  if (levels.empty()) return Verdict::Inconclusive;  // nothing proved is not a proof (as CheckList)
  Verdict v = Verdict::Holds;
  for (const LllVerification& l : levels) v = combine(v, l.verdict);
  return v;
}

LllVerification verify_lowest_landau_level(long M, const LllOptions& options) {
  check_options(M, options);
  return cross_check(solve_and_prove(M, options), options, 0);
}

std::vector<LllVerification> verify_lowest_landau_levels(long Mmax, const LllOptions& options,
                                                         const std::function<void(std::size_t, std::size_t)>& progress) {
  check_options(Mmax, options);
  const std::size_t n = static_cast<std::size_t>(Mmax) + 1;
  std::vector<LllVerification> out(n);
  // One M per thread, the largest first: they take longest, so the cores stay busy to the end.
  parallel_for_with_progress(
      n, 0,
      [&](std::size_t i) {
        const ball::ThreadCacheRelease release;  // the worker thread may end after this piece
        const long M = static_cast<long>(n - 1 - i);
        out[static_cast<std::size_t>(M)] = cross_check(solve_and_prove(M, options), options, 1);
      },
      progress);
  return out;
}

ball::ClassData class_table_data(long M) {
  const CharacterTable& t = cached_character_table(group_for_monopole(M));
  ball::ClassData c;
  c.order = t.order;
  c.class_sizes = t.class_sizes;
  c.irrep_names = t.irrep_names;
  c.characters = t.irr;
  for (std::size_t i = 0; i < t.irr.size(); ++i) {
    c.dimensions.push_back(t.dimension(i));
    c.spinorial.push_back(t.is_spinorial(i));
  }
  return c;
}

}  // namespace cubemono
