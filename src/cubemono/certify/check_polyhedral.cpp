// The polyhedral certificates (T/2T, I/2I): the group from its stored elements, both character
// tables, the names bound to characters built from geometry, the branching rows and the
// periodicity law, all in the checker's own quadratic-field arithmetic (quadratic_field.h).
#include <functional>
#include <map>

#include "cubemono/certify/checker_support.h"
#include "cubemono/certify/quadratic_field.h"

namespace cubemono::checker {

namespace {

using Golden = Quadratic<5>;
using GQ = Quaternion<Golden>;

GQ parse_golden_quaternion(const std::string& s) {
  const std::vector<std::string> w = split_words(s);
  if (w.size() != 4) throw std::invalid_argument("'" + s + "' is not a quaternion w x y z");
  return {parse_quadratic<5>(w[0]), parse_quadratic<5>(w[1]), parse_quadratic<5>(w[2]), parse_quadratic<5>(w[3])};
}

std::string key_of(const GQ& q) {
  std::string k;
  for (const Golden* c : {&q.w, &q.x, &q.y, &q.z}) k += c->a.get_str() + "," + c->b.get_str() + ";";
  return k;
}

GQ conjugate(const GQ& q) { return {q.w, -q.x, -q.y, -q.z}; }

// Whether a + b sqrt5 < 0: by the signs, and where they differ by comparing a^2 with 5 b^2.
bool negative(const Golden& x) {
  if (x.b == 0) return x.a < 0;
  if (x.a == 0) return x.b < 0;
  if ((x.a < 0) == (x.b < 0)) return x.a < 0;
  const bool rational_part_dominates = x.a * x.a > Rational(5) * x.b * x.b;
  return rational_part_dominates ? x.a < 0 : x.b < 0;
}

// A stored value of the lifts' field in the character field: Q(sqrt5) for I; for T the value
// must be rational.
template <long D>
Quadratic<D> to_character_field(const Golden& x) {
  if constexpr (D == 5) {
    return x;
  } else {
    if (!x.is_rational()) throw std::invalid_argument("a component of 2T is irrational");
    return Quadratic<D>(x.a);
  }
}

struct Group {
  std::vector<GQ> elements;
  std::map<std::string, int> index;
  std::vector<std::vector<int>> product;  // product[a][b] = index of a*b
  std::vector<int> class_of;              // conjugacy class id of each element, recomputed
  std::vector<int> class_size;            // size of each class id
  int find(const GQ& q) const {
    auto it = index.find(key_of(q));
    return it == index.end() ? -1 : it->second;
  }
};

Group checked_group(const Json& data, const std::string& family, Report& rep) {
  Group g;
  for (const Json& e : data.at("elements")) g.elements.push_back(parse_golden_quaternion(e.get<std::string>()));
  for (std::size_t i = 0; i < g.elements.size(); ++i) g.index[key_of(g.elements[i])] = static_cast<int>(i);
  const std::size_t n = g.elements.size(), expected = family == "T" ? 24 : 120;
  rep.add(n == expected && g.index.size() == n, "2" + family + ": " + std::to_string(expected) + " distinct stored elements",
          std::to_string(g.index.size()) + " distinct of " + std::to_string(n));
  bool unit = true;
  for (const GQ& q : g.elements) unit = unit && q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z == Golden(1);
  rep.add(unit, "every element is a unit quaternion");
  g.product.assign(n, std::vector<int>(n, -1));
  bool closed = true;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) {
      g.product[a][b] = g.find(g.elements[a] * g.elements[b]);
      closed = closed && g.product[a][b] >= 0;
    }
  rep.add(closed && g.find(GQ{Golden(1), 0, 0, 0}) >= 0, "the elements contain 1 and are closed under the product (a group)");
  if (!closed) throw std::invalid_argument("the stored elements are not a group");
  g.class_of.assign(n, -1);
  int classes = 0;
  for (std::size_t a = 0; a < n; ++a) {
    if (g.class_of[a] >= 0) continue;
    int size = 0;
    for (std::size_t h = 0; h < n; ++h) {
      const int c = g.find(g.elements[h] * g.elements[a] * conjugate(g.elements[h]));
      if (g.class_of[static_cast<std::size_t>(c)] < 0) {
        g.class_of[static_cast<std::size_t>(c)] = classes;
        ++size;
      }
    }
    g.class_size.push_back(size);
    ++classes;
  }
  return g;
}

// The class names of the certificates, from one element q = w + v (README, "Conventions"): the
// SU(2) trace for 2I and I; for 2T and T the axis too, where w = +-1/2: R(q) turns by 2 pi/3 about
// v (w > 0) or -v (w < 0), and that axis is a vertex of the tetrahedron (1,1,1), (1,-1,-1),
// (-1,1,-1), (-1,-1,1) exactly when the product of its components is positive.
std::string binary_class_name(const std::string& family, const GQ& q) {
  const Golden& w = q.w;
  if (w == Golden(1)) return "E";
  if (w == Golden(-1)) return "Ebar";
  if (w == Golden(0)) return family == "T" ? "6C2" : "30C2";
  if (family == "T") {
    const Rational s = (q.x * q.y * q.z).a;  // the components are +-1/2, so s != 0
    const bool positive_axis = negative(w) ? s < 0 : s > 0;
    const std::string bar = negative(w) ? "bar" : "";
    return std::string(positive_axis ? "4C3" : "4C3^2") + bar;
  }
  const Golden half(make_rational(1, 2)), phi_half(make_rational(1, 4), make_rational(1, 4)), inverse_half(make_rational(-1, 4), make_rational(1, 4));
  if (w == half) return "20C3";
  if (w == -half) return "20C3bar";
  if (w == phi_half) return "12C5";
  if (w == -phi_half) return "12C5bar";
  if (w == inverse_half) return "12C5^2";
  if (w == -inverse_half) return "12C5^2bar";
  return "?";
}

// The rotation group's name of R(q): tr R = 4w^2 - 1 for I; for T the same axis rule on the lift with w > 0.
std::string rotation_class_name(const std::string& family, const GQ& q) {
  const GQ p = negative(q.w) ? -q : q;
  const std::string binary = binary_class_name(family, p);
  if (binary == "E" || binary == "Ebar") return "E";
  if (binary == "6C2") return "3C2";
  if (binary == "30C2") return "15C2";
  return binary;  // 4C3, 4C3^2, 20C3, 12C5, 12C5^2
}

template <long D>
struct Table {
  std::string group;
  long order = 0;
  std::vector<std::string> class_names;
  std::vector<long> class_sizes;
  std::vector<int> representative;  // element index
  std::vector<std::string> irrep_names;
  std::vector<bool> spinorial;
  std::vector<std::vector<Quadratic<D>>> irr;
};

template <long D>
Table<D> parse_polyhedral_table(const Json& j, const Group& g) {
  Table<D> t;
  t.group = j.at("group").get<std::string>();
  t.order = j.at("order").get<long>();
  for (const Json& c : j.at("classes")) {
    t.class_names.push_back(c.at("name").get<std::string>());
    t.class_sizes.push_back(c.at("size").get<long>());
    const GQ q = parse_golden_quaternion(c.at("representative").get<std::string>());
    const int e = g.find(q);
    if (e < 0) throw std::invalid_argument("the representative of " + t.class_names.back() + " is not a stored element");
    if (parse_quadratic<5>(c.at("w").get<std::string>()) != q.w)
      throw std::invalid_argument("the w of " + t.class_names.back() + " is not its representative's scalar part");
    t.representative.push_back(e);
  }
  for (const Json& i : j.at("irreps")) {
    t.irrep_names.push_back(i.at("name").get<std::string>());
    t.spinorial.push_back(i.at("spinorial").get<bool>());
    std::vector<Quadratic<D>> values;
    for (const Json& v : i.at("characters")) values.push_back(parse_quadratic<D>(v.get<std::string>()));
    t.irr.push_back(std::move(values));
  }
  return t;
}

// Classes: each stored representative's recomputed class (of 2G; of G, the union with -q's), its
// size, its name by the rule; distinct classes that cover the group.
template <long D>
void check_classes(const Table<D>& t, const Group& g, const std::string& family, bool binary, Report& rep) {
  const int minus_one = g.find(GQ{Golden(-1), 0, 0, 0});
  std::vector<int> seen(g.class_size.size(), 0);
  long covered = 0;
  bool sizes = true, names = true, distinct = true;
  std::string where;
  for (std::size_t c = 0; c < t.class_names.size(); ++c) {
    const auto e = static_cast<std::size_t>(t.representative[c]);
    const int k = g.class_of[e];
    const int k_minus = g.class_of[static_cast<std::size_t>(g.product[static_cast<std::size_t>(minus_one)][e])];
    long size = g.class_size[static_cast<std::size_t>(k)];
    if (!binary) size = k == k_minus ? size / 2 : size;  // {q, -q} pairs of the classes of q and -q
    distinct = distinct && seen[static_cast<std::size_t>(k)]++ == 0 && (binary || k == k_minus || seen[static_cast<std::size_t>(k_minus)]++ == 0);
    covered += size;
    if (size != t.class_sizes[c]) {
      sizes = false;
      if (where.empty()) where = t.class_names[c] + " has " + std::to_string(size) + " elements";
    }
    const std::string name = binary ? binary_class_name(family, g.elements[e]) : rotation_class_name(family, g.elements[e]);
    if (name != t.class_names[c]) {
      names = false;
      if (where.empty()) where = "the class of the representative stored as " + t.class_names[c] + " is " + name;
    }
  }
  const long order = binary ? static_cast<long>(g.elements.size()) : static_cast<long>(g.elements.size()) / 2;
  rep.add(t.order == order, t.group + ": the order is " + std::to_string(order));
  rep.add(sizes && distinct && covered == order, t.group + ": the stored classes are the conjugacy classes, with their sizes", where);
  rep.add(names, t.group + ": every class name follows from its representative (trace and axis)", where);
}

template <long D>
Quadratic<D> inner(const Table<D>& t, const std::vector<Quadratic<D>>& f, const std::vector<Quadratic<D>>& h) {
  Quadratic<D> s;
  for (std::size_t c = 0; c < f.size(); ++c) s += Quadratic<D>(t.class_sizes[c]) * f[c] * h[c].conj();
  return s / Quadratic<D>(t.order);
}

template <long D>
void check_characters(const Table<D>& t, Report& rep) {
  const std::size_t k = t.class_names.size();
  rep.add(t.irr.size() == k, t.group + ": as many irreps as classes");
  // The checks below index characters by class and irreps by class: a table that is not square,
  // or has no Ebar column, stops here (as a failed check, never an out-of-range read).
  if (t.irr.size() != k || k < 2) throw std::invalid_argument(t.group + ": the table is not square with at least two classes");
  long squares = 0;
  bool integral = true, lengths = true;
  for (const auto& chi : t.irr) {
    lengths = lengths && chi.size() == k;
    if (!chi.empty() && chi[0].is_rational() && chi[0].a.get_den() == 1) squares += chi[0].a.get_num().get_si() * chi[0].a.get_num().get_si();
    for (const auto& v : chi) integral = integral && v.is_algebraic_integer();
  }
  if (!lengths) throw std::invalid_argument(t.group + ": a character row has the wrong length");
  rep.add(squares == t.order, t.group + ": the squared degrees sum to |G|");
  rep.add(integral, t.group + ": every value is an algebraic integer of Q(sqrt " + std::to_string(D) + ")");
  bool rows = true, columns = true;
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j) {
      rows = rows && inner(t, t.irr[i], t.irr[j]) == Quadratic<D>(i == j ? 1 : 0);
      Quadratic<D> s;
      for (std::size_t a = 0; a < t.irr.size(); ++a) s += t.irr[a][i] * t.irr[a][j].conj();
      columns = columns && s == (i == j ? Quadratic<D>(make_rational(t.order, t.class_sizes[i])) : Quadratic<D>(0));
    }
  rep.add(rows, t.group + ": the rows are orthonormal");
  rep.add(columns, t.group + ": the columns are orthogonal with |C_G(g)| = |G|/|C|");
}

