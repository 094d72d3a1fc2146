// verify-branching: the exact branching of the j = M/2 multiplet for M = 0..Mmax, with every
// check, as text, JSON or a LaTeX table. Exit 0 when every check passes, 1 when one fails.
#include <iostream>

#include "cubemono/group/branching.h"
#include "cli.h"
#include "cubemono/output/latex.h"
#include "cubemono/output/report.h"

using namespace cubemono;

static const char* kUsage =
    "usage: verify-branching --Mmax N [--format text|json|latex] [--exact-only]\n"
    "\n"
    "Decomposes the SU(2) multiplet D^(j), j = M/2, into irreps of O (M even) or 2O (M odd) for\n"
    "M = 0..N, exactly, and checks each row: integer multiplicities, dimensions summing to M+1,\n"
    "sum n chi_Gamma = chi_j on every class, chi_j by two independent formulas (M <= 500), and the\n"
    "periodicity law n(M+24) = n(M) + dim on the range the rows allow.\n"
    "  --Mmax N        0 <= N <= 100000\n"
    "  --format F      text (default), json, or latex (Table IV for M = 0..N)\n"
    "  --exact-only    only the exact checks (today the only ones; the numerical cross-check\n"
    "                  of the spectrum is added by a later release)\n"
    "Exit status: 0 all checks hold, 1 a check failed, 2 bad input or internal error.\n";

int main(int argc, char** argv) {
  return cli::run("verify-branching", [&] {
    cli::Args a = cli::parse(argc, argv, 1, {"--Mmax", "--format"}, {"--exact-only"});
    if (a.help) {
      std::cout << kUsage;
      return 0;
    }
    if (!a.positional.empty()) throw cli::UsageError("unexpected argument '" + a.positional.front() + "'");
    long mmax = cli::integer(a, "--Mmax", 0, kMaxMonopole, 0, true);
    std::string format = cli::choice(a, "--format", {"text", "json", "latex"}, "text");
    if (mmax > 20000) std::cerr << "verify-branching: M = 0.." << mmax << " (about " << mmax / 40000 + 1 << " s)\n";
    BranchingVerification v = verify_branching(mmax);
    if (format == "json") {
      std::cout << json_verification(v).dump(1) << "\n";
    } else if (format == "latex") {
      std::vector<Branching> rows;
      for (const BranchingCheck& r : v.rows) rows.push_back(r.row);
      std::cout << latex_branching_table(rows);
    } else {
      std::cout << text_verification(v);
    }
    return v.passed() ? 0 : 1;
  });
}
