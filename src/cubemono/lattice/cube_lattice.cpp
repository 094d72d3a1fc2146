#include "cubemono/lattice/cube_lattice.h"

#include <cstdlib>
#include <stdexcept>


#include "cubemono/exact/rational.h"

namespace cubemono {

namespace {

bool is_surface(int n, int X, int Y, int Z) {
  if (X < 0 || Y < 0 || Z < 0 || X > n || Y > n || Z > n) return false;
  return X == 0 || Y == 0 || Z == 0 || X == n || Y == n || Z == n;
}

// Outward normal axis and sign of each face, in the numbering of the header.
constexpr int kFaceAxis[6] = {2, 2, 1, 0, 1, 0};
constexpr int kFaceHigh[6] = {1, 0, 0, 1, 1, 0};  // 1: coordinate = n, 0: coordinate = 0


}  // namespace

bool on_face(const CubeLattice& l, const std::array<int, 3>& s, int face) {
  return s[kFaceAxis[face]] == (kFaceHigh[face] ? l.n : 0);
}

int CubeLattice::site_index(int X, int Y, int Z) const {
  if (!is_surface(n, X, Y, Z)) return -1;
  const int layer = (n + 1) * (n + 1), ring = 4 * n;
  if (Z == 0) return Y * (n + 1) + X;
  if (Z == n) return layer + (n - 1) * ring + Y * (n + 1) + X;
  int in_ring;
  if (Y == 0) in_ring = X;
  else if (Y == n) in_ring = (n + 1) + 2 * (n - 1) + X;
  else in_ring = (n + 1) + 2 * (Y - 1) + (X == n ? 1 : 0);
  return layer + (Z - 1) * ring + in_ring;
}

std::string range_message(long lo, long hi, const std::string& got) {
  return "must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + got;
}

void check_lattice_request(long M, long nd, long manifolds) {
  if (M < 0 || M > kMaxLatticeM) throw std::invalid_argument("M: " + range_message(0, kMaxLatticeM, std::to_string(M)));
  if (nd < 2 || nd > kMaxNd) throw std::invalid_argument("Nd: " + range_message(2, kMaxNd, std::to_string(nd)));
  if (manifolds < 1 || manifolds > kMaxManifolds)
    throw std::invalid_argument("manifolds: " + range_message(1, kMaxManifolds, std::to_string(manifolds)));
}

std::size_t cube_site_count(int nd) { return static_cast<std::size_t>(6L * nd * nd - 12L * nd + 8); }

CubeLattice cube_lattice(int nd) {
  if (nd < 2 || nd > kMaxNd)
    throw std::invalid_argument("cube_lattice: N_d must be in 2.." + std::to_string(kMaxNd) + ", got " + std::to_string(nd));
  CubeLattice l;
  l.nd = nd;
  l.n = nd - 1;
  const int n = l.n;
  // Sized up front (V = 6 N_d^2 - 12 N_d + 8, E = 12 n^2, F = 6 n^2): growing them by doubling
  // copies each and touches fresh memory several times over.
  l.sites.reserve(cube_site_count(nd));
  l.home_face.reserve(l.sites.capacity());
  l.links.reserve(12 * static_cast<std::size_t>(n) * n);
  l.link_axis.reserve(l.links.capacity());
  l.plaquettes.reserve(6 * static_cast<std::size_t>(n) * n);
  l.plaquette_face.reserve(l.plaquettes.capacity());
  for (int Z = 0; Z <= n; ++Z)
    for (int Y = 0; Y <= n; ++Y)
      for (int X = 0; X <= n; ++X)
        if (is_surface(n, X, Y, Z)) l.sites.push_back({X, Y, Z});
  for (std::size_t i = 0; i < l.sites.size(); ++i) {
    const auto& s = l.sites[i];
    if (l.site_index(s[0], s[1], s[2]) != static_cast<int>(i)) throw std::logic_error("cube_lattice: site order");
    int face = 0;
    while (!on_face(l, s, face)) ++face;
    l.home_face.push_back(face);
    for (int axis = 0; axis < 3; ++axis) {
      std::array<int, 3> t = s;
      ++t[axis];
      int j = l.site_index(t[0], t[1], t[2]);
      if (j < 0) continue;
      l.links.push_back({static_cast<int>(i), j});
      l.link_axis.push_back(axis);
    }
  }
  for (int face = 0; face < 6; ++face) {
    int k = kFaceAxis[face];
    int a = (k + 1) % 3, b = (k + 2) % 3;  // e_a x e_b = e_k
    for (int u = 0; u < n; ++u)
      for (int v = 0; v < n; ++v) {
        std::array<std::array<int, 3>, 4> corners;
        const int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
        for (int c = 0; c < 4; ++c) {
          corners[c][k] = kFaceHigh[face] ? n : 0;
          corners[c][a] = u + du[c];
          corners[c][b] = v + dv[c];
        }
        std::array<int, 4> p;
        for (int c = 0; c < 4; ++c) p[c] = l.site_index(corners[c][0], corners[c][1], corners[c][2]);
        if (!kFaceHigh[face]) std::swap(p[1], p[3]);  // inward e_k: reverse the circulation
        l.plaquettes.push_back(p);
        l.plaquette_face.push_back(face);
      }
  }
  return l;
}

LinkIndex::LinkIndex(const CubeLattice& l) : offset(l.sites.size() + 1, 0), entries(2 * l.links.size()) {
  for (const auto& link : l.links) {
    ++offset[link[0] + 1];
    ++offset[link[1] + 1];
  }
  for (std::size_t i = 0; i < l.sites.size(); ++i) offset[i + 1] += offset[i];
  std::vector<int> fill(offset.begin(), offset.end() - 1);
  for (std::size_t e = 0; e < l.links.size(); ++e) {
    const int s = static_cast<int>(e) + 1;
    entries[fill[l.links[e][0]]++] = {l.links[e][1], s};
    entries[fill[l.links[e][1]]++] = {l.links[e][0], -s};
  }
}

int LinkIndex::signed_link(int a, int b) const {
  for (const auto& [nb, s] : neighbours(a))
    if (nb == b) return s;
  return 0;
}

std::vector<int> coordination(const CubeLattice& l) {
  std::vector<int> deg(l.sites.size(), 0);
  for (const auto& e : l.links) {
    ++deg[e[0]];
    ++deg[e[1]];
  }
  return deg;
}

CheckList lattice_structure_checks(const CubeLattice& l) {
  CheckList lines;
  auto report = [&](bool ok, const std::string& what) { lines.add(ok, what); };
  const long nd = l.nd, n = l.n;
  const long V = static_cast<long>(l.sites.size()), E = static_cast<long>(l.links.size()),
             F = static_cast<long>(l.plaquettes.size());
  report(V == 6 * nd * nd - 12 * nd + 8, "sites: " + std::to_string(V) + " = 6 N_d^2 - 12 N_d + 8");
  report(E == 12 * n * n, "links: " + std::to_string(E) + " = 12 (N_d-1)^2");
  report(F == 6 * n * n, "plaquettes: " + std::to_string(F) + " = 6 (N_d-1)^2");
  report(V - E + F == 2, "Euler characteristic V - E + F = " + std::to_string(V - E + F) + " (sphere: 2)");
  std::vector<int> deg = coordination(l);
  long corners = 0;
  bool degrees = true;
  for (std::size_t i = 0; i < l.sites.size(); ++i) {
    const auto& s = l.sites[i];
    bool corner = (s[0] == 0 || s[0] == n) && (s[1] == 0 || s[1] == n) && (s[2] == 0 || s[2] == n);
    corners += corner ? 1 : 0;
    degrees = degrees && deg[i] == (corner ? 3 : 4);
  }
  report(degrees && corners == 8, "coordination 4 at every site except 3 at the 8 corners");
  // Each plaquette: consecutive corners one unit apart, and the circulation (d1 x d2) along the
  // outward normal of its face.
  bool plaquettes_ok = true;
  for (std::size_t p = 0; p < l.plaquettes.size(); ++p) {
    std::array<std::array<int, 3>, 4> c;
    for (int k = 0; k < 4; ++k) c[k] = l.sites[l.plaquettes[p][k]];
    for (int k = 0; k < 4; ++k) {
      int dist = 0;
      for (int a = 0; a < 3; ++a) dist += std::abs(c[(k + 1) % 4][a] - c[k][a]);
      plaquettes_ok = plaquettes_ok && dist == 1;
    }
    std::array<int, 3> d1, d2, cross;
    for (int a = 0; a < 3; ++a) {
      d1[a] = c[1][a] - c[0][a];
      d2[a] = c[2][a] - c[1][a];
    }
    cross = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]};
    int face = l.plaquette_face[p];
    int axis = kFaceAxis[face], outward = kFaceHigh[face] ? 1 : -1;
    plaquettes_ok = plaquettes_ok && cross[axis] == outward && cross[(axis + 1) % 3] == 0 && cross[(axis + 2) % 3] == 0;
  }
  report(plaquettes_ok, "every plaquette is a unit square oriented by the outward normal");
  return lines;
}

}  // namespace cubemono
