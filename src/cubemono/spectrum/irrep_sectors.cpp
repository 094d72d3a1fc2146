// Full-group sectors: one row of each irrep, from projectors built on each orbit of sites.
#include "cubemono/spectrum/irrep_sectors.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/numeric/parallel_for.h"

namespace cubemono {

namespace {

using Complex = std::complex<double>;

// One irrep's row: its dimension, the lambda of c and the projector's weights w(g).
struct Row {
  std::size_t irrep = 0;
  int dimension = 0;
  Complex lambda;
  std::vector<Complex> weight;  // [element]
};

// The rows that occur, each with an eigenvalue of U(c) of multiplicity one in the irrep.
std::vector<Row> rows_of(const IrrepRowGroup& g, const std::vector<std::string>& except) {
  const FiniteGroup& t = *g.table;
  const std::size_t order = t.order();
  const std::vector<int> inv = inverses(t);
  std::vector<int> powers{t.identity};  // c^j, j = 0..k-1
  for (int p = g.row_element; p != t.identity; p = t.multiply(g.row_element, p)) powers.push_back(p);
  const std::size_t k = powers.size();
  std::vector<Row> rows;
  for (std::size_t i = 0; i < g.characters.size(); ++i) {
    const std::vector<Complex>& chi = g.characters[i];
    const int d = irrep_dimension(g, i);
    if (g.central >= 0 && std::abs(chi[static_cast<std::size_t>(g.central)] - static_cast<double>(g.central_sign * d)) > 1e-9) continue;
    if (std::find(except.begin(), except.end(), g.irrep_names[i]) != except.end()) continue;
    Row row;
    row.irrep = i;
    row.dimension = d;
    bool found = false;
    for (std::size_t s = 0; s < k && !found; ++s) {
      const Complex lambda = std::polar(1.0, 2 * M_PI * static_cast<double>(s) / static_cast<double>(k));
      Complex mu = 0;
      for (std::size_t j = 0; j < k; ++j) mu += chi[static_cast<std::size_t>(powers[j])] * std::pow(lambda, -static_cast<int>(j));
      mu /= static_cast<double>(k);
      if (std::abs(mu - 1.0) < 1e-9) row.lambda = lambda, found = true;
    }
    if (!found)
      throw std::logic_error("irrep_row_sectors: " + g.irrep_names[i] + " has no eigenvalue of multiplicity one under the row element");
    row.weight.assign(order, Complex(0));
    const double scale = static_cast<double>(d) / static_cast<double>(order * k);
    for (std::size_t e = 0; e < order; ++e)
      for (std::size_t j = 0; j < k; ++j)
        row.weight[e] += std::conj(chi[static_cast<std::size_t>(t.multiply(static_cast<int>(e), inv[static_cast<std::size_t>(powers[j])]))]) *
                         std::pow(row.lambda, -static_cast<int>(j));
    for (Complex& w : row.weight) w *= scale;
    rows.push_back(std::move(row));
  }
  return rows;
}

// Where U(g) takes the orbit's first site r: U(g) e_r = exp(i pi phase[g] / D) e_{site[g]}.
struct OrbitAction {
  std::vector<int> site;
  std::vector<long long> phase;
};

OrbitAction orbit_action(int r, const std::vector<SiteAction>& generators, long long D, const FiniteGroup& t) {
  const std::size_t order = t.order();
  OrbitAction a;
  a.site.assign(order, -1);
  a.phase.assign(order, 0);
  a.site[static_cast<std::size_t>(t.identity)] = r;
  std::vector<int> queue{t.identity};
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int g = queue[q];
    for (const SiteAction& gen : generators) {
      const int h = t.multiply(gen.element, g);
      const int s = (*gen.image)[static_cast<std::size_t>(a.site[static_cast<std::size_t>(g)])];
      long long p = a.phase[static_cast<std::size_t>(g)] + (*gen.phase)[static_cast<std::size_t>(s)];
      if (p >= 2 * D) p -= 2 * D;
      if (a.site[static_cast<std::size_t>(h)] >= 0) {
        if (a.site[static_cast<std::size_t>(h)] != s || a.phase[static_cast<std::size_t>(h)] != p)
          throw std::logic_error("irrep_row_sectors: the generators' operators do not form a representation of the group (site " +
                                 std::to_string(r) + ")");
        continue;
      }
      a.site[static_cast<std::size_t>(h)] = s;
      a.phase[static_cast<std::size_t>(h)] = p;
      queue.push_back(h);
    }
  }
  if (queue.size() != order) throw std::logic_error("irrep_row_sectors: the generators do not generate the group");
  return a;
}

// One orbit's columns for one row: the range of P on the orbit's span, orthonormal.
using Column = std::vector<std::pair<int, Complex>>;

std::vector<Column> orbit_columns(const OrbitAction& a, const std::vector<int>& orbit, const std::vector<int>& first_element,
                                  const std::vector<int>& local, const std::vector<Complex>& unit, const Row& row, const FiniteGroup& t) {
  const Eigen::Index m = static_cast<Eigen::Index>(orbit.size());
  const std::size_t order = t.order();
  Eigen::MatrixXcd p = Eigen::MatrixXcd::Zero(m, m);  // column j: P e_{orbit[j]}
  for (Eigen::Index j = 0; j < m; ++j) {
    const int h = first_element[static_cast<std::size_t>(j)];
    const Complex inv_ch = std::conj(unit[static_cast<std::size_t>(h)]);
    for (std::size_t g = 0; g < order; ++g) {
      if (row.weight[g] == Complex(0)) continue;
      const std::size_t gh = static_cast<std::size_t>(t.multiply(static_cast<int>(g), h));
      p(local[static_cast<std::size_t>(a.site[gh])], j) += row.weight[g] * unit[gh] * inv_ch;
    }
  }
  const double trace = p.trace().real();
  const long rank = std::lround(trace);
  if (std::abs(trace - static_cast<double>(rank)) > 1e-8 || rank < 0 || rank > m)
    throw std::logic_error("irrep_row_sectors: a projector's trace on an orbit is " + std::to_string(trace) + ", not an integer");
  // Pivoted Gram-Schmidt on the columns of P: the largest remaining column each time, projected
  // out of all the others (twice, for orthogonality to rounding).
  std::vector<Column> out;
  Eigen::MatrixXcd rest = p;
  for (long r = 0; r < rank; ++r) {
    Eigen::Index best = 0;
    const double norm2 = rest.colwise().squaredNorm().maxCoeff(&best);
    if (!(norm2 > 1e-3)) throw std::logic_error("irrep_row_sectors: a projector's range on an orbit is not clean");
    Eigen::VectorXcd q = rest.col(best) / std::sqrt(norm2);
    for (int pass = 0; pass < 2; ++pass) {
      rest -= q * (q.adjoint() * rest);
    }
    Column col;
    for (Eigen::Index i = 0; i < m; ++i)
      if (std::abs(q[i]) > 1e-14) col.emplace_back(orbit[static_cast<std::size_t>(i)], q[i]);
    out.push_back(std::move(col));
  }
  if (rank < m && rest.colwise().squaredNorm().maxCoeff() > 1e-16)
    throw std::logic_error("irrep_row_sectors: a projector has more range on an orbit than its trace");
  return out;
}

}  // namespace

