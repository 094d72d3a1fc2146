// verify-branching for T and I: rows by one pass of two independent recurrences, and the proof of
// the periodicity law from finitely many exact identities.
#include "cubemono/group/polyhedral_verification.h"

#include <stdexcept>

#include "cubemono/group/branching.h"
#include "cubemono/group/character_table.h"
#include "cubemono/group/cube_groups.h"

namespace cubemono {

namespace {

template <int N>
struct Family {
  const PolyhedralGroup& binary;
  const PolyhedralCharacterTable<N>& table;
};

template <int N>
std::vector<Cyclotomic<N>> class_w(const PolyhedralGroup& g) {
  std::vector<Cyclotomic<N>> w;
  for (const auto& cls : g.classes) w.push_back(in_field<N>(g.lifts[static_cast<std::size_t>(cls.front())].w));
  return w;
}

template <int N>
bool spinorial(const PolyhedralCharacterTable<N>& t, std::size_t i) {
  return t.irr[i][1] == -t.irr[i][0];  // class 1 is Ebar
}

// The proof of the law from a table: class names (E and Ebar among them), the scalar part w of
// a lift of each class, the characters and their spinorial flags, and the table's orthonormality.
template <class F>
PeriodicityProof prove_law(const std::string& family, const std::vector<std::string>& names, const std::vector<F>& w,
                           const std::vector<std::vector<F>>& irr, const std::vector<bool>& spin, const Check& orthonormal) {
  PeriodicityProof p;
  p.family = family;
  p.period = periodicity_period(family);
  std::string lemma_failure;
  for (std::size_t c = 0; c < w.size() && lemma_failure.empty(); ++c) {
    if (names[c] == "E" || names[c] == "Ebar") {
      if (w[c] != F(names[c] == "E" ? 1 : -1)) lemma_failure = "w = " + to_string(w[c]) + " on " + names[c];
      continue;
    }
    F prev(1), cur = F(2) * w[c];  // U_0, U_1
    for (long n = 2; n <= p.period + 1; ++n) {
      F next = F(2) * w[c] * cur - prev;
      prev = std::move(cur);
      cur = std::move(next);
    }
    // now prev = U_P and cur = U_{P+1}
    if (prev != F(1) || cur != F(2) * w[c]) lemma_failure = "U_P(w) != U_0(w) or U_{P+1}(w) != U_1(w) on " + names[c];
  }
  p.lemma = check_from_failure("U_{n+" + std::to_string(p.period) + "}(w) = U_n(w) on every class but E and Ebar (U_P = U_0, U_{P+1} = U_1)",
                               lemma_failure);
  std::string increment_failure;
  for (int parity = 0; parity < 2; ++parity)
    for (std::size_t c = 0; c < w.size(); ++c) {
      F s(0);
      for (std::size_t i = 0; i < irr.size(); ++i)
        if (spin[i] == (parity == 1)) s += irr[i][0] * irr[i][c];
      const F expected = names[c] == "E" ? F(p.period) : names[c] == "Ebar" ? F(parity == 0 ? p.period : -p.period) : F(0);
      if (s != expected && increment_failure.empty())
        increment_failure = "sum of dim chi over the " + std::string(parity ? "spinorial" : "non-spinorial") + " irreps is " +
                            to_string(s) + " on " + names[c];
    }
  p.increment = check_from_failure("sum_Gamma allowed (dim Gamma) chi_Gamma = P delta_E + (-1)^M P delta_Ebar, both parities",
                                   increment_failure);
  p.orthonormal = Check{"the irreducible characters are orthonormal (first orthogonality relation)", orthonormal.verdict, orthonormal.detail};
  return p;
}

// The first orthogonality relation among a table's consistency checks, found by its name.
Check orthonormality_of(const CheckList& checks, const std::string& name_part) {
  for (const Check& c : checks.checks())
    if (c.name.find(name_part) != std::string::npos) return c;
  return make_check(false, "orthonormal", "the table's checks do not include orthonormality");
}

template <int N>
PeriodicityProof prove(const std::string& family, const Family<N>& f) {
  std::vector<bool> spin;
  for (std::size_t i = 0; i < f.table.irr.size(); ++i) spin.push_back(spinorial(f.table, i));
  return prove_law<Cyclotomic<N>>(family, f.table.class_names, class_w<N>(f.binary), f.table.irr, spin,
                                  orthonormality_of(polyhedral_consistency_checks(f.table), "orthonormal"));
}

PeriodicityProof prove_octahedral() {
  const CubeGroup& g = cached_binary_octahedral();
  const CharacterTable& t = cached_character_table(g);
  std::vector<QSqrt2> w;
  for (const auto& cls : g.classes) w.push_back(g.lifts[static_cast<std::size_t>(cls.front())].w);
  std::vector<bool> spin;
  for (std::size_t i = 0; i < t.irr.size(); ++i) spin.push_back(t.is_spinorial(i));
  return prove_law<QSqrt2>("O", t.class_names, w, t.irr, spin, orthonormality_of(consistency_checks(t), "row orthogonality"));
}

template <int N>
PolyhedralVerification verify(const std::string& family, const Family<N>& f, long Mmax) {
  using F = Cyclotomic<N>;
  PolyhedralVerification v;
  v.family = family;
  v.proof = prove<N>(family, f);
  const std::vector<F> w = class_w<N>(f.binary);
  const std::size_t nc = w.size();
  const F order(static_cast<long>(f.binary.table.order()));
  // |C| conj(chi_Gamma(C)) / |G|, once.
  std::vector<std::vector<F>> weight(f.table.irr.size(), std::vector<F>(nc));
  for (std::size_t i = 0; i < f.table.irr.size(); ++i)
    for (std::size_t c = 0; c < nc; ++c) weight[i][c] = F(f.table.class_sizes[c]) * f.table.irr[i][c].conj() / order;
  // U_M (second kind) by its recurrence; the weight sum S_M = sum_m e^{i m theta} by the first
  // kind: S_M = S_{M-2} + 2 T_M(w) with T_0 = 1, T_1 = w, T_{n+1} = 2w T_n - T_{n-1}.
  std::vector<F> u_prev(nc, F(0)), u(nc, F(1));
  std::vector<F> t_prev(nc), t(nc, F(1));
  std::vector<F> s_even(nc, F(1)), s_odd(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    t_prev[c] = w[c];  // T_{-1} = T_1 = w, so that T_1 = 2w T_0 - T_{-1}
  }
  for (long M = 0; M <= Mmax; ++M) {
    if (M > 0) {
      for (std::size_t c = 0; c < nc; ++c) {
        F next = F(2) * w[c] * u[c] - u_prev[c];
        u_prev[c] = std::move(u[c]);
        u[c] = std::move(next);
        F tn = F(2) * w[c] * t[c] - t_prev[c];
        t_prev[c] = std::move(t[c]);
        t[c] = std::move(tn);
        (M % 2 == 0 ? s_even : s_odd)[c] += F(2) * t[c];
      }
    }
    const std::vector<F>& s = M % 2 == 0 ? s_even : s_odd;
    PolyhedralBranchingCheck row;
    row.row.M = M;
    row.row.group = M % 2 == 0 ? family : "2" + family;
    row.row.irrep_names = f.table.irrep_names;
    for (std::size_t i = 0; i < f.table.irr.size(); ++i) {
      F n(0);
      for (std::size_t c = 0; c < nc; ++c) n += weight[i][c] * u[c];
      const bool allowed = spinorial(f.table, i) == (M % 2 == 1);
      if (!n.is_rational() || n.coefficients()[0].get_den() != 1 || n.coefficients()[0] < 0 || (!allowed && n != F(0)))
        throw std::logic_error(row.row.group + ": the multiplicity of " + f.table.irrep_names[i] + " in D^(" + spin_text(M) +
                               ") is " + to_string(n));
      row.row.multiplicity.push_back(n.coefficients()[0].get_num().get_si());
    }
    long dim = 0;
    for (std::size_t i = 0; i < row.row.multiplicity.size(); ++i)
      dim += row.row.multiplicity[i] * f.table.irr[i][0].coefficients()[0].get_num().get_si();
    row.dimension_sum = dim;
    row.dimension = make_check(dim == M + 1, "dimension sum = M + 1", "dimension " + std::to_string(dim));
    std::string char_failure, weight_failure;
    for (std::size_t c = 0; c < nc; ++c) {
      F r(0);
      for (std::size_t i = 0; i < f.table.irr.size(); ++i)
        if (row.row.multiplicity[i] != 0) r += F(row.row.multiplicity[i]) * f.table.irr[i][c];
      if (r != u[c] && char_failure.empty()) char_failure = "on " + f.table.class_names[c];
      if (s[c] != u[c] && weight_failure.empty()) weight_failure = "on " + f.table.class_names[c];
    }
    row.characters = check_from_failure("sum n chi_Gamma = chi_j on every class", char_failure);
    row.weights = check_from_failure("U_M(w) = the weight sum on every class", weight_failure);
    v.rows.push_back(std::move(row));
  }
  const long P = v.proof.period;
  if (Mmax >= P) {
    v.periodicity_checked_up_to = Mmax - P;
    std::string failure;
    for (long M = 0; M + P <= Mmax && failure.empty(); ++M)
      for (std::size_t i = 0; i < f.table.irr.size(); ++i) {
        const long d = spinorial(f.table, i) == (M % 2 == 1) ? f.table.irr[i][0].coefficients()[0].get_num().get_si() : 0;
        if (v.rows[static_cast<std::size_t>(M + P)].row.multiplicity[i] != v.rows[static_cast<std::size_t>(M)].row.multiplicity[i] + d) {
          failure = "n_" + f.table.irrep_names[i] + "(" + std::to_string(M + P) + ") != n_" + f.table.irrep_names[i] + "(" +
                    std::to_string(M) + ") + dim";
          break;
        }
      }
    v.periodicity = check_from_failure("periodicity law n(M+" + std::to_string(P) + ") = n(M) + dim", failure);
  }
  return v;
}

void require_family(const std::string& family, const char* who) {
  if (family != "T" && family != "I")
    throw std::invalid_argument(std::string(who) + ": the family is '" + family + "', not T or I");
}

}  // namespace

long periodicity_period(const std::string& family) {
  if (family == "T") return 12;
  if (family == "O") return 24;
  if (family == "I") return 60;
  throw std::invalid_argument("periodicity_period: the family is '" + family + "', not T, O or I");
}

Verdict PeriodicityProof::verdict() const {
  return combine(combine(lemma.verdict, increment.verdict), orthonormal.verdict);
}

Verdict PolyhedralBranchingCheck::verdict() const {
  return combine(combine(dimension.verdict, characters.verdict), weights.verdict);
}

Verdict PolyhedralVerification::verdict() const {
  Verdict out = proof.verdict();
  if (periodicity) out = combine(out, periodicity->verdict);
  for (const PolyhedralBranchingCheck& r : rows) out = combine(out, r.verdict());
  return out;
}

PeriodicityProof periodicity_proof(const std::string& family) {
  if (family == "O") return prove_octahedral();
  require_family(family, "periodicity_proof");
  if (family == "T") return prove<3>(family, Family<3>{polyhedral_group_named("2T"), cached_binary_tetrahedral_table()});
  return prove<5>(family, Family<5>{polyhedral_group_named("2I"), cached_binary_icosahedral_table()});
}

PolyhedralVerification verify_polyhedral_branching(const std::string& family, long Mmax) {
  require_family(family, "verify_polyhedral_branching");
  if (Mmax < 0 || Mmax > kMaxMonopole)
    throw std::invalid_argument("verify_polyhedral_branching: Mmax = " + std::to_string(Mmax) + " is outside 0.." +
                                std::to_string(kMaxMonopole));
  if (family == "T") return verify<3>(family, Family<3>{polyhedral_group_named("2T"), cached_binary_tetrahedral_table()}, Mmax);
  return verify<5>(family, Family<5>{polyhedral_group_named("2I"), cached_binary_icosahedral_table()}, Mmax);
}

std::string periodicity_statement(const std::string& family) {
  const long P = periodicity_period(family);
  const std::string ps = std::to_string(P), half = std::to_string(P / 2);
  const std::string binary = "2" + family;
  return "For every M >= 0 and every irrep Gamma that can occur at M (those of " + family + " for even M, the spinorial irreps of " +
         binary + " for odd M), n_Gamma(M + " + ps + ") = n_Gamma(M) + dim Gamma: D^(j+" + half + ") = D^(j) + (the regular "
         "representation of " + family + ") for integer j, and D^(j+" + half + ") = D^(j) + (the spinorial half of the regular "
         "representation of " + binary + ") for half-integer j. Proof: chi_j = U_2j(w), w the scalar part of a lift, and U obeys a "
         "second-order recurrence, so U_" + ps + "(w) = U_0(w) and U_" + std::to_string(P + 1) + "(w) = U_1(w), checked exactly on "
         "every class but E (w = 1) and Ebar (w = -1), give U_{n+" + ps + "} = U_n there; on E the character grows by " + ps +
         " and on Ebar by (-1)^M " + ps + ". That difference is checked, on every class and for both parities, to be the sum of "
         "(dim Gamma) chi_Gamma over the allowed irreps, which by orthonormality contains each allowed Gamma dim Gamma times.";
}

}  // namespace cubemono
