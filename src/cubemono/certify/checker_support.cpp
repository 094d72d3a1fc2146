// Parsers and shared checks of the certificate checker.
#include "cubemono/certify/checker_support.h"

namespace cubemono::checker {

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

namespace {

// sqrt(r) in Q(sqrt2) for a rational r >= 0 that is a square there: r = (p/q)^2, or r = p^2/(2q^2)
// with root (p/2q) sqrt2.
QSqrt2 sqrt_in_qsqrt2(const Rational& r) {
  auto square_root = [](const Rational& x, Rational& root) {
    if (sgn(x) < 0 || !mpz_perfect_square_p(x.get_num_mpz_t()) || !mpz_perfect_square_p(x.get_den_mpz_t())) return false;
    root = Rational(sqrt(mpz_class(x.get_num())), sqrt(mpz_class(x.get_den())));
    root.canonicalize();
    return true;
  };
  Rational root;
  if (square_root(r, root)) return QSqrt2(root);
  if (square_root(r * 2, root)) return QSqrt2(Rational(0), root / 2);
  throw std::invalid_argument("not a rotation of the cube (an entry of its lift is not in Q(sqrt2))");
}

}  // namespace

Q lift_rotation(const Matrix<Rational>& r) {
  // R = (w^2 - |v|^2) I + 2 v v^T + 2 w [v]_x, so tr R = 4w^2 - 1, R_ii = 2w^2 - 1 + 2 v_i^2 and
  // R_32 - R_23 = 4 w v_1 (cyclically); for w = 0, R_ij = 2 v_i v_j.
  const Rational tr = r(0, 0) + r(1, 1) + r(2, 2);
  Q q;
  q.w = sqrt_in_qsqrt2((tr + 1) / 4);
  if (!q.w.is_zero()) {
    const QSqrt2 four_w = QSqrt2(4) * q.w;
    q.x = QSqrt2(r(2, 1) - r(1, 2)) / four_w;
    q.y = QSqrt2(r(0, 2) - r(2, 0)) / four_w;
    q.z = QSqrt2(r(1, 0) - r(0, 1)) / four_w;
  } else {
    int lead = 0;
    for (int i = 1; i < 3; ++i)
      if (r(i, i) > r(lead, lead)) lead = i;
    QSqrt2* v[3] = {&q.x, &q.y, &q.z};
    *v[lead] = sqrt_in_qsqrt2((r(lead, lead) + 1) / 2);
    if (v[lead]->is_zero()) throw std::invalid_argument("not a rotation (no axis)");
    for (int j = 0; j < 3; ++j)
      if (j != lead) *v[j] = QSqrt2(r(lead, j)) / (QSqrt2(2) * *v[lead]);
  }
  if (q.norm2() != QSqrt2(1) || rotation_by_action(q) != r) throw std::invalid_argument("not a rotation of the cube");
  return q;
}

StoredTable parse_table(const Json& j) {
  // The shape, the bounds (order 1..48, 1..8 classes, sizes 1..48, one character value per class)
  // and the formats were validated before any check runs (validate_certificate).
  StoredTable t;
  t.group = j.at("group").get<std::string>();
  t.order = j.at("order").get<long>();
  for (const Json& c : j.at("classes")) {
    t.class_names.push_back(c.at("name").get<std::string>());
    t.class_sizes.push_back(c.at("size").get<long>());
    t.w.push_back(parse_qsqrt2(c.at("w").get<std::string>()));
    t.representatives.push_back(parse_quaternion(c.at("representative").get<std::string>()));
  }
  for (const Json& i : j.at("irreps")) {
    t.irrep_names.push_back(i.at("name").get<std::string>());
    t.spinorial.push_back(i.at("spinorial").get<bool>());
    std::vector<QSqrt2> values;
    for (const Json& v : i.at("characters")) values.push_back(parse_qsqrt2(v.get<std::string>()));
    t.irr.push_back(values);
  }
  return t;
}

std::array<StoredTable, 2> checked_tables(const Json& data, Report& rep) {
  std::array<StoredTable, 2> tables = {parse_table(data.at("tables").at(0)), parse_table(data.at("tables").at(1))};
  if (tables[0].group != "O" || tables[1].group != "2O") throw std::invalid_argument("the tables are not O and 2O, in that order");
  for (const StoredTable& t : tables) {
    check_table(t, rep);
    check_names(t, rep);
  }
  return tables;
}

QSqrt2 inner(const StoredTable& t, const std::vector<QSqrt2>& f, const std::vector<QSqrt2>& g) {
  QSqrt2 s;
  for (std::size_t c = 0; c < f.size(); ++c) s += QSqrt2(t.class_sizes[c]) * f[c] * g[c];
  return s / QSqrt2(t.order);
}

void check_table(const StoredTable& t, Report& rep) {
  const std::size_t k = t.class_names.size();
  long total = 0;
  for (long s : t.class_sizes) total += s;
  rep.add(total == t.order, t.group + ": class sizes sum to |G| = " + std::to_string(t.order));
  rep.add(t.irr.size() == k, t.group + ": " + std::to_string(t.irr.size()) + " irreps for " + std::to_string(k) + " classes");
  // In GMP integers: a stored degree may be any value, and its square must not wrap.
  QSqrt2 d2;
  bool integral = true;
  for (const auto& chi : t.irr) {
    d2 += chi[0] * chi[0];
    for (const QSqrt2& v : chi) integral = integral && is_integer(v.rational_part()) && is_integer(v.sqrt2_part());
  }
  rep.add(d2 == QSqrt2(t.order), t.group + ": squared degrees sum to |G|");
  rep.add(integral, t.group + ": every value lies in Z[sqrt2]");
  bool rows = true, cols = true;
  for (std::size_t i = 0; i < t.irr.size(); ++i)
    for (std::size_t j = 0; j < t.irr.size(); ++j) rows = rows && inner(t, t.irr[i], t.irr[j]) == QSqrt2(i == j ? 1 : 0);
  for (std::size_t c = 0; c < k; ++c)
    for (std::size_t c2 = 0; c2 < k; ++c2) {
      QSqrt2 s;
      for (const auto& chi : t.irr) s += chi[c] * chi[c2];
      cols = cols && s == (c == c2 ? QSqrt2(Rational(t.order) / Rational(t.class_sizes[c])) : QSqrt2());
    }
  rep.add(rows, t.group + ": rows orthonormal");
  rep.add(cols, t.group + ": columns orthogonal with norms |G|/|C|");
}

}  // namespace cubemono::checker
