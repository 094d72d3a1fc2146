#include "cubemono/group/branching.h"

#include "cubemono/exact/zsqrt2.h"

#include <algorithm>
#include <functional>
#include <stdexcept>

namespace cubemono {

namespace {

void check_range(long M) {
  if (M < 0 || M > kMaxMonopole)
    throw std::invalid_argument("branching: M = " + std::to_string(M) + " is outside 0.." + std::to_string(kMaxMonopole));
}

// The character table in Z[sqrt2], with the projection weights W[i][c] = |C| chi_i(C^-1), so that
// |G| n_i = sum_C W[i][c] chi_j(C): the scalar product with its class sizes folded in once per
// table, and |G| divided out once per multiplicity (the division must be exact).
struct IntegralTable {
  long order = 0;
  std::vector<std::vector<ZSqrt2>> irr, weights;
};

IntegralTable make_integral_table(const CharacterTable& t) {
  IntegralTable it;
  it.order = t.order;
  for (std::size_t i = 0; i < t.irr.size(); ++i) {
    std::vector<ZSqrt2> chi, w;
    for (std::size_t c = 0; c < t.irr[i].size(); ++c) {
      chi.push_back(from_qsqrt2(t.irr[i][c], "branching: chi_" + t.irrep_names[i]));
      w.push_back(from_qsqrt2(QSqrt2(t.class_sizes[c]) * t.irr[i][t.inverse_class[c]], "branching: |C| chi_" + t.irrep_names[i]));
    }
    it.irr.push_back(std::move(chi));
    it.weights.push_back(std::move(w));
  }
  return it;
}

const IntegralTable& integral_table(const CharacterTable& t) {
  static const IntegralTable o = make_integral_table(cached_character_table(cached_octahedral()));
  static const IntegralTable two_o = make_integral_table(cached_character_table(cached_binary_octahedral()));
  return t.group == "O" ? o : two_o;
}

std::vector<ZSqrt2> integral(const ClassFunction& f) {
  std::vector<ZSqrt2> out;
  for (const QSqrt2& x : f) out.push_back(from_qsqrt2(x, "branching: chi_j"));
  return out;
}

ClassFunction rational(const std::vector<ZSqrt2>& f) {
  ClassFunction out;
  for (const ZSqrt2& x : f) out.push_back(to_qsqrt2(x));
  return out;
}

// n = projection / |G|, which must be a non-negative integer.
long exact_multiplicity(const ZSqrt2& projection, long order, long M, const std::string& irrep) {
  if (projection.b != 0 || !mpz_divisible_ui_p(projection.a.get_mpz_t(), static_cast<unsigned long>(order)) ||
      projection.a < 0)
    throw std::logic_error("branching: multiplicity of " + irrep + " at M = " + std::to_string(M) + " is " +
                           to_string(to_qsqrt2(projection) / QSqrt2(order)) + ", not a non-negative integer");
  return mpz_class(projection.a / order).get_si();
}

Branching decompose(const CharacterTable& t, long M, const std::vector<ZSqrt2>& chi_j) {
  Branching b;
  b.M = M;
  b.group = t.group;
  const IntegralTable& it = integral_table(t);
  ZSqrt2 projection;
  mpz_class scratch;
  for (std::size_t i = 0; i < t.irr.size(); ++i) {
    projection.a = 0;
    projection.b = 0;
    for (std::size_t c = 0; c < chi_j.size(); ++c) add_product(projection, it.weights[i][c], chi_j[c], scratch);
    long n = exact_multiplicity(projection, it.order, M, t.irrep_names[i]);
    bool spinorial = t.is_spinorial(i);
    if (n != 0 && spinorial != (M % 2 == 1))
      throw std::logic_error("branching: irrep " + t.irrep_names[i] + " of the wrong parity at M = " + std::to_string(M));
    b.multiplicity.push_back(n);
  }
  if (dimension(b) != M + 1)
    throw std::logic_error("branching: dimensions at M = " + std::to_string(M) + " sum to " +
                           std::to_string(dimension(b)) + ", not M + 1");
  return b;
}

// sum_Gamma n_Gamma chi_Gamma == chi_j on every class, in Z[sqrt2].
bool reproduces(const CharacterTable& t, const Branching& b, const std::vector<ZSqrt2>& chi_j) {
  const IntegralTable& it = integral_table(t);
  ZSqrt2 sum;
  for (std::size_t c = 0; c < chi_j.size(); ++c) {
    sum.a = 0;
    sum.b = 0;
    for (std::size_t i = 0; i < it.irr.size(); ++i)
      if (b.multiplicity[i] != 0) add_multiple(sum, b.multiplicity[i], it.irr[i][c]);
    if (sum != chi_j[c]) return false;
  }
  return true;
}

// chi_j on the classes of O and 2O for M = 0..Mmax in one pass: one recurrence
// U_{n+1} = 2w U_n - U_{n-1} per class of each group, in Z[sqrt2]; row M uses group M mod 2.
void for_each_integral_character(long Mmax,
                                 const std::function<void(long, const CharacterTable&, const std::vector<ZSqrt2>&)>& fn) {
  check_range(Mmax);
  const CubeGroup* groups[2] = {&cached_octahedral(), &cached_binary_octahedral()};
  std::vector<ZSqrt2> prev[2], cur[2], two_w[2];
  for (int p = 0; p < 2; ++p)
    for (const auto& cls : groups[p]->classes) {
      prev[p].push_back(ZSqrt2{0, 0});  // U_{-1} = 0
      cur[p].push_back(ZSqrt2{1, 0});   // U_0 = 1
      two_w[p].push_back(from_qsqrt2(QSqrt2(2) * groups[p]->lifts[cls.front()].w, "branching: 2w"));
    }
  mpz_class scratch;
  for (long M = 0; M <= Mmax; ++M) {
    int p = static_cast<int>(M % 2);
    fn(M, cached_character_table(*groups[p]), cur[p]);
    for (int q = 0; q < 2; ++q)
      for (std::size_t c = 0; c < cur[q].size(); ++c) chebyshev_step(prev[q][c], cur[q][c], two_w[q][c], scratch);
  }
}

}  // namespace

QSqrt2 chebyshev_u(long n, const QSqrt2& w) {
  if (n < 0) return QSqrt2();
  QSqrt2 prev(1), cur = QSqrt2(2) * w;
  if (n == 0) return prev;
  const QSqrt2 two_w = QSqrt2(2) * w;
  for (long k = 1; k < n; ++k) {
    QSqrt2 next = two_w * cur - prev;
    prev = std::move(cur);
    cur = std::move(next);
  }
  return cur;
}

ClassFunction su2_character(const CubeGroup& g, long twice_j) {
  return class_function(g, [&](int e) { return chebyshev_u(twice_j, g.lifts[e].w); });
}

ClassFunction su2_character_by_weights(const CubeGroup& g, long twice_j) {
  return class_function(g, [&](int e) {
    const QSqrt2& w = g.lifts[e].w;
    // T_n(w) = cos(n theta/2); the weight pair +-m contributes 2 cos(m theta) = 2 T_2m(w).
    std::vector<QSqrt2> t{QSqrt2(1), w};
    for (long n = 2; n <= twice_j; ++n) t.push_back(QSqrt2(2) * w * t[n - 1] - t[n - 2]);
    QSqrt2 sum;
    for (long two_m = twice_j; two_m > 0; two_m -= 2) sum += QSqrt2(2) * t[two_m];
    if (twice_j % 2 == 0) sum += QSqrt2(1);  // the weight m = 0
    return sum;
  });
}

WeightSum::WeightSum(const CubeGroup& g, int parity) : twice_j_(parity) {
  // In V_n = 2 T_n(w) = 2 cos(n theta/2), an algebraic integer (T_n itself may be 1/2):
  // V_{n+1} = 2w V_n - V_{n-1}, V_0 = 2, V_1 = 2w, V_{-1} = V_1.
  for (const auto& cls : g.classes) {
    const ZSqrt2 two_w = from_qsqrt2(QSqrt2(2) * g.lifts[cls.front()].w, "WeightSum: 2w");
    two_w_.push_back(two_w);
    v_prev_.push_back(parity == 0 ? two_w : ZSqrt2{2, 0});
    v_cur_.push_back(parity == 0 ? ZSqrt2{2, 0} : two_w);
    sum_.push_back(parity == 0 ? ZSqrt2{1, 0} : two_w);  // S_0 = 1 (the weight 0), S_1 = 2 T_1
  }
}

void WeightSum::advance() {
  for (std::size_t c = 0; c < sum_.size(); ++c) {
    chebyshev_step(v_prev_[c], v_cur_[c], two_w_[c], scratch_);
    chebyshev_step(v_prev_[c], v_cur_[c], two_w_[c], scratch_);
    add_multiple(sum_[c], 1, v_cur_[c]);  // the pair of weights +-(j+1): 2 T_{2j+2}
  }
  twice_j_ += 2;
}

ClassFunction WeightSum::value() const { return rational(sum_); }

Branching branching(long M) {
  check_range(M);
  const CubeGroup& g = group_for_monopole(M);
  return decompose(cached_character_table(g), M, integral(su2_character(g, M)));
}

void for_each_su2_character(long Mmax, const std::function<void(long, const CharacterTable&, const ClassFunction&)>& fn) {
  for_each_integral_character(Mmax, [&](long M, const CharacterTable& t, const std::vector<ZSqrt2>& chi) { fn(M, t, rational(chi)); });
}

std::vector<Branching> branching_table(long Mmax) {
  std::vector<Branching> rows;
  rows.reserve(static_cast<std::size_t>(std::max(0L, Mmax) + 1));
  for_each_integral_character(Mmax, [&](long M, const CharacterTable& t, const std::vector<ZSqrt2>& chi) {
    rows.push_back(decompose(t, M, chi));
  });
  return rows;
}

ClassFunction reconstructed_character(const CharacterTable& t, const Branching& b) {
  ClassFunction sum(t.class_names.size());
  for (std::size_t i = 0; i < t.irr.size(); ++i)
    for (std::size_t c = 0; c < sum.size(); ++c) sum[c] += QSqrt2(b.multiplicity[i]) * t.irr[i][c];
  return sum;
}

BranchingVerification verify_branching(long Mmax) {
  BranchingVerification v;
  v.proof = periodicity_proof("O");
  v.rows.reserve(static_cast<std::size_t>(std::max(0L, Mmax) + 1));
  std::vector<Branching> table;
  WeightSum weights[2] = {WeightSum(cached_octahedral(), 0), WeightSum(cached_binary_octahedral(), 1)};
  for_each_integral_character(Mmax, [&](long M, const CharacterTable& t, const std::vector<ZSqrt2>& chi) {
    BranchingCheck row;
    row.row = decompose(t, M, chi);
    const long d = dimension(row.row);
    row.dimension = make_check(d == M + 1, "dimension sum = M + 1", "dimension " + std::to_string(d));
    row.characters = make_check(reproduces(t, row.row, chi), "sum n chi_Gamma = chi_j on every class");
    WeightSum& sum = weights[M % 2];
    if (sum.twice_j() < M) sum.advance();
    row.weights = make_check(sum.twice_j() == M && sum.integral_value() == chi, "chi_j = U_2j(w) equals the weight sum");
    table.push_back(row.row);
    v.rows.push_back(std::move(row));
  });
  if (Mmax >= 24) {
    v.periodicity_checked_up_to = Mmax - 24;
    v.periodicity = check_periodicity(table, Mmax - 24);
  }
  return v;
}

Verdict BranchingCheck::verdict() const {
  return combine(combine(dimension.verdict, characters.verdict), weights.verdict);
}

Verdict BranchingVerification::verdict() const {
  Verdict v = combine(proof.verdict(), periodicity ? periodicity->verdict : Verdict::Holds);
  for (const BranchingCheck& r : rows) v = combine(v, r.verdict());
  return v;
}

long dimension(const Branching& b) {
  const CharacterTable& t = cached_character_table(group_for_monopole(b.M));
  long d = 0;
  for (std::size_t i = 0; i < b.multiplicity.size(); ++i) d += b.multiplicity[i] * t.dimension(i);
  return d;
}

std::string decomposition_text(const Branching& b, const std::string& separator,
                               const std::function<std::string(const std::string&)>& name) {
  const CharacterTable& t = cached_character_table(group_for_monopole(b.M));
  std::string s;
  for (std::size_t i = 0; i < b.multiplicity.size(); ++i) {
    if (b.multiplicity[i] == 0) continue;
    if (!s.empty()) s += separator;
    if (b.multiplicity[i] > 1) s += std::to_string(b.multiplicity[i]);
    s += name(t.irrep_names[i]);
  }
  return s;
}

std::string decomposition_text(const Branching& b) {
  return decomposition_text(b, " + ", [](const std::string& n) { return n; });
}

std::string spin_text(long M) { return M % 2 == 0 ? std::to_string(M / 2) : std::to_string(M) + "/2"; }

std::string periodicity_law_statement() {
  return "For every M >= 0 and every irrep Gamma that can occur at M (those of O for even M, the spinorial "
         "irreps G1, G2, H of 2O for odd M), n_Gamma(M + 24) = n_Gamma(M) + dim Gamma; that is, "
         "D^(j+12) = D^(j) + (the regular representation of O) for integer j, and D^(j+12) = D^(j) + (the "
         "spinorial half of the regular representation of 2O) for half-integer j. Proof: chi_j(theta) = "
         "sin((2j+1)theta/2)/sin(theta/2), and on every class except E and Ebar the SU(2) angle theta is a "
         "multiple of pi/2 or of 2pi/3, so 12*theta is a multiple of 2pi and chi_{j+12} = chi_j there; on E the "
         "character grows by 24 and on Ebar by (-1)^{2j} 24. The difference is therefore 24 delta_E (+-) 24 "
         "delta_Ebar, which is the character of the regular representation of O (pulled back to 2O) for integer j "
         "and of sum over spinorial Gamma of (dim Gamma) Gamma for half-integer j; each contains Gamma with "
         "multiplicity dim Gamma.";
}

namespace {
std::string check_periodicity_failure(const std::vector<Branching>& table, long Mmax) {
  if (static_cast<long>(table.size()) < Mmax + 25) return "the table is shorter than Mmax + 25";
  for (long M = 0; M <= Mmax; ++M) {
    const CharacterTable& t = cached_character_table(group_for_monopole(M));
    for (std::size_t i = 0; i < t.irr.size(); ++i) {
      bool can_occur = t.is_spinorial(i) == (M % 2 == 1);
      long expected = table[M].multiplicity[i] + (can_occur ? t.dimension(i) : 0);
      if (table[M + 24].multiplicity[i] != expected)
        return "n_" + t.irrep_names[i] + "(" + std::to_string(M + 24) + ") != n_" + t.irrep_names[i] + "(" +
               std::to_string(M) + ") + dim at M = " + std::to_string(M);
    }
  }
  return "";
}
}  // namespace

Check check_periodicity(const std::vector<Branching>& table, long Mmax) {
  return check_from_failure("periodicity law n(M+24) = n(M) + dim", check_periodicity_failure(table, Mmax));
}

}  // namespace cubemono
