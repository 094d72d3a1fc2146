// The sector driver: the lowest pairs of H found symmetry sector by symmetry sector.
#include "cubemono/numeric/sector_solver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>

#include <Eigen/Eigenvalues>

#include "cubemono/numeric/multiplet_span.h"
#include "cubemono/numeric/parallel_for.h"
#include "cubemono/numeric/shift_invert.h"

namespace cubemono {

using namespace detail;

// B^* H B, column by column: column b is B^* (H b_b). A symmetry-adapted basis vector b_b has
// one to eight sites, H a few neighbours per site and each site one or two basis columns, so each
// column takes a few dozen products, summed in a dense accumulator over the touched rows and
// written straight into the compressed columns. Two general sparse products, or a list of
// triplets, cost more in symbolic passes, sorting and memory (a triplet per entry of H) than the
// arithmetic.
SparseHermitian sector_hamiltonian(const SparseHermitian& h, const SparseHermitian& basis) {
  using Complex = std::complex<double>;
  // conj(B) by rows: which sector columns touch each site, with the conjugated coefficients.
  const Eigen::SparseMatrix<Complex, Eigen::RowMajor> rows = basis.conjugate();
  // Compressed storage, read by pointers (copies only of a matrix that is not compressed).
  SparseHermitian b_copy, h_copy;
  const auto compressed = [](const SparseHermitian& x, SparseHermitian& copy) -> const SparseHermitian& {
    if (x.isCompressed()) return x;
    copy = x;
    copy.makeCompressed();
    return copy;
  };
  const SparseHermitian& bb = compressed(basis, b_copy);
  const SparseHermitian& hh = compressed(h, h_copy);
  const int *b_outer = bb.outerIndexPtr(), *b_inner = bb.innerIndexPtr(), *h_outer = hh.outerIndexPtr(), *h_inner = hh.innerIndexPtr();
  const int *r_outer = rows.outerIndexPtr(), *r_inner = rows.innerIndexPtr();
  const Complex *b_value = bb.valuePtr(), *h_value = hh.valuePtr(), *r_value = rows.valuePtr();
  const Eigen::Index m = basis.cols();
  // The accumulator as (re, im) pairs, multiplied out by hand: the inner loop is the whole cost
  // and std::complex's product carries a NaN check.
  std::vector<double> sum(2 * static_cast<std::size_t>(m), 0.0);
  std::vector<unsigned char> touched(static_cast<std::size_t>(m), 0);  // bytes: no bit masking in the inner loop
  std::vector<int> list;
  std::vector<int> outer(static_cast<std::size_t>(m) + 1, 0), inner;
  std::vector<Complex> values;
  // About H's entries per row for each column (and room for the orbit couplings).
  inner.reserve(static_cast<std::size_t>(2 * m * (h.nonZeros() / std::max<Eigen::Index>(h.rows(), 1) + 1)));
  values.reserve(inner.capacity());
  for (Eigen::Index col = 0; col < m; ++col) {
    for (int p = b_outer[col]; p < b_outer[col + 1]; ++p) {
      const int site = b_inner[p];
      const double br = b_value[p].real(), bi = b_value[p].imag();
      for (int q = h_outer[site]; q < h_outer[site + 1]; ++q) {
        const double hr = h_value[q].real(), hi = h_value[q].imag();
        const double tr = hr * br - hi * bi, ti = hr * bi + hi * br;  // H_{r' r} B_{r, col}
        const int target = h_inner[q];
        for (int u = r_outer[target]; u < r_outer[target + 1]; ++u) {
          const int a = r_inner[u];
          if (!touched[a]) touched[a] = 1, list.push_back(a);
          const double cr = r_value[u].real(), ci = r_value[u].imag();  // conj(B_{r', a})
          sum[2 * a] += cr * tr - ci * ti;
          sum[2 * a + 1] += cr * ti + ci * tr;
        }
      }
    }
    std::sort(list.begin(), list.end());
    for (int a : list) {
      inner.push_back(a);
      values.emplace_back(sum[2 * a], sum[2 * a + 1]);
      sum[2 * a] = sum[2 * a + 1] = 0;
      touched[a] = 0;
    }
    list.clear();
    outer[static_cast<std::size_t>(col) + 1] = static_cast<int>(inner.size());
  }
  SparseHermitian out(m, m);
  out.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), out.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), out.innerIndexPtr());
  std::copy(values.begin(), values.end(), out.valuePtr());
  return out;
}

