// Burnside's algorithm over a quadratic character field inside Q(zeta_N), for T, 2T, I and 2I.
#include "cubemono/group/polyhedral_characters.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <stdexcept>

#include "cubemono/exact/matrix.h"

namespace cubemono {

namespace {

using Poly = std::vector<Rational>;  // c_0..c_n

void trim(Poly& p) {
  while (p.size() > 1 && p.back() == 0) p.pop_back();
}

// The remainder of a by b (b != 0).
Poly remainder(Poly a, const Poly& b) {
  trim(a);
  while (a.size() >= b.size() && !(a.size() == 1 && a[0] == 0)) {
    const Rational f = a.back() / b.back();
    const std::size_t shift = a.size() - b.size();
    for (std::size_t j = 0; j < b.size(); ++j) a[shift + j] -= f * b[j];
    a.pop_back();
    trim(a);
  }
  return a;
}

Poly quotient(Poly a, const Poly& b) {
  Poly q(a.size() >= b.size() ? a.size() - b.size() + 1 : 1);
  while (a.size() >= b.size()) {
    const Rational f = a.back() / b.back();
    const std::size_t shift = a.size() - b.size();
    q[shift] = f;
    for (std::size_t j = 0; j < b.size(); ++j) a[shift + j] -= f * b[j];
    a.pop_back();
  }
  return q;
}

bool is_zero(const Poly& p) { return std::all_of(p.begin(), p.end(), [](const Rational& c) { return c == 0; }); }

Poly gcd(Poly a, Poly b) {
  trim(a);
  trim(b);
  while (!is_zero(b)) {
    Poly r = remainder(a, b);
    a = std::move(b);
    b = std::move(r);
  }
  return a;
}

// p / gcd(p, p'): the same roots, each simple, made monic.
Poly square_free(const Poly& p) {
  Poly d(p.size() > 1 ? p.size() - 1 : 1);
  for (std::size_t k = 1; k < p.size(); ++k) d[k - 1] = p[k] * static_cast<long>(k);
  Poly q = quotient(p, gcd(p, d));
  trim(q);
  const Rational lead = q.back();
  for (Rational& c : q) c /= lead;
  return q;
}

// The complex roots of a monic polynomial with simple roots (Durand-Kerner; these have degree <= 9).
std::vector<std::complex<double>> numeric_roots(const Poly& p) {
  const std::size_t n = p.size() - 1;
  std::vector<std::complex<double>> z(n);
  for (std::size_t k = 0; k < n; ++k) z[k] = std::pow(std::complex<double>(0.4, 0.9), static_cast<double>(k)) * 2.0;
  auto value = [&](std::complex<double> x) {
    std::complex<double> v = 0;
    for (std::size_t k = p.size(); k-- > 0;) v = v * x + p[k].get_d();
    return v;
  };
  for (int iteration = 0; iteration < 2000; ++iteration) {
    double change = 0;
    for (std::size_t k = 0; k < n; ++k) {
      std::complex<double> den = 1;
      for (std::size_t j = 0; j < n; ++j)
        if (j != k) den *= z[k] - z[j];
      const std::complex<double> step = value(z[k]) / den;
      z[k] -= step;
      change = std::max(change, std::abs(step));
    }
    if (change < 1e-14) break;
  }
  return z;
}

template <int N>
Cyclotomic<N> evaluate(const Poly& p, const Cyclotomic<N>& x) {
  Cyclotomic<N> v(0);
  for (std::size_t k = p.size(); k-- > 0;) v = v * x + Cyclotomic<N>(p[k]);
  return v;
}

template <int N>
std::vector<PolyhedralClassFunction<N>> burnside(const PolyhedralGroup& g, long D, const Cyclotomic<N>& sqrt_d) {
  using F = Cyclotomic<N>;
  const std::size_t k = g.classes.size();
  const auto a = class_multiplication_coefficients(g.table, g.classes, g.class_of);
  std::vector<Matrix<F>> spaces{Matrix<F>::identity(k)};
  auto all_lines = [&] { return std::all_of(spaces.begin(), spaces.end(), [](const Matrix<F>& w) { return w.cols() == 1; }); };
  for (std::size_t r = 0; r < k && !all_lines(); ++r) {
    Matrix<Rational> ar(k, k);
    Matrix<F> af(k, k);
    for (std::size_t s = 0; s < k; ++s)
      for (std::size_t t = 0; t < k; ++t) {
        ar(s, t) = a[r][s][t];
        af(s, t) = F(Rational(a[r][s][t]));
      }
    const std::vector<F> roots = quadratic_integer_roots<N>(characteristic_polynomial(ar), D, sqrt_d);
    std::vector<Matrix<F>> refined;
    for (const Matrix<F>& w : spaces) {
      if (w.cols() == 1) {
        refined.push_back(w);
        continue;
      }
      std::size_t found = 0;
      for (const F& lambda : roots) {
        Matrix<F> shifted = af;
        for (std::size_t i = 0; i < k; ++i) shifted(i, i) -= lambda;
        const Matrix<F> kernel = null_space(shifted * w);
        if (kernel.cols() == 0) continue;
        refined.push_back(w * kernel);
        found += kernel.cols();
      }
      if (found != w.cols()) throw std::logic_error(g.name + ": a class-matrix eigenvalue lies outside the character field's integers");
    }
    spaces = refined;
  }
  const std::vector<int> inv = inverses(g.table);
  std::vector<PolyhedralClassFunction<N>> chars;
  for (const Matrix<F>& w : spaces) {
    if (w.cols() != 1) throw std::logic_error(g.name + ": a common eigenspace is not 1-dimensional");
    // omega_C = |C| chi(C) / chi(1), normalized so that omega on the identity class is 1.
    std::vector<F> omega(k);
    for (std::size_t c = 0; c < k; ++c) omega[c] = w(c, 0) / w(0, 0);
    // sum_g |chi(g)|^2 = |G| fixes chi(1)^2 = |G| / sum_C omega_C omega_{C^-1} / |C|.
    F s(0);
    for (std::size_t c = 0; c < k; ++c) {
      const std::size_t c_inv = static_cast<std::size_t>(g.class_of[static_cast<std::size_t>(inv[static_cast<std::size_t>(g.classes[c].front())])]);
      s += omega[c] * omega[c_inv] / F(static_cast<long>(g.classes[c].size()));
    }
    if (!s.is_rational() || s.is_zero()) throw std::logic_error(g.name + ": a degree normalization is not a rational number");
    Rational d2 = Rational(static_cast<long>(g.table.order())) / s.coefficients()[0];
    d2.canonicalize();
    const mpz_class d = sqrt(d2.get_num());
    if (d2.get_den() != 1 || d * d != d2.get_num()) throw std::logic_error(g.name + ": chi(1)^2 = " + to_string(d2) + " is not a square integer");
    PolyhedralClassFunction<N> chi(k);
    for (std::size_t c = 0; c < k; ++c) chi[c] = F(Rational(d)) * omega[c] / F(static_cast<long>(g.classes[c].size()));
    chars.push_back(std::move(chi));
  }
  return chars;
}

}  // namespace

template <int N>
std::vector<Cyclotomic<N>> quadratic_integer_roots(const std::vector<Rational>& p, long D, const Cyclotomic<N>& sqrt_d) {
  const Poly q = square_free(p);
  const std::vector<std::complex<double>> z = numeric_roots(q);
  const double root_d = std::sqrt(std::abs(static_cast<double>(D)));
  std::vector<Cyclotomic<N>> out;
  auto near_integer = [](double x) { return std::abs(x - std::round(x)) < 1e-6; };
  // lambda = (a + b sqrt D)/2 and its conjugate (a - b sqrt D)/2 are both roots: a = z_i + z_j,
  // b sqrt D = z_i - z_j (for D < 0 the conjugate is the complex conjugate, z_j = conj(z_i)).
  for (const auto& zi : z)
    for (const auto& zj : z) {
      const std::complex<double> sum = zi + zj, diff = zi - zj;
      double a = 0, b = 0;
      if (D > 0) {
        if (std::abs(sum.imag()) > 1e-6 || std::abs(diff.imag()) > 1e-6) continue;
        a = sum.real();
        b = diff.real() / root_d;
      } else {
        if (std::abs(sum.imag()) > 1e-6 || std::abs(diff.real()) > 1e-6) continue;
        a = sum.real();
        b = diff.imag() / root_d;
      }
      if (!near_integer(a) || !near_integer(b)) continue;
      const Cyclotomic<N> lambda =
          (Cyclotomic<N>(static_cast<long>(std::lround(a))) + Cyclotomic<N>(static_cast<long>(std::lround(b))) * sqrt_d) / Cyclotomic<N>(2);
      if (!evaluate(q, lambda).is_zero()) continue;  // decided exactly
      if (std::find(out.begin(), out.end(), lambda) == out.end()) out.push_back(lambda);
    }
  return out;
}

template std::vector<Cyclotomic<3>> quadratic_integer_roots<3>(const std::vector<Rational>&, long, const Cyclotomic<3>&);
template std::vector<Cyclotomic<5>> quadratic_integer_roots<5>(const std::vector<Rational>&, long, const Cyclotomic<5>&);

std::vector<PolyhedralClassFunction<3>> tetrahedral_characters(const PolyhedralGroup& g) {
  if (g.name != "T" && g.name != "2T") throw std::invalid_argument("tetrahedral_characters: the group is " + g.name + ", not T or 2T");
  // sqrt(-3) = zeta_3 - zeta_3^-1 = 2 zeta_3 + 1.
  return burnside<3>(g, -3, Cyclotomic<3>::zeta() - Cyclotomic<3>::zeta(-1));
}

std::vector<PolyhedralClassFunction<5>> icosahedral_characters(const PolyhedralGroup& g) {
  if (g.name != "I" && g.name != "2I") throw std::invalid_argument("icosahedral_characters: the group is " + g.name + ", not I or 2I");
  return burnside<5>(g, 5, Cyclotomic<5>::sqrt5());
}

namespace {

// The one derived character that `rule` picks (std::logic_error if none or several).
template <int N>
const PolyhedralClassFunction<N>& unique(const PolyhedralGroup& g, const std::vector<PolyhedralClassFunction<N>>& derived, const std::string& name,
                                         const std::function<bool(const PolyhedralClassFunction<N>&)>& rule) {
  std::vector<const PolyhedralClassFunction<N>*> hits;
  for (const auto& f : derived)
    if (rule(f)) hits.push_back(&f);
  if (hits.size() != 1) throw std::logic_error(g.name + ": irrep " + name + " matched " + std::to_string(hits.size()) + " derived characters");
  return *hits.front();
}

// Names the derived characters: each rule picks exactly one, and every character is picked.
template <int N>
PolyhedralCharacterTable<N> named(const PolyhedralGroup& g, const std::vector<PolyhedralClassFunction<N>>& derived,
                                  const std::vector<std::pair<std::string, std::function<bool(const PolyhedralClassFunction<N>&)>>>& rules) {
  PolyhedralCharacterTable<N> t;
  t.group = g.name;
  t.class_names = g.class_names;
  const std::vector<int> orders = element_orders(g.table);
  for (const auto& c : g.classes) {
    t.class_sizes.push_back(static_cast<long>(c.size()));
    t.class_orders.push_back(orders[static_cast<std::size_t>(c.front())]);
  }
  for (const auto& [name, rule] : rules) {
    t.irrep_names.push_back(name);
    t.irr.push_back(unique<N>(g, derived, name, rule));
  }
  if (t.irr.size() != derived.size()) throw std::logic_error(g.name + ": " + std::to_string(derived.size() - t.irr.size()) + " characters left unnamed");
  return t;
}

template <int N>
PolyhedralClassFunction<N> times(const PolyhedralClassFunction<N>& a, const PolyhedralClassFunction<N>& b) {
  PolyhedralClassFunction<N> p(a.size());
  for (std::size_t c = 0; c < a.size(); ++c) p[c] = a[c] * b[c];
  return p;
}

template <int N>
PolyhedralClassFunction<N> galois_image(const PolyhedralClassFunction<N>& f, long t) {
  PolyhedralClassFunction<N> out;
  for (const auto& v : f) out.push_back(v.galois(t));
  return out;
}

std::size_t class_named(const PolyhedralGroup& g, const std::string& name) {
  const auto it = std::find(g.class_names.begin(), g.class_names.end(), name);
  if (it == g.class_names.end()) throw std::logic_error(g.name + ": no class " + name);
  return static_cast<std::size_t>(it - g.class_names.begin());
}

// The value of a field element of the lifts' field Q(zeta_5) that is rational, in Q(zeta_N).
}  // namespace

PolyhedralCharacterTable<3> tetrahedral_character_table(const PolyhedralGroup& g) {
  using C = Cyclotomic<3>;
  using Fn = PolyhedralClassFunction<3>;
  const auto derived = tetrahedral_characters(g);
  const bool spin = g.name == "2T";
  // T's classes as seen from g: for 2T, a character of T is one with chi(Ebar) = chi(E).
  const std::size_t c3 = class_named(g, "4C3");
  Fn trace, one(g.classes.size(), C(1)), spin_half;
  for (const auto& cls : g.classes) {
    trace.push_back(in_field<3>(g.rotations[static_cast<std::size_t>(cls.front())].trace()));
    spin_half.push_back(in_field<3>(GoldenField(2) * g.lifts[static_cast<std::size_t>(cls.front())].w));
  }
  auto non_spinorial = [&](const Fn& f) { return !spin || f[1] == f[0]; };
  auto one_dim_with = [&](const C& value) { return [&, value](const Fn& f) { return f[0] == C(1) && f[c3] == value && non_spinorial(f); }; };
  const C w = C::zeta(), w2 = C::zeta(2);
  std::vector<std::pair<std::string, std::function<bool(const Fn&)>>> rules = {
      {"A", [&](const Fn& f) { return f == one; }},
      {"1E", one_dim_with(w)},
      {"2E", one_dim_with(w2)},
      {"T", [&](const Fn& f) { return f == trace; }}};
  if (spin) {
    const Fn e1 = unique<3>(g, derived, "1E", rules[1].second), e2 = unique<3>(g, derived, "2E", rules[2].second);
    rules.push_back({"E1/2", [&](const Fn& f) { return f == spin_half; }});
    rules.push_back({"1F3/2", [&, e1](const Fn& f) { return f == times(spin_half, e1); }});
    rules.push_back({"2F3/2", [&, e2](const Fn& f) { return f == times(spin_half, e2); }});
  }
  return named<3>(g, derived, rules);
}

PolyhedralCharacterTable<5> icosahedral_character_table(const PolyhedralGroup& g) {
  using C = Cyclotomic<5>;
  using Fn = PolyhedralClassFunction<5>;
  const auto derived = icosahedral_characters(g);
  const bool spin = g.name == "2I";
  Fn trace, one(g.classes.size(), C(1)), spin_half;
  for (const auto& cls : g.classes) {
    trace.push_back(g.rotations[static_cast<std::size_t>(cls.front())].trace());
    spin_half.push_back(C(2) * g.lifts[static_cast<std::size_t>(cls.front())].w);
  }
  auto spinorial = [&](const Fn& f) { return spin && f[1] == -f[0]; };
  auto of_degree = [&](long d, bool spinor) { return [&, d, spinor](const Fn& f) { return f[0] == C(d) && spinorial(f) == spinor; }; };
  // zeta_5 -> zeta_5^2 takes sqrt5 to -sqrt5: the Galois partner of a character with values in Q(sqrt5).
  std::vector<std::pair<std::string, std::function<bool(const Fn&)>>> rules = {
      {"A", [&](const Fn& f) { return f == one; }},
      {"T1", [&](const Fn& f) { return f == trace; }},
      {"T2", [&](const Fn& f) { return f == galois_image(trace, 2); }},
      {"G", of_degree(4, false)},
      {"H", of_degree(5, false)}};
  if (spin) {
    rules.push_back({"E1/2", [&](const Fn& f) { return f == spin_half; }});
    rules.push_back({"E7/2", [&](const Fn& f) { return f == galois_image(spin_half, 2); }});
    rules.push_back({"G3/2", of_degree(4, true)});
    rules.push_back({"I5/2", of_degree(6, true)});
  }
  return named<5>(g, derived, rules);
}

namespace {

template <int N>
std::vector<long> branching_of(const PolyhedralGroup& binary, const PolyhedralCharacterTable<N>& table, long M) {
  using F = Cyclotomic<N>;
  if (M < 0) throw std::invalid_argument("polyhedral_branching: M = " + std::to_string(M) + " is negative");
  if (table.class_names != binary.class_names) throw std::invalid_argument("polyhedral_branching: the table is not of " + binary.name);
  std::vector<F> chi_j;
  for (const auto& cls : binary.classes) {
    // chi_{n/2}(w) = sum over m = -n/2..n/2 of e^{i m theta}: U_n(w), by U_{n+1} = 2 w U_n - U_{n-1}.
    const F w = in_field<N>(binary.lifts[static_cast<std::size_t>(cls.front())].w);
    F previous(1), current = F(2) * w;  // U_0, U_1
    if (M == 0) current = previous;
    for (long n = 2; n <= M; ++n) {
      F next = F(2) * w * current - previous;
      previous = std::move(current);
      current = std::move(next);
    }
    chi_j.push_back(current);
  }
  const F order(static_cast<long>(binary.table.order()));
  std::vector<long> out;
  for (std::size_t i = 0; i < table.irr.size(); ++i) {
    F s(0);
    for (std::size_t c = 0; c < chi_j.size(); ++c) s += F(table.class_sizes[c]) * chi_j[c] * table.irr[i][c].conj();
    s /= order;
    if (!s.is_rational() || s.coefficients()[0].get_den() != 1 || s.coefficients()[0] < 0)
      throw std::logic_error(binary.name + ": the multiplicity of " + table.irrep_names[i] + " in D^(" + std::to_string(M) + "/2) is " + to_string(s));
    out.push_back(s.coefficients()[0].get_num().get_si());
  }
  return out;
}

}  // namespace

std::vector<long> polyhedral_branching(const PolyhedralGroup& binary, const PolyhedralCharacterTable<3>& table, long M) {
  return branching_of<3>(binary, table, M);
}
std::vector<long> polyhedral_branching(const PolyhedralGroup& binary, const PolyhedralCharacterTable<5>& table, long M) {
  return branching_of<5>(binary, table, M);
}

namespace {

template <int N>
CheckList consistency_of(const PolyhedralCharacterTable<N>& t) {
  using F = Cyclotomic<N>;
  CheckList out;
  const std::size_t k = t.class_sizes.size();
  long order = 0;
  for (long s : t.class_sizes) order += s;
  out.add(t.irr.size() == k, t.group + ": as many irreps as classes (" + std::to_string(k) + ")");
  long squares = 0;
  bool integral = true;
  for (const auto& chi : t.irr) {
    const F& d = chi[0];
    if (d.is_rational()) squares += Rational(d.coefficients()[0] * d.coefficients()[0]).get_num().get_si();
    for (const F& v : chi)
      for (const Rational& c : v.coefficients()) integral = integral && c.get_den() == 1;
  }
  out.add(squares == order, t.group + ": the squared degrees sum to |G| = " + std::to_string(order));
  out.add(integral, t.group + ": every value is an algebraic integer (integral in Z[zeta" + std::to_string(N) + "])");
  bool rows = true, columns = true;
  for (std::size_t i = 0; i < t.irr.size(); ++i)
    for (std::size_t j = 0; j < t.irr.size(); ++j) {
      F r(0);
      for (std::size_t c = 0; c < k; ++c) r += F(t.class_sizes[c]) * t.irr[i][c] * t.irr[j][c].conj();
      rows = rows && r == (i == j ? F(order) : F(0));
    }
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t b = 0; b < k; ++b) {
      F s(0);
      for (const auto& chi : t.irr) s += chi[a] * chi[b].conj();
      columns = columns && s == (a == b ? F(order) / F(t.class_sizes[a]) : F(0));
    }
  out.add(rows, t.group + ": the rows are orthonormal (first orthogonality relation)");
  out.add(columns, t.group + ": the columns are orthogonal with |C_G(g)| = |G|/|C| (second relation)");
  return out;
}

}  // namespace

