#pragma once
// cubemono's exit contract for every executable: 0 holds, 1 refuted or undecided, 2 bad input with
// one line naming the bad value (a parse or validation error, a UsageError, an
// std::invalid_argument from the library, output that cannot be written, memory that runs out);
// any other exception is a bug ("internal error", exit 2). Also the help layout and the
// all-or-nothing file writes that the commands share.
#include <CLI/CLI.hpp>

#include "cubemono/core/version.h"

#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cli/process_tuning.h"
#include "cubemono/core/folder_write.h"

namespace cubemono::cli {


struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A CLI11 app with cubemono's help layout ("usage: ..." and the option table).
inline void configure(CLI::App& app) {
  app.get_formatter()->label("Usage", "usage");
  app.get_formatter()->column_width(34);
  app.set_help_flag("-h,--help", "print this help and exit");
  app.set_version_flag("--version", provenance_line(), "print the version and the git commit, and exit");
}

/// Writes every (name, content) into `dir` all or nothing (cubemono::write_into_folder: one
/// atomic switch of the folder, a lock against a second writer, which waits and says so here).
inline void write_files(const std::string& dir, const FileContents& files) {
  write_into_folder(dir, files, [](const std::string& m) { std::cerr << "cubemono: " << m << "\n"; });
}

/// `text` with every control character spelled out (\n, \t, \r, \xNN), so that a value holding a
/// newline or an escape sequence cannot break the one-line message or the terminal.
inline std::string escape_controls(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (u < 0x20 || u == 0x7f) {
      static const char hex[] = "0123456789abcdef";
      out += std::string("\\x") + hex[u >> 4] + hex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

/// Parses argv into `app` and runs `body` (the chosen command), mapping the outcomes to the exit
/// contract: --help exits 0; a parse or validation error, a UsageError or std::invalid_argument
/// exits 2 with one line "<prog>: <message>"; running out of memory and output that cannot be
/// written exit 2 saying so; any other exception is an internal error, exit 2.
template <class Body>
int run(CLI::App& app, int argc, char** argv, Body body) {
  keep_freed_memory();
  throw_when_gmp_runs_out();
  const std::string prog = app.get_name();
  auto say = [&](const std::string& message) { std::cerr << prog << ": " << escape_controls(message) << "\n"; };
  // Output that could not be written (a full disk, a closed pipe, /dev/full) is a failure, exit 2.
  auto written = [&](int status) {
    std::cout.flush();
    if (std::cout.good()) return status;
    say("cannot write the output to stdout");
    return 2;
  };
  try {
    app.parse(argc, argv);
    return written(body());
  } catch (const CLI::CallForHelp&) {
    // help() shows the subcommand that was given, if any.
    std::cout << app.help();
    return written(0);
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what() << "\n";
    return written(0);
  } catch (const std::bad_alloc&) {
    say("out of memory (the problem is too large for this process's memory)");
    return 2;
  } catch (const CLI::ParseError& e) {
    // CLI11 checks required options before it complains about unknown ones; an unknown option
    // is the more useful news (`cubemono --bogus` said only "A subcommand is required").
    const std::vector<std::string> extra = app.remaining(true);
    if (!extra.empty()) {
      std::string list;
      for (const std::string& x : extra) list += (list.empty() ? "'" : ", '") + x + "'";
      say("unknown option or argument " + list + " (see " + prog + " --help)");
      return 2;
    }
    say(std::string(e.what()) + " (see " + prog + " --help)");
    return 2;
  } catch (const UsageError& e) {
    say(std::string(e.what()) + " (see " + prog + " --help)");
    return 2;
  } catch (const WriteError& e) {
    say(e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    say(e.what());
    return 2;
  } catch (const std::exception& e) {
    say(std::string("internal error: ") + e.what());
    return 2;
  }
}

}  // namespace cubemono::cli
