// The branching certificate: each stored decomposition against its own Chebyshev and weight sums.
#include "cubemono/certify/checker_support.h"

namespace cubemono::checker {

// chi_j on a class with half-angle cosine w is the sum of the weights e^{i m theta}, m = -j..j:
// 2 T_2m(w) for each pair +-m, plus 1 for m = 0. Built by adding the outermost pair,
// chi_{2j} = chi_{2j-2} + 2 T_{2j}(w), so that each next row costs O(1), and only the last two
// values are held (a certificate of M up to 10^5 would otherwise hold 1.3 10^6 of them).
WeightSums::WeightSums(const QSqrt2& w) : w_(w), t_prev_(1), t_cur_(w), chi_prev_(0), chi_(1) {}

void WeightSums::advance() {
  ++n_;
  QSqrt2 next_chi;
  if (n_ == 1) {
    next_chi = QSqrt2(2) * w_;
  } else {
    QSqrt2 next_t = QSqrt2(2) * w_ * t_cur_ - t_prev_;
    t_prev_ = std::move(t_cur_);
    t_cur_ = std::move(next_t);
    next_chi = chi_prev_ + QSqrt2(2) * t_cur_;
  }
  chi_prev_ = std::move(chi_);
  chi_ = std::move(next_chi);
}

QSqrt2 weight_sum(long two_j, const QSqrt2& w) {
  WeightSums s(w);
  while (s.two_j() < two_j) s.advance();
  return s.value();
}

bool decomposition_reproduces(const StoredTable& t, long M, const Json& decomposition, const std::vector<QSqrt2>& chi_j) {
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
  return parity && dim == QSqrt2(M + 1) && sum == chi_j;
}

void check_branching(const Json& data, std::size_t rows, const StreamedEntries& entries, Report& rep) {
  const std::array<StoredTable, 2> tables = checked_tables(data, rep);
  const long mmax = data.at("Mmax").get<long>();
  // weights[p][c]: chi_{M/2} on class c of the table of parity p, advanced row by row.
  std::array<std::vector<WeightSums>, 2> weights;
  for (int p = 0; p < 2; ++p)
    for (const QSqrt2& w : tables[p].w) weights[p].emplace_back(w);
  bool all = rows == static_cast<std::size_t>(mmax + 1);
  // The first rows that fail are named; the rest are counted, so that a report stays readable (and
  // small) whatever the file holds.
  constexpr std::size_t kNamed = 10;
  std::size_t failed = 0;
  auto fail_row = [&](const std::string& what) {
    if (failed++ < kNamed) rep.add(false, what);
    all = false;
  };
  entries([&](std::size_t r, const Json& row) {
    const long M = row.at("M").get<long>(), expected_M = static_cast<long>(r);
    // Row r is M = r: the rows are checked in order, with chi_j advanced one step per row.
    if (M != expected_M)
      return fail_row("row " + std::to_string(r) + " holds M = " + std::to_string(M) + " where M = " + std::to_string(expected_M) + " belongs");
    const StoredTable& t = tables[M % 2];
    std::vector<QSqrt2> chi_j;
    for (auto& per_class : weights[M % 2]) {
      while (per_class.two_j() < M) per_class.advance();
      chi_j.push_back(per_class.value());
    }
    if (row.at("group").get<std::string>() != t.group) return fail_row("M = " + std::to_string(M) + ": the row names the group " + row.at("group").get<std::string>() + ", not " + t.group);
    if (!decomposition_reproduces(t, M, row.at("decomposition"), chi_j))
      fail_row("M = " + std::to_string(M) + ": the stored decomposition does not reproduce chi_j");
  });
  if (failed > kNamed) rep.add(false, std::to_string(failed - kNamed) + " more rows fail as those above");
  rep.add(all, "M = 0.." + std::to_string(mmax) + ": every decomposition reproduces the weight-sum character chi_j, "
                 "with non-negative multiplicities of the right parity summing to dimension M+1");
}

}  // namespace cubemono::checker
