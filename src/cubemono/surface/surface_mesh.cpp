#include "cubemono/surface/surface_mesh.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <map>
#include <stdexcept>

namespace cubemono {

namespace {

using Key = std::vector<std::pair<int, int>>;

// The key of the point with weights w[k] on the face's vertices (zero weights left out).
Key point_key(const std::vector<int>& face, std::initializer_list<int> w) {
  Key key;
  std::size_t k = 0;
  for (int weight : w) {
    if (weight > 0) key.push_back({face[k], weight});
    ++k;
  }
  std::sort(key.begin(), key.end());
  return key;
}

// A square face's site (i, j): i along V0 -> V1, j along V0 -> V3, bilinear weights over n^2.
Key square_key(const std::vector<int>& face, int n, int i, int j) {
  return point_key(face, {(n - i) * (n - j), i * (n - j), i * j, (n - i) * j});
}

}  // namespace

std::size_t surface_mesh_site_count(const Polyhedron& solid, int nd) {
  const std::size_t n = static_cast<std::size_t>(nd - 1), s = solid.face_size();
  // V = E - F + 2 with F = faces n^2 and E = s F / 2.
  return solid.faces.size() * n * n * (s - 2) / 2 + 2;
}

int SurfaceMesh::site_of(const std::vector<std::pair<int, int>>& key) const {
  auto it = std::lower_bound(sites_by_key.begin(), sites_by_key.end(), key,
                             [this](int site, const Key& k) { return keys[static_cast<std::size_t>(site)] < k; });
  return it != sites_by_key.end() && keys[static_cast<std::size_t>(*it)] == key ? *it : -1;
}

std::vector<std::vector<std::pair<int, int>>> SurfaceMesh::neighbours() const {
  std::vector<std::vector<std::pair<int, int>>> out(keys.size());
  for (std::size_t e = 0; e < links.size(); ++e) {
    out[static_cast<std::size_t>(links[e][0])].push_back({links[e][1], static_cast<int>(e)});
    out[static_cast<std::size_t>(links[e][1])].push_back({links[e][0], static_cast<int>(e)});
  }
  return out;
}

std::pair<int, int> SurfaceMesh::link_of(int a, int b) const {
  const std::array<int, 2> key{std::min(a, b), std::max(a, b)};
  auto it = std::lower_bound(links.begin(), links.end(), key);
  if (a == b || it == links.end() || *it != key) return {-1, 0};
  return {static_cast<int>(it - links.begin()), a < b ? 1 : -1};
}

std::vector<int> SurfaceMesh::permute_sites(const std::vector<int>& vertex_permutation) const {
  std::vector<int> image(keys.size());
  Key moved;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    moved.clear();
    for (const auto& [v, w] : keys[i]) moved.push_back({vertex_permutation[static_cast<std::size_t>(v)], w});
    std::sort(moved.begin(), moved.end());
    image[i] = site_of(moved);
    if (image[i] < 0) throw std::logic_error("surface_mesh: a rotation maps a site off the mesh");
  }
  return image;
}

std::array<double, 3> SurfaceMesh::position(int site) const {
  std::array<double, 3> p{0, 0, 0};
  const double scale = 1.0 / (weight_total() * std::sqrt(solid->edge_length_squared.get_d()));
  for (const auto& [v, w] : keys[static_cast<std::size_t>(site)])
    for (std::size_t k = 0; k < 3; ++k) p[k] += w * solid->vertices[static_cast<std::size_t>(v)][k].to_complex().real() * scale;
  return p;
}

SurfaceMesh surface_mesh(std::shared_ptr<const Polyhedron> solid, int nd) {
  if (!solid) throw std::invalid_argument("surface_mesh: no solid");
  if (nd < 2 || nd > kMaxSurfaceNd)
    throw std::invalid_argument("N_d = " + std::to_string(nd) + " is outside 2.." + std::to_string(kMaxSurfaceNd));
  if (solid->face_size() != 3 && solid->face_size() != 4)
    throw std::invalid_argument("the " + solid->name + " has faces of " + std::to_string(solid->face_size()) +
                                " edges: surface_mesh meshes triangle and square faces");
  SurfaceMesh m;
  m.solid = solid;
  m.nd = nd;
  m.n = nd - 1;
  m.plaquette_size = static_cast<int>(solid->face_size());
  const int n = m.n;
  const bool squares = m.plaquette_size == 4;

  // Sites in canonical order; a sorted table of keys for the lookups below.
  std::map<Key, int> index;
  auto add = [&](Key key, std::size_t f) {
    if (index.emplace(key, static_cast<int>(m.keys.size())).second) {
      m.keys.push_back(std::move(key));
      m.home_face.push_back(static_cast<int>(f));
    }
  };
  for (std::size_t f = 0; f < solid->faces.size(); ++f) {
    const auto& face = solid->faces[f];
    if (squares) {
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) add(square_key(face, n, i, j), f);
    } else {
      for (int b = 0; b <= n; ++b)
        for (int c = 0; c <= n - b; ++c) add(point_key(face, {n - b - c, b, c}), f);
    }
  }
  m.sites_by_key.reserve(index.size());
  for (const auto& entry : index) m.sites_by_key.push_back(entry.second);
  index.clear();

  // Plaquettes per face: the squares, or the up triangles then the down triangles.
  for (std::size_t f = 0; f < solid->faces.size(); ++f) {
    const auto& face = solid->faces[f];
    if (squares) {
      auto site = [&](int i, int j) { return m.site_of(square_key(face, n, i, j)); };
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          m.plaquettes.push_back({site(i, j), site(i + 1, j), site(i + 1, j + 1), site(i, j + 1)});
          m.plaquette_face.push_back(static_cast<int>(f));
        }
      continue;
    }
    auto site = [&](int a, int b, int c) { return m.site_of(point_key(face, {a, b, c})); };
    for (int b = 0; b <= n - 1; ++b)
      for (int c = 0; c <= n - 1 - b; ++c) {
        const int a = n - 1 - b - c;
        m.plaquettes.push_back({site(a + 1, b, c), site(a, b + 1, c), site(a, b, c + 1), -1});
        m.plaquette_face.push_back(static_cast<int>(f));
      }
    for (int b = 0; b <= n - 2; ++b)
      for (int c = 0; c <= n - 2 - b; ++c) {
        const int a = n - 2 - b - c;
        m.plaquettes.push_back({site(a + 1, b + 1, c), site(a, b + 1, c + 1), site(a + 1, b, c + 1), -1});
        m.plaquette_face.push_back(static_cast<int>(f));
      }
  }

  // Links and plaquette counts from the plaquettes.
  const int s = m.plaquette_size;
  m.plaquettes_at.assign(m.keys.size(), 0);
  std::vector<std::array<int, 2>> links;
  links.reserve(static_cast<std::size_t>(s) * m.plaquettes.size());
  for (const auto& p : m.plaquettes)
    for (int k = 0; k < s; ++k) {
      ++m.plaquettes_at[static_cast<std::size_t>(p[k])];
      links.push_back({std::min(p[k], p[(k + 1) % s]), std::max(p[k], p[(k + 1) % s])});
    }
  std::sort(links.begin(), links.end());
  links.erase(std::unique(links.begin(), links.end()), links.end());
  m.links = std::move(links);

  // The group on sites, through the vertex permutations.
  for (const auto& perm : solid->vertex_permutations) m.site_permutations.push_back(m.permute_sites(perm));
  return m;
}