std::size_t represented_states(const std::vector<Sector>& sectors) {
  std::size_t total = 0;
  for (const Sector& s : sectors) total += static_cast<std::size_t>(s.basis.cols()) * static_cast<std::size_t>(s.multiplicity);
  return total;
}

std::size_t solved_states(const std::vector<Sector>& sectors) {
  std::size_t total = 0;
  for (const Sector& s : sectors)
    if (s.mirror_of < 0) total += static_cast<std::size_t>(s.basis.cols());
  return total;
}

namespace {

// The states a sector eigenvector stands for, in the full space: the vector itself, its mirror
// image, or its whole multiplet (one row of an irrep, spanned by words in the partners).
Eigen::MatrixXcd lifted_states(const Sector& sector, const Eigen::VectorXcd& full) {
  if (sector.multiplicity <= 1) return full;
  if (!sector.partners) throw std::logic_error("an irrep row of multiplicity " + std::to_string(sector.multiplicity) + " has no partners");
  return multiplet_span(full, *sector.partners, sector.multiplicity);
}

}  // namespace

SectorResult lowest_eigenpairs_in_sectors(const SparseHermitian& h, const std::vector<Sector>& sectors, std::size_t k,
                                          const EigenOptions& options, std::size_t sector_block) {
  const std::size_t n = static_cast<std::size_t>(h.rows());
  if (k == 0 || k > n)
    throw std::invalid_argument("lowest_eigenpairs_in_sectors: k = " + std::to_string(k) + " must be in 1.." +
                                std::to_string(n) + " (the matrix dimension)");
  if (represented_states(sectors) != n) throw std::invalid_argument("lowest_eigenpairs_in_sectors: the sectors do not span the space");
  SectorResult out;
  EigenResult& merged = out.result;
  merged.norm_bound = std::max(gershgorin_norm(h), 1.0);
  merged.residual_tolerance = options.tolerance * merged.norm_bound;
  merged.cluster_tolerance = options.cluster_tolerance * merged.norm_bound;
  const std::size_t S = sectors.size();
  // Each sector is prepared once (projection and factorization) and keeps them across rounds.
  std::vector<SparseHermitian> hs(S);
  std::vector<ShiftInvert> prepared(S);
  std::vector<std::size_t> want(S), block(S, std::max<std::size_t>(sector_block, 1));
  std::vector<unsigned> seed(S);
  // Projection and factorization, sector by sector in parallel (they are independent). Each
  // sector's spectrum lies inside H's, so H's Gershgorin bound serves every sector's shift.
  const double lower = gershgorin_bounds(h).first;
  // An external solver's calls may be collective over processes: one sector at a time, in order.
  const unsigned threads = options.external ? 1u : options.threads;
  parallel_for(S, threads, [&](std::size_t s) {
    if (sectors[s].mirror_of >= 0) return;  // solved through its mirror
    hs[s] = sector_hamiltonian(h, sectors[s].basis);
  });
  // The threads take the sectors in turn: the costliest first (by the sector matrix's entries,
  // which the factor's fill and every solve follow), so that no large one starts last and runs
  // alone (the longest-processing-time rule). Results do not depend on the order.
  std::vector<std::size_t> by_cost(S);
  std::iota(by_cost.begin(), by_cost.end(), std::size_t{0});
  std::stable_sort(by_cost.begin(), by_cost.end(), [&](std::size_t a, std::size_t b) { return hs[a].nonZeros() > hs[b].nonZeros(); });
  parallel_for(S, threads, [&](std::size_t i) {
    const std::size_t s = by_cost[i];
    if (sectors[s].mirror_of < 0 && hs[s].rows() > 0)
      prepare(prepared[s], hs[s], options, merged.residual_tolerance, merged.cluster_tolerance, lower);
  });
  for (std::size_t s = 0; s < S; ++s) {
    if (prepared[s].failed) {
      merged = prepared[s].base;
      return out;
    }
    // Just over its share by dimension (each multiplet appears at most once per sector, so the
    // lowest states spread over the sectors roughly in proportion); one that needs more is asked again.
    const std::size_t dim = static_cast<std::size_t>(sectors[s].basis.cols());
    want[s] = std::min<std::size_t>(hs[s].rows(), (k * dim + n - 1) / n + 1);
    seed[s] = options.seed + 104729u * static_cast<unsigned>(s);
  }
  out.per_sector.assign(S, EigenResult());
  // A sector that failed ends the solve; the report is what it reached: its values and residuals.
  auto report_failed_sector = [&](std::size_t s) {
    merged.status = out.per_sector[s].status;
    merged.detail = "sector " + std::to_string(s) + ": " + out.per_sector[s].detail;
    merged.values = out.per_sector[s].values;
    merged.residuals = out.per_sector[s].residuals;
    return out;
  };
  std::vector<bool> solved(S, false);
  for (int round = 0; round < 40; ++round) {
    parallel_for(S, threads, [&](std::size_t i) {
      const std::size_t s = by_cost[i];
      if (solved[s] || hs[s].rows() == 0) return;
      out.per_sector[s] = solve_prepared(prepared[s], std::max<std::size_t>(want[s], 1), options, block[s], seed[s]);
      // A sector that hits the basis limit (two eigenvalues very close inside it) is solved again
      // with a wider block, which separates such pairs much faster.
      while (out.per_sector[s].status == SolverStatus::NotConverged && block[s] < 4 && prepared[s].factor) {
        block[s] *= 2;
        seed[s] += 7919u;
        out.per_sector[s] = solve_prepared(prepared[s], std::max<std::size_t>(want[s], 1), options, block[s], seed[s]);
      }
    });
    for (std::size_t s = 0; s < S; ++s) {
      if (solved[s] || hs[s].rows() == 0) continue;
      solved[s] = true;
      if (out.per_sector[s].status != SolverStatus::Converged) return report_failed_sector(s);
    }
    // Merge and find the k-th state overall, its cluster completed. A mirrored sector repeats
    // its source's eigenvalues; an irrep row's eigenvalue is `multiplicity` states (copies
    // 0..d-1, consecutive after sorting, so that a cluster never splits a multiplet).
    auto source = [&](std::size_t s) { return sectors[s].mirror_of >= 0 ? static_cast<std::size_t>(sectors[s].mirror_of) : s; };
    std::vector<std::tuple<double, int, int, int>> all;  // value, sector, pair, copy
    for (std::size_t s = 0; s < S; ++s)
      for (Eigen::Index i = 0; i < out.per_sector[source(s)].values.size(); ++i)
        for (int c = 0; c < sectors[s].multiplicity; ++c)
          all.emplace_back(out.per_sector[source(s)].values[i], static_cast<int>(s), static_cast<int>(i), c);
    std::sort(all.begin(), all.end());
    std::size_t kk = std::min(k, all.size());
    while (kk < all.size() && std::get<0>(all[kk]) - std::get<0>(all[kk - 1]) <= merged.cluster_tolerance) ++kk;
    double top = std::get<0>(all[kk - 1]);
    // A sector whose next unreturned eigenvalue could belong to the wanted range must give more.
    bool complete = kk >= k;
    for (std::size_t s = 0; s < S; ++s) {
      if (sectors[s].mirror_of >= 0) continue;  // its source is checked (the same values, extended together)
      const EigenResult& r = out.per_sector[s];
      bool exhausted = static_cast<Eigen::Index>(r.values.size()) == hs[s].rows();
      if (exhausted || hs[s].rows() == 0) continue;
      if (r.next_value <= top + merged.cluster_tolerance) {
        want[s] = std::min<std::size_t>(hs[s].rows(), 2 * static_cast<std::size_t>(r.values.size()) + 1);
        solved[s] = false;
        complete = false;
      }
    }
    if (!complete) continue;
    double next = kk < all.size() ? std::get<0>(all[kk]) : std::numeric_limits<double>::infinity();
    for (std::size_t s = 0; s < S; ++s) next = std::min(next, out.per_sector[source(s)].next_value);
    // Sylvester's law in every sector at one common shift tau above the top of the merged list: a
    // sector counted at its own, lower shift could hide an eigenvalue between that shift and the
    // top. Missed eigenvalues below tau are found by deflated restarts.
    const double tau = std::isfinite(next) ? 0.5 * (top + next) : std::nan("");
    long inertia = 0;
    std::vector<int> restarts(S, 0);
    parallel_for(S, threads, [&](std::size_t s) {
      if (sectors[s].mirror_of < 0 && hs[s].rows() > 0 && prepared[s].sparse())
        out.per_sector[s] = certify_with_restarts(prepared[s], std::move(out.per_sector[s]), std::max<std::size_t>(want[s], 1),
                                                  options, block[s], seed[s], &restarts[s], tau);
    });
    // Below tau: the count of a dense sector is its computed values there (its whole spectrum is known).
    auto below_tau = [&](const EigenResult& r) {
      long c = 0;
      for (Eigen::Index i = 0; i < r.values.size(); ++i) c += !(r.values[i] >= tau) ? 1 : 0;
      return c;
    };
    double backward_error = 0, clearance = std::numeric_limits<double>::infinity();
    bool restarted = false, uncounted = false;
    std::vector<long> counted(S, 0);
    for (std::size_t s = 0; s < S; ++s) {
      if (sectors[s].mirror_of >= 0 || hs[s].rows() == 0) continue;
      if (!prepared[s].sparse()) {
        counted[s] = below_tau(out.per_sector[s]);
        continue;
      }
      if (out.per_sector[s].status != SolverStatus::Converged) return report_failed_sector(s);
      restarted = restarted || restarts[s] > 0;
      counted[s] = std::isnan(tau) ? below_tau(out.per_sector[s]) : out.per_sector[s].inertia_count;
      if (counted[s] < 0) {  // an external solver's: no count, its pairs below tau stand for it
        uncounted = true;
        counted[s] = below_tau(out.per_sector[s]);
      }
      backward_error = std::max(backward_error, out.per_sector[s].inertia_backward_error);
      clearance = std::min(clearance, out.per_sector[s].inertia_clearance);
    }
    if (restarted) continue;  // merge again with the completed sectors, and check them again
    for (std::size_t s = 0; s < S; ++s) inertia += counted[source(s)] * sectors[s].multiplicity;
    if (inertia != static_cast<long>(kk) && !std::isnan(tau)) {
      merged.status = SolverStatus::InertiaMismatch;
      merged.detail = "the sectors' Sylvester counts at tau = " + scientific(tau) + " add up to " + std::to_string(inertia) +
                       ", not to the " + std::to_string(kk) + " pairs below it";
      return out;
    }
    std::size_t solved_sectors = 0, dense_sectors = 0;
    for (std::size_t s = 0; s < S; ++s)
      if (sectors[s].mirror_of < 0 && sectors[s].basis.cols() > 0) {
        ++solved_sectors;
        dense_sectors += prepared[s].sparse() ? 0 : 1;
      }
    // The factors and sector matrices are done with: their memory goes to the lifted vectors
    // (first-touched memory is a large part of a solve's cost on a virtual machine).
    prepared.clear();
    hs.clear();
    merged.values.resize(kk);
    merged.residuals.resize(kk);
    merged.vectors.resize(n, kk);
    out.sector_of.resize(kk);
    // Each pair lifted to the full space (with its multiplet's partners, at its first copy) and
    // every state's residual taken there with H itself (a column each).
    std::vector<std::size_t> firsts;
    for (std::size_t i = 0; i < kk; ++i)
      if (std::get<3>(all[i]) == 0) firsts.push_back(i);
    std::string lift_error;
    std::mutex lift_mutex;
    parallel_for(firsts.size(), options.threads, [&](std::size_t f) {
      const std::size_t i = firsts[f];
      const auto [value, s, j, copy] = all[i];
      const std::size_t src = source(static_cast<std::size_t>(s));
      const Eigen::VectorXcd v = sectors[src].basis * out.per_sector[src].vectors.col(j);
      const Sector& sector = sectors[static_cast<std::size_t>(s)];
      Eigen::MatrixXcd states;
      try {
        states = sector.mirror_of >= 0 ? Eigen::MatrixXcd(sector.mirror * v) : lifted_states(sector, v);
      } catch (const std::logic_error& e) {
        const std::lock_guard<std::mutex> lock(lift_mutex);
        lift_error = e.what();  // any one of them is the report
        return;
      }
      for (Eigen::Index c = 0; c < states.cols(); ++c) {
        merged.values[i + c] = value;
        merged.vectors.col(i + c) = states.col(c);
        merged.residuals[i + c] = (h * states.col(c) - value * states.col(c)).norm();
        out.sector_of[i + c] = s;
      }
    });
    if (!lift_error.empty()) {
      merged.status = SolverStatus::NotConverged;
      merged.detail = "a multiplet could not be spanned from its sector vector: " + lift_error;
      return out;
    }
    merged.next_value = next;
    merged.inertia_count = uncounted ? -1 : inertia;
    merged.inertia_shift = tau;
    merged.inertia_backward_error = backward_error;
    merged.inertia_clearance = clearance;
    merged.status = SolverStatus::Converged;
    merged.block_size = *std::max_element(block.begin(), block.end());
    merged.iterations = 0;
    for (const EigenResult& r : out.per_sector) merged.iterations += r.iterations;
    const bool rows = std::any_of(sectors.begin(), sectors.end(), [](const Sector& x) { return !x.irrep.empty(); });
    merged.detail = "per symmetry sector (" + std::to_string(S) + " sectors" +
                     (rows ? ", one row of each irrep, " + std::to_string(solved_states(sectors)) + " of " + std::to_string(n) +
                                 " states solved, the partners spanned by the generators"
                           : ", " + std::to_string(solved_sectors) + " solved, the others their mirror images") +
                     (options.external ? "), " + options.external->name()
                                       : "), shift-invert block Lanczos, block " + std::to_string(merged.block_size) + ", " +
                                             std::to_string(merged.iterations) + " block iterations in all") +
                     (dense_sectors ? " (" + std::to_string(dense_sectors) + " small sectors solved densely: their whole "
                                      "spectrum is computed, so they are counted by their values)" : "") +
                     (uncounted ? "; not counted by Sylvester's law (the external solver has no inertia): an eigenvalue it "
                                  "missed is not detected (a missed partner would leave its manifold's label unresolved)"
                      : std::isnan(tau) ? "; every eigenvalue found, no count needed"
                                      : "; Sylvester counts at the common shift tau = " + scientific(tau) + ": " +
                                            std::to_string(inertia) + " below it in all, the pairs returned" +
                                            (solved_sectors == dense_sectors ? ""
                                             : options.external
                                                 ? " (by " + options.external->count_name() + ", clearance " + scientific(clearance) +
                                                       "; no backward-error bound: a count resting on its pivoting being stable)"
                                                 : " (LDL^T backward error <= " + scientific(backward_error) +
                                                       ", below the clearance " + scientific(clearance) + ")"));
    return out;
  }
  merged.status = SolverStatus::NotConverged;
  merged.detail = "sectors did not settle after 40 rounds";
  return out;
}

