#include "cubemono/lattice/gauge_rotation.h"

#include <deque>
#include <stdexcept>

namespace cubemono {

namespace {

long long integer_monopole(const GaugeField& f) {
  if (!is_integer(f.M)) throw std::invalid_argument("gauge rotations need an integer M, got M = " + to_string(f.M));
  return f.M.get_num().get_si();
}

}  // namespace

std::vector<int> rotate_sites(const CubeLattice& l, const RotationMatrix& r) {
  const int n = l.n;
  std::vector<int> image(l.sites.size());
  for (std::size_t i = 0; i < l.sites.size(); ++i) {
    // Centred coordinates u = 2X - n, rotated by the integer matrix r, mapped back.
    long u[3], v[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a) u[a] = 2L * l.sites[i][a] - n;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) v[a] += r(a, b).get_num().get_si() * u[b];
    for (int a = 0; a < 3; ++a)
      if (r(a, 0).get_den() != 1 || r(a, 1).get_den() != 1 || r(a, 2).get_den() != 1)
        throw std::logic_error("rotate_sites: not an integer rotation");
    int j = l.site_index(static_cast<int>((v[0] + n) / 2), static_cast<int>((v[1] + n) / 2), static_cast<int>((v[2] + n) / 2));
    if (j < 0) throw std::logic_error("rotate_sites: a site is not mapped onto a site");
    image[i] = j;
  }
  return image;
}

namespace {

GaugeRotation solve_with_links(const GaugeField& f, const LinkIndex& links, const RotationMatrix& r, int anchor,
                               long long anchor_phase) {
  const CubeLattice& l = *f.lattice;
  GaugeRotation u;
  u.image = rotate_sites(l, r);
  // g(i) = chi(R(i)) satisfies g(j) - g(i) = theta_{R(i)R(j)} - theta_ij on every link i -> j.
  std::vector<long long> g(l.sites.size(), 0);
  std::vector<bool> seen(l.sites.size(), false);
  std::deque<int> queue{0};
  seen[0] = true;
  while (!queue.empty()) {
    int i = queue.front();
    queue.pop_front();
    for (const auto& [j, e] : links.neighbours(i)) {
      if (seen[j]) continue;
      long long delta = oriented_theta(f, links, u.image[i], u.image[j]) - oriented_theta(f, links, i, j);
      g[j] = reduce_phase(g[i] + delta, f.D);
      seen[j] = true;
      queue.push_back(j);
    }
  }
  u.phase.assign(l.sites.size(), 0);
  for (std::size_t i = 0; i < l.sites.size(); ++i) u.phase[u.image[i]] = g[i];
  long long shift = anchor_phase - u.phase[anchor];
  for (long long& p : u.phase) p = reduce_phase(p + shift, f.D);
  return u;
}

}  // namespace

GaugeRotation solve_gauge_rotation(const GaugeField& f, const RotationMatrix& r, int anchor, long long anchor_phase) {
  return solve_with_links(f, LinkIndex(*f.lattice), r, anchor, anchor_phase);
}

namespace {

// The site action of U_a U_b without the product of the 2O elements, which in GMP arithmetic
// costs more than the action itself; callers that know the element set it.
GaugeRotation compose_action(const GaugeRotation& a, const GaugeRotation& b, long long D) { return compose_site_action(a, b, D); }

}  // namespace

GaugeRotation compose(const GaugeRotation& a, const GaugeRotation& b, long long D) {
  GaugeRotation c = compose_action(a, b, D);
  c.element = a.element * b.element;
  return c;
}

bool same_operator(const GaugeRotation& a, const GaugeRotation& b) { return a.image == b.image && a.phase == b.phase; }

GaugeRotation scalar_operator(std::size_t n, long long k) {
  GaugeRotation u;
  u.image.resize(n);
  for (std::size_t i = 0; i < n; ++i) u.image[i] = static_cast<int>(i);
  u.phase.assign(n, k);
  return u;
}