// The name rules as characters built from geometry: tr R = 4w^2 - 1 and 2w (the rotation and the
// SU(2) representations), products, complex and Galois conjugates, Sym^2 (chi^2 + chi(g^2))/2 and
// differences of them. A rule's value is a virtual character; the stored row equals it and has
// norm 1 and positive degree, so it is irreducible. One-dimensional rows are checked to be
// homomorphisms outright.
template <long D>
void check_polyhedral_names(const Table<D>& t, const Group& g, const std::string& family, Report& rep) {
  using F = Quadratic<D>;
  using Row = std::vector<F>;
  const std::size_t k = t.class_names.size();
  std::map<std::string, const Row*> stored;
  for (std::size_t i = 0; i < t.irr.size(); ++i) stored[t.irrep_names[i]] = &t.irr[i];
  const std::vector<std::string> expected_names =
      family == "T" ? std::vector<std::string>{"A", "1E", "2E", "T", "E1/2", "1F3/2", "2F3/2"}
                    : std::vector<std::string>{"A", "T1", "T2", "G", "H", "E1/2", "E7/2", "G3/2", "I5/2"};
  rep.add(t.irrep_names == expected_names, t.group + ": the irreps are named " + (family == "T" ? "A 1E 2E T E1/2 1F3/2 2F3/2" : "A T1 T2 G H E1/2 E7/2 G3/2 I5/2") + ", in that order");
  if (t.irrep_names != expected_names) return;
  std::vector<int> square_class(k);
  std::vector<F> w(k);
  std::map<int, std::size_t> class_index;  // element -> stored class, through the recomputed class id
  for (std::size_t c = 0; c < k; ++c) class_index[g.class_of[static_cast<std::size_t>(t.representative[c])]] = c;
  auto stored_class = [&](int element) { return class_index.at(g.class_of[static_cast<std::size_t>(element)]); };
  for (std::size_t c = 0; c < k; ++c) {
    const auto e = static_cast<std::size_t>(t.representative[c]);
    w[c] = to_character_field<D>(g.elements[e].w);
    square_class[c] = static_cast<int>(stored_class(g.product[e][e]));
  }
  auto each = [&](const std::function<F(std::size_t)>& f) { Row r(k); for (std::size_t c = 0; c < k; ++c) r[c] = f(c); return r; };
  auto times = [&](const Row& a, const Row& b) { return each([&](std::size_t c) { return a[c] * b[c]; }); };
  auto minus = [&](const Row& a, const Row& b) { return each([&](std::size_t c) { return a[c] - b[c]; }); };
  auto galois = [&](const Row& a) { return each([&](std::size_t c) { return a[c].galois(); }); };
  auto conj = [&](const Row& a) { return each([&](std::size_t c) { return a[c].conj(); }); };
  auto sym2 = [&](const Row& a) {
    return each([&](std::size_t c) { return (a[c] * a[c] + a[static_cast<std::size_t>(square_class[c])]) / F(2); });
  };
  const Row one = each([](std::size_t) { return F(1); });
  const Row rotation = each([&](std::size_t c) { return F(4) * w[c] * w[c] - F(1); });
  const Row spinor = each([&](std::size_t c) { return F(2) * w[c]; });
  std::map<std::string, Row> rule;
  rule["A"] = one;
  rule["E1/2"] = spinor;
  if (family == "T") {
    // 1E: the stored one-dimensional row, a homomorphism, with value omega on 4C3.
    const Row& e1 = *stored.at("1E");
    bool homomorphism = true;
    for (std::size_t a = 0; a < g.elements.size(); ++a)
      for (std::size_t b = 0; b < g.elements.size(); ++b)
        homomorphism = homomorphism && e1[stored_class(static_cast<int>(a))] * e1[stored_class(static_cast<int>(b))] ==
                                           e1[stored_class(g.product[a][b])];
    std::size_t c3 = 0;
    while (c3 < k && t.class_names[c3] != "4C3") ++c3;
    const F omega(make_rational(-1, 2), make_rational(1, 2));
    rep.add(homomorphism && c3 < k && e1[c3] == omega, t.group + ": 1E is a homomorphism to C with value omega = e^{2 pi i/3} on 4C3");
    rule["1E"] = e1;
    rule["2E"] = conj(e1);
    rule["T"] = rotation;
    rule["1F3/2"] = times(spinor, rule["1E"]);
    rule["2F3/2"] = times(spinor, rule["2E"]);
  } else {
    rule["T1"] = rotation;
    rule["T2"] = galois(rotation);
    rule["H"] = minus(sym2(rotation), one);
    rule["G"] = minus(times(rule["T1"], rule["T2"]), rule["H"]);
    rule["E7/2"] = galois(spinor);
    rule["G3/2"] = minus(times(spinor, rotation), spinor);
    rule["I5/2"] = minus(times(spinor, rule["H"]), rule["G3/2"]);
  }
  std::string failed;
  for (std::size_t i = 0; i < t.irr.size(); ++i) {
    const std::string& name = t.irrep_names[i];
    const bool spin = t.irr[i][1] == -t.irr[i][0];
    if (t.spinorial[i] != spin && failed.empty()) failed = name + "'s spinorial flag";
    auto it = rule.find(name);
    if (it == rule.end()) continue;  // a name of the binary table absent from the rotation group's
    if (it->second != t.irr[i] && failed.empty()) failed = name + " is not its defining character";
  }
  rep.add(failed.empty(), t.group + ": every irrep equals the character its name defines (A; T, T1 = tr R; E1/2 = 2w; products, "
                              "conjugates, Sym^2 and differences of them)", failed);
}