EigenResult all_eigenpairs_in_sectors(const SparseHermitian& h, const std::vector<Sector>& sectors) {
  const Eigen::Index n = h.rows();
  const std::size_t total = represented_states(sectors);
  if (total != static_cast<std::size_t>(n))
    throw std::invalid_argument("all_eigenpairs_in_sectors: the sectors hold " + std::to_string(total) + " of " + std::to_string(n) + " states");
  EigenResult r;
  std::vector<Eigen::VectorXd> values(sectors.size());
  std::vector<Eigen::MatrixXcd> vectors(sectors.size());
  for (std::size_t s = 0; s < sectors.size(); ++s) {
    const Sector& sector = sectors[s];
    if (sector.mirror_of >= 0) continue;
    const Eigen::MatrixXcd hs(sector_hamiltonian(h, sector.basis));
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> eig(hs);
    if (eig.info() != Eigen::Success) {
      r.status = SolverStatus::NotConverged;
      r.detail = "the dense eigensolver did not converge in sector " + std::to_string(s);
      return r;
    }
    const Eigen::MatrixXcd own = sector.basis * eig.eigenvectors();
    const int d = sector.multiplicity;
    values[s].resize(eig.eigenvalues().size() * d);
    vectors[s].resize(n, own.cols() * d);
    for (Eigen::Index j = 0; j < own.cols(); ++j) {
      values[s].segment(j * d, d).setConstant(eig.eigenvalues()[j]);
      vectors[s].middleCols(j * d, d) = lifted_states(sector, own.col(j));
    }
  }
  for (std::size_t s = 0; s < sectors.size(); ++s)
    if (sectors[s].mirror_of >= 0) {
      const auto t = static_cast<std::size_t>(sectors[s].mirror_of);
      values[s] = values[t];
      vectors[s] = sectors[s].mirror * vectors[t];
    }
  std::vector<std::pair<double, std::pair<std::size_t, Eigen::Index>>> order;
  for (std::size_t s = 0; s < sectors.size(); ++s)
    for (Eigen::Index j = 0; j < values[s].size(); ++j) order.push_back({values[s][j], {s, j}});
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  r.status = SolverStatus::Converged;
  r.detail = "dense, per symmetry sector (" + std::to_string(sectors.size()) + " sectors, " + std::to_string(solved_states(sectors)) +
             " of " + std::to_string(n) + " states solved)";
  r.values.resize(n);
  r.vectors.resize(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& [value, where] = order[static_cast<std::size_t>(i)];
    r.values[i] = value;
    r.vectors.col(i) = vectors[where.first].col(where.second);
  }
  r.norm_bound = std::max(gershgorin_norm(h), 1.0);
  return r;
}

}  // namespace cubemono
