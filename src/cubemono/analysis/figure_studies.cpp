#include "cubemono/analysis/figure_studies.h"
#include "cubemono/spectrum/sectors.h"
#include "cubemono/numeric/sector_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

#include <Eigen/Dense>

#include "cubemono/analysis/corner_states.h"
#include "cubemono/group/branching.h"
#include "cubemono/group/character_table.h"
#include "cubemono/group/cube_groups.h"
#include "cubemono/lattice/gauge_rotation.h"
#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/numeric/parallel_for.h"
#include "cubemono/spectrum/c4_eigenbasis.h"
#include "cubemono/spectrum/labels.h"

namespace cubemono {

namespace {

void say(const StudyProgress& p, const std::string& message) {
  if (p) p(message);
}

void require_converged(const std::vector<SpectrumResult>& columns) {
  const Check converged = spectra_converged(columns);
  if (!converged.holds()) throw StudyNotComputed(converged.detail);
}

// The manifolds `keep` of s, with their vectors, as a spectrum of their own.
SpectrumResult select_manifolds(const SpectrumResult& s, const std::vector<std::size_t>& keep) {
  SpectrumResult out = s;
  out.manifolds.clear();
  std::vector<Eigen::Index> offset(s.manifolds.size() + 1, 0);
  for (std::size_t k = 0; k < s.manifolds.size(); ++k) offset[k + 1] = offset[k] + static_cast<Eigen::Index>(s.manifolds[k].degeneracy);
  Eigen::Index cols = 0;
  for (std::size_t k : keep) cols += static_cast<Eigen::Index>(s.manifolds[k].degeneracy);
  out.solver.vectors.resize(s.solver.vectors.rows(), cols);
  out.solver.values.resize(cols);
  out.solver.residuals.resize(cols);
  Eigen::Index at = 0;
  for (std::size_t k : keep) {
    const auto d = static_cast<Eigen::Index>(s.manifolds[k].degeneracy);
    out.solver.vectors.middleCols(at, d) = s.solver.vectors.middleCols(offset[k], d);
    out.solver.values.segment(at, d) = s.solver.values.segment(offset[k], d);
    out.solver.residuals.segment(at, d) = s.solver.residuals.segment(offset[k], d);
    out.manifolds.push_back(s.manifolds[k]);
    at += d;
  }
  return out;
}

}  // namespace

LinkVariablesStudy link_variables_study(long M, int nd) {
  LinkVariablesStudy out{gauge_field(M, nd), {}, {}};
  const GaugeField& f = out.field;
  const CubeLattice& l = *f.lattice;
  for (std::size_t e = 0; e < l.links.size(); ++e) {
    const auto [a, b] = l.links[e];
    const bool cut = site_gauge(l, a) != site_gauge(l, b);
    out.seam_links += cut ? 1 : 0;
    out.links.push_back({a, b, l.link_axis[e], f.phase_over_pi(f.theta[e]), cut});
  }
  // Each plaquette's oriented phase sum, exactly, reduced to [0, 2 pi): all must be B/(N_d-1)^2.
  const LinkIndex index(l);
  for (std::size_t p = 0; p < l.plaquettes.size(); ++p) {
    const auto& q = l.plaquettes[p];
    long long sum = 0;
    bool cut = false;
    for (int k = 0; k < 4; ++k) {
      sum += oriented_theta(f, index, q[k], q[(k + 1) % 4]);
      cut = cut || site_gauge(l, q[k]) != site_gauge(l, q[(k + 1) % 4]);
    }
    sum = reduce_phase(sum, f.D);
    out.wrong_flux += sum == f.flux_per_plaquette() ? 0 : 1;
    out.cut_plaquettes += cut ? 1 : 0;
    out.plaquettes.push_back({{q[0], q[1], q[2], q[3]}, l.plaquette_face[p], f.phase_over_pi(sum), cut});
  }
  return out;
}

std::vector<LandauLevelCount> landau_level_counts(int nd, long mmax) {
  const double scale = static_cast<double>((nd - 1) * (nd - 1));
  // The continuum H is (N_d-1)^2 (D - A_U): the onsite hopping matrix's spectrum, scaled.
  const auto columns = hofstadter_butterfly(nd, 0, mmax, HamiltonianKind::Onsite);
  std::vector<LandauLevelCount> out;
  for (const ButterflyColumn& c : columns) {
    LandauLevelCount r;
    r.M = c.M;
    const double B = M_PI / 3 * static_cast<double>(c.M);
    r.e0 = B;
    r.e1 = 3 * B;
    r.e2 = 5 * B;
    for (double x : c.energies) r.energies.push_back(x * scale);
    // The broadened lowest level: the states below the midpoint of E_0 and E_1. Between the n = 1
    // and n = 2 levels: the states a quarter of the spacing 2B or more away from both lines, where
    // neither broadened level reaches.
    // At M = 0 the midpoint is 0 itself, the exact ground state: the eigenvalues' rounding (1e-13 ||H||
    // here, ||H|| <= 8 (N_d-1)^2) must not decide, so the cut sits 1e-9 ||H|| higher.
    const double rounding = 1e-9 * 8 * scale;
    const auto& e = r.energies;
    const double q = (r.e2 - r.e1) / 4;
    for (double x : e) {
      r.in_lll.push_back(x < (r.e0 + r.e1) / 2 + rounding);
      r.in_gap.push_back(x > r.e1 + q && x < r.e2 - q);
    }
    r.lll_states = std::count(r.in_lll.begin(), r.in_lll.end(), 1);
    r.between_n1_n2 = std::count(r.in_gap.begin(), r.in_gap.end(), 1);
    out.push_back(std::move(r));
  }
  return out;
}

long eight_in_gap_from(const std::vector<LandauLevelCount>& counts) {
  long from = -1;
  for (auto it = counts.rbegin(); it != counts.rend() && it->between_n1_n2 == 8; ++it) from = it->M;
  return from;
}

std::vector<LllSplittingRow> lll_splitting_study(int nd, long mmax, const std::vector<int>& ladder, const StudyProgress& progress) {
  std::vector<LllSplittingRow> out;
  for (long M = 0; M <= mmax; ++M) {
    say(progress, "lowest Landau level, N_d = " + std::to_string(nd) + ", M = " + std::to_string(M));
    const Branching row = branching(M);
    const std::size_t lll_manifolds = static_cast<std::size_t>(std::accumulate(row.multiplicity.begin(), row.multiplicity.end(), 0L));
    SpectrumOptions so;
    so.keep_vectors = false;
    const SpectrumResult s = lowest_manifolds(M, nd, lll_manifolds + 1, so);
    require_converged({s});
    LllSplittingRow r;
    r.M = M;
    r.B = M_PI / 3 * static_cast<double>(M);
    // The level: the manifolds up to M + 1 states (their mean energy), and its decomposition
    // against the branching.
    std::size_t states = 0, k = 0;
    for (; k < s.manifolds.size() && states < static_cast<std::size_t>(M) + 1; ++k) {
      states += s.manifolds[k].degeneracy;
      r.mean += s.manifolds[k].energy * static_cast<double>(s.manifolds[k].degeneracy);
    }
    r.mean /= static_cast<double>(M + 1);
    r.level.assign(s.manifolds.begin(), s.manifolds.begin() + static_cast<std::ptrdiff_t>(k));
    const auto decomposition = level_decomposition(s.manifolds, static_cast<std::size_t>(M) + 1);
    r.matches_branching = decomposition && *decomposition == row.multiplicity;
    ContinuumOptions co;
    if (!ladder.empty()) co.ladder = ladder;
    co.manifolds = lll_manifolds;
    const ContinuumStudy study = continuum_limit(M, co);
    if (study.levels.empty()) throw StudyNotComputed(study.lll.detail);  // the solver did not converge
    for (std::size_t j = 0; j < study.lll.manifolds && j < study.levels.size(); ++j) {
      const ContinuumLevel& l = study.levels[j];
      if (l.fit.ok) r.continuum.push_back({l.label, l.fit.value, l.fit.error});
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<CornerWeightedColumn> corner_weighted_butterfly(int nd, long mmin, long mmax, const StudyProgress& progress) {
  // One lattice shared by the fields of every M.
  const auto lattice = std::make_shared<const CubeLattice>(cube_lattice(nd));
  const std::vector<int> region = corner_region(*lattice, default_corner_radius(nd));
  std::vector<CornerWeightedColumn> out(static_cast<std::size_t>(mmax - mmin + 1));
  const double period = 6.0 * (nd - 1) * (nd - 1);
  parallel_for_with_progress(out.size(), 0, [&](std::size_t i) {
    const long M = mmin + static_cast<long>(i);
    const GaugeField f = gauge_field(lattice, Rational(M));
    // By the irrep rows (dense in each: about 80 times cheaper than the whole matrix).
    const EigenResult r = all_eigenpairs_in_sectors(build_hamiltonian(f, HamiltonianKind::Hofstadter),
                                                    irrep_sectors(f, gauge_rotations(f, irrep_sector_operator_indices())));
    if (r.status != SolverStatus::Converged) throw StudyNotComputed("corner weights at M = " + std::to_string(M) + ": " + r.detail);
    CornerWeightedColumn& c = out[i];
    c.M = M;
    c.flux = static_cast<double>(M) / period;
    for (Eigen::Index k = 0; k < r.values.size(); ++k) {
      c.energies.push_back(r.values[k]);
      double w = 0;
      for (int s : region) w += std::norm(r.vectors(s, k));
      c.corner_weight.push_back(w);
    }
  }, std::function<void(std::size_t, std::size_t)>([&](std::size_t done, std::size_t total) {
    if (done % 50 == 0 || done == total) say(progress, "corner weights: " + std::to_string(done) + "/" + std::to_string(total) + " values of M");
  }));
  return out;
}

double even_corner_share(int nd) {
  const CubeLattice l = cube_lattice(nd);
  return static_cast<double>(corner_region(l, default_corner_radius(nd)).size()) / static_cast<double>(l.sites.size());
}

namespace {

// Distance from e to the nearest value of the ascending list t.
double distance_to(const std::vector<double>& t, double e) {
  const auto it = std::lower_bound(t.begin(), t.end(), e);
  double d = std::numeric_limits<double>::infinity();
  if (it != t.end()) d = std::min(d, *it - e);
  if (it != t.begin()) d = std::min(d, e - *(it - 1));
  return d;
}

}  // namespace

std::vector<InGapCornerState> corner_octets(const std::vector<CornerWeightedColumn>& cube, const std::vector<ButterflyColumn>& torus,
                                            double threshold, double cluster) {
  std::vector<InGapCornerState> out;
  for (const auto& c : cube) {
    const std::vector<double>& t = torus.at(static_cast<std::size_t>(c.M)).energies;  // ascending
    const std::vector<double>& e = c.energies;
    std::size_t start = 0;
    for (std::size_t k = 1; k <= e.size(); ++k) {
      if (k < e.size() && e[k] - e[k - 1] <= cluster) continue;
      // [start, k) is a run of states each within `cluster` of the next.
      if (k - start == 8) {
        double weight = 0, nearest = std::numeric_limits<double>::infinity();
        for (std::size_t i = start; i < k; ++i) weight += c.corner_weight[i] / 8, nearest = std::min(nearest, distance_to(t, e[i]));
        if (weight >= threshold && nearest > cluster)
          for (std::size_t i = start; i < k; ++i) out.push_back({c.M, c.flux, e[i], c.corner_weight[i], distance_to(t, e[i])});
      }
      start = k;
    }
  }
  return out;
}

double spectral_asymmetry(const std::vector<ButterflyColumn>& columns, double centre) {
  double asymmetry = 0;
  for (const auto& c : columns) {
    const std::size_t n = c.energies.size();
    for (std::size_t k = 0; k < n; ++k) asymmetry = std::max(asymmetry, std::abs(c.energies[k] + c.energies[n - 1 - k] - 2 * centre));
  }
  return asymmetry;
}

CornerStateStudy corner_state_study(long M, int nd) {
  SpectrumOptions so;
  so.kind = HamiltonianKind::Hofstadter;
  const SpectrumResult s = lowest_manifolds(M, nd, 24, so);
  require_converged({s});
  CornerStateStudy out{nd, M, 0, {}, 0, 0, {}, {}, gauge_field(M, nd)};
  const GaugeField& f = out.field;
  const auto ops = gauge_rotations(f);
  const CornerReport r = corner_states(s, f, ops);
  if (r.groups.empty()) throw StudyNotComputed("no corner states found at N_d = " + std::to_string(nd));
  std::optional<std::size_t> t2;
  for (std::size_t k : r.groups.front().manifolds)
    if (s.manifolds[k].label == std::optional<std::string>("T2")) t2 = k;
  if (!t2) throw StudyNotComputed("the lowest corner group has no T2 manifold at N_d = " + std::to_string(nd));
  Eigen::Index offset = 0;
  for (std::size_t k = 0; k < *t2; ++k) offset += static_cast<Eigen::Index>(s.manifolds[k].degeneracy);
  const C4Eigenbasis b = c4_eigenbasis(f, gauge_generators(f).first, s.solver.vectors.middleCols(offset, 3));
  std::size_t pick = 0;
  for (std::size_t j = 1; j < b.lambda.size(); ++j)
    if (std::abs(b.lambda[j] - std::complex<double>(0, 1)) < std::abs(b.lambda[pick] - std::complex<double>(0, 1))) pick = j;
  for (Eigen::Index i = 0; i < b.basis.rows(); ++i) out.density.push_back(std::norm(b.basis(i, static_cast<Eigen::Index>(pick))));
  out.energy = s.manifolds[*t2].energy;
  out.lambda = b.lambda[pick];
  out.corner_weight = r.weight[*t2];
  out.even_share = r.even_share;
  out.group_label = r.groups.front().label;
  return out;
}

GalleryStudy gallery_study(long M, int nd, std::size_t manifolds) {
  SpectrumOptions so;
  const SpectrumResult s = lowest_manifolds(M, nd, manifolds, so);
  require_converged({s});
  const CharacterTable& t = cached_character_table(group_for_monopole(M));
  std::vector<std::size_t> keep;
  std::vector<std::string> seen;
  for (std::size_t k = 0; k < s.manifolds.size(); ++k) {
    const auto& label = s.manifolds[k].label;
    // One irrep only, and the first of its kind.
    if (!label || std::find(t.irrep_names.begin(), t.irrep_names.end(), *label) == t.irrep_names.end()) continue;
    if (std::find(seen.begin(), seen.end(), *label) != seen.end()) continue;
    seen.push_back(*label);
    keep.push_back(k);
  }
  return {select_manifolds(s, keep), seen, gauge_field(M, nd)};
}

}  // namespace cubemono
