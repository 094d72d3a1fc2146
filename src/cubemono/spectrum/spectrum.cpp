// The spectrum driver: H from the exact field, the sector solver, manifolds and their labels.
#include "cubemono/spectrum/spectrum.h"

#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <thread>

#include "cubemono/group/character_table.h"
#include "cubemono/numeric/memory_estimate.h"
#include "cubemono/numeric/parallel_for.h"

namespace cubemono {

namespace {

// The request's checks; returns how many problems of its size fit at once in 80% of the
// available memory (at least one, or the request is refused; unbounded if that is unknown).
std::size_t checked_problems_that_fit(int nd, std::size_t count, const SpectrumOptions& options) {
  if (count == 0) throw std::invalid_argument("lowest_manifolds: ask for at least one manifold");
  if (nd < 2 || nd > kMaxNd) throw std::invalid_argument("lowest_manifolds: N_d = " + std::to_string(nd) + " is outside 2.." + std::to_string(kMaxNd));
  const std::size_t n = cube_site_count(nd);
  if (count > n) throw std::invalid_argument("lowest_manifolds: " + std::to_string(count) + " manifolds requested but the N_d = " +
                                             std::to_string(nd) + " matrix has only " + std::to_string(n) + " rows");
  // An external solver (the SLEPc backend) lays out its own factors, over processes that may be
  // on other machines: it reports its own shortage of memory.
  if (options.eigen.external) return 1;
  // By sectors the factors are of the states solved: by default 0.42 N for even M (the largest
  // sector N/8) and 0.5 N for odd M (N/4), estimated as the 0.75 N of all six C4 and U_x sectors,
  // which bounds both; at most 0.45 N by irrep rows (the largest N/8) (sectors.h).
  const bool sectors = options.method == SolverMethod::Sectors, rows = options.method == SolverMethod::Rows;
  double need = estimated_solver_bytes(n, 4 * count, options.eigen, sectors ? 0.75 : rows ? 0.45 : 1.0,
                                       sectors ? 0.26 : rows ? 0.13 : 1.0);
  double have = available_memory_bytes();
  if (have <= 0 || need <= 0) return std::numeric_limits<std::size_t>::max();
  require_memory(need, "lowest_manifolds: N_d = " + std::to_string(nd));
  return static_cast<std::size_t>(std::floor(0.8 * have / need));
}

}  // namespace

void check_spectrum_request(int nd, std::size_t count, const SpectrumOptions& options) {
  checked_problems_that_fit(nd, count, options);
}

SpectrumResult lowest_manifolds(long M, int nd, std::size_t count, const SpectrumOptions& options) {
  check_spectrum_request(nd, count, options);
  auto lattice = std::make_shared<const CubeLattice>(cube_lattice(nd));
  const std::size_t n = lattice->sites.size();
  GaugeField f = gauge_field(lattice, Rational(M));
  const CubeGroup& g = group_for_monopole(M);
  // Only the operators used: the sectors' (three, or two for the rows) and one per class for the
  // labels (of the 48, each 12 bytes per site: 87 MB at N_d = 160).
  const std::vector<int> for_sectors = options.method == SolverMethod::Sectors ? spectrum_sector_operator_indices()
                                       : options.method == SolverMethod::Rows  ? irrep_sector_operator_indices()
                                                                               : std::vector<int>();
  const std::vector<int> for_labels = class_operator_indices(g);
  SparseHermitian h;
  std::vector<GaugeRotation> ops, label_ops;
  std::vector<Sector> sectors;
  // H then the labels' operators, and the sectors' operators then the sectors, need only the
  // field and the generators (solved once for both): built side by side (a sixth of the whole at
  // N_d = 160 is this set-up; the sectors are the longer part).
  const auto generators = gauge_generators(f);
  parallel_for(2, options.eigen.threads, [&](std::size_t part) {
    if (part == 0) {
      h = build_hamiltonian(f, options.kind);
      label_ops = gauge_rotations(f, generators, for_labels);
      return;
    }
    if (for_sectors.empty()) return;
    ops = gauge_rotations(f, generators, for_sectors);
    if (options.method == SolverMethod::Sectors) sectors = spectrum_sectors(f, ops, options.eigen.threads);
    if (options.method == SolverMethod::Rows) sectors = irrep_sectors(f, ops, options.eigen.threads);
  });
  if (ops.empty()) ops = std::move(label_ops);
  else
    for (int e : for_labels)
      if (ops[static_cast<std::size_t>(e)].image.empty()) ops[static_cast<std::size_t>(e)] = std::move(label_ops[static_cast<std::size_t>(e)]);
  SpectrumResult out;
  out.nd = nd;
  out.M = M;
  out.kind = options.kind;
  out.group = g.name;
  out.irrep_names = cached_character_table(g).irrep_names;
  out.class_names = cached_character_table(g).class_names;
  std::size_t k = std::min(n, 3 * count);
  while (true) {
    out.solver = options.method != SolverMethod::Full ? std::move(lowest_eigenpairs_in_sectors(h, sectors, k, options.eigen).result)
                                                      : lowest_eigenpairs(h, k, options.eigen);
    // The suite's way to a solver that does not converge in every command (as CUBEMONO_FAULT_STEP
    // is the writes' way to a crash): each command's exit code on non-convergence is held to its
    // --help (tests/tools/test_cli.cpp).
    if (std::getenv("CUBEMONO_FAULT_UNCONVERGED") != nullptr) {
      out.solver.status = SolverStatus::NotConverged;
      out.solver.detail = "treated as not converged (CUBEMONO_FAULT_UNCONVERGED is set)";
    }
    const EigenResult& r = out.solver;
    if (r.status != SolverStatus::Converged) return out;
    const auto groups = manifold_ranges(r);
    if (groups.size() < count && static_cast<std::size_t>(r.values.size()) < n) {
      k = std::min(n, k + k / 2 + 4);
      continue;
    }
    const double inf = std::numeric_limits<double>::infinity();
    const std::vector<ClassAction> actions = class_actions(f, ops, g, options.eigen.threads);
    out.manifolds.resize(std::min(count, groups.size()));
    parallel_for(out.manifolds.size(), options.eigen.threads, [&](std::size_t m) {
      auto [b, e] = groups[m];
      double below = b == 0 ? inf : r.values[b] - r.values[b - 1];
      double above = e < static_cast<std::size_t>(r.values.size()) ? r.values[e] - r.values[e - 1] : r.next_value - r.values[e - 1];
      Manifold man = label_manifold(f, actions, r.vectors.middleCols(b, e - b), r.values.segment(b, e - b),
                                r.residuals.segment(b, e - b), below, above, r.residual_tolerance);
      double nearest = std::min(below, above);
      man.near_degenerate = nearest < options.near_degenerate * std::max(1.0, std::abs(man.energy));
      out.manifolds[m] = std::move(man);
    });
    if (!options.keep_vectors) out.solver.vectors = Eigen::MatrixXcd();
    return out;
  }
}

std::vector<std::pair<std::size_t, std::size_t>> manifold_ranges(const EigenResult& r) {
  // Each computed value lies within its residual of an exact eigenvalue (Weyl), so two values of
  // one exact eigenvalue differ by at most the sum of their residuals; neighbours farther apart
  // than that are separated, whatever ||H||. The solver completes clusters of its (wider) cluster
  // tolerance, so every manifold is complete. The residuals are computed in double: 100 eps ||H||
  // covers the rounding of the computed residual and value themselves (sums of a few terms per row).
  const double rounding = 100 * std::numeric_limits<double>::epsilon() * r.norm_bound;
  std::vector<std::pair<std::size_t, std::size_t>> groups;  // [begin, end)
  for (Eigen::Index i = 0; i < r.values.size(); ++i) {
    if (i > 0 && r.values[i] - r.values[i - 1] <= r.residuals[i] + r.residuals[i - 1] + rounding)
      groups.back().second = static_cast<std::size_t>(i) + 1;
    else groups.push_back({static_cast<std::size_t>(i), static_cast<std::size_t>(i) + 1});
  }
  return groups;
}

std::vector<SpectrumResult> lowest_manifolds_for_each(int nd, const std::vector<long>& Ms, std::size_t count,
                                                      const SpectrumOptions& options) {
  // Problems solved at once each need their own memory: no more at once than fit.
  const std::size_t fit = checked_problems_that_fit(nd, count, options);
  std::vector<SpectrumResult> out(Ms.size());
  unsigned cores = options.eigen.threads ? options.eigen.threads : std::max(1u, std::thread::hardware_concurrency());
  cores = static_cast<unsigned>(std::min<std::size_t>(cores, fit));
  SpectrumOptions each = options;
  // Whole problems per core keep every core busy through the serial parts (operators, sectors,
  // labels) too; with fewer problems than cores the spare cores go to the sectors.
  each.eigen.threads = Ms.size() >= cores ? 1 : std::max(1u, cores / static_cast<unsigned>(std::max<std::size_t>(Ms.size(), 1)));
  parallel_for(Ms.size(), cores, [&](std::size_t i) { out[i] = lowest_manifolds(Ms[i], nd, count, each); });
  return out;
}

std::vector<SpectrumResult> table_three_spectra() {
  std::vector<long> Ms;
  for (long M = 0; M <= kTableThreeMmax; ++M) Ms.push_back(M);
  SpectrumOptions options;
  options.keep_vectors = false;
  return lowest_manifolds_for_each(kTableThreeNd, Ms, kTableThreeManifolds, options);
}

Check spectra_converged(const std::vector<SpectrumResult>& spectra) {
  for (const SpectrumResult& s : spectra)
    if (s.solver.status != SolverStatus::Converged)
      return {"the solver converged", Verdict::Inconclusive,
              "the solver did not converge at M = " + std::to_string(s.M) + ", N_d = " + std::to_string(s.nd) +
                  (s.solver.detail.empty() ? "" : ": " + s.solver.detail)};
  return {"the solver converged", Verdict::Holds, ""};
}

}  // namespace cubemono