#include "cubemono/analysis/surface_figure_studies.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <functional>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "cubemono/analysis/corner_states.h"
#include "cubemono/ball/arb.h"
#include "cubemono/lattice/gauge_field.h"
#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/numeric/eigensolver.h"
#include "cubemono/numeric/parallel_for.h"
#include "cubemono/spectrum/c4_eigenbasis.h"
#include "cubemono/spectrum/spectrum.h"
#include "cubemono/spectrum/surface_sectors.h"
#include "cubemono/spectrum/sectors.h"
#include "cubemono/lattice/gauge_rotation.h"
#include "cubemono/numeric/sector_solver.h"
#include "cubemono/surface/surface_gauge_field.h"
#include "cubemono/surface/surface_group.h"
#include "cubemono/surface/surface_hamiltonian.h"
#include "cubemono/surface/surface_rotation.h"

namespace cubemono {

namespace {

// Breadth first from all sources at once over the undirected links.
std::vector<int> graph_distances(std::size_t sites, const std::vector<std::array<int, 2>>& links, const std::vector<int>& sources) {
  std::vector<std::vector<int>> adjacency(sites);
  for (const auto& e : links) {
    adjacency[static_cast<std::size_t>(e[0])].push_back(e[1]);
    adjacency[static_cast<std::size_t>(e[1])].push_back(e[0]);
  }
  std::vector<int> distance(sites, -1);
  std::deque<int> queue;
  for (int s : sources) {
    distance[static_cast<std::size_t>(s)] = 0;
    queue.push_back(s);
  }
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    for (int j : adjacency[static_cast<std::size_t>(i)])
      if (distance[static_cast<std::size_t>(j)] < 0) {
        distance[static_cast<std::size_t>(j)] = distance[static_cast<std::size_t>(i)] + 1;
        queue.push_back(j);
      }
  }
  return distance;
}

}  // namespace

Rational cone_nu(const Polyhedron& solid) {
  const long k = static_cast<long>(solid.face_size());
  const long valence = solid.vertex_valence();
  return make_rational(2 * k, valence * (k - 2));
}

Rational cone_level(const Rational& nu, long n_r, long m) {
  return make_rational(2 * n_r + 1) + nu * make_rational(std::labs(m) - m);
}

std::vector<int> vertex_distances(const SurfaceMesh& m) {
  std::vector<int> sources;
  for (std::size_t v = 0; v < m.solid->vertices.size(); ++v) sources.push_back(m.vertex_site(static_cast<int>(v)));
  return graph_distances(m.site_count(), m.links, sources);
}

std::vector<int> corner_distances(const CubeLattice& l) {
  std::vector<int> valence(l.sites.size(), 0), corners;
  for (const auto& e : l.links) {
    ++valence[static_cast<std::size_t>(e[0])];
    ++valence[static_cast<std::size_t>(e[1])];
  }
  for (std::size_t i = 0; i < valence.size(); ++i)
    if (valence[i] == 3) corners.push_back(static_cast<int>(i));
  return graph_distances(l.sites.size(), l.links, corners);
}

std::vector<int> vertex_region(const SurfaceMesh& m, int radius) {
  const std::vector<int> d = vertex_distances(m);
  std::vector<int> out;
  for (std::size_t i = 0; i < d.size(); ++i)
    if (d[i] <= radius) out.push_back(static_cast<int>(i));
  return out;
}

std::vector<double> region_weights(const Eigen::MatrixXcd& vectors, const std::vector<int>& region) {
  std::vector<double> out(static_cast<std::size_t>(vectors.cols()), 0.0);
  for (Eigen::Index c = 0; c < vectors.cols(); ++c)
    for (int i : region) out[static_cast<std::size_t>(c)] += std::norm(vectors(i, c));
  return out;
}

LandauFan landau_fan(const std::string& surface, int nd, long mmax, const StudyProgress& progress) {
  return landau_fan(surface, nd, 0, mmax, progress);
}

