#include "cubemono/surface/surface_gauge_field.h"

#include <algorithm>
#include <deque>
#include <numeric>
#include <stdexcept>

#include "cubemono/lattice/gauge_field.h"

namespace cubemono {

namespace {

std::pair<int, int> find_link(const SurfaceMesh& m, int a, int b) {
  const auto link = m.link_of(a, b);
  if (link.first < 0) throw std::logic_error("surface gauge field: a plaquette edge is not a link");
  return link;
}

// The (link, sign) of each plaquette's edges, counterclockwise.
std::vector<std::vector<std::pair<int, int>>> plaquette_links(const SurfaceMesh& m) {
  const int s = m.plaquette_size;
  std::vector<std::vector<std::pair<int, int>>> out(m.plaquettes.size());
  for (std::size_t p = 0; p < m.plaquettes.size(); ++p)
    for (int k = 0; k < s; ++k) out[p].push_back(find_link(m, m.plaquettes[p][k], m.plaquettes[p][(k + 1) % s]));
  return out;
}

}  // namespace

long long phase_lcm(const Polyhedron& solid) { return std::lcm<long long>(solid.vertex_valence(), static_cast<long long>(solid.face_size())); }

long long SurfaceGaugeField::flux_per_plaquette() const {
  // Phi / pi = 2 M / P = 2 p L / D with D = q P L (L = lcm of valence and face size; see the header).
  const long long p = M.get_num().get_si();
  return reduce_phase(2 * p * phase_lcm(*mesh->solid), D);
}

SurfaceGaugeField surface_gauge_field(std::shared_ptr<const SurfaceMesh> mesh, const Rational& M) {
  if (!mesh) throw std::invalid_argument("surface_gauge_field: no mesh");
  if (!M.get_num().fits_slong_p() || !M.get_den().fits_slong_p() || abs(M) > 1000000)
    throw std::invalid_argument("M = " + to_string(M) + " is too large");
  const SurfaceMesh& m = *mesh;
  SurfaceGaugeField f;
  f.mesh = mesh;
  f.M = M;
  const long long P = static_cast<long long>(m.plaquettes.size());
  f.D = M.get_den().get_si() * P * phase_lcm(*mesh->solid);
  const long long phi = f.flux_per_plaquette();
  const std::size_t nl = m.links.size();
  f.theta.assign(nl, 0);
  f.tree_link.assign(nl, 0);

  // Breadth-first spanning tree from site 0.
  const auto adjacent = m.neighbours();
  std::vector<char> reached(m.site_count(), 0);
  std::deque<int> queue{0};
  reached[0] = 1;
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    for (const auto& [j, e] : adjacent[i])
      if (!reached[j]) reached[j] = 1, f.tree_link[e] = 1, queue.push_back(j);
  }

  // Peel the dual tree of the co-tree links from its leaves.
  const auto links_of = plaquette_links(m);
  std::vector<std::vector<int>> plaquettes_of(nl);
  for (std::size_t p = 0; p < links_of.size(); ++p)
    for (const auto& [e, s] : links_of[p]) plaquettes_of[e].push_back(static_cast<int>(p));
  std::vector<char> known(f.tree_link);
  std::vector<int> unknown(links_of.size(), 0);
  for (std::size_t p = 0; p < links_of.size(); ++p)
    for (const auto& [e, s] : links_of[p]) unknown[p] += !known[e];
  f.root_plaquette = static_cast<int>(P - 1);
  std::deque<int> leaves;
  for (int p = 0; p < static_cast<int>(P) - 1; ++p)
    if (unknown[p] == 1) leaves.push_back(p);
  while (!leaves.empty()) {
    const int p = leaves.front();
    leaves.pop_front();
    if (unknown[p] != 1) continue;
    long long sum = 0;
    int free_link = -1, free_sign = 0;
    for (const auto& [e, s] : links_of[p]) {
      if (known[e]) sum += s * f.theta[e];
      else free_link = e, free_sign = s;
    }
    f.theta[free_link] = reduce_phase(free_sign * (phi - sum), f.D);
    known[free_link] = 1;
    for (int q : plaquettes_of[free_link])
      if (--unknown[q] == 1 && q != f.root_plaquette) leaves.push_back(q);
  }
  if (std::find(known.begin(), known.end(), 0) != known.end())
    throw std::logic_error("surface_gauge_field: the co-tree links are not a dual spanning tree");
  return f;
}