CheckList polyhedral_consistency_checks(const PolyhedralCharacterTable<3>& t) { return consistency_of<3>(t); }
CheckList polyhedral_consistency_checks(const PolyhedralCharacterTable<5>& t) { return consistency_of<5>(t); }

PolyhedralBranching polyhedral_branching_row(const std::string& family, long M) {
  if (family != "T" && family != "I") throw std::invalid_argument("polyhedral_branching_row: the family is '" + family + "', not T or I");
  const PolyhedralGroup& binary = polyhedral_group_named("2" + family);
  PolyhedralBranching out;
  out.M = M;
  out.group = M % 2 == 0 ? family : "2" + family;
  if (family == "T") {
    const PolyhedralCharacterTable<3>& table = cached_binary_tetrahedral_table();
    out.irrep_names = table.irrep_names;
    out.multiplicity = polyhedral_branching(binary, table, M);
  } else {
    const PolyhedralCharacterTable<5>& table = cached_binary_icosahedral_table();
    out.irrep_names = table.irrep_names;
    out.multiplicity = polyhedral_branching(binary, table, M);
  }
  return out;
}

const PolyhedralCharacterTable<3>& cached_binary_tetrahedral_table() {
  static const PolyhedralCharacterTable<3> table = tetrahedral_character_table(polyhedral_group_named("2T"));
  return table;
}

