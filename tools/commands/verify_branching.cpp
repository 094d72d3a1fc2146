// verify-branching, declared once for both front ends: the `verify-branching` executable and
// `cubemono verify-branching`. This file links only what the quick start's main job needs.
#include "commands/commands.h"

#include <algorithm>
#include <iostream>
#include <memory>

#include "cli/run.h"
#include "cubemono/analysis/lowest_landau_level.h"
#include "cubemono/group/branching.h"
#include "cubemono/output/latex.h"
#include "cubemono/output/latex_polyhedral.h"
#include "cubemono/output/report.h"
#include "cubemono/output/surface_report.h"
#include "cubemono/surface/polyhedron.h"
#include "cubemono/spectrum/cross_check.h"

namespace cubemono::cli {

/// The default top of the lattice check, M = 0..60 (the README's quick start asks for M = 0..30).
constexpr long kNumericalMmaxDefault = 60;

Command declare_verify_branching(CLI::App* sub) {
  auto mmax = std::make_shared<long>();
  auto format = std::make_shared<std::string>("text");
  auto exact_only = std::make_shared<bool>(false);
  auto nd = std::make_shared<int>(0);
  auto numerical_mmax = std::make_shared<long>(kNumericalMmaxDefault);
  auto bits = std::make_shared<int>(128);
  auto group = std::make_shared<std::string>("O");
  auto surface = std::make_shared<std::string>("cube");
  sub->add_option("--Mmax", *mmax, "largest M")->required()->check(integer_in(0, kMaxMonopole));
  sub->add_option("--group", *group, "O (the cube, default), T (the tetrahedron) or I (the icosahedron and dodecahedron); "
                  "the binary cover 2O, 2T, 2I for odd M")->check(one_of({"O", "T", "I"}));
  sub->add_option("--surface", *surface, "cube (default), tetrahedron, octahedron or icosahedron: the lattice of the check and its group "
                  "(T, O, O, I)")->check(one_of({"cube", "tetrahedron", "octahedron", "icosahedron"}));
  sub->add_option("--format", *format, "text, json, or latex (Table IV for M = 0..N)")->check(one_of({"text", "json", "latex"}));
  auto* exact = sub->add_flag("--exact-only", *exact_only, "only the exact checks, no lattice spectrum");
  sub->add_option("--Nd", *nd, "lattice size for every M (default: the rule's, per M: the smallest N_d >= 8 with l_B/h >= 3)")
      ->check(integer_in(3, 60))->excludes(exact);
  sub->add_option("--numerical-Mmax", *numerical_mmax,
                  "the lattice check covers M = 0..min(Mmax, this) (default " + std::to_string(kNumericalMmaxDefault) + ")")
      ->check(integer_in(0, kMaxLllProofM))->excludes(exact);
  sub->add_option("--bits", *bits, "precision of the MPFR cross-check of the labels (default 128; 0: no cross-check)")
      ->check(CLI::IsMember({0}) | integer_in(kMinCrossCheckBits, kMaxCrossCheckBits))->excludes(exact);
  sub->footer(
      "Decomposes the SU(2) multiplet D^(j), j = M/2, into irreps of O (M even) or 2O (M odd) for M = 0..N (with\n"
      "--group T or I: of T/2T or I/2I), exactly, and checks each row: integer multiplicities, dimensions summing to\n"
      "M+1, sum n chi_Gamma = chi_j on every class, chi_j by two independent formulas. The periodicity law\n"
      "n(M+P) = n(M) + dim, P = |G| = 24 (O), 12 (T), 60 (I), is proved for every M (U_{n+P} = U_n off E and Ebar,\n"
      "and the increment is the allowed part of the regular character, both exact identities) and checked\n"
      "directly on the range the rows allow.\n"
      "Then, unless --exact-only, for each M up to --numerical-Mmax, a proof in ball arithmetic (Arb) on the\n"
      "lattice of the rule (the smallest N_d >= 8 with l_B/h = (N_d-1)/sqrt(B) >= 3; --Nd fixes one): exactly M+1\n"
      "eigenvalues of the continuum lattice Hamiltonian below a shift (Sylvester's law on a ball LDL^H), each\n"
      "manifold's eigenvalues enclosed (Kahan) and its irrep content proved (Davis-Kahan on the exact gauge-modified\n"
      "class operators); the level must be a Landau level (mean within 5% of B, width below 5% of B, gap above at\n"
      "least B) and its content must equal the exact decomposition irrep by irrep; the MPFR cross-check relabels\n"
      "every manifold independently (--bits). Progress on stderr. --group T and --group I run the exact checks only.\n"
      "--surface tetrahedron|octahedron|icosahedron: the exact checks of its group (T, O, I), then for M up to\n"
      "--numerical-Mmax (at most 60) the lowest Landau level on its triangle mesh at the same rule (b = 2 pi M / area,\n"
      "unit edge), labelled by the exact gauge-modified rotations of 2T, 2O, 2I and proved in ball arithmetic as the\n"
      "cube's (the level's enclosure, Sylvester's count at the shift, its content as n_Gamma balls), the double-precision\n"
      "certificate beside it.\n"
      "Exit status: 0 every check holds and every level is proved and agrees, 1 a check failed, a level\n"
      "disagrees or is not proved, 2 bad input or internal error.");
  return [=] {
    if (*surface != "cube") {
      const std::string family = cached_platonic_solid(*surface)->group;
      if (sub->count("--group") > 0 && *group != family)
        throw UsageError("--group " + *group + ": the " + *surface + "'s group is " + family);
      for (const char* o : {"--Nd", "--bits"})
        if (sub->count(o) > 0) throw UsageError(std::string(o) + ": the surface check uses the rule's mesh and no MPFR cross-check");
      if (*format == "latex") throw UsageError("--format latex: the branching table is --group's, not --surface's");
      const long top = std::min(*mmax, *numerical_mmax);
      if (!*exact_only && top > 60) throw UsageError("--numerical-Mmax " + std::to_string(top) + ": the surface check covers M <= 60");
      std::vector<SurfaceLevelCheck> levels;
      if (!*exact_only) {
        std::cerr << "verify-branching: lowest Landau levels of M = 0.." << top << " on the " << *surface << "\n";
        levels = verify_surface_landau_levels(*surface, top, [](std::size_t done, std::size_t total) {
          if (done % 5 == 0 || done == total) std::cerr << "verify-branching: " << done << "/" << total << " levels done\n";
        });
      }
      Verdict exact_verdict;
      nlohmann::ordered_json exact_json;
      std::string exact_text;
      if (family == "O") {
        const BranchingVerification v = verify_branching(*mmax);
        exact_verdict = v.verdict();
        exact_json = json_verification(v, {});
        exact_text = text_verification(v, {});
      } else {
        const PolyhedralVerification v = verify_polyhedral_branching(family, *mmax);
        exact_verdict = v.verdict();
        exact_json = json_verification(v);
        exact_text = text_verification(v);
      }
      Verdict all = exact_verdict;
      for (const SurfaceLevelCheck& c : levels) all = combine(all, c.verdict);
      if (*format == "json") {
        nlohmann::ordered_json j = {{"surface", *surface}, {"exact", exact_json}};
        if (!levels.empty()) j["lattice"] = json_surface_levels(*surface, levels);
        j["verdict"] = verdict_name(all);
        print_json(j);
      } else {
        std::cout << exact_text;
        if (!levels.empty()) std::cout << text_surface_levels(*surface, levels);
      }
      return all == Verdict::Holds ? 0 : 1;
    }
    if (*group != "O") {
      for (const char* o : {"--Nd", "--numerical-Mmax", "--bits"})
        if (sub->count(o) > 0) throw UsageError(std::string(o) + ": the lattice check is the cube's, not --group " + *group + "'s");
      if (!*exact_only && *format != "latex")
        std::cerr << "verify-branching: --group " << *group << ": the exact checks only (the lattice check is the cube's)\n";
      if (*mmax > 20000) std::cerr << "verify-branching: M = 0.." << *mmax << " for " << *group << "\n";
      const PolyhedralVerification v = verify_polyhedral_branching(*group, *mmax);
      if (*format == "latex") std::cout << latex_polyhedral_branching_table(v);
      else if (*format == "json") print_json(json_verification(v));
      else std::cout << text_verification(v);
      return v.verdict() == Verdict::Holds ? 0 : 1;
    }
    if (*mmax > 20000) std::cerr << "verify-branching: M = 0.." << *mmax << " (about " << *mmax / 40000 + 1 << " s)\n";
    BranchingVerification v = verify_branching(*mmax);
    std::vector<LllVerification> numerical;
    if (!*exact_only && *format != "latex") {
      LllOptions options;
      if (*nd > 0) options.nd = *nd;
      options.bits = *bits;
      const long top = std::min(*mmax, *numerical_mmax);
      std::cerr << "verify-branching: lowest Landau levels of M = 0.." << top << " on the lattice\n";
      numerical = verify_lowest_landau_levels(top, options, [](std::size_t done, std::size_t total) {
        std::cerr << "verify-branching: numerical " << done << "/" << total << " levels done\n";
      });
    }
    if (*format == "json") {
      print_json(json_verification(v, numerical));
    } else if (*format == "latex") {
      std::vector<Branching> rows;
      for (const BranchingCheck& r : v.rows) rows.push_back(r.row);
      std::cout << latex_branching_table(rows);
    } else {
      std::cout << text_verification(v, numerical);
    }
    const Verdict all = numerical.empty() ? v.verdict() : combine(v.verdict(), combined_verdict(numerical));
    return all == Verdict::Holds ? 0 : 1;
  };
}

}  // namespace cubemono::cli
