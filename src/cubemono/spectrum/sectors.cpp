// The symmetry sectors of the gauge-modified C4 and U_x, with sparse orthonormal bases.
#include "cubemono/spectrum/sectors.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>
#include <stdexcept>

#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/group/character_table.h"
#include "cubemono/numeric/parallel_for.h"
#include "cubemono/spectrum/irrep_sectors.h"

namespace cubemono {

std::vector<Sector> rotation_sectors(const std::vector<int>& image, const std::vector<long long>& phase, long long D, int order,
                                     double M, bool real_only) {
  const std::size_t n = image.size();
  const std::size_t k = static_cast<std::size_t>(order);
  std::vector<std::complex<double>> lambda(k);
  // lambda^k = (-1)^M: exp(i pi (M + 2s)/k), written M/k + 2s/k so that the cube's C4 (k = 4)
  // rounds exactly as M/4 + s/2.
  for (std::size_t s = 0; s < k; ++s) lambda[s] = std::polar(1.0, M_PI * (M / static_cast<double>(k) + 2.0 * s / static_cast<double>(k)));
  const double amplitude = 1.0 / std::sqrt(static_cast<double>(k));  // 0.5 for C4, exactly
  // lambda_s is +-1 exactly when M + 2s is a multiple of k; its computed imaginary part is then
  // within a few ulps of 0, and otherwise at least sin(pi/k) away.
  std::vector<bool> keep(k, true);
  if (real_only)
    for (std::size_t s = 0; s < k; ++s) keep[s] = std::abs(lambda[s].imag()) < 1e-9;
  std::vector<std::vector<Eigen::Triplet<std::complex<double>>>> triplets(k);
  std::vector<int> columns(k, 0);
  std::vector<bool> seen(n, false);
  for (std::size_t r = 0; r < n; ++r) {
    if (seen[r]) continue;
    // The orbit r, R r, R^2 r, ... with U^j e_r = c_j e_{r_j}.
    std::vector<int> orbit{static_cast<int>(r)};
    std::vector<std::complex<double>> c{1.0};
    while (true) {
      int next = image[orbit.back()];
      std::complex<double> cn = c.back() * unit_phase(phase[next], D);
      if (next == static_cast<int>(r)) {
        // U^len e_r = cn e_r: a site on the axis is a sector by itself; an orbit off the axis has
        // all k sites (a rotation fixes only its axis) and closes with (-1)^M.
        if (orbit.size() == 1) {
          std::size_t s = 0;
          double best = 1e9;
          for (std::size_t t = 0; t < k; ++t)
            if (std::abs(cn - lambda[t]) < best) best = std::abs(cn - lambda[t]), s = t;
          if (best > 1e-9) throw std::logic_error("rotation_sectors: a fixed site's phase is not an eigenvalue of U");
          if (keep[s]) triplets[s].emplace_back(static_cast<int>(r), columns[s]++, 1.0);
        } else if (orbit.size() != k) {
          throw std::logic_error("rotation_sectors: an orbit of a rotation of order " + std::to_string(k) + " has " +
                                 std::to_string(orbit.size()) + " sites");
        }
        break;
      }
      orbit.push_back(next);
      c.push_back(cn);
    }
    for (int site : orbit) seen[site] = true;
    if (orbit.size() == k)
      for (std::size_t s = 0; s < k; ++s) {
        if (!keep[s]) continue;
        for (std::size_t j = 0; j < k; ++j)
          triplets[s].emplace_back(orbit[j], columns[s], amplitude * std::pow(lambda[s], -static_cast<int>(j)) * c[j]);
        ++columns[s];
      }
  }
  std::vector<Sector> sectors;
  for (std::size_t s = 0; s < k; ++s) {
    if (!keep[s]) continue;
    Sector sector;
    sector.basis.resize(static_cast<Eigen::Index>(n), columns[s]);
    sector.basis.setFromTriplets(triplets[s].begin(), triplets[s].end());
    sector.eigenvalue = lambda[s];
    sectors.push_back(std::move(sector));
  }
  return sectors;
}

std::vector<Sector> c4_sectors(const GaugeField& f, const GaugeRotation& c4, bool real_only) {
  return rotation_sectors(c4.image, c4.phase, f.D, 4, f.M.get_d(), real_only);
}

namespace {

// The rotation by pi/2 about z (q4) and by pi about x (the quaternion i), as indices into 2O.
int c4_index() { return element_index(cached_binary_octahedral(), generator_q4()); }
int c2x_index() { return element_index(cached_binary_octahedral(), Quat{QSqrt2(), QSqrt2(1), QSqrt2(), QSqrt2()}); }

// The gauge-modified rotation by pi about x as a sparse N x N unitary.
Eigen::SparseMatrix<std::complex<double>> c2x_matrix(const GaugeField& f, const std::vector<GaugeRotation>& ops) {
  return operator_matrix(f, ops.at(c2x_index()));
}

}  // namespace

void mark_mirror_sectors(const Eigen::SparseMatrix<std::complex<double>>& w, std::vector<Sector>& sectors) {
  for (std::size_t s = 0; s < sectors.size(); ++s)
    for (std::size_t r = s + 1; r < sectors.size(); ++r)
      if (sectors[r].mirror_of < 0 && sectors[s].mirror_of < 0 &&
          std::abs(sectors[r].eigenvalue - std::conj(sectors[s].eigenvalue)) < 1e-12) {
        sectors[r].mirror_of = static_cast<int>(s);
        sectors[r].mirror = w;
      }
}

void split_sectors_by(const Eigen::SparseMatrix<std::complex<double>>& w, std::vector<Sector>& sectors) {
  using Complex = std::complex<double>;
  // The tolerance for reading the monomial matrix B^* U_x B: its entries are sums of at most four
  // unit phases times 1/4 in double precision, exact to a few ulps; 1e-9 separates 0 from 1.
  const double tol = 1e-9;
  std::vector<Sector> out;
  std::vector<int> new_index(sectors.size(), -1);
  for (std::size_t s = 0; s < sectors.size(); ++s) {
    Sector& sec = sectors[s];
    if (sec.mirror_of >= 0 || std::abs(sec.eigenvalue.imag()) > tol || sec.basis.cols() == 0) {
      new_index[s] = static_cast<int>(out.size());
      out.push_back(std::move(sec));  // sectors is replaced by out below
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
          throw std::logic_error("split_sectors_by: W does not permute the orbit vectors");
        partner[j] = it.row();
        eta[j] = it.value();
      }
    // Columns of the halves as combinations of sector basis columns: U_x b_j = eta_j b_{j'}.
    std::vector<Eigen::Triplet<Complex>> plus, minus;
    Eigen::Index np = 0, nm = 0;
    const double r = std::sqrt(0.5);
    for (Eigen::Index j = 0; j < ns; ++j) {
      const Eigen::Index jp = partner[j];
      if (jp < 0) throw std::logic_error("split_sectors_by: W does not preserve the sector");
      if (jp == j) {
        // U_x b_j = eta b_j with eta = +-1 (U_x^2 = 1).
        if (std::abs(eta[j] - 1.0) < tol) plus.emplace_back(j, np++, 1.0);
        else if (std::abs(eta[j] + 1.0) < tol) minus.emplace_back(j, nm++, 1.0);
        else throw std::logic_error("split_sectors_by: W^2 is not 1 on the sector");
        continue;
      }
      if (jp < j) continue;  // the pair was taken at its first column
      if (partner[jp] != j || std::abs(eta[jp] * eta[j] - 1.0) > tol)
        throw std::logic_error("split_sectors_by: W^2 is not 1 on the sector");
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

void mirror_conjugate_sectors(const GaugeField& f, const std::vector<GaugeRotation>& ops, std::vector<Sector>& sectors) {
  mark_mirror_sectors(c2x_matrix(f, ops), sectors);
}

void split_self_conjugate_sectors(const GaugeField& f, const std::vector<GaugeRotation>& ops, std::vector<Sector>& sectors) {
  split_sectors_by(c2x_matrix(f, ops), sectors);
}

std::vector<int> sector_operator_indices() { return {c4_index(), c2x_index()}; }

std::vector<int> irrep_sector_operator_indices() { return {c4_index(), element_index(cached_binary_octahedral(), generator_q3())}; }

namespace {

// 2O for both parities (for even M, U(-1) = 1 and only O's irreps occur), with the row element
// C4 about +z.
IrrepRowGroup cube_row_group(const GaugeField& f) {
  const CubeGroup& g = cached_binary_octahedral();
  IrrepRowGroup group;
  group.table = &g.table;
  set_irrep_characters(group, cached_character_table(g), g.class_of);
  group.row_element = c4_index();
  group.central = element_index(g, Quat{QSqrt2(-1), QSqrt2(), QSqrt2(), QSqrt2()});
  group.central_sign = f.M.get_num().get_si() % 2 == 0 ? 1 : -1;
  return group;
}

// The rows' generators, C4 about +z then C3 about (1,1,1), as site actions of the stored operators.
std::vector<SiteAction> row_generators(const std::vector<GaugeRotation>& ops) {
  std::vector<SiteAction> generators;
  for (int e : irrep_sector_operator_indices()) {
    const GaugeRotation& u = ops.at(static_cast<std::size_t>(e));
    generators.push_back({e, &u.image, &u.phase});
  }
  return generators;
}

}  // namespace

std::vector<Sector> irrep_sectors(const GaugeField& f, const std::vector<GaugeRotation>& ops, unsigned threads) {
  IrrepRowOptions options;
  options.threads = threads;
  return irrep_row_sectors(f.lattice->sites.size(), row_generators(ops), f.D, cube_row_group(f), options);
}

std::vector<Sector> symmetry_sectors(const GaugeField& f, const std::vector<GaugeRotation>& ops) {
  std::vector<Sector> sectors = c4_sectors(f, ops.at(c4_index()));
  const Eigen::SparseMatrix<std::complex<double>> w = c2x_matrix(f, ops);
  mark_mirror_sectors(w, sectors);
  split_sectors_by(w, sectors);
  return sectors;
}

std::vector<Sector> spectrum_sectors(const GaugeField& f, const std::vector<GaugeRotation>& ops, unsigned threads) {
  const IrrepRowGroup group = cube_row_group(f);
  if (group.central_sign < 0) {
    // Odd M: C4's eigenvalues are not real (lambda^4 = -1), no sector is split and every one
    // holds two irreps of 2O; the rows would then cost more than the C4 sectors (their G_3/2 row
    // has 4 x 4 blocks).
    std::vector<Sector> sectors = c4_sectors(f, ops.at(c4_index()));
    mark_mirror_sectors(c2x_matrix(f, ops), sectors);
    return sectors;
  }
  // Even M: which one-dimensional characters (lambda, mu) of D4 = <C4, U_x> hold one irrep
  // alone, from the characters before any sector is built (only real lambda = +-1 are split;
  // the conjugate pair +-i holds the E of D4, in T1 and T2 both).
  struct Alone {
    double lambda, mu;
    std::size_t irrep;
  };
  std::vector<Alone> alone;
  std::vector<std::string> names;
  for (double lambda : {1.0, -1.0})
    for (double mu : {1.0, -1.0}) {
      const std::vector<int> content = eigenspace_irrep_content(group, {{c4_index(), lambda}, {c2x_index(), mu}});
      if (std::accumulate(content.begin(), content.end(), 0) != 1) continue;
      const std::size_t i = static_cast<std::size_t>(std::find(content.begin(), content.end(), 1) - content.begin());
      if (std::find(names.begin(), names.end(), group.irrep_names[i]) != names.end()) continue;
      alone.push_back({lambda, mu, i});
      names.push_back(group.irrep_names[i]);
    }
  if (alone.empty()) throw std::logic_error("spectrum_sectors: no sector of C4 and U_x holds one irrep alone");
  const std::vector<SiteAction> generators = row_generators(ops);
  IrrepRowOptions row_options;
  row_options.except = names;
  row_options.partners = row_partners(generators, f.D);
  // The dihedral sectors and the other irreps' rows are independent: built side by side, the
  // rows' orbits on `threads` threads of their own (so one thread more than the limit while both
  // run: the dihedral part is a single thread's work; everything on the caller's thread for
  // threads = 1, as when the M values of a table run at once).
  row_options.threads = threads;
  std::vector<Sector> dihedral, rows;
  parallel_for(2, threads, [&](std::size_t part) {
    if (part == 1) {
      rows = irrep_row_sectors(f.lattice->sites.size(), generators, f.D, group, row_options);
      return;
    }
    std::vector<Sector> real = c4_sectors(f, ops.at(c4_index()), /*real_only=*/true);
    split_sectors_by(c2x_matrix(f, ops), real);
    for (const Alone& a : alone)
      for (Sector& x : real)
        if (std::abs(x.eigenvalue - a.lambda) < 1e-9 && x.c2x_eigenvalue == a.mu) {
          x.multiplicity = irrep_dimension(group, a.irrep);
          x.irrep = group.irrep_names[a.irrep];
          x.partners = row_options.partners;
          dihedral.push_back(std::move(x));
          break;
        }
  });
  for (Sector& x : rows) dihedral.push_back(std::move(x));
  return dihedral;
}

std::vector<int> spectrum_sector_operator_indices() {
  std::vector<int> used = sector_operator_indices();
  used.push_back(irrep_sector_operator_indices()[1]);
  return used;
}

}  // namespace cubemono
