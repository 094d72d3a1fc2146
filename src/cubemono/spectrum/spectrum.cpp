#include "cubemono/spectrum/spectrum.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "cubemono/group/branching.h"
#include "cubemono/group/character_table.h"
#include "cubemono/numeric/parallel_for.h"

namespace cubemono {

namespace {

// The class representatives as (image, exp(i pi phase)) pairs, the phases evaluated once.
struct ClassAction {
  std::vector<int> image;
  std::vector<std::complex<double>> phase;  // at the target site
};

std::vector<ClassAction> class_actions(const GaugeField& f, const std::vector<GaugeRotation>& ops, const CubeGroup& g) {
  std::vector<ClassAction> actions;
  for (int e : class_operator_indices(g)) {
    ClassAction a;
    a.image = ops[e].image;
    for (long long p : ops[e].phase) a.phase.push_back(unit_phase(p, f.D));
    actions.push_back(std::move(a));
  }
  return actions;
}

// tr(W^* U W) without forming U W.
std::complex<double> restricted_trace(const ClassAction& u, const Eigen::MatrixXcd& w) {
  std::complex<double> tr = 0;
  for (Eigen::Index c = 0; c < w.cols(); ++c)
    for (Eigen::Index i = 0; i < w.rows(); ++i) tr += std::conj(w(u.image[i], c)) * u.phase[u.image[i]] * w(i, c);
  return tr;
}

Manifold label_with(const GaugeField& f, const std::vector<ClassAction>& actions, const Eigen::MatrixXcd& basis,
                    const Eigen::VectorXd& values, const Eigen::VectorXd& residuals, double gap_below, double gap_above);

}  // namespace

std::string hamiltonian_kind_name(HamiltonianKind k) {
  switch (k) {
    case HamiltonianKind::Continuum: return "continuum";
    case HamiltonianKind::Hofstadter: return "hofstadter";
    case HamiltonianKind::Onsite: return "onsite";
  }
  return "?";
}

std::vector<Sector> c4_sectors(const GaugeField& f, const GaugeRotation& c4) {
  const std::size_t n = c4.image.size();
  const long long D = f.D;
  const double M = f.M.get_d();
  std::vector<std::complex<double>> lambda(4);
  for (int s = 0; s < 4; ++s) lambda[s] = std::polar(1.0, M_PI * (M / 4.0 + s / 2.0));
  std::vector<std::vector<Eigen::Triplet<std::complex<double>>>> triplets(4);
  std::vector<int> columns(4, 0);
  std::vector<bool> seen(n, false);
  for (std::size_t r = 0; r < n; ++r) {
    if (seen[r]) continue;
    // The orbit r, R r, R^2 r, ... with U^k e_r = c_k e_{r_k}.
    std::vector<int> orbit{static_cast<int>(r)};
    std::vector<std::complex<double>> c{1.0};
    while (true) {
      int next = c4.image[orbit.back()];
      std::complex<double> cn = c.back() * unit_phase(c4.phase[next], D);
      if (next == static_cast<int>(r)) {
        // U^len e_r = cn e_r: a one-site orbit is a sector by itself; a four-site orbit closes with (-1)^M.
        if (orbit.size() == 1) {
          int s = 0;
          double best = 1e9;
          for (int t = 0; t < 4; ++t)
            if (std::abs(cn - lambda[t]) < best) best = std::abs(cn - lambda[t]), s = t;
          if (best > 1e-9) throw std::logic_error("c4_sectors: fixed site phase is not a C4 eigenvalue");
          triplets[s].emplace_back(static_cast<int>(r), columns[s]++, 1.0);
        } else if (orbit.size() != 4) {
          throw std::logic_error("c4_sectors: an orbit of C4 has " + std::to_string(orbit.size()) + " sites");
        }
        break;
      }
      orbit.push_back(next);
      c.push_back(cn);
    }
    for (int site : orbit) seen[site] = true;
    if (orbit.size() == 4)
      for (int s = 0; s < 4; ++s) {
        for (int k = 0; k < 4; ++k)
          triplets[s].emplace_back(orbit[k], columns[s], 0.5 * std::pow(lambda[s], -k) * c[k]);
        ++columns[s];
      }
  }
  std::vector<Sector> sectors(4);
  for (int s = 0; s < 4; ++s) {
    sectors[s].basis.resize(static_cast<Eigen::Index>(n), columns[s]);
    sectors[s].basis.setFromTriplets(triplets[s].begin(), triplets[s].end());
    sectors[s].eigenvalue = lambda[s];
  }
  return sectors;
}

namespace {

// The gauge-modified rotation by pi about x (the quaternion i) as a sparse N x N unitary.
Eigen::SparseMatrix<std::complex<double>> c2x_matrix(const GaugeField& f, const std::vector<GaugeRotation>& ops) {
  const Quat cx{QSqrt2(), QSqrt2(1), QSqrt2(), QSqrt2()};
  const GaugeRotation& ux = ops.at(element_index(cached_binary_octahedral(), cx));
  const Eigen::Index n = static_cast<Eigen::Index>(ux.image.size());
  std::vector<Eigen::Triplet<std::complex<double>>> t;
  for (Eigen::Index i = 0; i < n; ++i) t.emplace_back(ux.image[i], i, unit_phase(ux.phase[ux.image[i]], f.D));
  Eigen::SparseMatrix<std::complex<double>> w(n, n);
  w.setFromTriplets(t.begin(), t.end());
  return w;
}

void mark_mirrors(const Eigen::SparseMatrix<std::complex<double>>& w, std::vector<Sector>& sectors) {
  for (std::size_t s = 0; s < sectors.size(); ++s)
    for (std::size_t r = s + 1; r < sectors.size(); ++r)
      if (sectors[r].mirror_of < 0 && sectors[s].mirror_of < 0 &&
          std::abs(sectors[r].eigenvalue - std::conj(sectors[s].eigenvalue)) < 1e-12) {
        sectors[r].mirror_of = static_cast<int>(s);
        sectors[r].mirror = w;
      }
}

void split_by(const Eigen::SparseMatrix<std::complex<double>>& w, std::vector<Sector>& sectors) {
  using Complex = std::complex<double>;
  // The tolerance for reading the monomial matrix B^* U_x B: its entries are sums of at most four
  // unit phases times 1/4 in double precision, exact to a few ulps; 1e-9 separates 0 from 1.
  const double tol = 1e-9;
  std::vector<Sector> out;
  std::vector<int> new_index(sectors.size(), -1);
  for (std::size_t s = 0; s < sectors.size(); ++s) {
    const Sector& sec = sectors[s];
    if (sec.mirror_of >= 0 || std::abs(sec.eigenvalue.imag()) > tol || sec.basis.cols() == 0) {
      new_index[s] = static_cast<int>(out.size());
      out.push_back(sec);
      continue;
    }
    const Eigen::SparseMatrix<Complex> bt = sec.basis.adjoint();
    const Eigen::SparseMatrix<Complex> m = bt * (w * sec.basis);  // N_s x N_s, one unit entry per column
    const Eigen::Index ns = m.cols();
    std::vector<Eigen::Index> partner(ns, -1);
    std::vector<Complex> eta(ns);
    for (Eigen::Index j = 0; j < ns; ++j)
      for (Eigen::SparseMatrix<Complex>::InnerIterator it(m, j); it; ++it) {
        if (std::abs(it.value()) < tol) continue;
        if (partner[j] >= 0 || std::abs(std::abs(it.value()) - 1.0) > tol)
          throw std::logic_error("split_self_conjugate_sectors: U_x does not permute the orbit vectors");
        partner[j] = it.row();
        eta[j] = it.value();
      }
    // Columns of the halves as combinations of sector basis columns: U_x b_j = eta_j b_{j'}.
    std::vector<Eigen::Triplet<Complex>> plus, minus;
    Eigen::Index np = 0, nm = 0;
    const double r = std::sqrt(0.5);
    for (Eigen::Index j = 0; j < ns; ++j) {
      const Eigen::Index jp = partner[j];
      if (jp < 0) throw std::logic_error("split_self_conjugate_sectors: U_x does not preserve the sector");
      if (jp == j) {
        // U_x b_j = eta b_j with eta = +-1 (U_x^2 = 1).
        if (std::abs(eta[j] - 1.0) < tol) plus.emplace_back(j, np++, 1.0);
        else if (std::abs(eta[j] + 1.0) < tol) minus.emplace_back(j, nm++, 1.0);
        else throw std::logic_error("split_self_conjugate_sectors: U_x^2 is not 1 on the sector");
        continue;
      }
      if (jp < j) continue;  // the pair was taken at its first column
      if (partner[jp] != j || std::abs(eta[jp] * eta[j] - 1.0) > tol)
        throw std::logic_error("split_self_conjugate_sectors: U_x^2 is not 1 on the sector");
      // U_x (b_j +- eta b_j') = eta b_j' +- eta eta_j' b_j = +-(b_j +- eta b_j').
      plus.emplace_back(j, np, r);
      plus.emplace_back(jp, np++, r * eta[j]);
      minus.emplace_back(j, nm, r);
      minus.emplace_back(jp, nm++, -r * eta[j]);
    }
    new_index[s] = static_cast<int>(out.size());
    for (auto* half : {&plus, &minus}) {
      Eigen::Index cols = half == &plus ? np : nm;
      if (cols == 0) continue;
      Eigen::SparseMatrix<Complex> c(ns, cols);
      c.setFromTriplets(half->begin(), half->end());
      Sector h;
      h.basis = sec.basis * c;
      h.eigenvalue = sec.eigenvalue;
      h.c2x_eigenvalue = half == &plus ? 1.0 : -1.0;
      out.push_back(std::move(h));
    }
  }
  for (Sector& sec : out)
    if (sec.mirror_of >= 0) sec.mirror_of = new_index[sec.mirror_of];
  sectors = std::move(out);
}

}  // namespace

void mirror_conjugate_sectors(const GaugeField& f, const std::vector<GaugeRotation>& ops, std::vector<Sector>& sectors) {
  mark_mirrors(c2x_matrix(f, ops), sectors);
}

void split_self_conjugate_sectors(const GaugeField& f, const std::vector<GaugeRotation>& ops, std::vector<Sector>& sectors) {
  split_by(c2x_matrix(f, ops), sectors);
}

std::vector<Sector> symmetry_sectors(const GaugeField& f, const std::vector<GaugeRotation>& ops) {
  std::vector<Sector> sectors = c4_sectors(f, ops.at(element_index(cached_binary_octahedral(), generator_q4())));
  const Eigen::SparseMatrix<std::complex<double>> w = c2x_matrix(f, ops);
  mark_mirrors(w, sectors);
  split_by(w, sectors);
  return sectors;
}

Manifold label_manifold(const GaugeField& f, const std::vector<GaugeRotation>& ops, const Eigen::MatrixXcd& basis,
                        const Eigen::VectorXd& values, const Eigen::VectorXd& residuals, double gap_below,
                        double gap_above) {
  const CubeGroup& g = group_for_monopole(f.M.get_num().get_si());
  return label_with(f, class_actions(f, ops, g), basis, values, residuals, gap_below, gap_above);
}

namespace {

Manifold label_with(const GaugeField& f, const std::vector<ClassAction>& actions, const Eigen::MatrixXcd& basis,
                    const Eigen::VectorXd& values, const Eigen::VectorXd& residuals, double gap_below, double gap_above) {
  const long M = f.M.get_num().get_si();
  const CubeGroup& g = group_for_monopole(M);
  const CharacterTable& t = cached_character_table(g);
  Manifold m;
  m.degeneracy = static_cast<std::size_t>(basis.cols());
  m.energy = values.mean();
  m.spread = values.maxCoeff() - values.minCoeff();
  m.max_residual = residuals.maxCoeff();
  m.gap_below = gap_below;
  m.gap_above = gap_above;
  for (const ClassAction& a : actions) m.traces.push_back(restricted_trace(a, basis));
  const double d = static_cast<double>(m.degeneracy);
  const double gap = std::min(gap_below, gap_above);
  const double sin_theta = std::sqrt(residuals.squaredNorm()) / gap;
  // Rounding in the inner products: about d N eps per trace.
  const double rounding = d * static_cast<double>(basis.rows()) * 1e-15;
  m.label_error_bound = 2.0 * d * sin_theta + rounding;
  std::vector<long> nearest;
  std::vector<double> distance;
  for (std::size_t i = 0; i < t.irr.size(); ++i) {
    std::complex<double> s = 0;
    for (std::size_t c = 0; c < m.traces.size(); ++c)
      s += static_cast<double>(t.class_sizes[c]) * t.irr[i][c].to_double() * m.traces[c];
    s /= static_cast<double>(t.order);
    nearest.push_back(std::lround(s.real()));
    distance.push_back(std::abs(s - std::complex<double>(static_cast<double>(nearest.back()), 0.0)));
  }
  // 10^-10 absorbs the rounding of the sum itself.
  LabelDecision decision = decide_label(M, nearest, distance, m.label_error_bound, 1e-10, m.degeneracy);
  m.label = decision.label;
  m.multiplicity = decision.multiplicity;
  m.note = decision.note;
  return m;
}

}  // namespace

LabelDecision decide_label(long M, const std::vector<long>& nearest, const std::vector<double>& distance, double bound,
                           double slack, std::size_t degeneracy) {
  const CharacterTable& t = cached_character_table(group_for_monopole(M));
  LabelDecision out;
  bool resolved = bound < 0.5;
  long dimension = 0;
  for (std::size_t i = 0; i < t.irr.size(); ++i) {
    // The exact n_Gamma is an integer within the bound of the computed one: accept only if the
    // computed value is that close to an integer.
    if (distance[i] > bound + slack || nearest[i] < 0) resolved = false;
    if (nearest[i] > 0 && t.is_spinorial(i) != (M % 2 != 0)) {
      resolved = false;
      out.note = "an irrep of the wrong parity appears";
    }
    dimension += nearest[i] * t.dimension(i);
  }
  if (resolved && dimension != static_cast<long>(degeneracy)) {
    resolved = false;
    out.note = "multiplicities do not add up to the degeneracy";
  }
  if (!resolved) {
    out.label = "unresolved";
    if (out.note.empty()) {
      char text[96];
      std::snprintf(text, sizeof text, "traces do not decompose into non-negative integers within the bound %.3g", bound);
      out.note = text;
    }
    return out;
  }
  out.multiplicity = nearest;
  out.label = irrep_label(M, nearest);
  return out;
}

std::string irrep_label(long M, const std::vector<long>& multiplicity) {
  const CharacterTable& t = cached_character_table(group_for_monopole(M));
  return decomposition_text(Branching{M, t.group, multiplicity}, "+", [](const std::string& name) { return name; });
}

namespace {

// The request's checks; returns how many problems of its size fit at once in 80% of the
// available memory (at least one, or the request is refused; unbounded if that is unknown).
std::size_t checked_problems_that_fit(int nd, std::size_t count, const SpectrumOptions& options) {
  if (count == 0) throw std::invalid_argument("lowest_manifolds: ask for at least one manifold");
  if (nd < 2 || nd > kMaxNd) throw std::invalid_argument("lowest_manifolds: N_d = " + std::to_string(nd) + " is outside 2.." + std::to_string(kMaxNd));
  const std::size_t n = cube_site_count(nd);
  if (count > n) throw std::invalid_argument("lowest_manifolds: " + std::to_string(count) + " manifolds requested but the N_d = " +
                                             std::to_string(nd) + " matrix has only " + std::to_string(n) + " rows");
  double need = estimated_solver_bytes(n, 4 * count, options.eigen);
  double have = available_memory_bytes();
  if (have <= 0 || need <= 0) return std::numeric_limits<std::size_t>::max();
  if (need > 0.8 * have)
    throw std::invalid_argument("lowest_manifolds: N_d = " + std::to_string(nd) + " needs about " +
                             std::to_string(static_cast<long>(need / 1e9)) + " GB, more than 80% of the " +
                             std::to_string(static_cast<long>(have / 1e9)) + " GB available; refused before allocating");
  return static_cast<std::size_t>(std::floor(0.8 * have / need));
}

}  // namespace

void check_spectrum_request(int nd, std::size_t count, const SpectrumOptions& options) {
  checked_problems_that_fit(nd, count, options);
}

SpectrumResult lowest_manifolds(int nd, long M, std::size_t count, const SpectrumOptions& options) {
  check_spectrum_request(nd, count, options);
  auto lattice = std::make_shared<const CubeLattice>(cube_lattice(nd));
  const std::size_t n = lattice->sites.size();
  GaugeField f = gauge_field(lattice, Rational(M));
  std::vector<GaugeRotation> ops = gauge_rotations(f);
  SparseHermitian h = build_hamiltonian(f, options.kind);
  std::vector<Sector> sectors;
  if (options.method == SolverMethod::Sectors) sectors = symmetry_sectors(f, ops);
  SpectrumResult out;
  out.nd = nd;
  out.M = M;
  out.kind = options.kind;
  const CubeGroup& g = group_for_monopole(M);
  out.group = g.name;
  out.irrep_names = cached_character_table(g).irrep_names;
  out.class_names = cached_character_table(g).class_names;
  std::size_t k = std::min(n, 3 * count);
  while (true) {
    out.solver = options.method == SolverMethod::Sectors ? std::move(lowest_eigenpairs_in_sectors(h, sectors, k, options.eigen).result)
                                                         : lowest_eigenpairs(h, k, options.eigen);
    const EigenResult& r = out.solver;
    if (r.status != SolverStatus::Converged) return out;
    // Group into manifolds; all are complete because the solver completes the last cluster.
    std::vector<std::pair<std::size_t, std::size_t>> groups;  // [begin, end)
    for (Eigen::Index i = 0; i < r.values.size(); ++i) {
      if (i > 0 && r.values[i] - r.values[i - 1] <= r.cluster_tolerance) groups.back().second = i + 1;
      else groups.push_back({static_cast<std::size_t>(i), static_cast<std::size_t>(i) + 1});
    }
    if (groups.size() < count && static_cast<std::size_t>(r.values.size()) < n) {
      k = std::min(n, k + k / 2 + 4);
      continue;
    }
    const double inf = std::numeric_limits<double>::infinity();
    const std::vector<ClassAction> actions = class_actions(f, ops, g);
    for (std::size_t m = 0; m < std::min(count, groups.size()); ++m) {
      auto [b, e] = groups[m];
      double below = b == 0 ? inf : r.values[b] - r.values[b - 1];
      double above = e < static_cast<std::size_t>(r.values.size()) ? r.values[e] - r.values[e - 1] : r.next_value - r.values[e - 1];
      Manifold man = label_with(f, actions, r.vectors.middleCols(b, e - b), r.values.segment(b, e - b),
                                r.residuals.segment(b, e - b), below, above);
      double nearest = std::min(below, above);
      man.near_degenerate = nearest < options.near_degenerate * std::max(1.0, std::abs(man.energy));
      out.manifolds.push_back(man);
    }
    if (!options.keep_vectors) out.solver.vectors = Eigen::MatrixXcd();
    return out;
  }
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
  parallel_for(Ms.size(), cores, [&](std::size_t i) { out[i] = lowest_manifolds(nd, Ms[i], count, each); });
  return out;
}

}  // namespace cubemono
