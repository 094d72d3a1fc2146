// The independent re-checking path: reads the stored data and recomputes every claim with exact
// arithmetic only. It deliberately does not include the group, character_table, representation or
// branching headers, so an error in them cannot hide an error here.
#include <array>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "cubemono/certify/certificates.h"
#include "cubemono/exact/cyclotomic8.h"
#include "cubemono/exact/matrix.h"
#include "cubemono/exact/quaternion.h"

namespace cubemono {

namespace {

using Q = Quaternion<QSqrt2>;
using Json = CertificateJson;

struct Report {
  std::vector<std::string> lines;
  bool ok = true;
  void check(bool holds, const std::string& what) {
    lines.push_back((holds ? "ok   " : "FAIL ") + what);
    ok = ok && holds;
  }
};

std::vector<std::string> split_words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

Q parse_quaternion(const std::string& s) {
  std::vector<std::string> w = split_words(s);
  if (w.size() != 4) throw std::invalid_argument("not a quaternion: '" + s + "'");
  return {parse_qsqrt2(w[0]), parse_qsqrt2(w[1]), parse_qsqrt2(w[2]), parse_qsqrt2(w[3])};
}

Matrix<Rational> parse_rotation(const std::string& s) {
  std::vector<std::string> w = split_words(s);
  if (w.size() != 9) throw std::invalid_argument("not a 3x3 matrix: '" + s + "'");
  Matrix<Rational> m(3, 3);
  for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = parse_rational(w[k]);
  return m;
}

// The rotation of a unit quaternion computed by its action v -> q v q^* on the basis vectors,
// not by the closed-form matrix the generator uses.
Matrix<Rational> rotation_by_action(const Q& q) {
  Matrix<Rational> r(3, 3);
  for (int col = 0; col < 3; ++col) {
    Q v{QSqrt2(), QSqrt2(col == 0 ? 1 : 0), QSqrt2(col == 1 ? 1 : 0), QSqrt2(col == 2 ? 1 : 0)};
    Q image = q * v * q.conj();
    const QSqrt2* parts[3] = {&image.x, &image.y, &image.z};
    for (int row = 0; row < 3; ++row) {
      if (!parts[row]->is_rational()) throw std::invalid_argument("a rotation entry is irrational");
      r(row, col) = parts[row]->rational_part();
    }
  }
  return r;
}

// Index of each stored element, keyed by its exact text, and the product table recomputed.
template <class T, class Key>
std::vector<std::vector<int>> product_table(const std::vector<T>& elements, Key key, Report& rep) {
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < elements.size(); ++i) index[key(elements[i])] = static_cast<int>(i);
  rep.check(index.size() == elements.size(), "the " + std::to_string(elements.size()) + " stored elements are distinct");
  std::vector<std::vector<int>> table(elements.size(), std::vector<int>(elements.size(), -1));
  bool closed = true;
  for (std::size_t a = 0; a < elements.size(); ++a)
    for (std::size_t b = 0; b < elements.size(); ++b) {
      auto it = index.find(key(elements[a] * elements[b]));
      if (it == index.end()) closed = false;
      else table[a][b] = it->second;
    }
  rep.check(closed, "the stored elements are closed under the product");
  return table;
}

struct StoredTable {
  std::string group;
  long order = 0;
  std::vector<std::string> class_names;
  std::vector<long> class_sizes;
  std::vector<QSqrt2> w;  // scalar part of a lift of each class representative
  std::vector<std::string> irrep_names;
  std::vector<bool> spinorial;
  std::vector<std::vector<QSqrt2>> irr;
};

StoredTable parse_table(const Json& j) {
  StoredTable t;
  t.group = j.at("group").get<std::string>();
  t.order = j.at("order").get<long>();
  for (const Json& c : j.at("classes")) {
    t.class_names.push_back(c.at("name").get<std::string>());
    t.class_sizes.push_back(c.at("size").get<long>());
    if (c.contains("w")) t.w.push_back(parse_qsqrt2(c.at("w").get<std::string>()));
  }
  for (const Json& i : j.at("irreps")) {
    t.irrep_names.push_back(i.at("name").get<std::string>());
    t.spinorial.push_back(i.value("spinorial", false));
    std::vector<QSqrt2> values;
    for (const Json& v : i.at("characters")) values.push_back(parse_qsqrt2(v.get<std::string>()));
    if (values.size() != t.class_names.size()) throw std::invalid_argument("a character has the wrong length");
    t.irr.push_back(values);
  }
  return t;
}

// (1/|G|) sum_C |C| f(C) g(C); the stored values are real, so no conjugation is needed.
QSqrt2 inner(const StoredTable& t, const std::vector<QSqrt2>& f, const std::vector<QSqrt2>& g) {
  QSqrt2 s;
  for (std::size_t c = 0; c < f.size(); ++c) s += QSqrt2(t.class_sizes[c]) * f[c] * g[c];
  return s / QSqrt2(t.order);
}

void check_table(const StoredTable& t, Report& rep) {
  const std::size_t k = t.class_names.size();
  long total = 0;
  for (long s : t.class_sizes) total += s;
  rep.check(total == t.order, t.group + ": class sizes sum to |G| = " + std::to_string(t.order));
  rep.check(t.irr.size() == k, t.group + ": " + std::to_string(t.irr.size()) + " irreps for " + std::to_string(k) + " classes");
  long d2 = 0;
  bool integral = true;
  for (const auto& chi : t.irr) {
    d2 += chi[0].rational_part().get_num().get_si() * chi[0].rational_part().get_num().get_si();
    for (const QSqrt2& v : chi) integral = integral && is_integer(v.rational_part()) && is_integer(v.sqrt2_part());
  }
  rep.check(d2 == t.order, t.group + ": squared degrees sum to |G|");
  rep.check(integral, t.group + ": every value lies in Z[sqrt2]");
  bool rows = true, cols = true;
  for (std::size_t i = 0; i < t.irr.size(); ++i)
    for (std::size_t j = 0; j < t.irr.size(); ++j) rows = rows && inner(t, t.irr[i], t.irr[j]) == QSqrt2(i == j ? 1 : 0);
  for (std::size_t c = 0; c < k; ++c)
    for (std::size_t c2 = 0; c2 < k; ++c2) {
      QSqrt2 s;
      for (const auto& chi : t.irr) s += chi[c] * chi[c2];
      cols = cols && s == (c == c2 ? QSqrt2(Rational(t.order) / Rational(t.class_sizes[c])) : QSqrt2());
    }
  rep.check(rows, t.group + ": rows orthonormal");
  rep.check(cols, t.group + ": columns orthogonal with norms |G|/|C|");
}

void check_cube_groups(const Json& data, Report& rep) {
  std::vector<Q> elements;
  for (const Json& e : data.at("elements_2O")) elements.push_back(parse_quaternion(e.get<std::string>()));
  const Q one{QSqrt2(1), QSqrt2(), QSqrt2(), QSqrt2()};
  const Q q4{QSqrt2(Rational(0), make_rational(1, 2)), QSqrt2(), QSqrt2(), QSqrt2(Rational(0), make_rational(1, 2))};
  const Q q3{QSqrt2(make_rational(1, 2)), QSqrt2(make_rational(1, 2)), QSqrt2(make_rational(1, 2)), QSqrt2(make_rational(1, 2))};
  rep.check(elements.size() == 48, "2O has 48 stored elements");
  bool unit = true;
  for (const Q& q : elements) unit = unit && q.norm2() == QSqrt2(1);
  rep.check(unit, "every element is a unit quaternion");
  auto key = [](const Q& q) { return to_string(q); };
  auto table = product_table(elements, key, rep);
  // Every element is a word in q4, q3: breadth-first search from 1 reaches all of them.
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < elements.size(); ++i) index[key(elements[i])] = static_cast<int>(i);
  std::set<std::string> reached{key(one)};
  std::vector<Q> frontier{one};
  while (!frontier.empty()) {
    std::vector<Q> next;
    for (const Q& x : frontier)
      for (const Q& s : {q4, q3}) {
        Q y = x * s;
        if (reached.insert(key(y)).second) next.push_back(y);
      }
    frontier = next;
  }
  bool generated = reached.size() == elements.size();
  for (const std::string& r : reached) generated = generated && index.count(r);
  rep.check(generated, "q4 and q3 generate exactly the stored 48 elements");
  std::vector<Q> centre;
  for (const Q& z : elements) {
    bool central = true;
    for (const Q& g : elements) central = central && z * g == g * z;
    if (central) centre.push_back(z);
  }
  rep.check(centre.size() == 2 && ((centre[0] == one && centre[1] == -one) || (centre[0] == -one && centre[1] == one)),
            "the centre is {+1, -1}");
  // Classes: each stored class is one conjugation orbit, the orbits partition the group, and
  // the naming rule (SU(2) trace, axis direction) and orders hold on every element.
  const std::map<std::string, QSqrt2> traces = {{"E", QSqrt2(2)},     {"Ebar", QSqrt2(-2)}, {"8C3", QSqrt2(1)},
                                                {"8C3bar", QSqrt2(-1)}, {"6C4", QSqrt2::sqrt2()}, {"6C4bar", -QSqrt2::sqrt2()},
                                                {"6C2", QSqrt2()},    {"12C2p", QSqrt2()}};
  const std::map<std::string, std::size_t> sizes = {{"E", 1},   {"Ebar", 1},   {"8C3", 8}, {"8C3bar", 8},
                                                    {"6C4", 6}, {"6C4bar", 6}, {"6C2", 6}, {"12C2p", 12}};
  const std::map<std::string, int> orders = {{"E", 1},   {"Ebar", 2},   {"8C3", 6}, {"8C3bar", 3},
                                             {"6C4", 8}, {"6C4bar", 8}, {"6C2", 4}, {"12C2p", 4}};
  std::vector<int> stored_orders = data.at("element_orders_2O").get<std::vector<int>>();
  std::set<int> covered;
  bool orbits = true, names = true, order_ok = true;
  for (const Json& cls : data.at("classes_2O")) {
    std::string name = cls.at("name").get<std::string>();
    std::vector<int> members = cls.at("elements").get<std::vector<int>>();
    std::set<std::string> orbit;
    const Q& x = elements.at(members.at(0));
    for (const Q& g : elements) orbit.insert(key(g * x * g.conj()));
    std::set<std::string> stored;
    for (int m : members) stored.insert(key(elements.at(m)));
    orbits = orbits && orbit == stored;
    names = names && traces.count(name) && members.size() == sizes.at(name);
    for (int m : members) {
      covered.insert(m);
      const Q& q = elements.at(m);
      if (traces.count(name)) names = names && QSqrt2(2) * q.w == traces.at(name);
      if (name == "6C2" || name == "12C2p") {
        int nonzero = !q.x.is_zero() + !q.y.is_zero() + !q.z.is_zero();
        names = names && (nonzero == 1) == (name == "6C2");
      }
      Q p = q;
      int n = 1;
      while (p != one && n <= 48) {
        p = p * q;
        ++n;
      }
      order_ok = order_ok && orders.count(name) && n == orders.at(name) && stored_orders.at(m) == n;
    }
  }
  rep.check(orbits && covered.size() == elements.size(), "the eight stored classes are the conjugation orbits");
  rep.check(names, "class names follow the SU(2) trace and axis rule, with the stated sizes");
  rep.check(order_ok, "stored element orders are the orders (1, 2, 6, 3, 8, 8, 4, 4 by class)");
  // O: the rotations v -> q v q^*.
  std::map<std::string, Matrix<Rational>> image;
  std::size_t kernel = 0;
  for (const Q& q : elements) {
    Matrix<Rational> r = rotation_by_action(q);
    std::string s;
    for (int i = 0; i < 9; ++i) s += to_string(r(i / 3, i % 3)) + " ";
    image[s] = r;
    if (r == Matrix<Rational>::identity(3)) ++kernel;
  }
  rep.check(image.size() == 24 && kernel == 2, "the image O has 24 rotations and the kernel has 2 elements");
  std::vector<Matrix<Rational>> rots;
  for (auto& kv : image) rots.push_back(kv.second);
  std::multiset<std::size_t> class_sizes;
  std::set<std::string> seen;
  for (const auto& kv : image) {
    if (seen.count(kv.first)) continue;
    std::set<std::string> orbit;
    for (const auto& g : rots) {
      Matrix<Rational> c = g * kv.second;
      Matrix<Rational> gt(3, 3);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) gt(i, j) = g(j, i);  // g^-1 = g^T for a rotation
      c = c * gt;
      std::string s;
      for (int i = 0; i < 9; ++i) s += to_string(c(i / 3, i % 3)) + " ";
      orbit.insert(s);
    }
    seen.insert(orbit.begin(), orbit.end());
    class_sizes.insert(orbit.size());
  }
  std::multiset<std::size_t> expected_o;
  for (const Json& c : data.at("class_sizes_O")) expected_o.insert(c.at("size").get<std::size_t>());
  rep.check(class_sizes == std::multiset<std::size_t>{1, 3, 6, 6, 8} && class_sizes == expected_o,
            "O has five classes of sizes 1, 8, 6, 3, 6");
}

