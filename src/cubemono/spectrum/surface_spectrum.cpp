#include "cubemono/spectrum/surface_spectrum.h"

#include <limits>
#include <stdexcept>

#include "cubemono/group/branching.h"
#include "cubemono/group/polyhedral_characters.h"
#include "cubemono/lattice/gauge_rotation.h"
#include "cubemono/spectrum/spectrum.h"
#include "cubemono/spectrum/surface_sectors.h"
#include "cubemono/surface/surface_hamiltonian.h"
#include "cubemono/surface/surface_rotation.h"

namespace cubemono {

namespace {

template <int N>
LabelTable polyhedral_label_table(const PolyhedralCharacterTable<N>& t) {
  LabelTable out;
  out.group = t.group;
  out.irrep_names = t.irrep_names;
  out.class_sizes = t.class_sizes;
  for (long s : t.class_sizes) out.order += s;
  for (const auto& row : t.irr) {
    out.dimensions.push_back(row[0].rational_part().get_num().get_si());
    out.spinorial.push_back(row.size() > 1 && row[1] == -row[0]);  // classes E, Ebar first
    std::vector<std::complex<double>> values;
    for (const auto& v : row) values.push_back(v.to_complex());
    out.values.push_back(values);
  }
  return out;
}

// The solid's rotation group, "T", "O" or "I" (platonic_solid refuses a name that is not a solid).
const std::string& family_of(const std::string& surface) { return cached_platonic_solid(surface)->group; }

}  // namespace

const LabelTable& surface_label_table(const std::string& surface, long M) {
  const std::string& family = family_of(surface);
  if (family == "O") return cube_label_table(M);
  static const LabelTable two_t = polyhedral_label_table(cached_binary_tetrahedral_table());
  static const LabelTable two_i = polyhedral_label_table(cached_binary_icosahedral_table());
  return family == "T" ? two_t : two_i;
}

std::vector<int> surface_class_representatives(const std::string& surface, const SurfaceGroup& g, long M) {
  if (family_of(surface) == "O") return class_operator_indices(group_for_monopole(M));
  std::vector<int> out;
  for (const auto& cls : g.classes) out.push_back(cls.front());
  return out;
}

std::vector<long> surface_branching(const std::string& surface, long M) {
  const std::string& family = family_of(surface);
  if (family == "O") return branching(M).multiplicity;
  return polyhedral_branching_row(family, M).multiplicity;
}

std::vector<SurfaceSpectrum> surface_table_spectra(const std::string& surface) {
  std::vector<SurfaceSpectrum> out;
  for (long M = 0; M <= kTableThreeMmax; ++M)
    out.push_back(surface_spectrum(surface, M, kSurfaceTableNd, static_cast<std::size_t>(kTableThreeManifolds)));
  return out;
}

SpectrumResult as_spectrum_result(const SurfaceSpectrum& s) {
  SpectrumResult r;
  r.nd = s.nd;
  r.M = s.M;
  r.group = s.group;
  r.kind = HamiltonianKind::Continuum;
  r.manifolds = s.manifolds;
  r.solver = s.solver;
  r.irrep_names = s.irrep_names;
  r.class_names = s.class_names;
  return r;
}

SurfaceSpectrum surface_spectrum(const std::string& surface, long M, int nd, std::size_t count, const EigenOptions& options,
                                 bool keep_vectors, SolverMethod method) {
  const std::string& family = family_of(surface);
  if (M < 0 || M > kMaxLatticeM) throw std::invalid_argument("M: " + range_message(0, kMaxLatticeM, std::to_string(M)));
  if (count == 0) throw std::invalid_argument("the number of manifolds must be at least 1");
  const auto solid = cached_platonic_solid(surface);
  const auto mesh = std::make_shared<const SurfaceMesh>(surface_mesh(solid, nd));
  const SurfaceGaugeField f = surface_gauge_field(mesh, make_rational(M));
  const SurfaceGroup g = surface_group(*solid);
  const std::vector<SurfaceRotation> ops = surface_rotations(f, g);

  SurfaceSpectrum out;
  out.surface = surface;
  out.M = M;
  out.nd = nd;
  out.sites = mesh->site_count();
  out.group = (M % 2 ? "2" : "") + family;
  out.field_strength = field_strength(f);
  out.checks.append(mesh_checks(*mesh));
  out.checks.append(surface_flux_checks(f));
  out.checks.append(surface_rotation_checks(f, g, ops));
  const LabelTable& table = surface_label_table(surface, M);
  out.irrep_names = table.irrep_names;
  out.class_names = family == "O" ? group_for_monopole(M).class_names
                                  : (family == "T" ? cached_binary_tetrahedral_table().class_names : cached_binary_icosahedral_table().class_names);

  const std::vector<int> representatives = surface_class_representatives(surface, g, M);
  std::vector<std::vector<std::complex<double>>> phases;
  for (int e : representatives) phases.push_back(unit_phases(ops[static_cast<std::size_t>(e)].phase, f.D));

  const SparseComplex h = build_surface_hamiltonian(f);
  const std::size_t n = out.sites;
  std::vector<Sector> sectors;  // built on the first sparse solve: a dense solve does not use them
  std::size_t k = std::min(n, 3 * count + 6);
  int widened = 0;
  while (true) {
    // Asking for a large part of a small matrix: solve it densely (the Lanczos basis would be the
    // whole space; the tetrahedron's manifolds are whole Landau levels, so a few manifolds can be
    // most of a coarse mesh's states). A sector is about a k-th of the space and asked for about
    // its share: the same rule applies to it.
    EigenOptions o = options;
    const bool dense = 6 * k >= n || n <= 400;
    if (dense) o.dense_limit = std::max(o.dense_limit, n);
    const bool by_sectors = method != SolverMethod::Full && !dense;
    if (by_sectors && sectors.empty())
      sectors = method == SolverMethod::Rows ? surface_irrep_sectors(f, g, ops) : surface_symmetry_sectors(f, g, ops);
    out.solver = by_sectors ? std::move(lowest_eigenpairs_in_sectors(h, sectors, k, o).result) : lowest_eigenpairs(h, k, o);
    const EigenResult& r = out.solver;
    // A Sylvester count that disagrees or is undecided at a shift inside a cluster of (near-)equal
    // values: the request ended inside a degenerate level (the tetrahedron's Landau levels are
    // whole clusters, a sector holding a third of one), which more values move past. Widen a few
    // times, as for too few manifolds, before reporting the solver's status.
    const bool count_inside = r.status == SolverStatus::InertiaMismatch || r.status == SolverStatus::InertiaUndecided;
    if (count_inside && widened < 3 && k < n) {
      ++widened;
      k = std::min(n, 2 * k);
      continue;
    }
    if (r.status != SolverStatus::Converged) {
      out.solver.vectors = Eigen::MatrixXcd();
      return out;
    }
    const auto groups = manifold_ranges(r);
    if (groups.size() < count && static_cast<std::size_t>(r.values.size()) < n) {
      k = std::min(n, k + k / 2 + 6);
      continue;
    }
    const double inf = std::numeric_limits<double>::infinity();
    for (std::size_t m = 0; m < std::min(count, groups.size()); ++m) {
      const auto [b, e] = groups[m];
      const double below = b == 0 ? inf : r.values[b] - r.values[b - 1];
      const double above = e < static_cast<std::size_t>(r.values.size()) ? r.values[e] - r.values[e - 1] : r.next_value - r.values[e - 1];
      const Eigen::MatrixXcd basis = r.vectors.middleCols(b, e - b);
      std::vector<std::complex<double>> traces;
      for (std::size_t c = 0; c < representatives.size(); ++c)
        traces.push_back(restricted_trace(ops[static_cast<std::size_t>(representatives[c])].image, phases[c], basis));
      out.manifolds.push_back(label_from_traces(table, M, std::move(traces), r.values.segment(b, e - b), r.residuals.segment(b, e - b), n,
                                                below, above, r.residual_tolerance));
    }
    if (keep_vectors) {
      const Eigen::Index kept = out.manifolds.empty() ? 0 : static_cast<Eigen::Index>(groups[out.manifolds.size() - 1].second);
      out.solver.vectors = Eigen::MatrixXcd(r.vectors.leftCols(kept));
    } else {
      out.solver.vectors = Eigen::MatrixXcd();
    }
    return out;
  }
}

}  // namespace cubemono