LandauFan landau_fan(const std::string& surface, int nd, long mmin, long mmax, const StudyProgress& progress) {
  if (nd < 2 || nd > kMaxSurfaceNd) throw std::invalid_argument("N_d = " + std::to_string(nd) + " is outside 2.." + std::to_string(kMaxSurfaceNd));
  if (mmax < 0 || mmax > 1000) throw std::invalid_argument("Mmax = " + std::to_string(mmax) + " is outside 0..1000");
  if (mmin < 0 || mmin > mmax) throw std::invalid_argument("Mmin = " + std::to_string(mmin) + " is outside 0.." + std::to_string(mmax));
  const auto solid = cached_platonic_solid(surface);  // refuses an unknown name
  const bool cube = surface == "cube";
  LandauFan fan;
  fan.surface = surface;
  fan.nd = nd;
  fan.vertices = solid->vertices.size();
  fan.valence = solid->vertex_valence();
  fan.area = surface_area(*solid);
  fan.radius = default_corner_radius(nd);
  fan.nu = cone_nu(*solid);
  fan.first_cone_level = cone_level(fan.nu, 0, -1);
  fan.predicted_in_gap = fan.first_cone_level > make_rational(7, 2) && fan.first_cone_level < make_rational(9, 2) ? static_cast<long>(fan.vertices) : 0;

  std::shared_ptr<const SurfaceMesh> mesh;
  const SurfaceGroup group = surface_group(*solid);
  std::vector<int> distance;
  if (cube) {
    distance = corner_distances(cube_lattice(nd));
  } else {
    mesh = std::make_shared<const SurfaceMesh>(surface_mesh(solid, nd));
    distance = vertex_distances(*mesh);
  }
  fan.sites = distance.size();
  std::vector<int> region;
  for (std::size_t i = 0; i < distance.size(); ++i) {
    if (distance[i] <= fan.radius) region.push_back(static_cast<int>(i));
    const auto d = static_cast<std::size_t>(distance[i]);
    if (fan.distance_share.size() <= d) fan.distance_share.resize(d + 1, 0.0);
    fan.distance_share[d] += 1.0 / static_cast<double>(fan.sites);
  }
  fan.even_share = static_cast<double>(region.size()) / static_cast<double>(fan.sites);
  const double unit = 2 * M_PI / fan.area;  // E in units of 2 pi / A: E_n = (2n + 1) M

  fan.columns.resize(static_cast<std::size_t>(mmax - mmin + 1));
  parallel_for_with_progress(fan.columns.size(), 0, [&](std::size_t k) {
    // The rows read the 2T and 2I characters (FLINT's exact numbers) on this worker thread: its
    // FLINT caches go with it (LeakSanitizer reports them otherwise).
    const ball::ThreadCacheRelease release;
    const long M = mmin + static_cast<long>(k);
    EigenResult r;
    if (cube) {
      const GaugeField f = gauge_field(make_rational(M), nd);
      r = all_eigenpairs_in_sectors(build_hamiltonian(f, HamiltonianKind::Continuum),
                                    irrep_sectors(f, gauge_rotations(f, irrep_sector_operator_indices())));
    } else {
      const SurfaceGaugeField f = surface_gauge_field(mesh, make_rational(M));
      r = all_eigenpairs_in_sectors(build_surface_hamiltonian(f), surface_irrep_sectors(f, group, surface_rotations(f, group)));
    }
    if (r.status != SolverStatus::Converged) throw StudyNotComputed("the dense eigensolver did not converge: " + r.detail);
    FanColumn& c = fan.columns[k];
    c.M = M;
    for (Eigen::Index i = 0; i < r.values.size(); ++i) c.energies.push_back(r.values[i] / unit);
    c.vertex_weight = region_weights(r.vectors, region);
    // The broadened lowest level: below the midpoint 2M of the n = 0 and n = 1 lines. At M = 0 the
    // midpoint is the exact ground state 0 itself, so the cut sits above the dense solver's rounding
    // (1e-12 ||H|| is far above it and far below the first excited level).
    const double rounding = 1e-12 * r.norm_bound / unit;
    const double m = static_cast<double>(M);
    for (std::size_t i = 0; i < c.energies.size(); ++i) {
      const double x = c.energies[i];
      c.lll_states += x < 2 * m + rounding ? 1 : 0;
      if (x > 3.5 * m && x < 4.5 * m) {
        ++c.in_gap;
        c.in_gap_mean += x / m;
        c.in_gap_at_vertices += c.vertex_weight[i] >= fan.enrichment * fan.even_share ? 1 : 0;
        if (c.in_gap_profile.empty()) c.in_gap_profile.assign(fan.distance_share.size(), 0.0);
        for (std::size_t site = 0; site < fan.sites; ++site)
          c.in_gap_profile[static_cast<std::size_t>(distance[site])] += std::norm(r.vectors(static_cast<Eigen::Index>(site), static_cast<Eigen::Index>(i)));
      }
    }
    for (std::size_t d = 0; d < c.in_gap_profile.size(); ++d) c.in_gap_profile[d] /= static_cast<double>(c.in_gap) * fan.distance_share[d];
    if (c.in_gap > 0) c.in_gap_mean /= static_cast<double>(c.in_gap);
  }, std::function<void(std::size_t, std::size_t)>([&](std::size_t done, std::size_t n) {
    if (progress) progress(surface + ": " + std::to_string(done) + " of " + std::to_string(n) + " spectra");
  }));
  return fan;
}

