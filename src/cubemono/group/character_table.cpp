#include "cubemono/group/character_table.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "cubemono/exact/matrix.h"

namespace cubemono {

namespace {

// Roots in Z[sqrt2] of a polynomial with integer coefficients c_0..c_n (given as rationals;
// a non-integer one is a logic error), bounded by `bound` in absolute value together with their
// Galois conjugates: eigenvalues of class matrices are algebraic integers bounded by the class
// size, and conjugates are eigenvalues too. A candidate a + b sqrt2 then has |a| + |b| sqrt2 <=
// bound. The polynomial is evaluated in Z[sqrt2] with GMP integers, exactly and without the
// gcd normalizations of rational arithmetic.
std::vector<QSqrt2> roots_in_z_sqrt2(const std::vector<Rational>& c, long bound) {
  std::vector<mpz_class> coefficient;
  for (const Rational& x : c) {
    if (x.get_den() != 1) throw std::logic_error("roots_in_z_sqrt2: coefficient " + to_string(x) + " is not an integer");
    coefficient.push_back(x.get_num());
  }
  std::vector<QSqrt2> roots;
  mpz_class p, q, t;
  for (long a = -bound; a <= bound; ++a) {
    const long room = bound - std::labs(a);
    for (long b = -room; b <= room; ++b) {
      if (2 * b * b > room * room) continue;
      // Horner: (p + q sqrt2) <- (p + q sqrt2)(a + b sqrt2) + c_k.
      p = 0;
      q = 0;
      for (std::size_t k = coefficient.size(); k-- > 0;) {
        t = p * a + 2 * b * q;
        q = p * b + q * a;
        p = t + coefficient[k];
      }
      if (p == 0 && q == 0) roots.push_back(QSqrt2{Rational(a), Rational(b)});
    }
  }
  return roots;
}


}  // namespace

std::vector<ClassFunction> burnside_characters(const CubeGroup& g) {
  const std::size_t k = g.classes.size();
  const long order = static_cast<long>(g.table.order());
  auto a = class_multiplication_coefficients(g.table, g.classes, g.class_of);
  std::vector<Matrix<QSqrt2>> spaces{Matrix<QSqrt2>::identity(k)};
  // Once every common eigenspace is a line the characters are determined; the remaining class
  // matrices cannot split them further.
  auto all_lines = [&] { return std::all_of(spaces.begin(), spaces.end(), [](const Matrix<QSqrt2>& w) { return w.cols() == 1; }); };
  for (std::size_t r = 0; r < k && !all_lines(); ++r) {
    Matrix<Rational> ar(k, k);
    Matrix<QSqrt2> aq(k, k);
    for (std::size_t s = 0; s < k; ++s)
      for (std::size_t t = 0; t < k; ++t) {
        ar(s, t) = a[r][s][t];
        aq(s, t) = QSqrt2(Rational(a[r][s][t]));
      }
    std::vector<QSqrt2> roots =
        roots_in_z_sqrt2(characteristic_polynomial(ar), static_cast<long>(g.classes[r].size()));
    std::vector<Matrix<QSqrt2>> refined;
    for (const Matrix<QSqrt2>& w : spaces) {
      if (w.cols() == 1) {
        refined.push_back(w);
        continue;
      }
      std::size_t found = 0;
      for (const QSqrt2& lambda : roots) {
        Matrix<QSqrt2> shifted = aq;
        for (std::size_t i = 0; i < k; ++i) shifted(i, i) -= lambda;
        Matrix<QSqrt2> kernel = null_space(shifted * w);
        if (kernel.cols() == 0) continue;
        refined.push_back(w * kernel);
        found += kernel.cols();
      }
      if (found != w.cols())
        throw std::logic_error("burnside_characters: a class-matrix eigenvalue lies outside Z[sqrt2]");
    }
    spaces = refined;
  }
  std::vector<int> inverse_class(k);
  std::vector<int> inv = inverses(g.table);
  for (std::size_t c = 0; c < k; ++c) inverse_class[c] = g.class_of[inv[g.classes[c].front()]];

  std::vector<ClassFunction> chars;
  for (const Matrix<QSqrt2>& w : spaces) {
    if (w.cols() != 1) throw std::logic_error("burnside_characters: a common eigenspace is not 1-dimensional");
    // omega_C = |C| chi(C) / chi(1), normalized so that omega on the identity class is 1.
    std::vector<QSqrt2> omega(k);
    for (std::size_t c = 0; c < k; ++c) omega[c] = w(c, 0) / w(0, 0);
    // sum_g |chi(g)|^2 = |G| fixes chi(1)^2 = |G| / sum_C omega_C omega_{C^-1} / |C|.
    QSqrt2 s;
    for (std::size_t c = 0; c < k; ++c)
      s += omega[c] * omega[inverse_class[c]] / QSqrt2(static_cast<long>(g.classes[c].size()));
    if (!s.is_rational() || s.rational_part() == 0)
      throw std::logic_error("burnside_characters: degree normalization is not a rational number");
    Rational d2 = Rational(order) / s.rational_part();
    d2.canonicalize();
    mpz_class d = sqrt(d2.get_num());
    if (d2.get_den() != 1 || d * d != d2.get_num())
      throw std::logic_error("burnside_characters: chi(1)^2 = " + to_string(d2) + " is not a square integer");
    ClassFunction chi(k);
    for (std::size_t c = 0; c < k; ++c)
      chi[c] = QSqrt2(Rational(d)) * omega[c] / QSqrt2(static_cast<long>(g.classes[c].size()));
    chars.push_back(chi);
  }
  return chars;
}

ClassFunction product(const ClassFunction& f1, const ClassFunction& f2) {
  ClassFunction p(f1.size());
  for (std::size_t c = 0; c < f1.size(); ++c) p[c] = f1[c] * f2[c];
  return p;
}

CharacterTable character_table(const CubeGroup& g) {
  CharacterTable t;
  t.group = g.name;
  t.order = static_cast<long>(g.table.order());
  t.class_names = g.class_names;
  std::vector<int> orders = element_orders(g.table);
  std::vector<int> inv = inverses(g.table);
  for (const auto& cls : g.classes) {
    t.class_sizes.push_back(static_cast<long>(cls.size()));
    t.class_orders.push_back(orders[cls.front()]);
    t.inverse_class.push_back(g.class_of[inv[cls.front()]]);
  }
  std::vector<ClassFunction> derived = burnside_characters(g);

  const bool spin = g.name == "2O";
  const std::size_t central = spin ? 1 : 0;  // class of -1 in 2O (Ebar)
  auto dim = [](const ClassFunction& f) { return f[0]; };
  auto find_unique = [&](const std::string& name, auto predicate) -> ClassFunction {
    std::vector<ClassFunction> hits;
    for (const ClassFunction& f : derived)
      if (predicate(f)) hits.push_back(f);
    if (hits.size() != 1)
      throw std::logic_error("character_table: irrep " + name + " matched " + std::to_string(hits.size()) +
                             " derived characters");
    return hits.front();
  };
  auto equal_to = [](const ClassFunction& expected) { return [expected](const ClassFunction& f) { return f == expected; }; };
  auto non_spinorial = [&](const ClassFunction& f) { return !spin || f[central] == f[0]; };

  ClassFunction ones(g.classes.size(), QSqrt2(1));
  ClassFunction t1 = class_function(g, [&](int e) { return QSqrt2(g.rotations[e].trace()); });
  ClassFunction a1 = find_unique("A1", equal_to(ones));
  ClassFunction a2 =
      find_unique("A2", [&](const ClassFunction& f) { return dim(f) == QSqrt2(1) && f != ones && non_spinorial(f); });
  ClassFunction e = find_unique("E", [&](const ClassFunction& f) { return dim(f) == QSqrt2(2) && non_spinorial(f); });
  t.irrep_names = {"A1", "A2", "E", "T1", "T2"};
  t.irr = {a1, a2, e, find_unique("T1", equal_to(t1)), find_unique("T2", equal_to(product(t1, a2)))};
  if (spin) {
    ClassFunction g1 = class_function(g, [&](int el) { return QSqrt2(2) * g.lifts[el].w; });
    ClassFunction h = product(g1, t1);
    for (std::size_t c = 0; c < h.size(); ++c) h[c] -= g1[c];
    t.irrep_names.insert(t.irrep_names.end(), {"G1", "G2", "H"});
    t.irr.push_back(find_unique("G1", equal_to(g1)));
    t.irr.push_back(find_unique("G2", equal_to(product(g1, a2))));
    t.irr.push_back(find_unique("H", equal_to(h)));
  }
  if (t.irr.size() != derived.size())
    throw std::logic_error("character_table: " + std::to_string(derived.size() - t.irr.size()) +
                           " derived characters have no name");
  return t;
}

const CharacterTable& cached_character_table(const CubeGroup& g) {
  static const CharacterTable o = character_table(cached_octahedral());
  static const CharacterTable two_o = character_table(cached_binary_octahedral());
  return g.name == "O" ? o : two_o;
}

std::size_t CharacterTable::irrep_index(const std::string& name) const {
  auto it = std::find(irrep_names.begin(), irrep_names.end(), name);
  if (it == irrep_names.end()) throw std::invalid_argument("CharacterTable: no irrep named '" + name + "' in " + group);
  return static_cast<std::size_t>(it - irrep_names.begin());
}

bool CharacterTable::is_spinorial(std::size_t irrep) const {
  return group == "2O" && irr[irrep][1] == -irr[irrep][0];
}

QSqrt2 scalar_product(const CharacterTable& t, const ClassFunction& f1, const ClassFunction& f2) {
  QSqrt2 s;
  for (std::size_t c = 0; c < f1.size(); ++c) s += QSqrt2(t.class_sizes[c]) * f1[c] * f2[t.inverse_class[c]];
  return s / QSqrt2(t.order);
}

CheckList consistency_checks(const CharacterTable& t) {
  CheckList lines;
  auto report = [&](bool ok, const std::string& what) { lines.add(ok, what); };
  const std::size_t k = t.class_names.size();
  report(t.irr.size() == k, "number of irreps (" + std::to_string(t.irr.size()) + ") = number of classes (" +
                                std::to_string(k) + ")");
  long sum_d2 = 0;
  bool divides = true;
  for (std::size_t i = 0; i < t.irr.size(); ++i) {
    long d = t.dimension(i);
    sum_d2 += d * d;
    divides = divides && t.order % d == 0;
  }
  report(sum_d2 == t.order, "sum of squared dimensions = " + std::to_string(sum_d2) + " = |G| = " + std::to_string(t.order));
  report(divides, "every dimension divides |G|");
  bool rows = true;
  for (std::size_t i = 0; i < t.irr.size(); ++i)
    for (std::size_t j = 0; j < t.irr.size(); ++j) rows = rows && scalar_product(t, t.irr[i], t.irr[j]) == QSqrt2(i == j ? 1 : 0);
  report(rows, "row orthogonality <chi_i, chi_j> = delta_ij");
  bool cols = true;
  for (std::size_t c = 0; c < k; ++c)
    for (std::size_t c2 = 0; c2 < k; ++c2) {
      QSqrt2 s;
      for (const ClassFunction& chi : t.irr) s += chi[c] * chi[t.inverse_class[c2]];
      QSqrt2 expected = c == c2 ? QSqrt2(Rational(t.order) / Rational(t.class_sizes[c])) : QSqrt2();
      cols = cols && s == expected;
    }
  report(cols, "column orthogonality sum_i chi_i(C) chi_i(C'^-1) = delta_CC' |G|/|C|");
  bool integral = true;
  for (const ClassFunction& chi : t.irr)
    for (const QSqrt2& v : chi) integral = integral && is_integer(v.rational_part()) && is_integer(v.sqrt2_part());
  report(integral, "every character value lies in Z[sqrt2]");
  return lines;
}

bool is_internally_consistent(const CharacterTable& t) { return consistency_checks(t).holds(); }

}  // namespace cubemono
