#include "cubemono/surface/surface_rotation.h"

#include <algorithm>
#include <deque>
#include <stdexcept>

#include "cubemono/lattice/gauge_field.h"
#include "cubemono/lattice/gauge_rotation.h"

namespace cubemono {

namespace {

long long integer_charge(const SurfaceGaugeField& f) {
  if (!is_integer(f.M)) throw std::invalid_argument("M = " + to_string(f.M) + " is not an integer: the Dirac condition fails, so no rotation commutes with H");
  return f.M.get_num().get_si();
}

// The element closure of a set of generators: its size.
std::size_t closure_size(const FiniteGroup& t, const std::vector<int>& generators) {
  std::vector<char> reached(t.order(), 0);
  reached[static_cast<std::size_t>(t.identity)] = 1;
  std::deque<int> queue{t.identity};
  std::size_t count = 1;
  while (!queue.empty()) {
    const int p = queue.front();
    queue.pop_front();
    for (int s : generators) {
      const int b = t.multiply(p, s);
      if (!reached[static_cast<std::size_t>(b)]) reached[static_cast<std::size_t>(b)] = 1, ++count, queue.push_back(b);
    }
  }
  return count;
}

// The two generators and where the continuum rule anchors each: the rotations at vertex 0 and at
// its first neighbour (adjacent vertices, whose rotations generate 2G on the triangle-faced
// solids), or, where they generate less (the cube: its C3s generate 2T), the rotation at vertex 0
// and the one about face 0 (vertex -1: anchored at the face's centre).
struct Generator {
  int element = -1;
  int vertex = -1;
};

std::vector<Generator> generators_of(const Polyhedron& solid, const SurfaceGroup& g) {
  const int neighbour = solid.edges.front()[1];
  const std::vector<Generator> vertices{{vertex_generator(solid, g, 0), 0}, {vertex_generator(solid, g, neighbour), neighbour}};
  if (closure_size(g.table, {vertices[0].element, vertices[1].element}) == g.table.order()) return vertices;
  return {vertices.front(), {face_generator(solid, g, 0), -1}};
}

std::vector<int> generator_elements(const Polyhedron& solid, const SurfaceGroup& g) {
  std::vector<int> out;
  for (const Generator& s : generators_of(solid, g)) out.push_back(s.element);
  return out;
}

// Where the continuum rule is read at the centre of face f, for the face's rotation with site
// image `image`: the centre itself when it is a site (the key with weight W/s on each of the
// face's s vertices), else the plaquette centred there, corners p_0..p_{s-1} with R p_k = p_{k+1}.
struct FaceCentre {
  int site = -1;
  std::vector<int> corners;
};

FaceCentre face_centre(const SurfaceMesh& m, int f, const std::vector<int>& image) {
  const auto& face = m.solid->faces[static_cast<std::size_t>(f)];
  const int s = static_cast<int>(face.size()), W = m.weight_total();
  FaceCentre c;
  if (W % s == 0) {
    std::vector<std::pair<int, int>> key;
    for (int v : face) key.push_back({v, W / s});
    std::sort(key.begin(), key.end());
    c.site = m.site_of(key);
    if (c.site >= 0) return c;
  }
  for (std::size_t p = 0; p < m.plaquettes.size(); ++p) {
    if (m.plaquette_face[p] != f) continue;
    bool rotated = true;
    for (int k = 0; k < s && rotated; ++k) rotated = image[static_cast<std::size_t>(m.plaquettes[p][k])] == m.plaquettes[p][(k + 1) % s];
    if (!rotated) continue;
    c.corners.assign(m.plaquettes[p].begin(), m.plaquettes[p].begin() + s);
    return c;
  }
  throw std::logic_error("surface_rotation: face " + std::to_string(f) + " has neither a centre site nor a centre plaquette");
}

// The continuum rule at a face centre for the j-th power U(g^j) of the face's generator. The
// gauge-invariant datum: at a centre site c, chi(c); at a centre plaquette, chi(p_j) less the phase
// carried along its boundary p_0 -> p_1 -> ... -> p_j (carried_to). The rule: j M / s at a site,
// j (M / s - Phi / (s pi)) at a plaquette (rule_value): in a gauge regular at the centre (no vortex
// there) and symmetric about it, U(g^j) = exp(i pi j M / s) R^j and each side of the central
// plaquette carries Phi / s. Both as numerators over D, unreduced.
long long carried_to(const SurfaceGaugeField& f, const FaceCentre& c, long long j) {
  if (c.site >= 0) return 0;
  const auto s = static_cast<long long>(c.corners.size());
  long long carried = 0;
  for (long long k = 0; k < j; ++k)
    carried += oriented_surface_theta(f, c.corners[static_cast<std::size_t>(k % s)], c.corners[static_cast<std::size_t>((k + 1) % s)]);
  return carried;
}

long long rule_value(const SurfaceGaugeField& f, const FaceCentre& c, long long j, long long M) {
  const long long s = static_cast<long long>(f.mesh->solid->face_size());
  return c.site >= 0 ? j * M * f.D / s : j * (M * f.D - f.flux_per_plaquette()) / s;
}

// The site where U(g^j) is read: the centre site, or the corner p_j of the centre plaquette.
int rule_site(const FaceCentre& c, long long j) {
  return c.site >= 0 ? c.site : c.corners[static_cast<std::size_t>(j % static_cast<long long>(c.corners.size()))];
}

// (the datum of u = U(g^j), the rule's value), both reduced.
std::pair<long long, long long> face_rule(const SurfaceGaugeField& f, const FaceCentre& c, const SurfaceRotation& u, long long j, long long M) {
  return {reduce_phase(u.phase[static_cast<std::size_t>(rule_site(c, j))] - carried_to(f, c, j), f.D), reduce_phase(rule_value(f, c, j, M), f.D)};
}

}  // namespace

SurfaceRotation solve_surface_rotation(const SurfaceGaugeField& f, const std::vector<int>& image, int anchor, long long anchor_phase) {
  const SurfaceMesh& m = *f.mesh;
  const std::size_t n = m.site_count();
  if (image.size() != n) throw std::invalid_argument("solve_surface_rotation: the permutation has the wrong size");
  std::vector<int> preimage(n, -1);
  for (std::size_t i = 0; i < n; ++i) preimage[static_cast<std::size_t>(image[i])] = static_cast<int>(i);
  SurfaceRotation u;
  u.image = image;
  u.phase.assign(n, 0);
  std::vector<char> done(n, 0);
  const auto adjacent = m.neighbours();
  // chi(R j) = chi(R i) + theta_{R i, R j} - theta_ij along a breadth-first tree of source sites.
  const int start = preimage[static_cast<std::size_t>(anchor)];
  u.phase[static_cast<std::size_t>(anchor)] = reduce_phase(anchor_phase, f.D);
  done[static_cast<std::size_t>(start)] = 1;
  std::deque<int> queue{start};
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    for (const auto& [j, e] : adjacent[static_cast<std::size_t>(i)]) {
      if (done[static_cast<std::size_t>(j)]) continue;
      done[static_cast<std::size_t>(j)] = 1;
      const int ri = image[static_cast<std::size_t>(i)], rj = image[static_cast<std::size_t>(j)];
      u.phase[static_cast<std::size_t>(rj)] =
          reduce_phase(u.phase[static_cast<std::size_t>(ri)] + oriented_surface_theta(f, ri, rj) - oriented_surface_theta(f, i, j), f.D);
      queue.push_back(j);
    }
  }
  return u;
}

