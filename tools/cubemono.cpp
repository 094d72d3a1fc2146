// cubemono: the toolkit's command-line front end, main and the table of its commands. Each command
// lives in tools/commands/ (declared once: options, help and the library call it makes); the exit
// contract is tools/cli/run.h. Nothing here computes or formats.
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "cli/run.h"
#include "commands/commands.h"

using namespace cubemono;

namespace {

// The commands, in the order --help lists them.
using Declare = cli::Command (*)(CLI::App&);
cli::Command declare_verify_branching(CLI::App& app) {
  return cli::declare_verify_branching(
      app.add_subcommand("verify-branching", "the exact branching of D^(M/2) for M = 0..N, with every check"));
}
const Declare kCommands[] = {
    declare_verify_branching,       cli::declare_character_table, cli::declare_branching,
    cli::declare_make_tables,       cli::declare_make_certificates, cli::declare_check_certificate,
    cli::declare_lattice_check,     cli::declare_lattice_sweep,   cli::declare_dirac,
    cli::declare_lattice,           cli::declare_spectrum,        cli::declare_oracle,
    cli::declare_corners,           cli::declare_butterfly,       cli::declare_continuum,      cli::declare_merge_shards,
    cli::declare_figures,
};

// Old names kept for one release: they run the canonical command, which records its own name in
// what it writes, after a line on stderr.
const std::pair<const char*, const char*> kDeprecatedAliases[] = {
    {"make-proofs", "make-certificates"},
    {"chartable", "character-table"},
};

}  // namespace

// The whole command line; with execute false, only parsed and validated (the option fuzzer,
// tests/fuzz/fuzz_options.cpp, drives it that way).
int cubemono_main(int argc, char** argv, bool execute) {
  CLI::App app("cubemono: exact group theory, lattice gauge fields and certified spectra for Landau levels on the\n"
               "surface of a cube (cubemono <command> --help for each)",
               "cubemono");
  cli::configure(app);
  app.require_subcommand(1);
  app.footer("Exit status: 0 every check holds, 1 a check was refuted, 2 bad input (one line naming the value).\n"
             "Cite the paper, A. Kura, B. Tekin and M. O. Oktel, \"Landau Levels on the Surface of a Cube\", and cubemono\n"
             "itself with its version and commit (cubemono --version; CITATION.cff in the source).");
  std::vector<std::pair<CLI::App*, cli::Command>> commands;
  for (Declare declare : kCommands) {
    cli::Command c = declare(app);
    commands.emplace_back(app.get_subcommands({}).back(), std::move(c));
  }
  for (const auto& [old_name, name] : kDeprecatedAliases) app.get_subcommand(name)->alias(old_name);
  if (argc < 2) {
    std::cout << app.help();
    return 2;
  }
  const std::string first = argv[1];
  for (const auto& [old_name, name] : kDeprecatedAliases)
    if (first == old_name)
      std::cerr << "cubemono: '" << old_name << "' is deprecated and will be removed in the next release; use '" << name << "'\n";
  if (!first.empty() && first[0] != '-') {
    bool known = false;
    for (auto& c : commands) known = known || c.first->check_name(first);
    if (!known) {
      std::cerr << "cubemono: unknown command '" << cli::escape_controls(first) << "' (see cubemono --help)\n";
      return 2;
    }
  }
  return cli::run(app, argc, argv, [&]() -> int {
    for (auto& [sub, command] : commands)
      if (sub->parsed()) return execute ? command() : 0;
    throw cli::UsageError("no command given");
  });
}