template <class T, class Key>
void check_representations_on(const std::vector<T>& elements, Key key, const Json& data, const StoredTable& t, Report& rep) {
  auto table = product_table(elements, key, rep);
  std::vector<int> element_class = data.at("element_class").get<std::vector<int>>();
  for (const Json& irrep : data.at("irreps")) {
    std::string name = irrep.at("name").get<std::string>();
    std::vector<Matrix<Cyc8>> rho;
    for (const Json& m : irrep.at("matrices")) {
      std::size_t d = m.size();
      Matrix<Cyc8> mat(d, d);
      for (std::size_t r = 0; r < d; ++r)
        for (std::size_t c = 0; c < d; ++c) mat(r, c) = parse_cyc8(m.at(r).at(c).get<std::string>());
      rho.push_back(mat);
    }
    bool hom = rho.size() == elements.size();
    for (std::size_t a = 0; a < elements.size() && hom; ++a)
      for (std::size_t b = 0; b < elements.size() && hom; ++b)
        hom = table[a][b] >= 0 && rho[a] * rho[b] == rho[table[a][b]];
    rep.check(hom, name + ": rho(g) rho(h) = rho(gh) for all pairs");
    std::vector<QSqrt2> chi;
    for (const Json& v : irrep.at("characters")) chi.push_back(parse_qsqrt2(v.get<std::string>()));
    bool traces = hom;
    Cyc8 norm;
    for (std::size_t e = 0; e < rho.size() && traces; ++e) {
      Cyc8 tr = rho[e].trace();
      traces = tr == Cyc8(chi.at(element_class.at(e)));
      norm += tr * tr.conj();
    }
    rep.check(traces, name + ": traces equal the stored character");
    rep.check(traces && norm == Cyc8(t.order), name + ": sum_g |tr rho(g)|^2 = |G| (irreducible)");
  }
}