std::vector<SurfaceRotation> surface_rotations(const SurfaceGaugeField& f, const SurfaceGroup& g) {
  const long long M = integer_charge(f);
  const SurfaceMesh& m = *f.mesh;
  const Polyhedron& solid = *m.solid;
  const long long k = solid.vertex_valence();
  // The generators, each anchored by the continuum rule: chi(v) = M / k at the vertex v it turns
  // about, and for a face generator the face rule at face 0's centre (face_rule, j = 1).
  std::vector<int> generators;
  std::vector<SurfaceRotation> ops(g.table.order());
  for (const Generator& gen : generators_of(solid, g)) {
    const int e = gen.element;
    const std::vector<int> image = m.permute_sites(g.vertex_permutations[static_cast<std::size_t>(e)]);
    SurfaceRotation u;
    if (gen.vertex >= 0) {
      u = solve_surface_rotation(f, image, m.vertex_site(gen.vertex), M * f.D / k);
    } else {
      // The face rule at j = 1 fixes chi at the rule's site.
      const FaceCentre c = face_centre(m, 0, image);
      u = solve_surface_rotation(f, image, rule_site(c, 1), rule_value(f, c, 1, M) + carried_to(f, c, 1));
    }
    u.element = e;
    ops[static_cast<std::size_t>(e)] = std::move(u);
    generators.push_back(e);
  }
  // Every element as a word: U(p s) = U(p) U(s), breadth first from the identity.
  const int id = g.table.identity;
  ops[static_cast<std::size_t>(id)].element = id;
  ops[static_cast<std::size_t>(id)].image.resize(m.site_count());
  for (std::size_t i = 0; i < m.site_count(); ++i) ops[static_cast<std::size_t>(id)].image[i] = static_cast<int>(i);
  ops[static_cast<std::size_t>(id)].phase.assign(m.site_count(), 0);
  std::vector<char> reached(g.table.order(), 0);
  reached[static_cast<std::size_t>(id)] = 1;
  std::deque<int> queue{id};
  std::size_t count = 1;
  while (!queue.empty()) {
    const int p = queue.front();
    queue.pop_front();
    for (int s : generators) {
      const int b = g.table.multiply(p, s);
      if (reached[static_cast<std::size_t>(b)]) continue;
      reached[static_cast<std::size_t>(b)] = 1;
      ++count;
      if (b != s || p != id) {
        ops[static_cast<std::size_t>(b)] = compose_site_action(ops[static_cast<std::size_t>(p)], ops[static_cast<std::size_t>(s)], f.D);
        ops[static_cast<std::size_t>(b)].element = b;
      }
      queue.push_back(b);
    }
  }
  if (count != g.table.order())
    throw std::logic_error("surface_rotations: the vertex generators reach " + std::to_string(count) + " of the " +
                           std::to_string(g.table.order()) + " elements of " + g.name);
  return ops;
}

