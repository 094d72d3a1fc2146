#include "cubemono/analysis/surface_landau_level.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "cubemono/analysis/lowest_landau_level.h"
#include "cubemono/ball/level_proof.h"
#include "cubemono/core/lll_rule.h"
#include "cubemono/group/branching.h"
#include "cubemono/group/polyhedral_characters.h"
#include "cubemono/numeric/parallel_for.h"
#include "cubemono/spectrum/surface_spectrum.h"
#include "cubemono/surface/surface_ball_operators.h"
#include "cubemono/surface/surface_group.h"
#include "cubemono/surface/surface_hamiltonian.h"
#include "cubemono/surface/surface_rotation.h"

namespace cubemono {

namespace {

double area_of(const std::string& surface) { return surface_area(*cached_platonic_solid(surface)); }

// A polyhedral table for the proof: its values sum_k c_k exp(2 pi i k / N) as balls of the exact
// numbers (arb_sin_cos_pi_fmpq encloses each root of unity).
template <int N>
ball::ClassData polyhedral_class_data(const PolyhedralCharacterTable<N>& t) {
  ball::ClassData c;
  c.class_sizes = t.class_sizes;
  for (long k : t.class_sizes) c.order += k;
  c.irrep_names = t.irrep_names;
  const slong prec = ball::kProofPrecision;
  for (const auto& row : t.irr) {
    c.dimensions.push_back(row[0].rational_part().get_num().get_si());
    c.spinorial.push_back(row.size() > 1 && row[1] == -row[0]);  // classes E, Ebar first
    std::vector<ball::Acb> values;
    for (const auto& v : row) {
      ball::Acb z;
      const std::vector<Rational> coefficients = v.coefficients();
      for (std::size_t k = 0; k < coefficients.size(); ++k) {
        if (coefficients[k] == 0) continue;
        fmpq_t angle;  // 2k/N: exp(i pi 2k/N)
        fmpq_init(angle);
        fmpq_set_si(angle, static_cast<slong>(2 * k), static_cast<ulong>(N));
        ball::Acb root;
        arb_sin_cos_pi_fmpq(acb_imagref(root.get()), acb_realref(root.get()), angle, prec);
        fmpq_clear(angle);
        const ball::Arb q = ball::rational_arb(coefficients[k], prec);
        acb_mul_arb(root.get(), root.get(), q.get(), prec);
        acb_add(z.get(), z.get(), root.get(), prec);
      }
      values.push_back(std::move(z));
    }
    c.complex_characters.push_back(std::move(values));
  }
  return c;
}

// The level's proof in ball arithmetic (the header's "The proof"), filling c's proved fields;
// `basis` the level's M + 1 solver vectors, `next` the solver's next eigenvalue above the level.
void prove_surface_level(SurfaceLevelCheck& c, const std::string& surface, const Eigen::MatrixXcd& basis, double top, double next) {
  const auto solid = cached_platonic_solid(surface);
  const auto mesh = std::make_shared<const SurfaceMesh>(surface_mesh(solid, c.nd));
  const SurfaceGaugeField f = surface_gauge_field(mesh, make_rational(c.M));
  const SurfaceGroup g = surface_group(*solid);
  const std::vector<SurfaceRotation> ops = surface_rotations(f, g);
  ball::ClassData classes = solid->group == "O"   ? class_table_data(c.M)
                            : solid->group == "T" ? polyhedral_class_data(cached_binary_tetrahedral_table())
                                                  : polyhedral_class_data(cached_binary_icosahedral_table());
  for (int e : surface_class_representatives(surface, g, c.M)) classes.operators.push_back(surface_ball_operator(ops.at(static_cast<std::size_t>(e))));
  ball::PhaseTable phases(f.D, ball::kProofPrecision);
  const ball::HermitianBallMatrix h = surface_ball_hamiltonian(f, phases);
  // The shift just below the next eigenvalue, as the cube's (a decimal, so that a reader can redo it).
  c.shift = ball::decimal_down(next - 1e-3 * (next - top), 12);
  const ball::LevelProof p = ball::prove_level(h, {basis}, ball::parse_decimal(c.shift), classes, c.M, phases);
  if (p.count.below) c.below_shift = *p.count.below;
  c.separated = p.separated;
  c.proved_mean_lower = ball::lower_bound(p.mean);
  c.proved_mean_upper = ball::upper_bound(p.mean);
  c.proved_width_upper = p.width_upper;
  c.proved_gap_lower = p.gap_lower;
  if (!p.manifolds.empty()) c.proved_radius = p.manifolds.front().label_radius();
  if (!p.separated || !p.labelled) {
    c.detail = "not proved: " + p.detail;
    return;
  }
  c.proved_content = p.content;
  // b = 2 pi M / A with A = F sqrt3 / 4: 8 pi M / (F sqrt3); the tolerances' scale b (M = 1's at M = 0).
  const slong prec = ball::kProofPrecision;
  ball::Arb b, ref, root3;
  arb_sqrt_ui(root3.get(), 3, prec);
  arb_const_pi(ref.get(), prec);
  arb_mul_ui(ref.get(), ref.get(), 8, prec);
  arb_div_ui(ref.get(), ref.get(), static_cast<ulong>(solid->faces.size()), prec);
  arb_div(ref.get(), ref.get(), root3.get(), prec);
  arb_mul_si(b.get(), ref.get(), c.M, prec);
  if (c.M > 0) ref = b;
  const bool landau = ball::is_landau_level(p, b, ref, c.M == 0 ? "2 pi/A" : "b", c.criteria);
  if (c.proved_content != c.expected) {
    c.verdict = Verdict::Fails;
    c.detail = "the proved content differs from the branching";
  } else if (!landau) {
    c.detail = "the proved level is not a Landau level by the rule: " + c.criteria;
  } else {
    c.verdict = Verdict::Holds;
    c.detail.clear();
  }
}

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
  std::vector<SurfaceLevelCheck> out(static_cast<std::size_t>(Mmax + 1));
  const double b_ref = 2 * M_PI / area_of(surface);
  // The M values run concurrently (one solver thread each), the larger first so that the last
  // piece of work is a small one.
  EigenOptions eigen;
  eigen.threads = 1;
  parallel_for_with_progress(out.size(), 0, [&](std::size_t piece) {
    const ball::ThreadCacheRelease release;  // the worker thread may end after this piece
    const long M = Mmax - static_cast<long>(piece);
    SurfaceLevelCheck& c = out[static_cast<std::size_t>(M)];
    c.M = M;
    c.nd = surface_rule_nd(surface, M);
    c.expected = surface_branching(surface, M);
    // M + 1 states need at most M + 1 manifolds and one more to see the gap above; ask for few
    // first, since a manifold can be a whole Landau level (the tetrahedron's are exactly
    // degenerate), and for more only while the level is not yet covered.
    SurfaceSpectrum s;
    for (std::size_t count = 2;; count = std::min<std::size_t>(2 * count, static_cast<std::size_t>(M + 2))) {
      s = surface_spectrum(surface, M, c.nd, count, eigen, true);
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
      // The certificate's findings, which the proof below then replaces (or confirms).
      if (!landau) c.detail = "certificate: not a separated Landau level by the rule's criteria";
      else if (!content) c.detail = "certificate: the level's traces do not decide its content: " + whole.detail;
      else if (*content != c.expected) c.detail = "certificate: the level's content differs from the branching";
      prove_surface_level(c, surface, s.solver.vectors.leftCols(states), s.solver.values[states - 1],
                          s.manifolds[*level].energy - s.manifolds[*level].spread / 2);
    }
  }, progress);
  return out;
}

}  // namespace cubemono
