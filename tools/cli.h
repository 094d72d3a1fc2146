#pragma once
// What the cubemono executables share: CLI11 with cubemono's exit-code contract (0 holds, 1 refuted,
// 2 bad input with one line naming the bad value), strict validators declared with each option,
// and all-or-nothing file writes. Nothing here computes or formats a result.
#include <CLI/CLI.hpp>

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

/// A finite number above zero (strtod syntax, the whole word).
inline CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0' || errno == ERANGE || !(v > 0) || v == HUGE_VAL)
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

/// Writes every (name, content) into `dir` all or nothing. A name may hold subfolders
/// ("lowest_landau_level/M_00.json"), so that one call covers a tree. Each file is first written
/// in full to a temporary file beside its final place; only when all are written are they renamed
/// into place, each old file moved aside first; if any step fails, the files already renamed are
/// taken back, the old ones restored and every temporary removed, so the folder is as it was.
/// $CUBEMONO_FAULT_RENAME=<name> makes the rename of that file fail (fault injection, for the test
/// of this rollback).
inline void write_files(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) throw UsageError("cannot create output directory '" + dir + "'");
  struct Entry {
    fs::path tmp, final_path, backup;
    bool moved_old = false, placed = false;
  };
  std::vector<Entry> entries;
  auto discard = [&] {
    std::error_code e;
    for (auto it = entries.rbegin(); it != entries.rend(); ++it) {
      if (it->placed) fs::remove(it->final_path, e);
      if (it->moved_old) fs::rename(it->backup, it->final_path, e);
      fs::remove(it->tmp, e);
    }
  };
  for (const auto& [name, content] : files) {
    Entry x;
    x.final_path = fs::path(dir) / name;
    const fs::path parent = x.final_path.parent_path();
    fs::create_directories(parent, ec);
    x.tmp = parent / ("." + x.final_path.filename().string() + ".tmp");
    x.backup = parent / ("." + x.final_path.filename().string() + ".old");
    if (fs::is_directory(x.final_path)) {
      discard();
      throw UsageError("cannot write '" + x.final_path.string() + "': a folder of that name is in the way");
    }
    std::ofstream out(x.tmp, std::ios::binary);
    out << content;
    out.close();
    entries.push_back(x);
    if (!out) {
      discard();
      throw UsageError("cannot write '" + x.final_path.string() + "'");
    }
  }
  const char* fault = std::getenv("CUBEMONO_FAULT_RENAME");
  for (Entry& x : entries) {
    std::error_code e;
    if (fs::exists(x.final_path)) {
      fs::rename(x.final_path, x.backup, e);
      x.moved_old = !e;
    }
    if (!e && fault && x.final_path.filename() == fault) e = std::make_error_code(std::errc::io_error);
    if (!e) fs::rename(x.tmp, x.final_path, e);
    if (e) {
      discard();
      throw UsageError("cannot write '" + x.final_path.string() + "' (" + e.message() + "); nothing was changed");
    }
    x.placed = true;
  }
  for (const Entry& x : entries)
    if (x.moved_old) fs::remove(x.backup, ec);
}

/// Parses argv into `app` and runs `body` (the chosen command), mapping the outcomes to the exit
/// contract: --help exits 0; a parse or validation error, a UsageError or std::invalid_argument
/// exits 2 with one line "<prog>: <message>"; running out of memory and output that cannot be
/// written exit 2 saying so; any other exception is an internal error, exit 2.
template <class Body>
int run(CLI::App& app, int argc, char** argv, Body body) {
  keep_freed_memory();
  const std::string prog = app.get_name();
  // Output that could not be written (a full disk, a closed pipe, /dev/full) is a failure, exit 2.
  auto written = [&](int status) {
    std::cout.flush();
    if (std::cout.good()) return status;
    std::cerr << prog << ": cannot write the output to stdout\n";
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
    std::cerr << prog << ": out of memory (the problem is too large for this process's memory)\n";
    return 2;
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    for (char& c : what)
      if (c == '\n') c = ' ';
    std::cerr << prog << ": " << what << " (see " << prog << " --help)\n";
    return 2;
  } catch (const UsageError& e) {
    std::cerr << prog << ": " << e.what() << " (see " << prog << " --help)\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << prog << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << prog << ": internal error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace cubemono::cli
