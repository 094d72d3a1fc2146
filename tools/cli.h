#pragma once
// What the cubemono executables share: CLI11 with cubemono's exit-code contract (0 holds, 1 refuted,
// 2 bad input with one line naming the bad value), strict validators declared with each option,
// and all-or-nothing file writes. Nothing here computes or formats a result.
#include <CLI/CLI.hpp>

#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cubemono/core/folder_write.h"
#include "process_tuning.h"

namespace cubemono::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A strict decimal integer: an optional '-' and digits only (no blanks, no '+', no exponent),
/// within [lo, hi]; the message names the bad value.
inline CLI::Validator integer_in(long lo, long hi) {
  const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& s) -> std::string {
        std::size_t k = (!s.empty() && s[0] == '-') ? 1 : 0;
        bool digits = k < s.size();
        for (std::size_t i = k; i < s.size(); ++i) digits = digits && s[i] >= '0' && s[i] <= '9';
        if (!digits) return "must be an integer, got '" + s + "'";
        errno = 0;
        const long v = std::strtol(s.c_str(), nullptr, 10);
        if (errno == ERANGE || v < lo || v > hi) return "must be in " + range + ", got " + s;
        return "";
      },
      range);
}

/// An integer "p" or a fraction "p/q" (q >= 1, at most max_den) with lo <= p/q <= hi.
inline CLI::Validator rational_in(long lo, long hi, long max_den) {
  const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, max_den, range](std::string& s) -> std::string {
        auto digits = [](const std::string& t, bool sign) {
          std::size_t k = (sign && !t.empty() && t[0] == '-') ? 1 : 0;
          if (k == t.size() || t.size() - k > 9) return false;
          for (; k < t.size(); ++k)
            if (t[k] < '0' || t[k] > '9') return false;
          return true;
        };
        const std::size_t slash = s.find('/');
        const std::string num = s.substr(0, slash), den = slash == std::string::npos ? "1" : s.substr(slash + 1);
        if (!digits(num, true) || !digits(den, false) || std::stol(den) == 0)
          return "must be an integer or a fraction p/q, got '" + s + "'";
        const long p = std::stol(num), q = std::stol(den);
        if (q > max_den) return "denominator must be at most " + std::to_string(max_den) + ", got '" + s + "'";
        if (p < lo * q || p > hi * q) return "must be in " + range + ", got " + s;
        return "";
      },
      "p or p/q, " + range);
}

/// A finite number above zero (strtod syntax, the whole word; no blanks around it, the rule of
/// the integer options too: ' 1e-3' is refused as ' 4' is).
inline CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(s.c_str(), &end);
        const bool blank = !s.empty() && (std::isspace(static_cast<unsigned char>(s.front())) != 0);
        if (s.empty() || blank || *end != '\0' || errno == ERANGE || !(v > 0) || v == HUGE_VAL)
          return "must be a positive number, got '" + s + "'";
        return "";
      },
      "NUMBER > 0");
}

/// A path, list or name: anything but the empty string (an empty --vectors or --tables once
/// exited 0 having written nothing, and an empty --only or --Nd meant the default).
inline CLI::Validator non_empty() {
  return CLI::Validator([](std::string& s) -> std::string { return s.empty() ? "must not be empty" : ""; }, "");
}

/// One of the listed words.
inline CLI::Validator one_of(const std::vector<std::string>& allowed) {
  std::string list;
  for (const std::string& x : allowed) list += (list.empty() ? "" : "|") + x;
  return CLI::Validator(
      [allowed, list](std::string& s) -> std::string {
        for (const std::string& x : allowed)
          if (x == s) return "";
        return "must be one of " + list + ", got '" + s + "'";
      },
      list);
}

/// A CLI11 app with cubemono's help layout ("usage: ..." and the option table).
inline void configure(CLI::App& app) {
  app.get_formatter()->label("Usage", "usage");
  app.get_formatter()->column_width(34);
  app.set_help_flag("-h,--help", "print this help and exit");
}

/// Writes every (name, content) into `dir` all or nothing (cubemono::write_into_folder: one
/// atomic switch of the folder, a lock against a second writer, which waits and says so here).
inline void write_files(const std::string& dir, const FileContents& files) {
  write_into_folder(dir, files, [](const std::string& m) { std::cerr << "cubemono: " << m << "\n"; });
}

/// Parses argv into `app` and runs `body` (the chosen command), mapping the outcomes to the exit
/// contract: --help exits 0; a parse or validation error, a UsageError or std::invalid_argument
/// exits 2 with one line "<prog>: <message>"; running out of memory and output that cannot be
/// written exit 2 saying so; any other exception is an internal error, exit 2.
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