std::pair<GaugeRotation, GaugeRotation> gauge_generators(const GaugeField& f, bool flip_sign) {
  const long long M = integer_monopole(f);
  const CubeLattice& l = *f.lattice;
  const long long D = f.D;
  // C4: chi = M/4 on the top face (anchor: any top-face site), from exp(-i alpha J_z), alpha = pi/2.
  int top = l.site_index(0, 0, l.n);
  long long c4_phase = reduce_phase(M * D / 4 + (flip_sign ? D : 0), D);
  const LinkIndex links(l);
  GaugeRotation c4 = solve_with_links(f, links, rotation_matrix(generator_q4()), top, c4_phase);
  c4.element = generator_q4();
  c4.class_name = class_name_2O(c4.element);
  // C3: solve with constant 0, then fix it by (C4 C3)^2 = z and C3^3 = z, z = (-1)^M.
  GaugeRotation c3 = solve_with_links(f, links, rotation_matrix(generator_q3()), 0, 0);
  c3.element = generator_q3();
  c3.class_name = class_name_2O(c3.element);
  const long long z = reduce_phase(M * D, D);  // (-1)^M = exp(i pi M)
  GaugeRotation c4c3 = compose_action(c4, c3, D);
  GaugeRotation sq = compose_action(c4c3, c4c3, D);
  // (C4 C3)^2 = exp(i pi phi) identity; adding b to C3 adds 2b: need phi + 2b = z (mod 2D).
  long long phi = sq.phase[0];
  long long twice_b = reduce_phase(z - phi, D);
  if (twice_b % 2 != 0) throw std::logic_error("gauge_generators: (C4 C3)^2 constant is not on the phase grid");
  for (long long b : {twice_b / 2, twice_b / 2 + D}) {
    GaugeRotation trial = c3;
    for (long long& p : trial.phase) p = reduce_phase(p + b, D);
    GaugeRotation cube = compose_action(compose_action(trial, trial, D), trial, D);
    if (same_operator(cube, scalar_operator(l.sites.size(), z))) return {c4, trial};
  }
  throw std::logic_error("gauge_generators: no constant satisfies C3^3 = (-1)^M");
}

namespace {

// For every element y of 2O its parent x and generator s with y = x s, breadth first from the
// identity over the Cayley table (whose products are exact, tested against the quaternions), so
// that op(y) = op(x) op(s) along a shortest word.
struct WordTree {
  std::vector<int> parent, generator, order;  // order: the elements in breadth-first order
};

WordTree word_tree(const CubeGroup& g, int idx4, int idx3) {
  const std::size_t n = g.table.order();
  WordTree t{std::vector<int>(n, -1), std::vector<int>(n, -1), {}};
  std::vector<bool> done(n, false);
  done[g.table.identity] = true;
  std::deque<int> queue{g.table.identity};
  while (!queue.empty()) {
    const int x = queue.front();
    queue.pop_front();
    t.order.push_back(x);
    for (int s : {idx4, idx3}) {
      const int y = g.table.multiply(x, s);
      if (done[y]) continue;
      done[y] = true;
      t.parent[y] = x;
      t.generator[y] = s;
      queue.push_back(y);
    }
  }
  if (t.order.size() != n) throw std::logic_error("gauge_rotations: the generators do not reach every element");
  return t;
}

}  // namespace

std::vector<GaugeRotation> gauge_rotations(const GaugeField& f, bool flip_sign) {
  std::vector<int> all(cached_binary_octahedral().table.order());
  for (std::size_t e = 0; e < all.size(); ++e) all[e] = static_cast<int>(e);
  return gauge_rotations(f, all, flip_sign);
}

std::vector<GaugeRotation> gauge_rotations(const GaugeField& f, const std::vector<int>& elements, bool flip_sign) {
  return gauge_rotations(f, gauge_generators(f, flip_sign), elements);
}

