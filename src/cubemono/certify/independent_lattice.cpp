#include "cubemono/certify/independent_lattice.h"

#include <array>
#include <deque>
#include <map>
#include <stdexcept>

#include "cubemono/certify/checker_support.h"

namespace cubemono::checker {

namespace {

long long reduce(long long k, long long D) {
  k %= 2 * D;
  return k < 0 ? k + 2 * D : k;
}

// The four corners of each unit square of the faces, counterclockwise about the outward normal.
std::vector<std::array<int, 4>> face_squares(const IndependentLattice& l) {
  std::vector<std::array<int, 4>> out;
  const int n = l.n;
  for (int a = 0; a < 3; ++a) {
    // (b, c) follow a cyclically, so e_b x e_c = e_a: counterclockwise about +e_a.
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    for (int side : {0, n})
      for (int u = 0; u < n; ++u)
        for (int v = 0; v < n; ++v) {
          std::array<std::array<int, 3>, 4> corner;
          const int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
          for (int k = 0; k < 4; ++k) {
            corner[k][a] = side;
            corner[k][b] = u + du[k];
            corner[k][c] = v + dv[k];
          }
          std::array<int, 4> sq;
          for (int k = 0; k < 4; ++k) sq[k] = l.site(corner[k][0], corner[k][1], corner[k][2]);
          // The face at coordinate 0 has outward normal -e_a: the other way round.
          if (side == 0) std::swap(sq[1], sq[3]);
          out.push_back(sq);
        }
  }
  return out;
}

// theta along a -> b given the stored link orientation (i < j).
long long along(const std::vector<long long>& theta, int signed_link) {
  return signed_link > 0 ? theta[static_cast<std::size_t>(signed_link - 1)] : -theta[static_cast<std::size_t>(-signed_link - 1)];
}

int signed_link(const IndependentLattice& l, int a, int b) {
  for (const auto& [j, s] : l.neighbours[static_cast<std::size_t>(a)])
    if (j == b) return s;
  return 0;
}

// The site permutation of a rotation (exact rational 3x3 matrix), in centred coordinates 2X - n.
std::vector<int> permutation(const IndependentLattice& l, const Matrix<Rational>& r) {
  std::vector<int> image(l.sites.size());
  for (std::size_t i = 0; i < l.sites.size(); ++i) {
    long u[3], v[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a) u[a] = 2L * l.sites[i][static_cast<std::size_t>(a)] - l.n;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        if (r(a, b).get_den() != 1) throw std::logic_error("independent_operators: a rotation entry is not an integer");
        v[a] += r(a, b).get_num().get_si() * u[b];
      }
    const int j = l.site(static_cast<int>((v[0] + l.n) / 2), static_cast<int>((v[1] + l.n) / 2), static_cast<int>((v[2] + l.n) / 2));
    if (j < 0) throw std::logic_error("independent_operators: a rotation does not map the lattice onto itself");
    image[i] = j;
  }
  return image;
}

// chi on the images, solved from g(j) - g(i) = theta(R i -> R j) - theta(i -> j), g(i) = chi(R i),
// with g(site 0) = 0, then checked on every link.
ball::PhasePermutation solve_phases(const IndependentLattice& l, const std::vector<int>& image) {
  const std::size_t n = l.sites.size();
  std::vector<long long> g(n, 0);
  std::vector<bool> seen(n, false);
  std::deque<int> queue{0};
  seen[0] = true;
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    for (const auto& [j, s] : l.neighbours[static_cast<std::size_t>(i)]) {
      if (seen[static_cast<std::size_t>(j)]) continue;
      g[static_cast<std::size_t>(j)] = reduce(g[static_cast<std::size_t>(i)] + l.theta_along(image[static_cast<std::size_t>(i)], image[static_cast<std::size_t>(j)]) - along(l.theta, s), l.D);
      seen[static_cast<std::size_t>(j)] = true;
      queue.push_back(j);
    }
  }
  for (std::size_t e = 0; e < l.links.size(); ++e) {
    const int i = l.links[e][0], j = l.links[e][1];
    const long long lhs = l.theta_along(image[static_cast<std::size_t>(i)], image[static_cast<std::size_t>(j)]);
    const long long rhs = l.theta[e] + g[static_cast<std::size_t>(j)] - g[static_cast<std::size_t>(i)];
    if (reduce(lhs - rhs, l.D) != 0) throw std::logic_error("independent_operators: a rotation does not commute with H on a link");
  }
  ball::PhasePermutation u;
  u.image = image;
  u.phase.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) u.phase[static_cast<std::size_t>(image[i])] = g[i];
  return u;
}

