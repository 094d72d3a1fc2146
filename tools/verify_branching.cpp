// verify-branching: the exact branching of the j = M/2 multiplet for M = 0..Mmax, with every
// check, as text, JSON or a LaTeX table (the same command as `cubemono verify-branching`).
#include "cli/run.h"
#include "commands/commands.h"

int main(int argc, char** argv) {
  cubemono::cli::use_huge_pages(argv);
  CLI::App app("verify-branching: the branching rule of the lowest Landau level, exactly", "verify-branching");
  cubemono::cli::configure(app);
  auto command = cubemono::cli::declare_verify_branching(&app);
  return cubemono::cli::run(app, argc, argv, command);
}
