#include "cubemono/surface/surface_hamiltonian.h"

#include <cmath>

namespace cubemono {

// Regular faces with k sides of unit length: k / (4 tan(pi/k)) each (sqrt(3)/4 for triangles, 1 for squares).
double surface_area(const Polyhedron& solid) {
  const double k = static_cast<double>(solid.face_size());
  return static_cast<double>(solid.faces.size()) * k / (4 * std::tan(M_PI / k));
}

double field_strength(const SurfaceGaugeField& f) {
  return 2 * M_PI * f.M.get_d() / surface_area(*f.mesh->solid);
}

long stencil_scale(const SurfaceMesh& m) { return (m.plaquette_size == 3 ? 4L : 1L) * m.n * m.n; }

int area_weight(const SurfaceMesh& m, std::size_t site) { return m.plaquette_size == 3 ? m.plaquettes_at[site] : 1; }

std::vector<double> dual_areas(const SurfaceMesh& m) {
  std::vector<double> a(m.site_count());
  const double h2 = 1.0 / (static_cast<double>(m.n) * m.n);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = m.plaquette_size == 3 ? m.plaquettes_at[i] * std::sqrt(3.0) * h2 / 12 : h2;
  return a;
}

SparseComplex build_surface_hopping(const SurfaceGaugeField& f) {
  const SurfaceMesh& m = *f.mesh;
  std::vector<Eigen::Triplet<std::complex<double>>> entries;
  entries.reserve(2 * m.links.size());
  for (std::size_t e = 0; e < m.links.size(); ++e) {
    const std::complex<double> u = unit_phase(-f.theta[e], f.D);  // exp(-i theta_ij)
    entries.emplace_back(m.links[e][0], m.links[e][1], -u);
    entries.emplace_back(m.links[e][1], m.links[e][0], -std::conj(u));
  }
  SparseComplex h(static_cast<Eigen::Index>(m.site_count()), static_cast<Eigen::Index>(m.site_count()));
  h.setFromTriplets(entries.begin(), entries.end());
  return h;
}

SparseComplex build_surface_hamiltonian(const SurfaceGaugeField& f) {
  const SurfaceMesh& m = *f.mesh;
  const long c = stencil_scale(m);
  const double scale = static_cast<double>(c);
  std::vector<Eigen::Triplet<std::complex<double>>> entries;
  entries.reserve(m.site_count() + 2 * m.links.size());
  for (std::size_t i = 0; i < m.site_count(); ++i)  // c t_i / a_i, an integer
    entries.emplace_back(static_cast<int>(i), static_cast<int>(i), static_cast<double>(c * m.plaquettes_at[i] / area_weight(m, i)));
  for (std::size_t e = 0; e < m.links.size(); ++e) {
    const int i = m.links[e][0], j = m.links[e][1];
    const double w = scale / std::sqrt(static_cast<double>(area_weight(m, i)) * area_weight(m, j));
    const std::complex<double> u = unit_phase(-f.theta[e], f.D);  // exp(-i theta_ij)
    entries.emplace_back(i, j, -w * u);
    entries.emplace_back(j, i, -w * std::conj(u));
  }
  SparseComplex h(static_cast<Eigen::Index>(m.site_count()), static_cast<Eigen::Index>(m.site_count()));
  h.setFromTriplets(entries.begin(), entries.end());
  return h;
}

}  // namespace cubemono