std::vector<GaugeRotation> gauge_rotations(const GaugeField& f, const std::pair<GaugeRotation, GaugeRotation>& generators,
                                           const std::vector<int>& elements) {
  const CubeGroup& g = cached_binary_octahedral();
  const std::size_t order = g.table.order();
  for (int e : elements)
    if (e < 0 || static_cast<std::size_t>(e) >= order)
      throw std::invalid_argument("gauge_rotations: element " + std::to_string(e) + " is not an index into 2O");
  const auto& [c4, c3] = generators;
  const int idx4 = element_index(g, generator_q4()), idx3 = element_index(g, generator_q3());
  const WordTree tree = word_tree(g, idx4, idx3);
  // The wanted elements and their ancestors are built, in breadth-first order; an ancestor that is
  // not wanted is dropped once its last child is built, so that few N-site operators are held at once.
  std::vector<bool> wanted(order, false), needed(order, false);
  std::vector<int> children_left(order, 0);
  for (int e : elements) {
    wanted[e] = true;
    for (int y = e; y >= 0 && !needed[y]; y = tree.parent[y]) {
      needed[y] = true;
      if (tree.parent[y] >= 0) ++children_left[tree.parent[y]];
    }
  }
  std::vector<GaugeRotation> ops(order);
  for (int y : tree.order) {
    if (!needed[y]) continue;
    if (y == g.table.identity) {
      ops[y] = scalar_operator(f.lattice->sites.size(), 0);
    } else {
      const int x = tree.parent[y];
      ops[y] = compose_action(ops[x], tree.generator[y] == idx4 ? c4 : c3, f.D);
      if (--children_left[x] == 0 && !wanted[x]) ops[x] = GaugeRotation();
    }
    ops[y].element = g.lifts[y];
    ops[y].class_name = g.class_names[g.class_of[y]];
  }
  return ops;
}

std::vector<int> class_operator_indices(const CubeGroup& g) {
  std::vector<int> idx;
  for (const auto& cls : g.classes) idx.push_back(element_index(cached_binary_octahedral(), g.lifts[cls.front()]));
  return idx;
}

namespace {

std::string commutation_failure(const GaugeField& f, const LinkIndex& links, const GaugeRotation& u) {
  const CubeLattice& l = *f.lattice;
  for (std::size_t i = 0; i < l.sites.size(); ++i)
    if (links.neighbours(u.image[i]).size() != links.neighbours(static_cast<int>(i)).size()) return "site " + std::to_string(i) + " changes its degree";
  for (std::size_t e = 0; e < l.links.size(); ++e) {
    int i = l.links[e][0], j = l.links[e][1];
    int ri = u.image[i], rj = u.image[j];
    if (links.signed_link(ri, rj) == 0) return "link " + std::to_string(e) + " is not mapped onto a link";
    long long lhs = oriented_theta(f, links, ri, rj);
    long long rhs = f.theta[e] + u.phase[rj] - u.phase[ri];
    if (reduce_phase(lhs - rhs, f.D) != 0)
      return "link " + std::to_string(e) + " (" + std::to_string(i) + " -> " + std::to_string(j) +
             "): theta_R(i)R(j) != theta_ij + pi chi(R(j)) - pi chi(R(i))";
  }
  return "";
}

}  // namespace

namespace {
std::string check_commutes_with_hamiltonian_failure(const GaugeField& f, const GaugeRotation& u) {
  return commutation_failure(f, LinkIndex(*f.lattice), u);
}
}  // namespace

Check check_commutes_with_hamiltonian(const GaugeField& f, const GaugeRotation& u) {
  return check_from_failure("U commutes with H link by link", check_commutes_with_hamiltonian_failure(f, u));
}

