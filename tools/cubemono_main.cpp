// The cubemono executable: its command line is tools/cubemono.cpp (cubemono_main), shared with the
// fuzz harness of the command line (tests/fuzz/fuzz_options.cpp), which parses without running.
#include "cli/process_tuning.h"

int cubemono_main(int argc, char** argv, bool execute);

int main(int argc, char** argv) {
  cubemono::cli::use_huge_pages(argv);
  return cubemono_main(argc, argv, true);
}
