// libFuzzer harness of the command line: the input, split at NUL bytes into arguments, is parsed
// and validated by the real cubemono command line (tools/cubemono.cpp) without running the
// command. Parsing may accept or refuse (exit 0, 1 or 2) but must not crash or throw out.
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

int cubemono_main(int argc, char** argv, bool execute);

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // The refusals are printed; a fuzzing run makes millions of them.
  std::cerr.setstate(std::ios::failbit);
  std::cout.setstate(std::ios::failbit);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;
  std::vector<std::string> args{"cubemono"};
  std::string current;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(static_cast<char>(data[i]));
    }
  }
  args.push_back(current);
  if (args.size() > 64) return 0;
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = cubemono_main(static_cast<int>(args.size()), argv.data(), false);
  if (rc < 0 || rc > 2) std::abort();
  std::cout.clear();
  std::cout.setstate(std::ios::failbit);
  return 0;
}
