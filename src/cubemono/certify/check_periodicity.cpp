// The periodicity certificate: n(M+24) = n(M) + dim, by its own recurrence.
#include "cubemono/certify/checker_support.h"

namespace cubemono::checker {

void check_periodicity(const Json& data, Report& rep) {
  const std::array<StoredTable, 2> tables = checked_tables(data, rep);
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
  rep.add(lemma, "U_{n+24}(w) = U_n(w) on every class except E (w = 1) and Ebar (w = -1)");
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
  rep.add(regular, "sum of (dim Gamma) chi_Gamma over allowed irreps = chi_{j+12} - chi_j on every class");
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
  rep.add(direct && data.at("direct_check_holds").get<bool>(),
            "n(M+24) = n(M) + dim directly for M = 0.." + std::to_string(mmax));
}

}  // namespace cubemono::checker
