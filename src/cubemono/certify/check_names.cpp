// What binds a stored character table's names to the group: each class's name, from the geometry of
// its stored SU(2) representative, and its size, from conjugation in the group the representatives
// generate; each irrep's name, from characters recomputed here by their definitions:
//   A1 = 1; A2 = the sign of the permutation of the four body diagonals; T1 = tr R(q);
//   G1 = tr q = 2w (the SU(2) matrix); H = tr Sym^3 q = U_3(w) = 8w^3 - 4w;
//   T2 = A2 T1, G2 = A2 G1, E = T1^2 - 1 - T1 - T2 (T1 x T1 = A1 + E + T1 + T2).
// Swapped columns, swapped class names or renamed irreps then fail even though the orthogonality
// relations, which are blind to names, still hold.
#include "cubemono/certify/checker_support.h"

namespace cubemono::checker {

namespace {

// The axis of a cube rotation by the support of the quaternion's vector part.
enum class Axis { None, Face, Edge, Body, Other };

Axis axis_of(const Q& q) {
  const QSqrt2* v[3] = {&q.x, &q.y, &q.z};
  std::vector<QSqrt2> sizes;
  for (const QSqrt2* c : v)
    if (!c->is_zero()) sizes.push_back(c->sign() < 0 ? -*c : *c);
  for (const QSqrt2& s : sizes)
    if (s != sizes.front()) return Axis::Other;
  switch (sizes.size()) {
    case 0: return Axis::None;
    case 1: return Axis::Face;
    case 2: return Axis::Edge;
    default: return Axis::Body;
  }
}

// The class name that the representative's geometry gives (Tables I and II), or "" if none.
std::string class_name_of(const Q& q, bool binary) {
  const Axis a = axis_of(q);
  const QSqrt2 half(make_rational(1, 2)), r2(Rational(0), make_rational(1, 2));  // 1/2 and sqrt2/2
  const QSqrt2& w = q.w;
  if (a == Axis::None && w == QSqrt2(1)) return "E";
  if (a == Axis::None && w == QSqrt2(-1)) return binary ? "Ebar" : "E";
  if (a == Axis::Body && w == half) return "8C3";
  if (a == Axis::Body && w == -half) return binary ? "8C3bar" : "8C3";
  if (a == Axis::Face && w == r2) return "6C4";
  if (a == Axis::Face && w == -r2) return binary ? "6C4bar" : "6C4";
  if (a == Axis::Face && w.is_zero()) return binary ? "6C2" : "3C2";
  if (a == Axis::Edge && w.is_zero()) return binary ? "12C2p" : "6C2p";
  return "";
}

// The sign of the permutation that R induces on the four body diagonals (as lines).
long diagonal_sign(const Matrix<Rational>& r) {
  const int d[4][3] = {{1, 1, 1}, {1, 1, -1}, {1, -1, 1}, {-1, 1, 1}};
  int image[4];
  for (int k = 0; k < 4; ++k) {
    Rational v[3];
    for (int i = 0; i < 3; ++i) v[i] = r(i, 0) * d[k][0] + r(i, 1) * d[k][1] + r(i, 2) * d[k][2];
    image[k] = -1;
    for (int m = 0; m < 4; ++m) {
      bool plus = true, minus = true;
      for (int i = 0; i < 3; ++i) {
        plus = plus && v[i] == Rational(d[m][i]);
        minus = minus && v[i] == Rational(-d[m][i]);
      }
      if (plus || minus) image[k] = m;
    }
    if (image[k] < 0) throw std::invalid_argument("a representative does not permute the body diagonals");
  }
  long sign = 1;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      if (image[a] > image[b]) sign = -sign;
  return sign;
}

// The defining characters on one representative.
std::map<std::string, QSqrt2> defining_characters(const Q& q) {
  const Matrix<Rational> r = rotation_by_action(q);
  const QSqrt2 t1(r(0, 0) + r(1, 1) + r(2, 2));
  const QSqrt2 a2(diagonal_sign(r));
  const QSqrt2 g1 = QSqrt2(2) * q.w;
  const QSqrt2 h = QSqrt2(8) * q.w * q.w * q.w - QSqrt2(4) * q.w;
  return {{"A1", QSqrt2(1)}, {"A2", a2},      {"E", t1 * t1 - QSqrt2(1) - t1 - a2 * t1},
          {"T1", t1},        {"T2", a2 * t1}, {"G1", g1},
          {"G2", a2 * g1},   {"H", h}};
}

std::string key(const Q& q) { return to_string(q); }

// The group the representatives generate, by closure under the product.
std::vector<Q> generated(const std::vector<Q>& generators, std::size_t limit) {
  std::vector<Q> elements{{QSqrt2(1), QSqrt2(), QSqrt2(), QSqrt2()}};
  std::set<std::string> seen{key(elements.front())};
  for (std::size_t i = 0; i < elements.size(); ++i)
    for (const Q& g : generators) {
      Q p = elements[i] * g;
      if (seen.insert(key(p)).second) {
        if (elements.size() >= limit) throw std::invalid_argument("the representatives generate more than " + std::to_string(limit) + " elements");
        elements.push_back(p);
      }
    }
  return elements;
}

}  // namespace

void check_names(const StoredTable& t, Report& rep) {
  const bool binary = t.group == "2O";
  if (!binary && t.group != "O") throw std::invalid_argument("unknown group '" + t.group + "'");
  if (t.representatives.size() != t.class_names.size()) throw std::invalid_argument("a class has no representative");
  bool unit = true, named = true, w_matches = true;
  for (std::size_t c = 0; c < t.representatives.size(); ++c) {
    const Q& q = t.representatives[c];
    unit = unit && q.norm2() == QSqrt2(1);
    named = named && class_name_of(q, binary) == t.class_names[c];
    if (c < t.w.size()) w_matches = w_matches && t.w[c] == q.w;
  }
  rep.add(unit, t.group + ": every class representative is a unit quaternion");
  if (!unit) return;
  rep.add(named, t.group + ": each class's name is that of its representative's rotation (axis and angle)");
  rep.add(w_matches, t.group + ": each class's w is the scalar part of its representative");

  // Class sizes by conjugation in the generated group (for O, elements up to sign).
  const std::vector<Q> g = generated(t.representatives, 48);
  rep.add(g.size() == 48, t.group + ": the representatives generate the 48 elements of 2O");
  bool sizes = true;
  for (std::size_t c = 0; c < t.representatives.size() && g.size() == 48; ++c) {
    std::set<std::string> orbit;
    for (const Q& x : g) {
      Q y = x * t.representatives[c] * x.conj();
      if (!binary && y.w.sign() < 0) y = -y;  // O: one lift per rotation
      if (!binary && y.w.is_zero()) {
        // w = 0: choose the lift whose first nonzero vector component is positive.
        const QSqrt2& lead = !y.x.is_zero() ? y.x : !y.y.is_zero() ? y.y : y.z;
        if (lead.sign() < 0) y = -y;
      }
      orbit.insert(key(y));
    }
    sizes = sizes && static_cast<long>(orbit.size()) == t.class_sizes[c];
  }
  rep.add(sizes, t.group + ": each class size is the size of its representative's conjugacy class");

  check_irrep_names(t.group, t.representatives, t.irrep_names, t.irr, &t.spinorial, rep);
}

void check_irrep_names(const std::string& group, const std::vector<Q>& representatives, const std::vector<std::string>& names,
                       const std::vector<std::vector<QSqrt2>>& irr, const std::vector<bool>* spinorial_flags, Report& rep) {
  const bool binary = group == "2O";
  std::vector<std::map<std::string, QSqrt2>> defined;
  for (const Q& q : representatives) defined.push_back(defining_characters(q));
  const std::set<std::string> expected = binary ? std::set<std::string>{"A1", "A2", "E", "T1", "T2", "G1", "G2", "H"}
                                                : std::set<std::string>{"A1", "A2", "E", "T1", "T2"};
  const std::set<std::string> given(names.begin(), names.end());
  rep.add(given == expected && given.size() == names.size(),
          group + ": the irreps are named " + (binary ? "A1, A2, E, T1, T2, G1, G2, H" : "A1, A2, E, T1, T2") + ", once each");
  bool characters = true, flags = true;
  for (std::size_t i = 0; i < irr.size(); ++i) {
    const std::string& name = names[i];
    if (!expected.count(name)) continue;
    for (std::size_t c = 0; c < irr[i].size(); ++c) characters = characters && c < defined.size() && irr[i][c] == defined[c].at(name);
    const bool spinorial = name == "G1" || name == "G2" || name == "H";
    if (spinorial_flags) flags = flags && (*spinorial_flags)[i] == spinorial;
  }
  rep.add(characters, group + ": each irrep's characters are those that define its name (A1 trivial, A2 the "
                      "body-diagonal sign, T1 = tr R, G1 = tr q, H = tr Sym^3 q, and E, T2, G2 from them)");
  if (spinorial_flags) rep.add(flags, binary ? "2O: exactly G1, G2 and H are flagged spinorial" : "O: no irrep is flagged spinorial");
}

}  // namespace cubemono::checker