CheckList mesh_checks(const SurfaceMesh& m) {
  CheckList list;
  const long V = static_cast<long>(m.site_count()), E = static_cast<long>(m.links.size()), F = static_cast<long>(m.plaquettes.size());
  const long faces = static_cast<long>(m.solid->faces.size()), n = m.n, s = m.plaquette_size;
  list.add(V - E + F == 2, "Euler characteristic V - E + F = 2 of the mesh",
           std::to_string(V) + " - " + std::to_string(E) + " + " + std::to_string(F));
  const std::string ss = std::to_string(s);
  list.add(F == faces * n * n && E == s * faces * n * n / 2 && V == faces * n * n * (s - 2) / 2 + 2,
           "F n^2 plaquettes, " + ss + " F n^2 / 2 links, " + (s == 3 ? std::string("F n^2 / 2") : std::string("F n^2")) + " + 2 sites",
           "counts " + std::to_string(F) + ", " + std::to_string(E) + ", " + std::to_string(V));

  std::vector<int> degree(m.site_count(), 0);
  for (const auto& l : m.links) ++degree[l[0]], ++degree[l[1]];
  const int valence = m.solid->vertex_valence();
  const int flat = 2 * m.plaquette_size / (m.plaquette_size - 2);  // s-gons meeting at a flat site: 6 triangles, 4 squares
  std::string bad;
  long corners = 0;
  for (long i = 0; i < V && bad.empty(); ++i) {
    const bool corner = m.keys[i].size() == 1;
    corners += corner;
    const int expected = corner ? valence : flat;
    if (degree[i] != expected || m.plaquettes_at[i] != expected)
      bad = "site " + std::to_string(i) + " has " + std::to_string(degree[i]) + " neighbours and " + std::to_string(m.plaquettes_at[i]) +
            " plaquettes, not " + std::to_string(expected);
  }
  const std::string fs = std::to_string(flat);
  list.add(check_from_failure(fs + " neighbours and " + fs + " plaquettes at every site but the " + std::to_string(m.solid->vertices.size()) +
                                  " solid vertices, which have " + std::to_string(valence),
                              bad.empty() && corners != static_cast<long>(m.solid->vertices.size()) ? "wrong corner count" : bad));

  std::map<std::pair<int, int>, int> directed;
  for (const auto& p : m.plaquettes)
    for (int k = 0; k < s; ++k) ++directed[{p[k], p[(k + 1) % s]}];
  bool paired = static_cast<long>(directed.size()) == 2 * E;
  for (const auto& [edge, count] : directed)
    if (count != 1 || !directed.count({edge.second, edge.first})) paired = false;
  list.add(paired, "every link in exactly two plaquettes, traversed oppositely (one outward orientation)",
           "a link is not shared by two oppositely oriented plaquettes");

  const FiniteGroup& g = m.solid->group_table;
  std::string broken;
  for (int a = 0; a < static_cast<int>(g.order()) && broken.empty(); ++a)
    for (int b = 0; b < static_cast<int>(g.order()) && broken.empty(); ++b) {
      const auto& ab = m.site_permutations[g.multiply(a, b)];
      for (long i = 0; i < V; ++i)
        if (ab[i] != m.site_permutations[a][m.site_permutations[b][i]]) {
          broken = "perm(g h) != perm(g) perm(h) at site " + std::to_string(i);
          break;
        }
    }
  list.add(check_from_failure("the site permutations a homomorphism of " + m.solid->group + " (all " +
                                  std::to_string(g.order() * g.order()) + " pairs)",
                              broken));
  return list;
}

}  // namespace cubemono
