// The cubemono executable: its command line is tools/cubemono.cpp (cubemono_main), shared with the
// fuzz harness of the command line (tests/fuzz/fuzz_options.cpp), which parses without running.
#include <cstring>

#include "cli/process_tuning.h"

int cubemono_main(int argc, char** argv, bool execute);

namespace {

// The commands whose solves can reach hundreds of megabytes, where huge pages pay for the restart
// (a few milliseconds: the libraries are loaded twice). The others (certificate checks, character
// tables, branching, lattice checks, merges, --help, --version) run in milliseconds and small memory,
// and some run thousands of times in a row (the certificate mutation tests).
bool allocates_at_scale(int argc, char** argv) {
  if (argc < 2) return false;
  for (const char* command : {"spectrum", "oracle", "corners", "butterfly", "continuum", "figures", "lattice", "lattice-sweep",
                              "make-tables", "verify-branching"})
    if (std::strcmp(argv[1], command) == 0) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (allocates_at_scale(argc, argv)) cubemono::cli::use_huge_pages(argv);
  return cubemono_main(argc, argv, true);
}