void check_representations(const Json& data, Report& rep) {
  std::string group = data.at("group").get<std::string>();
  StoredTable t;
  t.group = group;
  t.order = static_cast<long>(data.at("elements").size());
  if (group == "2O") {
    std::vector<Q> elements;
    for (const Json& e : data.at("elements")) elements.push_back(parse_quaternion(e.get<std::string>()));
    check_representations_on(elements, [](const Q& q) { return to_string(q); }, data, t, rep);
  } else {
    std::vector<Matrix<Rational>> elements;
    for (const Json& e : data.at("elements")) elements.push_back(parse_rotation(e.get<std::string>()));
    auto key = [](const Matrix<Rational>& m) {
      std::string s;
      for (int i = 0; i < 9; ++i) s += to_string(m(i / 3, i % 3)) + " ";
      return s;
    };
    check_representations_on(elements, key, data, t, rep);
  }
}

// chi_j on a class with half-angle cosine w, as the sum of weights e^{i m theta}, m = -j..j:
// 2 T_2m(w) for each pair +-m, plus 1 for m = 0.
QSqrt2 weight_sum(long twice_j, const QSqrt2& w) {
  QSqrt2 t_prev(1), t_cur = w, sum;  // T_0, T_1
  if (twice_j % 2 == 0) sum += QSqrt2(1);
  for (long n = 1; n <= twice_j; ++n) {
    if (n % 2 == twice_j % 2) sum += QSqrt2(2) * t_cur;
    QSqrt2 next = QSqrt2(2) * w * t_cur - t_prev;
    t_prev = t_cur;
    t_cur = next;
  }
  return sum;
}

