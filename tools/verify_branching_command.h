#pragma once
// verify-branching, declared once for both front ends: the `verify-branching` executable and
// `cubemono verify-branching`.
#include <functional>
#include <iostream>
#include <memory>

#include "cli.h"
#include "cubemono/group/branching.h"
#include "cubemono/output/latex.h"
#include "cubemono/output/report.h"

namespace cubemono::cli {

/// Declares verify-branching's options on `sub` (the root of the verify-branching executable, or
/// cubemono's subcommand) and returns the command that runs it.
inline std::function<int()> verify_branching_command(CLI::App* sub) {
  auto mmax = std::make_shared<long>();
  auto format = std::make_shared<std::string>("text");
  auto exact_only = std::make_shared<bool>(false);
  sub->add_option("--Mmax", *mmax, "largest M")->required()->check(integer_in(0, kMaxMonopole));
  sub->add_option("--format", *format, "text, json, or latex (Table IV for M = 0..N)")->check(one_of({"text", "json", "latex"}));
  sub->add_flag("--exact-only", *exact_only, "only the exact checks (today the only ones; the numerical cross-check of\n"
                                             "the spectrum is added by a later release)");
  sub->footer(
      "Decomposes the SU(2) multiplet D^(j), j = M/2, into irreps of O (M even) or 2O (M odd) for M = 0..N,\n"
      "exactly, and checks each row: integer multiplicities, dimensions summing to M+1, sum n chi_Gamma = chi_j on\n"
      "every class, chi_j by two independent formulas (M <= 500), and the periodicity law n(M+24) = n(M) + dim\n"
      "on the range the rows allow.\n"
      "Exit status: 0 all checks hold, 1 a check failed, 2 bad input or internal error.");
  return [=] {
    if (*mmax > 20000) std::cerr << "verify-branching: M = 0.." << *mmax << " (about " << *mmax / 40000 + 1 << " s)\n";
    BranchingVerification v = verify_branching(*mmax);
    if (*format == "json") {
      std::cout << json_verification(v).dump(1) << "\n";
    } else if (*format == "latex") {
      std::vector<Branching> rows;
      for (const BranchingCheck& r : v.rows) rows.push_back(r.row);
      std::cout << latex_branching_table(rows);
    } else {
      std::cout << text_verification(v);
    }
    return v.verdict() == Verdict::Holds ? 0 : 1;
  };
}

}  // namespace cubemono::cli