void shift(ball::PhasePermutation& u, long long k, long long D) {
  for (long long& p : u.phase) p = reduce(p + k, D);
}

// U_a U_b: image a o b, chi(t) = chi_a(t) + chi_b(R_a^-1 t).
ball::PhasePermutation compose(const ball::PhasePermutation& a, const ball::PhasePermutation& b, long long D) {
  const std::size_t n = a.image.size();
  std::vector<int> a_inverse(n);
  for (std::size_t i = 0; i < n; ++i) a_inverse[static_cast<std::size_t>(a.image[i])] = static_cast<int>(i);
  ball::PhasePermutation c;
  c.image.resize(n);
  c.phase.resize(n);
  for (std::size_t i = 0; i < n; ++i) c.image[i] = a.image[static_cast<std::size_t>(b.image[i])];
  for (std::size_t t = 0; t < n; ++t) c.phase[t] = reduce(a.phase[t] + b.phase[static_cast<std::size_t>(a_inverse[t])], D);
  return c;
}

// The phase k with U = exp(i pi k / D) times the identity, or -1 if U is not a scalar.
long long scalar_phase(const ball::PhasePermutation& u) {
  for (std::size_t i = 0; i < u.image.size(); ++i)
    if (u.image[i] != static_cast<int>(i) || u.phase[i] != u.phase[0]) return -1;
  return u.phase.empty() ? -1 : u.phase[0];
}

}  // namespace

int IndependentLattice::site(int X, int Y, int Z) const {
  if (X < 0 || Y < 0 || Z < 0 || X > n || Y > n || Z > n) return -1;
  auto it = std::lower_bound(sites.begin(), sites.end(), std::array<int, 3>{X, Y, Z});
  return it != sites.end() && *it == std::array<int, 3>{X, Y, Z} ? static_cast<int>(it - sites.begin()) : -1;
}

long long IndependentLattice::theta_along(int a, int b) const {
  const int s = signed_link(*this, a, b);
  if (s == 0) throw std::logic_error("independent lattice: sites " + std::to_string(a) + " and " + std::to_string(b) + " are not neighbours");
  return along(theta, s);
}