int irrep_dimension(const IrrepRowGroup& group, std::size_t irrep) {
  return static_cast<int>(std::lround(group.characters.at(irrep).at(static_cast<std::size_t>(group.table->identity)).real()));
}

RowPartners row_partners(const std::vector<SiteAction>& generators, long long D) {
  auto partners = std::make_shared<std::vector<Eigen::SparseMatrix<Complex, Eigen::RowMajor>>>();
  for (const SiteAction& gen : generators) partners->push_back(phased_permutation_matrix(*gen.image, *gen.phase, D));
  return partners;
}

std::vector<int> eigenspace_irrep_content(const IrrepRowGroup& group, const std::vector<std::pair<int, Complex>>& eigen) {
  const FiniteGroup& t = *group.table;
  // H and psi on it, along the Cayley graph of the a_i: psi(a g) = psi(a) psi(g).
  std::vector<Complex> psi(t.order(), Complex(0));
  std::vector<char> in(t.order(), 0);
  std::vector<int> queue{t.identity};
  psi[static_cast<std::size_t>(t.identity)] = 1.0;
  in[static_cast<std::size_t>(t.identity)] = 1;
  // The alpha_i are unit complex numbers of a finite order, correct to a few ulps: 1e-9 tells a
  // character's value from any other root of unity of order at most |G|.
  const double tol = 1e-9;
  for (std::size_t q = 0; q < queue.size(); ++q)
    for (const auto& [a, alpha] : eigen) {
      const int h = t.multiply(a, queue[q]);
      const Complex value = alpha * psi[static_cast<std::size_t>(queue[q])];
      if (in[static_cast<std::size_t>(h)]) {
        if (std::abs(psi[static_cast<std::size_t>(h)] - value) > tol)
          throw std::logic_error("eigenspace_irrep_content: the eigenvalues are not the values of a character of the subgroup");
        continue;
      }
      in[static_cast<std::size_t>(h)] = 1;
      psi[static_cast<std::size_t>(h)] = value;
      queue.push_back(h);
    }
  std::vector<int> content;
  for (std::size_t i = 0; i < group.characters.size(); ++i) {
    Complex m = 0;
    for (int h : queue) m += group.characters[i][static_cast<std::size_t>(h)] * std::conj(psi[static_cast<std::size_t>(h)]);
    m /= static_cast<double>(queue.size());
    const long rounded = std::lround(m.real());
    if (std::abs(m - static_cast<double>(rounded)) > tol || rounded < 0)
      throw std::logic_error("eigenspace_irrep_content: " + group.irrep_names[i] + "'s multiplicity is not a natural number");
    content.push_back(static_cast<int>(rounded));
  }
  return content;
}

