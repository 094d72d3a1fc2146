// character-table and branching: the exact group theory, rendered.
#include "commands/commands.h"

#include "cubemono/group/branching.h"
#include "cubemono/group/character_table.h"
#include "cubemono/output/latex.h"
#include "cubemono/output/report.h"

namespace cubemono::cli {

Command declare_character_table(CLI::App& app) {
  auto* sub = app.add_subcommand("character-table", "the character table of O or 2O, derived by Burnside's algorithm");
  auto group = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>();
  sub->add_option("--group", *group, "the group")->required()->check(one_of({"O", "2O"}));
  format_option(sub, *format, {"text", "json", "latex"});
  sub->footer("Exit status: 0 the table passes its consistency checks, 1 not, 2 bad input.");
  return [=] {
    const CharacterTable& t = cached_character_table(group_named(*group));
    if (*format == "json") print_json(json_character_table(t));
    else if (*format == "latex") print(latex_character_table(t));
    else print(text_character_table(t));
    return is_internally_consistent(t) ? 0 : 1;
  };
}

Command declare_branching(CLI::App& app) {
  auto* sub = app.add_subcommand("branching", "D^(m/2) into irreps of O (m even) or 2O (m odd)");
  auto M = std::make_shared<long>();
  auto format = std::make_shared<std::string>();
  sub->add_option("--M", *M, "monopole number m")->required()->check(integer_in(0, kMaxMonopole));
  format_option(sub, *format, {"text", "json"});
  return [=] {
    Branching b = branching(*M);
    if (*format == "json") print_json(json_branching(b));
    else print(text_branching_row(b) + "\n");
    return 0;
  };
}

}  // namespace cubemono::cli