const PolyhedralCharacterTable<5>& cached_binary_icosahedral_table() {
  static const PolyhedralCharacterTable<5> table = icosahedral_character_table(polyhedral_group_named("2I"));
  return table;
}


std::string decomposition_text(const PolyhedralBranching& b, const std::string& separator, const std::string& times,
                               const std::function<std::string(const std::string&)>& name) {
  std::string out;
  for (std::size_t i = 0; i < b.multiplicity.size(); ++i) {
    if (b.multiplicity[i] == 0) continue;
    if (!out.empty()) out += separator;
    if (b.multiplicity[i] != 1) out += std::to_string(b.multiplicity[i]) + times;
    out += name(b.irrep_names[i]);
  }
  return out;
}

std::string decomposition_text(const PolyhedralBranching& b) {
  return decomposition_text(b, " + ", " ", [](const std::string& n) { return n; });
}

std::string polyhedral_value_text(const Cyclotomic<3>& x) {
  // x = a + b sqrt(-3): a = (x + conj x)/2, b sqrt(-3) = (x - conj x)/2, sqrt(-3) = 2 zeta_3 + 1.
  const Cyclotomic<3> s = Cyclotomic<3>::zeta() - Cyclotomic<3>::zeta(-1);
  const Cyclotomic<3> a = (x + x.conj()) / Cyclotomic<3>(2), b = (x - x.conj()) / (Cyclotomic<3>(2) * s);
  return quadratic_text(a.coefficients()[0], b.coefficients()[0], "i*sqrt3");
}

std::string polyhedral_value_text(const Cyclotomic<5>& x) {
  // A real value of Q(zeta_5) lies in Q(sqrt5); zeta -> zeta^2 takes sqrt5 to -sqrt5.
  if (x != x.conj()) return to_string(x);
  const Cyclotomic<5> s = Cyclotomic<5>::sqrt5();
  const Cyclotomic<5> a = (x + x.galois(2)) / Cyclotomic<5>(2), b = (x - x.galois(2)) / (Cyclotomic<5>(2) * s);
  return quadratic_text(a.coefficients()[0], b.coefficients()[0], "sqrt5");
}

}  // namespace cubemono