CheckList gauge_rotation_checks(const GaugeField& f, const std::vector<GaugeRotation>& ops) {
  CheckList lines;
  auto report = [&](bool ok, const std::string& what) { lines.add(ok, what); };
  const CubeGroup& g = cached_binary_octahedral();
  const CubeLattice& l = *f.lattice;
  const long long M = integer_monopole(f), D = f.D;
  std::string first_failure;
  const LinkIndex links(l);
  for (const GaugeRotation& u : ops) {
    std::string s = commutation_failure(f, links, u);
    if (!s.empty() && first_failure.empty()) first_failure = u.class_name + " " + to_string(u.element) + ": " + s;
  }
  report(first_failure.empty(), "commutation: all " + std::to_string(ops.size()) +
                                    " operators satisfy theta_R(i)R(j) = theta_ij + pi chi(R(j)) - pi chi(R(i)) on all " +
                                    std::to_string(l.links.size()) + " links" +
                                    (first_failure.empty() ? "" : "; " + first_failure));
  const std::size_t n = l.sites.size();
  const GaugeRotation z = scalar_operator(n, reduce_phase(M * D, D));
  // ops are indexed like 2O (gauge_rotations checks it).
  const Quat one{QSqrt2(1), QSqrt2(), QSqrt2(), QSqrt2()};
  const int i4 = element_index(g, generator_q4()), i3 = element_index(g, generator_q3()), minus_one = element_index(g, -one);
  const GaugeRotation &c4 = ops[i4], &c3 = ops[i3];
  GaugeRotation c4sq = compose(c4, c4, D), c4c3 = compose(c4, c3, D);
  bool relations = same_operator(compose(c4sq, c4sq, D), z) && same_operator(compose(compose(c3, c3, D), c3, D), z) &&
                   same_operator(compose(c4c3, c4c3, D), z);
  report(relations, "relations C4^4 = C3^3 = (C4 C3)^2 = (-1)^M = " + std::string(M % 2 ? "-1" : "+1"));
  report(same_operator(ops[minus_one], z), "the central element -1 of 2O acts as (-1)^M");
  std::size_t bad_pairs = 0;
  for (std::size_t a = 0; a < ops.size(); ++a)
    for (std::size_t b = 0; b < ops.size(); ++b)
      if (!same_operator(compose_action(ops[a], ops[b], D), ops[g.table.multiply(a, b)])) ++bad_pairs;
  report(bad_pairs == 0, "group law: U(a) U(b) = U(ab) for all " + std::to_string(ops.size() * ops.size()) +
                             " pairs, ab from the Cayley table of 2O" +
                             (bad_pairs ? " (" + std::to_string(bad_pairs) + " pairs fail)" : ""));
  // Fixed-point rule: the lift q = cos(a/2) + sin(a/2) n of a face rotation acts on the face with
  // outward normal n as exp(i a M/2), wherever that face's patch is symmetric (top, bottom).
  bool rule = true;
  std::size_t tested = 0;
  for (const GaugeRotation& u : ops) {
    if (u.class_name != "6C4" && u.class_name != "6C4bar" && u.class_name != "6C2") continue;
    const QSqrt2& nz = u.element.z;
    if (!u.element.x.is_zero() || !u.element.y.is_zero()) continue;  // axis along z: top or bottom face
    // alpha/2 is the angle with cos = w and sin = |z|; n = sign(z) zhat. exp(i alpha M/2) over D:
    // alpha/pi = 2 * (angle/pi); the angle is pi/4, 3pi/4 or pi/2 for the face classes.
    Rational half_angle_over_pi = u.element.w == QSqrt2(Rational(0), make_rational(1, 2))    ? make_rational(1, 4)
                                  : u.element.w == QSqrt2(Rational(0), make_rational(-1, 2)) ? make_rational(3, 4)
                                                                                             : make_rational(1, 2);
    Rational expected = half_angle_over_pi * static_cast<long>(M);  // alpha M / 2 over pi = (half angle) * M
    int face_z = nz.sign() > 0 ? l.n : 0;
    Rational e_num = expected * static_cast<long>(D);
    long long want = reduce_phase(e_num.get_num().get_si(), D);
    for (int X = 1; X < l.n; ++X)
      for (int Y = 1; Y < l.n; ++Y) rule = rule && u.phase[l.site_index(X, Y, face_z)] == want;
    ++tested;
  }
  report(rule && tested == 6, "fixed-point rule: each lift cos(a/2) + sin(a/2) n, n = +-z, acts on its face as exp(i a M/2) (" +
                                  std::to_string(tested) + " operators, top and bottom faces)");
  return lines;
}

}  // namespace cubemono