void check_decomposition(const StoredTable& t, long M, const Json& decomposition, const std::vector<QSqrt2>& chi_j,
                         Report& rep, bool& all) {
  std::vector<QSqrt2> sum(t.class_names.size());
  long dim = 0;
  bool parity = true;
  for (const auto& kv : decomposition.items()) {
    std::size_t i = 0;
    while (i < t.irrep_names.size() && t.irrep_names[i] != kv.key()) ++i;
    if (i == t.irrep_names.size()) throw std::invalid_argument("unknown irrep " + kv.key());
    long n = kv.value().get<long>();
    parity = parity && n > 0 && t.spinorial[i] == (M % 2 == 1);
    dim += n * t.irr[i][0].rational_part().get_num().get_si();
    for (std::size_t c = 0; c < sum.size(); ++c) sum[c] += QSqrt2(n) * t.irr[i][c];
  }
  bool ok = parity && dim == M + 1 && sum == chi_j;
  if (!ok) rep.check(false, "M = " + std::to_string(M) + ": the stored decomposition does not reproduce chi_j");
  all = all && ok;
}

void check_branching(const Json& data, Report& rep) {
  StoredTable tables[2] = {parse_table(data.at("tables").at(0)), parse_table(data.at("tables").at(1))};
  for (const StoredTable& t : tables) check_table(t, rep);
  long mmax = data.at("Mmax").get<long>();
  bool all = data.at("rows").size() == static_cast<std::size_t>(mmax + 1);
  for (const Json& row : data.at("rows")) {
    long M = row.at("M").get<long>();
    const StoredTable& t = tables[M % 2];
    all = all && row.at("group").get<std::string>() == t.group;
    std::vector<QSqrt2> chi_j;
    for (const QSqrt2& w : t.w) chi_j.push_back(weight_sum(M, w));
    check_decomposition(t, M, row.at("decomposition"), chi_j, rep, all);
  }
  rep.check(all, "M = 0.." + std::to_string(mmax) + ": every decomposition reproduces the weight-sum character chi_j, "
                 "with non-negative multiplicities of the right parity summing to dimension M+1");
}

