// The branching certificate: each stored decomposition against its own Chebyshev and weight sums.
#include "cubemono/certify/checker_support.h"

namespace cubemono::checker {

// chi_j on a class with half-angle cosine w, for every 2j = 0..mmax, as the sum of the weights
// e^{i m theta}, m = -j..j: 2 T_2m(w) for each pair +-m, plus 1 for m = 0. Built by adding the
// outermost pair, chi_{2j} = chi_{2j-2} + 2 T_{2j}(w), so that all rows cost O(mmax), not O(mmax^2).
std::vector<QSqrt2> weight_sums(long mmax, const QSqrt2& w) {
  std::vector<QSqrt2> chi;
  chi.reserve(static_cast<std::size_t>(mmax) + 1);
  QSqrt2 t_prev(1), t_cur = w;  // T_0, T_1
  for (long n = 0; n <= mmax; ++n) {
    if (n == 0) chi.push_back(QSqrt2(1));
    else if (n == 1) chi.push_back(QSqrt2(2) * w);
    else {
      QSqrt2 next = QSqrt2(2) * w * t_cur - t_prev;
      t_prev = t_cur;
      t_cur = next;
      chi.push_back(chi[n - 2] + QSqrt2(2) * t_cur);
    }
  }
  return chi;
}

void check_decomposition(const StoredTable& t, long M, const Json& decomposition, const std::vector<QSqrt2>& chi_j,
                         Report& rep, bool& all) {
  std::vector<QSqrt2> sum(t.class_names.size());
  QSqrt2 dim;  // exact: a stored degree may be anything
  bool parity = true;
  for (const auto& kv : decomposition.items()) {
    std::size_t i = 0;
    while (i < t.irrep_names.size() && t.irrep_names[i] != kv.key()) ++i;
    if (i == t.irrep_names.size()) throw std::invalid_argument("unknown irrep " + kv.key());
    long n = kv.value().get<long>();
    parity = parity && n > 0 && t.spinorial[i] == (M % 2 == 1);
    dim += QSqrt2(n) * t.irr[i][0];
    for (std::size_t c = 0; c < sum.size(); ++c) sum[c] += QSqrt2(n) * t.irr[i][c];
  }
  bool ok = parity && dim == QSqrt2(M + 1) && sum == chi_j;
  if (!ok) rep.add(false, "M = " + std::to_string(M) + ": the stored decomposition does not reproduce chi_j");
  all = all && ok;
}

void check_branching(const Json& data, Report& rep) {
  const std::array<StoredTable, 2> tables = checked_tables(data, rep);
  const long mmax = data.at("Mmax").get<long>();
  // weights[p][c][M]: chi_{M/2} on class c of the table of parity p.
  std::array<std::vector<std::vector<QSqrt2>>, 2> weights;
  for (int p = 0; p < 2; ++p)
    for (const QSqrt2& w : tables[p].w) weights[p].push_back(weight_sums(mmax, w));
  bool all = data.at("rows").size() == static_cast<std::size_t>(mmax + 1);
  long expected_M = 0;
  for (const Json& row : data.at("rows")) {
    const long M = row.at("M").get<long>();
    all = all && M == expected_M++;
    const StoredTable& t = tables[M % 2];
    all = all && row.at("group").get<std::string>() == t.group;
    std::vector<QSqrt2> chi_j;
    for (const auto& per_class : weights[M % 2]) chi_j.push_back(per_class.at(M));
    check_decomposition(t, M, row.at("decomposition"), chi_j, rep, all);
  }
  rep.add(all, "M = 0.." + std::to_string(mmax) + ": every decomposition reproduces the weight-sum character chi_j, "
                 "with non-negative multiplicities of the right parity summing to dimension M+1");
}

}  // namespace cubemono::checker