IndependentLattice independent_lattice(long M, int nd) {
  if (nd < 2 || nd > kIndependentNdMax)
    throw std::invalid_argument("independent lattice: N_d = " + std::to_string(nd) + " is outside 2.." + std::to_string(kIndependentNdMax));
  if (M < 0) throw std::invalid_argument("independent lattice: M = " + std::to_string(M) + " is negative");
  IndependentLattice l;
  l.nd = nd;
  l.n = nd - 1;
  l.M = M;
  l.D = 12LL * l.n * l.n;
  for (int X = 0; X <= l.n; ++X)
    for (int Y = 0; Y <= l.n; ++Y)
      for (int Z = 0; Z <= l.n; ++Z)
        if (X == 0 || Y == 0 || Z == 0 || X == l.n || Y == l.n || Z == l.n) l.sites.push_back({X, Y, Z});
  const std::vector<std::array<int, 4>> squares = face_squares(l);
  std::map<std::pair<int, int>, int> link_of;
  for (const auto& sq : squares)
    for (int k = 0; k < 4; ++k) {
      const int a = std::min(sq[k], sq[(k + 1) % 4]), b = std::max(sq[k], sq[(k + 1) % 4]);
      if (link_of.emplace(std::make_pair(a, b), static_cast<int>(l.links.size())).second) l.links.push_back({a, b});
    }
  l.neighbours.assign(l.sites.size(), {});
  for (std::size_t e = 0; e < l.links.size(); ++e) {
    l.neighbours[static_cast<std::size_t>(l.links[e][0])].emplace_back(l.links[e][1], static_cast<int>(e) + 1);
    l.neighbours[static_cast<std::size_t>(l.links[e][1])].emplace_back(l.links[e][0], -static_cast<int>(e) - 1);
  }
  const std::size_t V = l.sites.size(), E = l.links.size(), F = squares.size();
  if (V + F != E + 2) throw std::logic_error("independent lattice: V - E + F is not 2");

  // Phase 0 on a breadth-first spanning tree; the other links unknown.
  std::vector<bool> known(E, false), reached(V, false);
  l.theta.assign(E, 0);
  std::deque<int> queue{0};
  reached[0] = true;
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    for (const auto& [j, s] : l.neighbours[static_cast<std::size_t>(i)])
      if (!reached[static_cast<std::size_t>(j)]) {
        reached[static_cast<std::size_t>(j)] = true;
        known[static_cast<std::size_t>(std::abs(s) - 1)] = true;
        queue.push_back(j);
      }
  }
  // The plaquettes of each link, and how many unknown sides each plaquette has.
  const long long flux = 4 * M;  // B/n^2 = M pi / (3 n^2) = 4M pi / D
  std::vector<std::vector<int>> plaquettes_of(E);
  std::vector<int> unknown(F, 0);
  auto side = [&](std::size_t p, int k) { return signed_link(l, squares[p][static_cast<std::size_t>(k)], squares[p][static_cast<std::size_t>((k + 1) % 4)]); };
  for (std::size_t p = 0; p < F; ++p)
    for (int k = 0; k < 4; ++k) {
      const std::size_t e = static_cast<std::size_t>(std::abs(side(p, k)) - 1);
      plaquettes_of[e].push_back(static_cast<int>(p));
      if (!known[e]) ++unknown[p];
    }
  std::deque<int> ready;
  for (std::size_t p = 0; p < F; ++p)
    if (unknown[p] == 1) ready.push_back(static_cast<int>(p));
  std::vector<bool> solved(F, false);
  std::size_t count = 0;
  while (!ready.empty()) {
    const std::size_t p = static_cast<std::size_t>(ready.front());
    ready.pop_front();
    if (solved[p] || unknown[p] != 1) continue;
    // The one unknown side gets what the plaquette's flux needs.
    long long sum = 0;
    int free_side = 0;
    for (int k = 0; k < 4; ++k) {
      const int s = side(p, k);
      if (known[static_cast<std::size_t>(std::abs(s) - 1)]) sum += along(l.theta, s);
      else free_side = s;
    }
    const std::size_t e = static_cast<std::size_t>(std::abs(free_side) - 1);
    const long long value = reduce(flux - sum, l.D);
    l.theta[e] = free_side > 0 ? value : reduce(-value, l.D);
    known[e] = true;
    solved[p] = true;
    ++count;
    for (int q : plaquettes_of[e])
      if (!solved[static_cast<std::size_t>(q)] && --unknown[static_cast<std::size_t>(q)] == 1) ready.push_back(q);
  }
  // One plaquette is left with every side known: it must carry the flux too (Dirac: 6B in 2 pi Z).
  if (count + 1 != F) throw std::logic_error("independent lattice: the co-tree is not a tree of the dual graph");
  for (std::size_t p = 0; p < F; ++p) {
    long long sum = 0;
    for (int k = 0; k < 4; ++k) sum += along(l.theta, side(p, k));
    if (reduce(sum - flux, l.D) != 0) throw std::logic_error("independent lattice: plaquette " + std::to_string(p) + " does not carry B/n^2");
  }
  return l;
}

ball::HermitianBallMatrix independent_hamiltonian(const IndependentLattice& l, ball::PhaseTable& phases) {
  if (phases.denominator() != l.D) throw std::invalid_argument("independent_hamiltonian: the phase table has another denominator");
  ball::HermitianBallMatrix h(static_cast<int>(l.sites.size()), phases.precision());
  const long scale = static_cast<long>(l.n) * l.n;
  for (std::size_t i = 0; i < l.sites.size(); ++i) h.add_diagonal(static_cast<int>(i), scale * static_cast<long>(l.neighbours[i].size()));
  // H_ij = -n^2 exp(-i pi theta_ij / D).
  for (std::size_t e = 0; e < l.links.size(); ++e) h.add_pair(l.links[e][0], l.links[e][1], -scale, -l.theta[e], phases);
  h.finish();
  return h;
}