void check_periodicity(const Json& data, Report& rep) {
  StoredTable tables[2] = {parse_table(data.at("tables").at(0)), parse_table(data.at("tables").at(1))};
  for (const StoredTable& t : tables) check_table(t, rep);
  // Lemma: U_n(w) is 24-periodic on every class but E and Ebar.
  bool lemma = true;
  for (const StoredTable& t : tables)
    for (std::size_t c = 0; c < t.w.size(); ++c) {
      const std::string& name = t.class_names[c];
      if (name == "E" || name == "Ebar") {
        lemma = lemma && t.w[c] == QSqrt2(name == "E" ? 1 : -1);
        continue;
      }
      std::vector<QSqrt2> u{QSqrt2(1), QSqrt2(2) * t.w[c]};
      for (int n = 2; n <= 25; ++n) u.push_back(QSqrt2(2) * t.w[c] * u[n - 1] - u[n - 2]);
      lemma = lemma && u[24] == u[0] && u[25] == u[1];
    }
  rep.check(lemma, "U_{n+24}(w) = U_n(w) on every class except E (w = 1) and Ebar (w = -1)");
  // The increment 24 delta_E (+-) 24 delta_Ebar is sum_Gamma (dim Gamma) chi_Gamma over the irreps allowed at M.
  bool regular = true;
  for (int parity = 0; parity < 2; ++parity) {
    const StoredTable& t = tables[parity];
    for (std::size_t c = 0; c < t.class_names.size(); ++c) {
      QSqrt2 s;
      for (std::size_t i = 0; i < t.irr.size(); ++i)
        if (t.spinorial[i] == (parity == 1)) s += t.irr[i][0] * t.irr[i][c];
      const std::string& name = t.class_names[c];
      QSqrt2 expected = name == "E" ? QSqrt2(24) : (name == "Ebar" ? QSqrt2(parity == 0 ? 24 : -24) : QSqrt2());
      regular = regular && s == expected;
    }
  }
  rep.check(regular, "sum of (dim Gamma) chi_Gamma over allowed irreps = chi_{j+12} - chi_j on every class");
  // A direct check on the stated range with this path's own recurrence and decomposition.
  long mmax = data.at("direct_check_Mmax").get<long>();
  std::vector<std::vector<QSqrt2>> prev(2), cur(2);
  for (int p = 0; p < 2; ++p) {
    prev[p].assign(tables[p].w.size(), QSqrt2());
    cur[p].assign(tables[p].w.size(), QSqrt2(1));
  }
  std::vector<std::vector<QSqrt2>> mult;  // mult[M][i]
  for (long M = 0; M <= mmax + 24; ++M) {
    const StoredTable& t = tables[M % 2];
    std::vector<QSqrt2> row;
    for (const auto& chi : t.irr) row.push_back(inner(t, chi, cur[M % 2]));
    mult.push_back(row);
    for (int p = 0; p < 2; ++p)
      for (std::size_t c = 0; c < cur[p].size(); ++c) {
        QSqrt2 next = QSqrt2(2) * tables[p].w[c] * cur[p][c] - prev[p][c];
        prev[p][c] = cur[p][c];
        cur[p][c] = next;
      }
  }
  bool direct = true;
  for (long M = 0; M <= mmax; ++M) {
    const StoredTable& t = tables[M % 2];
    for (std::size_t i = 0; i < t.irr.size(); ++i) {
      QSqrt2 add = t.spinorial[i] == (M % 2 == 1) ? t.irr[i][0] : QSqrt2();
      direct = direct && mult[M + 24][i] == mult[M][i] + add;
    }
  }
  rep.check(direct && data.at("direct_check_holds").get<bool>(),
            "n(M+24) = n(M) + dim directly for M = 0.." + std::to_string(mmax));
}

