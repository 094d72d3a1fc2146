#include "cubemono/group/cube_groups.h"

#include "cubemono/group/class_naming.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <stdexcept>

namespace cubemono {

namespace {

const std::vector<std::string> kNames2O = {"E", "Ebar", "8C3", "8C3bar", "6C4", "6C4bar", "6C2", "12C2p"};
const std::vector<std::string> kNamesO = {"E", "8C3", "6C4", "3C2", "6C2p"};

}  // namespace

Quat generator_q4() {
  QSqrt2 h(Rational(0), make_rational(1, 2));  // 1/sqrt2 = sqrt2/2
  return {h, QSqrt2(), QSqrt2(), h};
}

Quat generator_q3() {
  QSqrt2 h(make_rational(1, 2));
  return {h, h, h, h};
}

RotationMatrix rotation_matrix(const Quat& q) {
  const QSqrt2 &w = q.w, &x = q.x, &y = q.y, &z = q.z;
  const QSqrt2 one(1), two(2);
  QSqrt2 e[3][3] = {{one - two * (y * y + z * z), two * (x * y - z * w), two * (x * z + y * w)},
                    {two * (x * y + z * w), one - two * (x * x + z * z), two * (y * z - x * w)},
                    {two * (x * z - y * w), two * (y * z + x * w), one - two * (x * x + y * y)}};
  RotationMatrix r(3, 3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (!e[i][j].is_rational()) throw std::domain_error("rotation_matrix: irrational entry " + to_string(e[i][j]));
      r(i, j) = e[i][j].rational_part();
    }
  return r;
}

std::string class_name_2O(const Quat& q) {
  const QSqrt2 tr = QSqrt2(2) * q.w;
  const QSqrt2 s2 = QSqrt2::sqrt2();
  if (tr == QSqrt2(2)) return "E";
  if (tr == QSqrt2(-2)) return "Ebar";
  if (tr == QSqrt2(1)) return "8C3";
  if (tr == QSqrt2(-1)) return "8C3bar";
  if (tr == s2) return "6C4";
  if (tr == -s2) return "6C4bar";
  if (tr.is_zero()) {
    int nonzero = !q.x.is_zero() + !q.y.is_zero() + !q.z.is_zero();
    return nonzero == 1 ? "6C2" : "12C2p";
  }
  return "?";
}

std::string class_name_O(const RotationMatrix& r) {
  Rational tr = r.trace();
  if (tr == 3) return "E";
  if (tr == 0) return "8C3";
  if (tr == 1) return "6C4";
  if (tr == -1) {
    bool diagonal = true;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (i != j && r(i, j) != 0) diagonal = false;
    return diagonal ? "3C2" : "6C2p";
  }
  return "?";
}

CubeGroup binary_octahedral_group() {
  const Quat one{QSqrt2(1), QSqrt2(), QSqrt2(), QSqrt2()};
  auto [elements, table] =
      generate_by_closure(one, {generator_q4(), generator_q3()}, [](const Quat& a, const Quat& b) { return a * b; }, 1000);
  CubeGroup g;
  g.name = "2O";
  g.table = table;
  g.lifts = elements;
  std::vector<std::string> names;
  for (const Quat& q : elements) {
    g.rotations.push_back(rotation_matrix(q));
    names.push_back(class_name_2O(q));
  }
  name_classes(g, kNames2O, names);
  return g;
}

CubeGroup octahedral_group() {
  const CubeGroup& two_o = cached_binary_octahedral();
  auto [elements, table] =
      generate_by_closure(RotationMatrix::identity(3), {rotation_matrix(generator_q4()), rotation_matrix(generator_q3())},
                          [](const RotationMatrix& a, const RotationMatrix& b) { return a * b; }, 1000);
  CubeGroup g;
  g.name = "O";
  g.table = table;
  g.rotations = elements;
  std::vector<std::string> names;
  for (const RotationMatrix& r : elements) {
    auto it = std::find(two_o.rotations.begin(), two_o.rotations.end(), r);
    if (it == two_o.rotations.end()) throw std::logic_error("O: a rotation has no lift in 2O");
    g.lifts.push_back(two_o.lifts[it - two_o.rotations.begin()]);
    names.push_back(class_name_O(r));
  }
  name_classes(g, kNamesO, names);
  return g;
}

const CubeGroup& cached_binary_octahedral() {
  static const CubeGroup g = binary_octahedral_group();
  return g;
}

const CubeGroup& cached_octahedral() {
  static const CubeGroup g = octahedral_group();
  return g;
}

int element_index(const CubeGroup& g, const Quat& q) {
  for (std::size_t e = 0; e < g.lifts.size(); ++e)
    if (g.lifts[e] == q) return static_cast<int>(e);
  return -1;
}

const CubeGroup& group_for_monopole(long M) { return M % 2 == 0 ? cached_octahedral() : cached_binary_octahedral(); }

const CubeGroup& group_named(const std::string& name) {
  if (name == "O") return cached_octahedral();
  if (name == "2O") return cached_binary_octahedral();
  throw std::invalid_argument("group '" + name + "' is not O or 2O");
}

namespace {
std::string check_covering_map_failure(const CubeGroup& two_o, const CubeGroup& o) {
  const std::size_t n = two_o.table.order();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b)
      if (two_o.rotations[two_o.table.multiply(a, b)] != two_o.rotations[a] * two_o.rotations[b])
        return "R(ab) != R(a)R(b) for elements " + std::to_string(a) + ", " + std::to_string(b);
  std::vector<Quat> kernel;
  for (std::size_t a = 0; a < n; ++a)
    if (two_o.rotations[a] == RotationMatrix::identity(3)) kernel.push_back(two_o.lifts[a]);
  const Quat one{QSqrt2(1), QSqrt2(), QSqrt2(), QSqrt2()};
  if (kernel.size() != 2 || kernel[0] != one || kernel[1] != -one) return "the kernel of R is not {+1, -1}";
  std::vector<int> z = centre(two_o.table);
  if (z.size() != 2) return "the centre of 2O does not have two elements";
  for (int e : z)
    if (two_o.lifts[e] != one && two_o.lifts[e] != -one) return "the centre of 2O is not {+1, -1}";
  for (const RotationMatrix& r : two_o.rotations)
    if (std::find(o.rotations.begin(), o.rotations.end(), r) == o.rotations.end()) return "O is not the image of 2O";
  if (o.table.order() * 2 != n) return "|2O| != 2|O|";
  return "";
}
}  // namespace

Check check_covering_map(const CubeGroup& two_o, const CubeGroup& o) {
  return check_from_failure("R: 2O -> O is a homomorphism onto O with kernel {+1, -1}", check_covering_map_failure(two_o, o));
}

}  // namespace cubemono
