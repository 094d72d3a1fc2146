#include "cubemono/surface/polyhedron.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>

#include "cubemono/group/cube_groups.h"

namespace cubemono {

namespace {

ExactPoint point(const GoldenField& x, const GoldenField& y, const GoldenField& z) { return {x, y, z}; }
ExactPoint minus(const ExactPoint& a, const ExactPoint& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
ExactPoint cross(const ExactPoint& a, const ExactPoint& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
GoldenField dot(const ExactPoint& a, const ExactPoint& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
ExactPoint apply(const GoldenRotation& r, const ExactPoint& v) {
  ExactPoint out{GoldenField(0), GoldenField(0), GoldenField(0)};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) out[i] += r(i, j) * v[j];
  return out;
}

std::vector<ExactPoint> solid_vertices(const std::string& name) {
  const GoldenField o(0), one(1), m(-1), phi = GoldenField::golden_ratio();
  std::vector<ExactPoint> v;
  if (name == "tetrahedron") return {point(one, one, one), point(one, m, m), point(m, one, m), point(m, m, one)};
  if (name == "cube") {
    for (int s = 0; s < 8; ++s) v.push_back(point(s & 1 ? m : one, s & 2 ? m : one, s & 4 ? m : one));
    return v;
  }
  if (name == "octahedron") {
    for (int axis = 0; axis < 3; ++axis)
      for (const GoldenField& s : {one, m}) {
        ExactPoint p{o, o, o};
        p[static_cast<std::size_t>(axis)] = s;
        v.push_back(p);
      }
    return v;
  }
  // icosahedron: the cyclic permutations of (+-phi, +-1, 0)
  for (int shift = 0; shift < 3; ++shift)
    for (const GoldenField& a : {phi, -phi})
      for (const GoldenField& b : {one, m}) {
        ExactPoint p{o, o, o};
        p[static_cast<std::size_t>(shift)] = a;
        p[static_cast<std::size_t>((shift + 1) % 3)] = b;
        v.push_back(p);
      }
  return v;
}

std::string solid_group(const std::string& name) {
  if (name == "tetrahedron") return "T";
  if (name == "icosahedron") return "I";
  return "O";
}

// The rotation group's table and matrices over the golden field (O's are rational).
void attach_group(Polyhedron& p) {
  if (p.group == "O") {
    const CubeGroup& o = cached_octahedral();
    p.group_table = o.table;
    for (const RotationMatrix& r : o.rotations) p.rotations.push_back(golden_rotation(r));
    return;
  }
  const PolyhedralGroup& g = polyhedral_group_named(p.group);
  p.group_table = g.table;
  p.rotations = g.rotations;
}

// The faces: the supporting planes through two consecutive edges a-b-c, each face's vertices
// those on the plane, walked around its edge cycle and oriented by the outward normal.
std::vector<std::vector<int>> solid_faces(const std::vector<ExactPoint>& v, const std::vector<std::vector<int>>& adjacent) {
  const int nv = static_cast<int>(v.size());
  std::set<std::vector<int>> seen;
  std::vector<std::vector<int>> faces;
  for (int a = 0; a < nv; ++a)
    for (int b : adjacent[a])
      for (int c : adjacent[b]) {
        if (c == a) continue;
        const ExactPoint normal = cross(minus(v[b], v[a]), minus(v[c], v[a]));
        std::vector<int> on;
        int side = 0;
        bool supporting = true;
        for (int w = 0; w < nv && supporting; ++w) {
          const int s = real_sign(dot(normal, minus(v[w], v[a])));
          if (s == 0) on.push_back(w);
          else if (side == 0) side = s;
          else if (s != side) supporting = false;
        }
        if (!supporting || !seen.insert(on).second) continue;
        // Walk the cycle from the smallest vertex through face neighbours.
        std::vector<int> cycle{on.front()};
        std::set<int> in(on.begin(), on.end());
        while (cycle.size() < on.size()) {
          const int last = cycle.back();
          int next = -1;
          for (int w : adjacent[last])
            if (in.count(w) && std::find(cycle.begin(), cycle.end(), w) == cycle.end()) { next = w; break; }
          if (next < 0) throw std::logic_error("platonic_solid: a face's vertices do not form a cycle of edges");
          cycle.push_back(next);
        }
        const ExactPoint n = cross(minus(v[cycle[1]], v[cycle[0]]), minus(v[cycle[2]], v[cycle[0]]));
        if (real_sign(dot(n, v[cycle[0]])) < 0) std::reverse(cycle.begin() + 1, cycle.end());
        faces.push_back(cycle);
      }
  std::sort(faces.begin(), faces.end());
  return faces;
}

}  // namespace

const std::vector<std::string>& surface_names() {
  static const std::vector<std::string> names{"tetrahedron", "cube", "octahedron", "icosahedron"};
  return names;
}

int real_sign(const GoldenField& x) {
  const GoldenField conjugate = x.galois(2);
  const Rational a = rational_value((x + conjugate) / GoldenField(2));
  const Rational b = rational_value((x - conjugate) / (GoldenField(2) * GoldenField::sqrt5()));
  // x = a + b sqrt5: compare a^2 with 5 b^2 when the signs of a and b differ.
  const int sa = sgn(a), sb = sgn(b);
  if (sa == sb || sb == 0) return sa;
  if (sa == 0) return sb;
  const Rational diff = a * a - 5 * b * b;
  return sgn(diff) * sa;  // |a| > |b| sqrt5 decides
}

std::vector<int> vertex_permutation(const Polyhedron& p, const GoldenRotation& r) {
  const std::size_t nv = p.vertices.size();
  std::vector<int> perm(nv, -1);
  for (std::size_t v = 0; v < nv; ++v) {
    const ExactPoint image = apply(r, p.vertices[v]);
    for (std::size_t w = 0; w < nv; ++w)
      if (image == p.vertices[w]) perm[v] = static_cast<int>(w);
    if (perm[v] < 0) throw std::logic_error("vertex_permutation: a rotation does not map the " + p.name + " to itself");
  }
  return perm;
}

GoldenRotation golden_rotation(const Matrix<Rational>& r) {
  GoldenRotation g(3, 3);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) g(i, j) = GoldenField(r(i, j));
  return g;
}

int Polyhedron::vertex_valence() const {
  int count = 0;
  for (const auto& f : faces) count += static_cast<int>(std::count(f.begin(), f.end(), 0));
  return count;
}

Polyhedron platonic_solid(const std::string& name) {
  const auto& names = surface_names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw std::invalid_argument("surface '" + name + "' is not tetrahedron, cube, octahedron or icosahedron");
  Polyhedron p;
  p.name = name;
  p.group = solid_group(name);
  p.vertices = solid_vertices(name);
  const int nv = static_cast<int>(p.vertices.size());

  // Edges: the pairs at the smallest distance.
  std::vector<std::vector<GoldenField>> d2(nv, std::vector<GoldenField>(nv, GoldenField(0)));
  GoldenField smallest(0);
  bool have = false;
  for (int a = 0; a < nv; ++a)
    for (int b = 0; b < nv; ++b) {
      const ExactPoint diff = minus(p.vertices[a], p.vertices[b]);
      d2[a][b] = dot(diff, diff);
      if (a != b && (!have || real_sign(d2[a][b] - smallest) < 0)) smallest = d2[a][b], have = true;
    }
  p.edge_length_squared = rational_value(smallest);
  std::vector<std::vector<int>> adjacent(nv);
  for (int a = 0; a < nv; ++a)
    for (int b = 0; b < nv; ++b)
      if (a != b && d2[a][b] == smallest) {
        adjacent[a].push_back(b);
        if (a < b) p.edges.push_back({a, b});
      }
  p.faces = solid_faces(p.vertices, adjacent);

  attach_group(p);
  for (const GoldenRotation& r : p.rotations) p.vertex_permutations.push_back(vertex_permutation(p, r));
  return p;
}

std::shared_ptr<const Polyhedron> cached_platonic_solid(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const Polyhedron>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, std::make_shared<const Polyhedron>(platonic_solid(name))).first;
  return it->second;
}

CheckList polyhedron_checks(const Polyhedron& p) {
  CheckList list;
  const long V = static_cast<long>(p.vertices.size()), E = static_cast<long>(p.edges.size()), F = static_cast<long>(p.faces.size());
  list.add(make_check(V - E + F == 2, "Euler characteristic V - E + F = 2 of the " + p.name,
                            std::to_string(V) + " - " + std::to_string(E) + " + " + std::to_string(F)));

  // Every directed edge of a face appears once, and its reverse in exactly one other face.
  std::map<std::pair<int, int>, int> directed;
  bool regular = true;
  for (const auto& f : p.faces) {
    for (std::size_t k = 0; k < f.size(); ++k) {
      const int a = f[k], b = f[(k + 1) % f.size()];
      ++directed[{a, b}];
      const ExactPoint diff = minus(p.vertices[a], p.vertices[b]);
      if (dot(diff, diff) != GoldenField(p.edge_length_squared)) regular = false;
    }
    if (f.size() != p.face_size()) regular = false;
  }
  bool paired = directed.size() == 2 * p.edges.size();
  for (const auto& [edge, count] : directed)
    if (count != 1 || !directed.count({edge.second, edge.first})) paired = false;
  list.add(make_check(regular, "every face a polygon of " + std::to_string(p.face_size()) + " edges of the edge length",
                            "a face edge differs"));
  list.add(make_check(paired, "every edge in exactly two faces, traversed oppositely (outward orientation)",
                            "an edge is not shared by two oppositely oriented faces"));

  bool permutations = true;
  for (const auto& perm : p.vertex_permutations) {
    std::vector<int> sorted = perm;
    std::sort(sorted.begin(), sorted.end());
    for (long v = 0; v < V; ++v)
      if (sorted[v] != v) permutations = false;
  }
  list.add(make_check(permutations && p.vertex_permutations.size() == p.group_table.order(),
                            "each of the " + std::to_string(p.group_table.order()) + " rotations of " + p.group + " permutes the vertices",
                            "a rotation is not a vertex permutation"));
  std::string broken;
  const int order = static_cast<int>(p.group_table.order());
  for (int g = 0; g < order && broken.empty(); ++g)
    for (int h = 0; h < order && broken.empty(); ++h) {
      const auto& gh = p.vertex_permutations[p.group_table.multiply(g, h)];
      for (long v = 0; v < V; ++v)
        if (gh[v] != p.vertex_permutations[g][p.vertex_permutations[h][v]])
          broken = "perm(g h) != perm(g) perm(h) at g = " + std::to_string(g) + ", h = " + std::to_string(h);
    }
  list.add(check_from_failure("the vertex permutations a homomorphism of " + p.group + " (all pairs)", broken));
  return list;
}

}  // namespace cubemono