long in_gap_count_from(const LandauFan& fan, long count) {
  long from = -1;
  for (auto it = fan.columns.rbegin(); it != fan.columns.rend() && it->in_gap == count; ++it) from = it->M;
  return from;
}

SurfaceGalleryStudy surface_gallery_study(const std::string& surface, long M, int nd, std::size_t states) {
  SurfaceGalleryStudy out;
  // Enough manifolds to hold `states` states: at most `states` of them.
  SurfaceSpectrum s = surface_spectrum(surface, M, nd, std::max<std::size_t>(states, 1), {}, true);
  if (s.solver.status != SolverStatus::Converged) throw StudyNotComputed(surface + ": the solver did not converge: " + s.solver.detail);
  const auto solid = cached_platonic_solid(surface);
  out.mesh = std::make_shared<const SurfaceMesh>(surface_mesh(solid, nd));
  const SurfaceGaugeField f = surface_gauge_field(out.mesh, make_rational(M));
  const SurfaceGroup g = surface_group(*solid);
  const std::vector<SurfaceRotation> ops = surface_rotations(f, g);
  const SurfaceRotation& u = ops[static_cast<std::size_t>(vertex_generator(*solid, g, 0))];
  out.generator_valence = solid->vertex_valence();
  const std::vector<std::complex<double>> phase = unit_phases(u.phase, f.D);
  const std::vector<int> region = vertex_region(*out.mesh, default_corner_radius(nd));

  Eigen::Index start = 0;
  std::size_t shown = 0;
  for (const Manifold& m : s.manifolds) {
    if (shown >= states) break;
    const auto d = static_cast<Eigen::Index>(m.degeneracy);
    const Eigen::MatrixXcd w = s.solver.vectors.middleCols(start, d);
    // U w, by the operators' convention: (U psi)(R i) = e^{i pi chi(R i)} psi(i).
    Eigen::MatrixXcd uw(w.rows(), w.cols());
    for (Eigen::Index i = 0; i < w.rows(); ++i) uw.row(u.image[static_cast<std::size_t>(i)]) = phase[static_cast<std::size_t>(u.image[static_cast<std::size_t>(i)])] * w.row(i);
    const C4Eigenbasis e = rotation_eigenbasis(w, uw);
    const std::vector<double> weight = region_weights(e.basis, region);
    SurfaceGalleryManifold gm;
    gm.manifold = m;
    for (Eigen::Index c = 0; c < d; ++c)
      gm.states.push_back({s.solver.values[start + c], e.lambda[static_cast<std::size_t>(c)], weight[static_cast<std::size_t>(c)],
                           e.basis.col(c)});
    out.manifolds.push_back(std::move(gm));
    shown += m.degeneracy;
    start += d;
  }
  s.solver.vectors = Eigen::MatrixXcd();
  out.spectrum = std::move(s);
  return out;
}

VertexStateStudy vertex_state_study(const std::string& surface, long M, int nd, std::size_t count) {
  if (surface == "cube") throw std::invalid_argument("vertex_state_study: the cube's corners are corner_study's");
  if (surface_mesh_site_count(*cached_platonic_solid(surface), nd) > 4000)
    throw std::invalid_argument("N_d = " + std::to_string(nd) + ": the " + surface + " has more than 4000 sites (the study solves the whole spectrum densely)");
  VertexStateStudy out;
  out.fan = landau_fan(surface, nd, M, M, {});
  out.spectrum = surface_spectrum(surface, M, nd, count);
  const double unit = 2 * M_PI / out.fan.area;
  for (std::size_t k = 0; k < out.spectrum.manifolds.size(); ++k) {
    const double x = out.spectrum.manifolds[k].energy / unit;
    if (x > 3.5 * static_cast<double>(M) && x < 4.5 * static_cast<double>(M)) out.in_gap_manifolds.push_back(k);
  }
  const FanColumn& c = out.fan.columns.front();
  if (c.in_gap == out.fan.predicted_in_gap) {
    out.verdict = Verdict::Holds;
  } else {
    out.detail = std::to_string(c.in_gap) + " states between n = 1 and n = 2, the cone predicts " + std::to_string(out.fan.predicted_in_gap) +
                 " for resolved levels (large M on a lattice that resolves l_B; the fan figure shows from which M)";
  }
  return out;
}

}  // namespace cubemono
