// Parsers and shared checks of the certificate checker.
#include "cubemono/certify/checker_support.h"

namespace cubemono::checker {

std::vector<std::string> split_words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

long bounded_integer(const Json& j, const std::string& key, long lo, long hi, const std::string& where) {
  const std::string at = where + "." + key;
  if (!j.is_object() || !j.contains(key)) throw std::invalid_argument(at + ": missing");
  const Json& v = j.at(key);
  if (!v.is_number_integer()) throw std::invalid_argument(at + ": expected an integer, got " + v.dump());
  // nlohmann keeps integers as int64 or uint64: a large unsigned is compared as unsigned, never
  // converted to a (negative) long first.
  bool in_range = false;
  long long value = 0;
  if (v.is_number_unsigned()) {
    const unsigned long long u = v.get<unsigned long long>();
    in_range = hi >= 0 && u <= static_cast<unsigned long long>(hi) && static_cast<long long>(u) >= lo;
    value = in_range ? static_cast<long long>(u) : 0;
  } else {
    value = v.get<long long>();
    in_range = value >= lo && value <= hi;
  }
  if (!in_range)
    throw std::invalid_argument(at + ": expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + v.dump());
  return static_cast<long>(value);
}

const Json& bounded_array(const Json& j, const std::string& key, std::size_t lo, std::size_t hi, const std::string& where) {
  const std::string at = where + "." + key;
  if (!j.is_object() || !j.contains(key)) throw std::invalid_argument(at + ": missing");
  const Json& v = j.at(key);
  if (!v.is_array() || v.size() < lo || v.size() > hi)
    throw std::invalid_argument(at + ": expected an array of " + std::to_string(lo) + ".." + std::to_string(hi) + " entries");
  return v;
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

StoredTable parse_table(const Json& j) {
  // The cube groups have order 24 and 48 and at most 8 classes: bounds that keep every later
  // division and index in range (a class of size 0 would divide by zero in the column relations).
  constexpr long kMaxOrder = 48;
  constexpr std::size_t kMaxClasses = 8;
  StoredTable t;
  t.group = j.at("group").get<std::string>();
  const std::string where = "table " + t.group;
  t.order = bounded_integer(j, "order", 1, kMaxOrder, where);
  const Json& classes = bounded_array(j, "classes", 1, kMaxClasses, where);
  for (std::size_t k = 0; k < classes.size(); ++k) {
    const Json& c = classes[k];
    t.class_names.push_back(c.at("name").get<std::string>());
    t.class_sizes.push_back(bounded_integer(c, "size", 1, t.order, where + ".classes[" + std::to_string(k) + "]"));
    if (c.contains("w")) t.w.push_back(parse_qsqrt2(c.at("w").get<std::string>()));
    if (c.contains("representative")) t.representatives.push_back(parse_quaternion(c.at("representative").get<std::string>()));
  }
  for (const Json& i : bounded_array(j, "irreps", 1, kMaxClasses, where)) {
    t.irrep_names.push_back(i.at("name").get<std::string>());
    t.spinorial.push_back(i.value("spinorial", false));
    std::vector<QSqrt2> values;
    for (const Json& v : i.at("characters")) values.push_back(parse_qsqrt2(v.get<std::string>()));
    if (values.size() != t.class_names.size()) throw std::invalid_argument("a character has the wrong length");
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
  long d2 = 0;
  bool integral = true;
  for (const auto& chi : t.irr) {
    d2 += chi[0].rational_part().get_num().get_si() * chi[0].rational_part().get_num().get_si();
    for (const QSqrt2& v : chi) integral = integral && is_integer(v.rational_part()) && is_integer(v.sqrt2_part());
  }
  rep.add(d2 == t.order, t.group + ": squared degrees sum to |G|");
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
