#pragma once
// Running the executables as a user would, for the command-line tests (tests/tools/): the exit
// status, stdout and stderr of one command, a fresh scratch folder, and the check of a usage error
// (exit 2, one line on stderr naming the bad value, nothing on stdout).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include "test_support.h"

namespace cubemono::test {


struct Result {
  int status;
  std::string out;
  std::string err;
};

/// One of build/bin's executables with its arguments (`args` starts with its name), started by
/// `launcher` (e.g. "mpirun -n 2") when not empty.
inline Result run_under(const std::string& launcher, const std::string& args) {
  namespace fs = std::filesystem;
  static int counter = 0;
  fs::path err = fs::temp_directory_path() / ("cubemono_cli_err_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::string cmd = (launcher.empty() ? "" : launcher + " ") + std::string(CUBEMONO_BIN_DIR) + "/" + args + " 2>" + err.string();
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::string out;
  std::array<char, 4096> buf;
  for (std::size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) out.append(buf.data(), n);
  int status = pclose(p);
  Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, cubemono::test::read_file(err.string())};
  fs::remove(err);
  return r;
}

inline Result run(const std::string& args) { return run_under("", args); }

inline std::filesystem::path fresh_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("cubemono_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

/// fresh_dir(name), created, as a string.
inline std::string made_dir(const std::string& name) {
  const auto d = fresh_dir(name);
  std::filesystem::create_directories(d);
  return d.string();
}

inline void expect_usage_error(const std::string& args, const std::string& named) {
  INFO(args);
  Result r = run(args);
  CHECK(r.status == 2);
  CHECK(r.err.find(named) != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);  // one line
  CHECK(r.out.empty());
}

}  // namespace cubemono::test

// The command-line tests use these unqualified.
using cubemono::test::expect_usage_error;
using cubemono::test::fresh_dir;
using cubemono::test::made_dir;
using cubemono::test::Result;
using cubemono::test::run;
using cubemono::test::run_under;