long long oriented_surface_theta(const SurfaceGaugeField& f, int a, int b) {
  const auto [e, s] = find_link(*f.mesh, a, b);
  return s * f.theta[static_cast<std::size_t>(e)];
}

long long plaquette_phase(const SurfaceGaugeField& f, int p) {
  const SurfaceMesh& m = *f.mesh;
  long long sum = 0;
  const int corners = m.plaquette_size;
  for (int k = 0; k < corners; ++k) {
    const auto [e, s] = find_link(m, m.plaquettes[p][k], m.plaquettes[p][(k + 1) % corners]);
    sum += s * f.theta[e];
  }
  return sum;
}

std::vector<int> failing_surface_plaquettes(const SurfaceGaugeField& f) {
  std::vector<int> out;
  const long long phi = f.flux_per_plaquette();
  for (int p = 0; p < static_cast<int>(f.mesh->plaquettes.size()); ++p)
    if (reduce_phase(plaquette_phase(f, p) - phi, f.D) != 0) out.push_back(p);
  return out;
}

std::string surface_plaquette_description(const SurfaceMesh& m, int p) {
  const int face = m.plaquette_face[p];
  const long n = m.n, per_face = n * n, up = n * (n + 1) / 2;
  const long local = p - face * per_face;
  const std::string kind = m.plaquette_size == 4 ? " (square)" : (local < up ? " (upward)" : " (downward)");
  std::string where = "plaquette " + std::to_string(p) + kind + " on face " + std::to_string(face) + " at sites ";
  for (int k = 0; k < m.plaquette_size; ++k) where += (k ? ", " : "") + std::to_string(m.plaquettes[p][k]);
  return where;
}

SurfaceDiracCondition derive_surface_dirac_condition(const SurfaceMesh& m) {
  SurfaceDiracCondition d;
  d.plaquettes = static_cast<long long>(m.plaquettes.size());
  std::vector<long> coefficient(m.links.size(), 0);
  for (const auto& row : plaquette_links(m))
    for (const auto& [e, s] : row) coefficient[e] += s;
  d.incidence_cancels = std::all_of(coefficient.begin(), coefficient.end(), [](long c) { return c == 0; });
  // P Phi = 2 pi M in 2 pi Z  <=>  M in Z  <=>  B = 2 pi M / F in (2 pi / F) Z.
  d.quantum_over_pi = make_rational(2, static_cast<long>(m.solid->faces.size()));
  return d;
}

CheckList surface_flux_checks(const SurfaceGaugeField& f) {
  CheckList list;
  const std::vector<int> failing = failing_surface_plaquettes(f);
  list.add(failing.empty(), "every plaquette carries Phi = 2 pi M / " + std::to_string(f.mesh->plaquettes.size()) + " = " +
                                pi_multiple_text(make_rational(2, 1) * f.M / static_cast<long>(f.mesh->plaquettes.size())) + " mod 2 pi",
           failing.empty() ? std::string()
                           : std::to_string(failing.size()) + " fail, first " + surface_plaquette_description(*f.mesh, failing.front()));
  bool tree_zero = true;
  for (std::size_t e = 0; e < f.theta.size(); ++e)
    if (f.tree_link[e] && f.theta[e] != 0) tree_zero = false;
  list.add(tree_zero, "the spanning tree's links carry theta = 0", "a tree link has a phase");
  long long total = 0;
  for (int p = 0; p < static_cast<int>(f.mesh->plaquettes.size()); ++p) total += plaquette_phase(f, p);
  list.add(total == 0, "the oriented plaquette sums add to 0 exactly (so the total flux 2 pi M is forced mod 2 pi)",
           "they add to " + std::to_string(total) + " pi / " + std::to_string(f.D));
  return list;
}

}  // namespace cubemono