std::vector<IndependentOperator> independent_operators(const IndependentLattice& l) {
  using Q = Quaternion<QSqrt2>;
  const QSqrt2 half(make_rational(1, 2)), half_sqrt2(Rational(0), make_rational(1, 2));
  const Q q4{half_sqrt2, QSqrt2(), QSqrt2(), half_sqrt2};  // (1 + k)/sqrt2: pi/2 about +z
  const Q q3{half, half, half, half};                      // (1 + i + j + k)/2: 2 pi/3 about (1,1,1)
  const long long D = l.D, minus_one = reduce(l.M * D, D);  // (-1)^M = exp(i pi M D / D)
  const int n = l.n;

  ball::PhasePermutation c4 = solve_phases(l, permutation(l, rotation_by_action(q4)));
  // The gauge-invariant form of the generator's rule for C4 (the file comment).
  if (n % 2 == 0) {
    const int centre = l.site(n / 2, n / 2, n);
    shift(c4, 3LL * n * n * l.M - c4.phase[static_cast<std::size_t>(centre)], D);
  } else {
    const int r = l.site((n + 1) / 2, (n - 1) / 2, n), rr = l.site((n + 1) / 2, (n + 1) / 2, n);
    if (c4.image[static_cast<std::size_t>(r)] != rr) throw std::logic_error("independent_operators: C4 does not rotate the central plaquette");
    const long long wanted = 3LL * n * n * l.M - l.M;  // pi M/4 - Phi/4 over pi/D
    shift(c4, wanted + l.theta_along(r, rr) - c4.phase[static_cast<std::size_t>(rr)], D);
  }
  ball::PhasePermutation c3 = solve_phases(l, permutation(l, rotation_by_action(q3)));
  // (C4 C3)^2 = exp(i pi a/D), C3^3 = exp(i pi b/D) for the constant 0; the constant c must give
  // 2c + a = 3c + b = M D (mod 2D), so c = a - b.
  const auto c43 = compose(c4, c3, D);
  const long long a = scalar_phase(compose(c43, c43, D)), b = scalar_phase(compose(c3, compose(c3, c3, D), D));
  if (a < 0 || b < 0) throw std::logic_error("independent_operators: (C4 C3)^2 or C3^3 is not a scalar");
  shift(c3, a - b, D);
  const auto c4c4 = compose(c4, c4, D);
  if (scalar_phase(compose(c4c4, c4c4, D)) != minus_one || scalar_phase(compose(c3, compose(c3, c3, D), D)) != minus_one ||
      scalar_phase(compose(compose(c4, c3, D), compose(c4, c3, D), D)) != minus_one)
    throw std::logic_error("independent_operators: the relations C4^4 = C3^3 = (C4 C3)^2 = (-1)^M fail");

  // The group by closure: products with the generators until nothing new appears.
  std::vector<IndependentOperator> out;
  std::map<std::string, std::size_t> index;
  auto add = [&](const Q& q, ball::PhasePermutation u) {
    if (index.emplace(to_string(q), out.size()).second) out.push_back({q, std::move(u)});
  };
  ball::PhasePermutation identity;
  identity.image.resize(l.sites.size());
  identity.phase.assign(l.sites.size(), 0);
  for (std::size_t i = 0; i < l.sites.size(); ++i) identity.image[i] = static_cast<int>(i);
  add(Q{QSqrt2(1), QSqrt2(), QSqrt2(), QSqrt2()}, identity);
  for (std::size_t k = 0; k < out.size(); ++k) {
    const IndependentOperator g = out[k];
    add(g.q * q4, compose(g.u, c4, D));
    add(g.q * q3, compose(g.u, c3, D));
  }
  if (out.size() != 48) throw std::logic_error("independent_operators: the generators give " + std::to_string(out.size()) + " elements, not 48");
  const auto minus = index.find(to_string(Q{QSqrt2(-1), QSqrt2(), QSqrt2(), QSqrt2()}));
  if (minus == index.end() || scalar_phase(out[minus->second].u) != minus_one)
    throw std::logic_error("independent_operators: U(-1) is not (-1)^M");
  return out;
}

}  // namespace cubemono::checker
