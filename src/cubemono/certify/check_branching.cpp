// The branching certificate: each stored decomposition against its own Chebyshev and weight sums.
#include "cubemono/certify/checker_support.h"

namespace cubemono::checker {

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
  if (!ok) rep.add(false, "M = " + std::to_string(M) + ": the stored decomposition does not reproduce chi_j");
  all = all && ok;
}

void check_branching(const Json& data, Report& rep) {
  const std::array<StoredTable, 2> tables = checked_tables(data, rep);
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
  rep.add(all, "M = 0.." + std::to_string(mmax) + ": every decomposition reproduces the weight-sum character chi_j, "
                 "with non-negative multiplicities of the right parity summing to dimension M+1");
}

}  // namespace cubemono::checker