std::vector<Sector> irrep_row_sectors(std::size_t sites, const std::vector<SiteAction>& generators, long long D,
                                      const IrrepRowGroup& group, const IrrepRowOptions& options) {
  const FiniteGroup& t = *group.table;
  const std::vector<Row> rows = rows_of(group, options.except);
  // The orbits, each by its first site (the generators' permutations generate the group's).
  std::vector<int> first;
  {
    std::vector<char> seen(sites, 0);
    std::vector<int> stack;
    for (std::size_t r = 0; r < sites; ++r) {
      if (seen[r]) continue;
      first.push_back(static_cast<int>(r));
      seen[r] = 1;
      stack.assign(1, static_cast<int>(r));
      while (!stack.empty()) {
        const int s = stack.back();
        stack.pop_back();
        for (const SiteAction& gen : generators) {
          const int u = (*gen.image)[static_cast<std::size_t>(s)];
          if (!seen[static_cast<std::size_t>(u)]) seen[static_cast<std::size_t>(u)] = 1, stack.push_back(u);
        }
      }
    }
  }
  // Each orbit's columns for every row, orbit by orbit (independent) on all cores. On an orbit
  // whose sites are moved by every element but the kernel {1, -1}, the basis f_h = U(h) e_r
  // (h = the first element reaching each site, in table order: the same h for every such orbit)
  // carries P as sum_g w(g) f_gh, the same matrix on each: the range found on the first such orbit
  // of a chunk, taken to f-coordinates (times conj c_h), serves all the others (times their c_h).
  // Orbits with stabilizers (sites on the axes) are done one by one.
  const std::size_t generic_size = t.order() / (group.central >= 0 ? 2 : 1);
  std::vector<std::vector<std::vector<Column>>> columns(first.size());  // [orbit][row]
  const std::size_t chunk = 256;
  parallel_for((first.size() + chunk - 1) / chunk, options.threads, [&](std::size_t c) {
    std::vector<int> local(sites, -1);
    std::vector<Eigen::MatrixXcd> templates;  // per row: the range in f-coordinates (generic orbits)
    for (std::size_t o = c * chunk; o < std::min(first.size(), (c + 1) * chunk); ++o) {
      const OrbitAction a = orbit_action(first[o], generators, D, t);
      std::vector<int> orbit, first_element;
      for (std::size_t g = 0; g < t.order(); ++g)
        if (local[static_cast<std::size_t>(a.site[g])] < 0) {
          local[static_cast<std::size_t>(a.site[g])] = static_cast<int>(orbit.size());
          orbit.push_back(a.site[g]);
          first_element.push_back(static_cast<int>(g));
        }
      std::vector<Complex> unit(t.order());
      for (std::size_t g = 0; g < t.order(); ++g) unit[g] = unit_phase(a.phase[g], D);
      columns[o].resize(rows.size());
      const bool generic = orbit.size() == generic_size;
      const Eigen::Index m = static_cast<Eigen::Index>(orbit.size());
      if (generic && !templates.empty()) {
        for (std::size_t i = 0; i < rows.size(); ++i)
          for (Eigen::Index r = 0; r < templates[i].cols(); ++r) {
            Column col;
            for (Eigen::Index j = 0; j < m; ++j) {
              const Complex v = templates[i](j, r) * unit[static_cast<std::size_t>(first_element[static_cast<std::size_t>(j)])];
              if (std::abs(v) > 1e-14) col.emplace_back(orbit[static_cast<std::size_t>(j)], v);
            }
            columns[o][i].push_back(std::move(col));
          }
      } else {
        for (std::size_t i = 0; i < rows.size(); ++i) columns[o][i] = orbit_columns(a, orbit, first_element, local, unit, rows[i], t);
        if (generic) {
          templates.resize(rows.size());
          for (std::size_t i = 0; i < rows.size(); ++i) {
            templates[i] = Eigen::MatrixXcd::Zero(m, static_cast<Eigen::Index>(columns[o][i].size()));
            for (std::size_t r = 0; r < columns[o][i].size(); ++r)
              for (const auto& [site, value] : columns[o][i][r]) {
                const int j = local[static_cast<std::size_t>(site)];
                templates[i](j, static_cast<Eigen::Index>(r)) = value * std::conj(unit[static_cast<std::size_t>(first_element[static_cast<std::size_t>(j)])]);
              }
          }
        }
      }
      for (int s : orbit) local[static_cast<std::size_t>(s)] = -1;
    }
  });
  const RowPartners partners = options.partners ? options.partners : row_partners(generators, D);
  std::vector<Sector> out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::vector<Eigen::Triplet<Complex>> triplets;
    int col = 0;
    for (std::size_t o = 0; o < first.size(); ++o)
      for (const Column& c : columns[o][i]) {
        for (const auto& [site, value] : c) triplets.emplace_back(site, col, value);
        ++col;
      }
    if (col == 0) continue;
    Sector s;
    s.basis.resize(static_cast<Eigen::Index>(sites), col);
    s.basis.setFromTriplets(triplets.begin(), triplets.end());
    s.eigenvalue = rows[i].lambda;
    s.multiplicity = rows[i].dimension;
    s.irrep = group.irrep_names[rows[i].irrep];
    s.partners = partners;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace cubemono