std::string surface_commutation_failure(const SurfaceGaugeField& f, const SurfaceRotation& u) {
  const SurfaceMesh& m = *f.mesh;
  for (std::size_t i = 0; i < m.site_count(); ++i)
    if (m.plaquettes_at[i] != m.plaquettes_at[static_cast<std::size_t>(u.image[i])])
      return "site " + std::to_string(i) + " goes to a site with another plaquette count";
  for (std::size_t e = 0; e < m.links.size(); ++e) {
    const int i = m.links[e][0], j = m.links[e][1];
    const int ri = u.image[static_cast<std::size_t>(i)], rj = u.image[static_cast<std::size_t>(j)];
    const auto [image, sign] = m.link_of(ri, rj);  // one search: this runs over every link for each of up to 120 operators
    if (image < 0) return "link " + std::to_string(e) + " goes to a non-link";
    const long long lhs = sign * f.theta[static_cast<std::size_t>(image)];
    const long long rhs = f.theta[e] + u.phase[static_cast<std::size_t>(rj)] - u.phase[static_cast<std::size_t>(ri)];
    if (reduce_phase(lhs - rhs, f.D) != 0) return "link " + std::to_string(i) + " -> " + std::to_string(j);
  }
  return "";
}

CheckList surface_rotation_checks(const SurfaceGaugeField& f, const SurfaceGroup& g, const std::vector<SurfaceRotation>& ops) {
  const long long M = integer_charge(f);
  const SurfaceMesh& m = *f.mesh;
  const Polyhedron& solid = *m.solid;
  CheckList list;
  std::string failure;
  for (std::size_t e = 0; e < ops.size() && failure.empty(); ++e) {
    const std::string why = surface_commutation_failure(f, ops[e]);
    if (!why.empty()) failure = "U(" + std::to_string(e) + "): " + why;
  }
  list.add(check_from_failure("all " + std::to_string(ops.size()) + " operators of " + g.name + " commute with H link by link", failure));

  const std::vector<int> generators = generator_elements(solid, g);
  failure.clear();
  for (std::size_t a = 0; a < ops.size() && failure.empty(); ++a)
    for (int s : generators) {
      const auto product = compose_site_action(ops[a], ops[static_cast<std::size_t>(s)], f.D);
      const auto& expected = ops[static_cast<std::size_t>(g.table.multiply(static_cast<int>(a), s))];
      if (product.image != expected.image || product.phase != expected.phase) {
        failure = "U(" + std::to_string(a) + ") U(" + std::to_string(s) + ") != U(their product)";
        break;
      }
    }
  list.add(check_from_failure("the group law of " + g.name + ": U(g) U(s) = U(g s) for every g and both generators", failure));

  const auto& minus = ops[static_cast<std::size_t>(g.minus_one)];
  bool sign_ok = true;
  for (std::size_t i = 0; i < m.site_count(); ++i)
    if (minus.image[i] != static_cast<int>(i) || minus.phase[i] != reduce_phase(M * f.D, f.D)) sign_ok = false;
  list.add(sign_ok, std::string("U(-1) = (-1)^M = ") + (M % 2 ? "-1" : "+1"), "U(-1) is not (-1)^M");

  failure.clear();
  const long long k = solid.vertex_valence();
  for (int v = 0; v < static_cast<int>(solid.vertices.size()) && failure.empty(); ++v) {
    const int s = vertex_generator(solid, g, v), c = m.vertex_site(v);
    int power = g.table.identity;
    for (long long p = 0; p < 2 * k; ++p) {
      if (ops[static_cast<std::size_t>(power)].phase[static_cast<std::size_t>(c)] != reduce_phase(p * M * f.D / k, f.D)) {
        failure = "vertex " + std::to_string(v) + ", power " + std::to_string(p);
        break;
      }
      power = g.table.multiply(power, s);
    }
  }
  list.add(check_from_failure("the continuum rule chi(v) = m M / " + std::to_string(k) + " at every solid vertex for every power m of its generator",
                              failure));

  failure.clear();
  const long long sides = static_cast<long long>(solid.face_size());
  for (int face = 0; face < static_cast<int>(solid.faces.size()) && failure.empty(); ++face) {
    const int s = face_generator(solid, g, face);
    const FaceCentre c = face_centre(m, face, ops[static_cast<std::size_t>(s)].image);
    int power = g.table.identity;
    for (long long j = 0; j < 2 * sides; ++j) {
      const auto [got, rule] = face_rule(f, c, ops[static_cast<std::size_t>(power)], j, M);
      if (got != rule) {
        failure = "face " + std::to_string(face) + ", power " + std::to_string(j);
        break;
      }
      power = g.table.multiply(power, s);
    }
  }
  list.add(check_from_failure("the continuum rule at every face centre for every power j of its generator (chi = j M / " +
                                  std::to_string(sides) + " at a centre site, less the phase along the boundary of a centre plaquette)",
                              failure));
  return list;
}

}  // namespace cubemono