// The rotation group's table is the binary table's non-spinorial part on the classes of q and -q.
template <long D>
void check_rotation_table(const Table<D>& rot, const Table<D>& bin, const Group& g, Report& rep) {
  bool same = true;
  std::map<int, std::size_t> bin_class;
  for (std::size_t c = 0; c < bin.class_names.size(); ++c) bin_class[g.class_of[static_cast<std::size_t>(bin.representative[c])]] = c;
  std::size_t r = 0;
  for (std::size_t i = 0; i < bin.irr.size(); ++i) {
    if (bin.spinorial[i]) continue;
    if (r >= rot.irr.size() || rot.irrep_names[r] != bin.irrep_names[i] || rot.spinorial[r]) {
      same = false;
      break;
    }
    for (std::size_t c = 0; c < rot.class_names.size(); ++c)
      same = same && rot.irr[r][c] == bin.irr[i][bin_class.at(g.class_of[static_cast<std::size_t>(rot.representative[c])])];
    ++r;
  }
  rep.add(same && r == rot.irr.size(), rot.group + ": its irreps are those of " + bin.group + " where -1 acts trivially");
}

template <long D>
void check_family(const Json& data, const std::string& family, std::size_t rows, const StreamedEntries& entries, Report& rep) {
  using F = Quadratic<D>;
  const Group g = checked_group(data, family, rep);
  const Table<D> rot = parse_polyhedral_table<D>(data.at("tables")[0], g);
  const Table<D> bin = parse_polyhedral_table<D>(data.at("tables")[1], g);
  rep.add(rot.group == family && bin.group == "2" + family, "the tables are of " + family + " and 2" + family);
  check_classes(rot, g, family, false, rep);
  check_classes(bin, g, family, true, rep);
  check_characters(rot, rep);
  check_characters(bin, rep);
  check_polyhedral_names(bin, g, family, rep);
  check_rotation_table(rot, bin, g, rep);
  // The branching rows, by this path's own recurrence U_{n+1} = 2w U_n - U_{n-1}.
  const std::size_t k = bin.class_names.size();
  std::vector<F> w(k), u_prev(k, F(0)), u(k, F(1));
  for (std::size_t c = 0; c < k; ++c) w[c] = to_character_field<D>(g.elements[static_cast<std::size_t>(bin.representative[c])].w);
  const long mmax = data.at("Mmax").get<long>();
  std::vector<std::vector<long>> n;  // recomputed n[M][irrep]
  std::vector<Json> expected;        // recomputed decomposition of each M, zeros left out
  bool dimensions = true;
  for (long M = 0; M <= mmax; ++M) {
    if (M > 0)
      for (std::size_t c = 0; c < k; ++c) {
        F next = F(2) * w[c] * u[c] - u_prev[c];
        u_prev[c] = u[c];
        u[c] = next;
      }
    std::vector<long> row;
    long dim = 0;
    Json decomposition = Json::object();
    for (std::size_t i = 0; i < bin.irr.size(); ++i) {
      const F m = inner(bin, u, bin.irr[i]);
      if (!m.is_rational() || m.a.get_den() != 1 || m.a < 0) throw std::invalid_argument("a multiplicity is not a natural number");
      row.push_back(m.a.get_num().get_si());
      dim += row.back() * bin.irr[i][0].a.get_num().get_si();
      if (row.back() != 0) decomposition[bin.irrep_names[i]] = row.back();
    }
    n.push_back(row);
    expected.push_back(decomposition);
    dimensions = dimensions && dim == M + 1;
  }
  bool in_order = rows == static_cast<std::size_t>(mmax + 1), decompositions = true;
  std::string where;
  entries([&](std::size_t r, const Json& row) {
    const long M = static_cast<long>(r);
    const std::string group = M % 2 == 0 ? family : "2" + family;
    if (M > mmax || row.at("M").get<long>() != M || row.at("group").get<std::string>() != group) {
      in_order = false;
      return;
    }
    const Json& stored = row.at("decomposition");
    const Json& want = expected[r];
    bool same = stored.size() == want.size();
    for (const auto& kv : want.items()) same = same && stored.contains(kv.key()) && stored.at(kv.key()).get<long>() == kv.value().get<long>();
    if (!same) {
      decompositions = false;
      if (where.empty()) where = "M = " + std::to_string(M);
    }
  });
  rep.add(in_order, "rows M = 0.." + std::to_string(mmax) + " in order, with the group of each parity");
  rep.add(decompositions, "every stored decomposition is D^(M/2) restricted to " + family + " / 2" + family + ", recomputed", where);
  rep.add(dimensions, "every decomposition has dimension M + 1");
  // The periodicity law: U_{n+P} = U_n off E and Ebar; the increment is the allowed regular part.
  const long P = data.at("period").get<long>();
  rep.add(P == rot.order, "the period P is |" + family + "| = " + std::to_string(rot.order));
  bool lemma = true;
  for (std::size_t c = 0; c < k; ++c) {
    const std::string& name = bin.class_names[c];
    if (name == "E" || name == "Ebar") {
      lemma = lemma && w[c] == F(name == "E" ? 1 : -1);
      continue;
    }
    std::vector<F> v{F(1), F(2) * w[c]};
    for (long m = 2; m <= P + 1; ++m) v.push_back(F(2) * w[c] * v[static_cast<std::size_t>(m - 1)] - v[static_cast<std::size_t>(m - 2)]);
    lemma = lemma && v[static_cast<std::size_t>(P)] == v[0] && v[static_cast<std::size_t>(P + 1)] == v[1];
  }
  rep.add(lemma, "U_{n+P}(w) = U_n(w) on every class except E (w = 1) and Ebar (w = -1)");
  bool increment = true;
  for (int parity = 0; parity < 2; ++parity)
    for (std::size_t c = 0; c < k; ++c) {
      F s;
      for (std::size_t i = 0; i < bin.irr.size(); ++i)
        if (bin.spinorial[i] == (parity == 1)) s += bin.irr[i][0] * bin.irr[i][c];
      const std::string& name = bin.class_names[c];
      increment = increment && s == (name == "E" ? F(P) : name == "Ebar" ? F(parity == 0 ? P : -P) : F(0));
    }
  rep.add(increment, "sum of (dim Gamma) chi_Gamma over the allowed irreps = chi_{j+P/2} - chi_j on every class");
  bool direct = true;
  for (long M = 0; M + P <= mmax; ++M)
    for (std::size_t i = 0; i < bin.irr.size(); ++i) {
      const long d = bin.spinorial[i] == (M % 2 == 1) ? bin.irr[i][0].a.get_num().get_si() : 0;
      direct = direct && n[static_cast<std::size_t>(M + P)][i] == n[static_cast<std::size_t>(M)][i] + d;
    }
  rep.add(direct, "n(M+P) = n(M) + dim directly on M = 0.." + std::to_string(std::max(-1L, mmax - P)));
}

}  // namespace

void check_polyhedral(const Json& data, std::size_t rows, const StreamedEntries& entries, Report& rep) {
  const std::string family = data.at("family").get<std::string>();
  if (family == "T") check_family<-3>(data, family, rows, entries, rep);
  else check_family<5>(data, family, rows, entries, rep);
}

}  // namespace cubemono::checker
