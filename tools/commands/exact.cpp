// character-table and branching: the exact group theory, rendered.
#include "commands/commands.h"

#include "cli/run.h"

#include "cubemono/group/branching.h"
#include "cubemono/group/character_table.h"
#include "cubemono/group/polyhedral_characters.h"
#include "cubemono/output/latex.h"
#include "cubemono/output/report.h"

namespace cubemono::cli {

Command declare_character_table(CLI::App& app) {
  auto* sub = app.add_subcommand("character-table", "the character table of O, 2O, T, 2T, I or 2I, derived by Burnside's algorithm");
  auto group = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>();
  sub->add_option("--group", *group, "the group")->required()->check(one_of({"O", "2O", "T", "2T", "I", "2I"}));
  format_option(sub, *format, {"text", "json", "latex"});
  sub->footer("T, 2T, I and 2I are built from their quaternion lifts (the Hurwitz units, the icosians) and their\n"
              "characters written exactly: a+b*i*sqrt3 for T and 2T, a+b*sqrt5 for I and 2I (README, \"Conventions\");\n"
              "--format latex is for O and 2O (the paper's Tables I and II).\n"
              "Exit status: 0 the table passes its consistency checks, 1 not, 2 bad input.");
  return [=] {
    if (*group != "O" && *group != "2O") {
      if (*format == "latex") throw UsageError("--format latex: only for O and 2O (the paper's tables), not " + *group);
      const PolyhedralGroup& g = polyhedral_group_named(*group);
      if (*group == "T" || *group == "2T") {
        const auto t = tetrahedral_character_table(g);
        if (*format == "json") print_json(json_character_table(t));
        else print(text_character_table(t));
        return polyhedral_consistency_checks(t).verdict() == Verdict::Holds ? 0 : 1;
      }
      const auto t = icosahedral_character_table(g);
      if (*format == "json") print_json(json_character_table(t));
      else print(text_character_table(t));
      return polyhedral_consistency_checks(t).verdict() == Verdict::Holds ? 0 : 1;
    }
    const CharacterTable& t = cached_character_table(group_named(*group));
    if (*format == "json") print_json(json_character_table(t));
    else if (*format == "latex") print(latex_character_table(t));
    else print(text_character_table(t));
    return is_internally_consistent(t) ? 0 : 1;
  };
}

Command declare_branching(CLI::App& app) {
  auto* sub = app.add_subcommand("branching", "D^(m/2) into irreps of O (m even) or 2O (m odd), or of T/2T or I/2I");
  auto M = std::make_shared<long>();
  auto format = std::make_shared<std::string>();
  auto group = std::make_shared<std::string>("O");
  sub->add_option("--M", *M, "monopole number m")->required()->check(integer_in(0, kMaxMonopole));
  sub->add_option("--group", *group, "O (the cube, default), T (the tetrahedron) or I (the icosahedron); the binary cover for odd m")
      ->check(one_of({"O", "T", "I"}));
  format_option(sub, *format, {"text", "json"});
  return [=] {
    if (*group != "O") {
      const PolyhedralBranching b = polyhedral_branching_row(*group, *M);
      if (*format == "json") print_json(json_branching(b));
      else print(text_branching_row(b) + "\n");
      return 0;
    }
    Branching b = branching(*M);
    if (*format == "json") print_json(json_branching(b));
    else print(text_branching_row(b) + "\n");
    return 0;
  };
}

}  // namespace cubemono::cli