// --- lattice: recomputed from the stored sites, links, plaquettes and integer phases -----------

struct StoredOperator {
  std::vector<int> image;
  std::vector<long long> phase;
};

long long mod2d(long long k, long long D) {
  long long r = k % (2 * D);
  return r < 0 ? r + 2 * D : r;
}

StoredOperator op_compose(const StoredOperator& a, const StoredOperator& b, long long D) {
  const std::size_t n = a.image.size();
  StoredOperator c;
  c.image.resize(n);
  c.phase.resize(n);
  std::vector<int> a_inv(n);
  for (std::size_t i = 0; i < n; ++i) a_inv[a.image[i]] = static_cast<int>(i);
  for (std::size_t i = 0; i < n; ++i) c.image[i] = a.image[b.image[i]];
  for (std::size_t r = 0; r < n; ++r) c.phase[r] = mod2d(a.phase[r] + b.phase[a_inv[r]], D);
  return c;
}

bool op_is_scalar(const StoredOperator& u, long long k) {
  for (std::size_t i = 0; i < u.image.size(); ++i)
    if (u.image[i] != static_cast<int>(i) || u.phase[i] != k) return false;
  return true;
}

void check_one_lattice(const Json& lat, Report& rep) {
  const long nd = lat.at("N_d").get<long>(), n = nd - 1;
  const std::string tag = "N_d = " + std::to_string(nd) + ": ";
  auto sites = lat.at("sites").get<std::vector<std::array<int, 3>>>();
  auto links = lat.at("links").get<std::vector<std::array<int, 2>>>();
  auto plaquettes = lat.at("plaquettes").get<std::vector<std::array<int, 4>>>();
  const long V = static_cast<long>(sites.size()), E = static_cast<long>(links.size()), F = static_cast<long>(plaquettes.size());
  std::map<std::array<int, 3>, int> where;
  bool surface = true;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    where[sites[i]] = static_cast<int>(i);
    bool on = false, inside = true;
    for (int c : sites[i]) {
      on = on || c == 0 || c == n;
      inside = inside && c >= 0 && c <= n;
    }
    surface = surface && on && inside;
  }
  rep.check(surface && where.size() == sites.size() && V == 6 * nd * nd - 12 * nd + 8 && E == 12 * n * n && F == 6 * n * n &&
                V - E + F == 2,
            tag + "distinct surface sites, counts 6N_d^2-12N_d+8, 12(N_d-1)^2, 6(N_d-1)^2, and V-E+F = 2");
  std::map<std::pair<int, int>, int> link_of;  // ordered pair -> +-(link index + 1)
  std::vector<int> degree(sites.size(), 0);
  bool unit = true;
  for (std::size_t e = 0; e < links.size(); ++e) {
    int a = links[e][0], b = links[e][1];
    int dist = 0;
    for (int k = 0; k < 3; ++k) dist += std::abs(sites.at(a)[k] - sites.at(b)[k]);
    unit = unit && dist == 1 && !link_of.count({a, b});
    link_of[{a, b}] = static_cast<int>(e) + 1;
    link_of[{b, a}] = -(static_cast<int>(e) + 1);
    ++degree[a];
    ++degree[b];
  }
  bool coordination = true;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    int extremes = 0;
    for (int c : sites[i]) extremes += (c == 0 || c == n) ? 1 : 0;
    coordination = coordination && degree[i] == (extremes == 3 ? 3 : 4);
  }
  rep.check(unit && coordination, tag + "links join nearest neighbours once each; coordination 4, 3 at the corners");
  bool outward = true;
  for (const auto& p : plaquettes) {
    std::array<int, 3> d1, d2;
    for (int k = 0; k < 3; ++k) {
      d1[k] = sites.at(p[1])[k] - sites.at(p[0])[k];
      d2[k] = sites.at(p[2])[k] - sites.at(p[1])[k];
    }
    std::array<int, 3> cross = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]};
    int axis = cross[0] != 0 ? 0 : (cross[1] != 0 ? 1 : 2);
    int level = sites.at(p[0])[axis];
    bool ok = std::abs(cross[axis]) == 1 && (level == 0 || level == n) && cross[axis] == (level == n ? 1 : -1);
    for (int k = 0; k < 4; ++k) ok = ok && link_of.count({p[k], p[(k + 1) % 4]}) && sites.at(p[k])[axis] == level;
    outward = outward && ok;
  }
  rep.check(outward, tag + "plaquettes are unit squares on the faces, counterclockwise about the outward normal");
  auto theta_of = [&](const std::vector<long long>& theta, int a, int b, long long D) {
    int e = link_of.at({a, b});
    return e > 0 ? theta[e - 1] : mod2d(-theta[-e - 1], D);
  };
  // The rotations of the generators, on centred coordinates u = 2X - n.
  auto rotate = [&](const std::array<int, 3>& s, bool c4) {
    int u[3] = {2 * s[0] - static_cast<int>(n), 2 * s[1] - static_cast<int>(n), 2 * s[2] - static_cast<int>(n)};
    int v[3];
    if (c4) {  // pi/2 about z: (x, y, z) -> (-y, x, z)
      v[0] = -u[1];
      v[1] = u[0];
      v[2] = u[2];
    } else {  // 2pi/3 about (1,1,1): (x, y, z) -> (z, x, y)
      v[0] = u[2];
      v[1] = u[0];
      v[2] = u[1];
    }
    return std::array<int, 3>{(v[0] + static_cast<int>(n)) / 2, (v[1] + static_cast<int>(n)) / 2, (v[2] + static_cast<int>(n)) / 2};
  };
  for (const Json& field : lat.at("fields")) {
    const long long M = field.at("M").get<long long>(), D = field.at("D").get<long long>();
    const std::string ftag = tag + "M = " + std::to_string(M) + ": ";
    auto theta = field.at("theta").get<std::vector<long long>>();
    bool flux = theta.size() == links.size();
    // B/(N_d-1)^2 over pi is M/(3 n^2); as a numerator over D it must be an integer.
    Rational phi = Rational(static_cast<long>(M)) / Rational(3 * n * n) * static_cast<long>(D);
    flux = flux && is_integer(phi);
    long long phi_k = flux ? mod2d(phi.get_num().get_si(), D) : 0;
    for (const auto& p : plaquettes) {
      long long sum = 0;
      for (int k = 0; k < 4 && flux; ++k) sum += theta_of(theta, p[k], p[(k + 1) % 4], D);
      flux = flux && mod2d(sum, D) == phi_k;
    }
    rep.check(flux, ftag + "every plaquette carries B/(N_d-1)^2 = M pi/(3(N_d-1)^2) mod 2pi");
    StoredOperator gens[2];
    bool commute = true;
    for (int g = 0; g < 2; ++g) {
      const Json& op = field.at(g == 0 ? "C4" : "C3");
      gens[g].image = op.at("image").get<std::vector<int>>();
      gens[g].phase = op.at("phase").get<std::vector<long long>>();
      for (std::size_t i = 0; i < sites.size(); ++i) commute = commute && gens[g].image.at(i) == where.at(rotate(sites[i], g == 0));
      for (std::size_t e = 0; e < links.size() && commute; ++e) {
        int i = links[e][0], j = links[e][1], ri = gens[g].image[i], rj = gens[g].image[j];
        commute = link_of.count({ri, rj}) &&
                  mod2d(theta_of(theta, ri, rj, D) - theta[e] - gens[g].phase[rj] + gens[g].phase[ri], D) == 0 &&
                  degree[ri] == degree[i];
      }
    }
    rep.check(commute, ftag + "C4 and C3 permute sites by their rotations and commute with H link by link");
    bool rule = true;
    for (std::size_t i = 0; i < sites.size(); ++i)
      if (sites[i][2] == n) rule = rule && gens[0].phase[i] == mod2d(M * D / 4, D) && (M * D) % 4 == 0;
    rep.check(rule, ftag + "C4 acts as exp(i pi M/4) on the top face");
    const long long z = mod2d(M * D, D);
    StoredOperator c4sq = op_compose(gens[0], gens[0], D), c43 = op_compose(gens[0], gens[1], D);
    bool relations = op_is_scalar(op_compose(c4sq, c4sq, D), z) &&
                     op_is_scalar(op_compose(op_compose(gens[1], gens[1], D), gens[1], D), z) &&
                     op_is_scalar(op_compose(c43, c43, D), z);
    rep.check(relations, ftag + "C4^4 = C3^3 = (C4 C3)^2 = (-1)^M");
    // The group generated: closure of {1} under right multiplication by the generators.
    std::set<std::pair<std::vector<int>, std::vector<long long>>> seen;
    StoredOperator id{std::vector<int>(sites.size()), std::vector<long long>(sites.size(), 0)};
    for (std::size_t i = 0; i < sites.size(); ++i) id.image[i] = static_cast<int>(i);
    std::vector<StoredOperator> frontier{id};
    seen.insert({id.image, id.phase});
    while (!frontier.empty() && seen.size() <= 100) {
      std::vector<StoredOperator> next;
      for (const StoredOperator& x : frontier)
        for (const StoredOperator& g : gens) {
          StoredOperator y = op_compose(x, g, D);
          if (seen.insert({y.image, y.phase}).second) next.push_back(y);
        }
      frontier = next;
    }
    std::size_t expected = M % 2 == 1 ? 48 : 24;
    rep.check(seen.size() == expected,
              ftag + "the generated group has " + std::to_string(seen.size()) + " elements (" +
                  (M % 2 == 1 ? "2O, with -1 acting as -1" : "O") + ")");
  }
}

void check_lattice(const Json& data, Report& rep) {
  for (const Json& lat : data.at("lattices")) check_one_lattice(lat, rep);
}

}  // namespace

CertificateVerdict check_certificate(const CertificateJson& c) {
  Report rep;
  try {
    std::string kind = c.at("kind").get<std::string>();
    rep.check(!c.at("claim").get<std::string>().empty() && !c.at("recheck").get<std::string>().empty(),
              "the certificate states its claim and its re-check command");
    const Json& data = c.at("data");
    if (kind == "cube_groups") {
      check_cube_groups(data, rep);
    } else if (kind == "character_table") {
      check_table(parse_table(data), rep);
    } else if (kind == "representations") {
      check_representations(data, rep);
    } else if (kind == "branching") {
      check_branching(data, rep);
    } else if (kind == "periodicity") {
      check_periodicity(data, rep);
    } else if (kind == "lattice") {
      check_lattice(data, rep);
    } else {
      rep.check(false, "unknown certificate kind '" + kind + "'");
    }
  } catch (const std::exception& e) {
    rep.check(false, std::string("malformed certificate: ") + e.what());
  }
  return {rep.ok, rep.lines};
}

}  // namespace cubemono
