// T, 2T, I and 2I by closure, their class names, and their element lists as the literature writes them.
#include "cubemono/group/polyhedral_groups.h"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "cubemono/group/class_naming.h"

namespace cubemono {

namespace {

using F = GoldenField;

const std::vector<std::string> kNames2T = {"E", "Ebar", "6C2", "4C3", "4C3^2", "4C3bar", "4C3^2bar"};
const std::vector<std::string> kNamesT = {"E", "3C2", "4C3", "4C3^2"};
const std::vector<std::string> kNames2I = {"E", "Ebar", "12C5", "12C5bar", "12C5^2", "12C5^2bar", "20C3", "20C3bar", "30C2"};
const std::vector<std::string> kNamesI = {"E", "12C5", "12C5^2", "20C3", "15C2"};

F half(const F& x) { return x / F(2); }

PolyhedralGroup binary_group(const std::string& name, const std::vector<GoldenQuat>& generators, const std::vector<std::string>& order,
                             std::string (*class_name)(const GoldenQuat&)) {
  const GoldenQuat one{F(1), F(0), F(0), F(0)};
  auto [elements, table] = generate_by_closure(one, generators, [](const GoldenQuat& a, const GoldenQuat& b) { return a * b; }, 1000);
  PolyhedralGroup g;
  g.name = name;
  g.table = std::move(table);
  g.lifts = std::move(elements);
  std::vector<std::string> names;
  for (const GoldenQuat& q : g.lifts) {
    g.rotations.push_back(golden_rotation_matrix(q));
    names.push_back(class_name(q));
  }
  name_classes(g, order, names);
  return g;
}

// The image of a binary group in SO(3), by closure of its generators' rotations; each element's
// lift found among the binary group's.
PolyhedralGroup rotation_group(const std::string& name, const PolyhedralGroup& binary, const std::vector<GoldenQuat>& generators,
                               const std::vector<std::string>& order, std::string (*class_name)(const GoldenRotation&)) {
  std::vector<GoldenRotation> gens;
  for (const GoldenQuat& q : generators) gens.push_back(golden_rotation_matrix(q));
  auto [elements, table] = generate_by_closure(GoldenRotation::identity(3), gens,
                                               [](const GoldenRotation& a, const GoldenRotation& b) { return a * b; }, 1000);
  PolyhedralGroup g;
  g.name = name;
  g.table = std::move(table);
  g.rotations = std::move(elements);
  std::vector<std::string> names;
  for (const GoldenRotation& r : g.rotations) {
    auto it = std::find(binary.rotations.begin(), binary.rotations.end(), r);
    if (it == binary.rotations.end()) throw std::logic_error(name + ": a rotation has no lift in " + binary.name);
    g.lifts.push_back(binary.lifts[static_cast<std::size_t>(it - binary.rotations.begin())]);
    names.push_back(class_name(r));
  }
  name_classes(g, order, names);
  return g;
}

// Whether the rational number x (an entry of T's rotations or 2T's lifts) is positive.
bool positive(const F& x) {
  if (!x.is_rational()) throw std::logic_error("polyhedral groups: an irrational value where a rational one was expected");
  return x.coefficients()[0] > 0;
}

// For the 2 pi/3 rotations of T: whether the axis about which R turns by +2 pi/3 points to a
// vertex of the tetrahedron (the product of its coordinates' signs is +1). The axis is
// (R32 - R23, R13 - R31, R21 - R12) / (2 sin theta), sin(2 pi/3) > 0.
bool turns_about_vertex(const GoldenRotation& r) {
  const F a = r(2, 1) - r(1, 2), b = r(0, 2) - r(2, 0), c = r(1, 0) - r(0, 1);
  return positive(a * b * c);
}

}  // namespace

GoldenQuat golden_generator_q3() { return {half(F(1)), half(F(1)), half(F(1)), half(F(1))}; }

GoldenQuat generator_q5() {
  const F phi = F::golden_ratio();
  return {half(phi), half(F(1)), half(F(1) / phi), F(0)};
}

GoldenRotation golden_rotation_matrix(const GoldenQuat& q) {
  const F &w = q.w, &x = q.x, &y = q.y, &z = q.z;
  const F one(1), two(2);
  const F e[3][3] = {{one - two * (y * y + z * z), two * (x * y - z * w), two * (x * z + y * w)},
                     {two * (x * y + z * w), one - two * (x * x + z * z), two * (y * z - x * w)},
                     {two * (x * z - y * w), two * (y * z + x * w), one - two * (x * x + y * y)}};
  GoldenRotation r(3, 3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(static_cast<std::size_t>(i), static_cast<std::size_t>(j)) = e[i][j];
  return r;
}

std::string class_name_2T(const GoldenQuat& q) {
  if (q.w == F(1)) return "E";
  if (q.w == F(-1)) return "Ebar";
  if (q.w.is_zero()) return "6C2";
  if (q.w == half(F(1)) || q.w == half(F(-1))) {
    // R(q) turns by 2 arccos(w) about v: 2 pi/3 (w = 1/2) or 4 pi/3 (w = -1/2), and about a vertex
    // exactly when the product of v's signs is +1.
    const bool vertex = positive(q.x * q.y * q.z);
    const bool c3 = (q.w == half(F(1))) == vertex;  // R(q) is 2 pi/3 about a vertex
    return std::string(c3 ? "4C3" : "4C3^2") + (q.w == half(F(1)) ? "" : "bar");
  }
  return "?";
}

std::string class_name_T(const GoldenRotation& r) {
  const F tr = r.trace();
  if (tr == F(3)) return "E";
  if (tr == F(-1)) return "3C2";
  if (tr.is_zero()) return turns_about_vertex(r) ? "4C3" : "4C3^2";
  return "?";
}

std::string class_name_2I(const GoldenQuat& q) {
  const F phi = F::golden_ratio(), w = q.w;
  if (w == F(1)) return "E";
  if (w == F(-1)) return "Ebar";
  if (w == half(phi)) return "12C5";   // cos(pi/5): R turns by 2 pi/5
  if (w == -half(phi)) return "12C5bar";
  if (w == half(phi - F(1))) return "12C5^2";  // cos(2 pi/5) = 1/(2 phi): 4 pi/5
  if (w == -half(phi - F(1))) return "12C5^2bar";
  if (w == half(F(1))) return "20C3";
  if (w == half(F(-1))) return "20C3bar";
  if (w.is_zero()) return "30C2";
  return "?";
}

std::string class_name_I(const GoldenRotation& r) {
  const F tr = r.trace(), phi = F::golden_ratio();
  if (tr == F(3)) return "E";
  if (tr == phi) return "12C5";            // 1 + 2 cos(2 pi/5)
  if (tr == F(1) - phi) return "12C5^2";   // 1 + 2 cos(4 pi/5) = -1/phi
  if (tr.is_zero()) return "20C3";
  if (tr == F(-1)) return "15C2";
  return "?";
}

PolyhedralGroup binary_tetrahedral_group() {
  return binary_group("2T", {golden_generator_q3(), GoldenQuat{F(0), F(1), F(0), F(0)}}, kNames2T, class_name_2T);
}

PolyhedralGroup tetrahedral_group() {
  return rotation_group("T", binary_tetrahedral_group(), {golden_generator_q3(), GoldenQuat{F(0), F(1), F(0), F(0)}}, kNamesT,
                        class_name_T);
}

PolyhedralGroup binary_icosahedral_group() { return binary_group("2I", {golden_generator_q3(), generator_q5()}, kNames2I, class_name_2I); }

PolyhedralGroup icosahedral_group() {
  return rotation_group("I", binary_icosahedral_group(), {golden_generator_q3(), generator_q5()}, kNamesI, class_name_I);
}

std::vector<GoldenQuat> hurwitz_units() {
  std::vector<GoldenQuat> out;
  for (int axis = 0; axis < 4; ++axis)
    for (int s : {1, -1}) {
      std::array<F, 4> c{F(0), F(0), F(0), F(0)};
      c[static_cast<std::size_t>(axis)] = F(s);
      out.push_back({c[0], c[1], c[2], c[3]});
    }
  for (int signs = 0; signs < 16; ++signs) {
    auto sign = [&](int bit) { return (signs >> bit) & 1 ? F(-1) : F(1); };
    out.push_back({half(sign(0)), half(sign(1)), half(sign(2)), half(sign(3))});
  }
  return out;
}

std::vector<GoldenQuat> icosians() {
  std::vector<GoldenQuat> out = hurwitz_units();
  const F phi = F::golden_ratio();
  const std::array<F, 4> base{F(0), half(F(1)), half(phi), half(F(1) / phi)};
  // The even permutations of four positions: those with an even number of inversions.
  std::array<int, 4> p{0, 1, 2, 3};
  do {
    int inversions = 0;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) inversions += p[static_cast<std::size_t>(a)] > p[static_cast<std::size_t>(b)] ? 1 : 0;
    if (inversions % 2 != 0) continue;
    // Signs on the three non-zero entries (positions 1, 2, 3 of base).
    for (int signs = 0; signs < 8; ++signs) {
      std::array<F, 4> v;
      for (std::size_t k = 0; k < 4; ++k) {
        const int from = p[k];
        const bool negative = from > 0 && ((signs >> (from - 1)) & 1);
        v[k] = negative ? -base[static_cast<std::size_t>(from)] : base[static_cast<std::size_t>(from)];
      }
      out.push_back({v[0], v[1], v[2], v[3]});
    }
  } while (std::next_permutation(p.begin(), p.end()));
  return out;
}

const PolyhedralGroup& polyhedral_group_named(const std::string& name) {
  static const PolyhedralGroup t = tetrahedral_group(), two_t = binary_tetrahedral_group(), i = icosahedral_group(),
                               two_i = binary_icosahedral_group();
  if (name == "T") return t;
  if (name == "2T") return two_t;
  if (name == "I") return i;
  if (name == "2I") return two_i;
  throw std::invalid_argument("unknown polyhedral group '" + name + "' (T, 2T, I or 2I)");
}

Rational rational_value(const GoldenField& x) {
  if (!x.is_rational()) throw std::logic_error("a value of T or 2T is irrational: " + to_string(x));
  return x.rational_part();
}

}  // namespace cubemono
