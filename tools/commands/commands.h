#pragma once
// Every command of the cubemono executable, one declare function each: it adds the subcommand's
// options to `app` (name, range or choices, exclusions; the help is generated from them) and
// returns what runs it, which makes the library call and prints what the output layer rendered.
// One file per family: exact.cpp, verify_branching.cpp, tables.cpp, certificates.cpp, lattice.cpp,
// spectrum.cpp, studies.cpp, figures.cpp.
#include <CLI/CLI.hpp>

#include "cli/options.h"

namespace cubemono::cli {

// verify-branching is declared on a given app: the root of the verify-branching executable, or
// cubemono's subcommand.
Command declare_verify_branching(CLI::App* sub);

Command declare_character_table(CLI::App& app);
Command declare_branching(CLI::App& app);
Command declare_make_tables(CLI::App& app);
Command declare_make_certificates(CLI::App& app);
Command declare_check_certificate(CLI::App& app);
Command declare_lattice_check(CLI::App& app);
Command declare_lattice_sweep(CLI::App& app);
Command declare_dirac(CLI::App& app);
Command declare_lattice(CLI::App& app);
Command declare_spectrum(CLI::App& app);
Command declare_oracle(CLI::App& app);
Command declare_corners(CLI::App& app);
Command declare_butterfly(CLI::App& app);
Command declare_continuum(CLI::App& app);
Command declare_merge_shards(CLI::App& app);
Command declare_figures(CLI::App& app);

}  // namespace cubemono::cli
