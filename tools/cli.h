#pragma once
// Command-line parsing shared by the cubemono executables: options into a struct, strict
// values, and one usage error type that the mains turn into exit code 2 with a one-line message.
#include "process_tuning.h"
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace cubemono::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Args {
  std::map<std::string, std::string> values;  // --name value
  std::set<std::string> flags;                // --name
  std::vector<std::string> positional;        // everything else, in order
  bool help = false;                          // --help or -h was given
};

/// Parses argv[start..]; `valued` options take one argument, `flags` none. Anything else that
/// starts with "-" is an error naming it.
inline Args parse(int argc, char** argv, int start, const std::set<std::string>& valued,
                  const std::set<std::string>& flags) {
  Args a;
  for (int i = start; i < argc; ++i) {
    std::string s = argv[i];
    if (s == "--help" || s == "-h") {
      a.help = true;
    } else if (valued.count(s)) {
      if (i + 1 >= argc) throw UsageError("option " + s + " needs a value");
      if (a.values.count(s)) throw UsageError("option " + s + " given twice");
      a.values[s] = argv[++i];
    } else if (flags.count(s)) {
      a.flags.insert(s);
    } else if (s.size() > 1 && s[0] == '-') {
      throw UsageError("unknown option '" + s + "'");
    } else {
      a.positional.push_back(s);
    }
  }
  return a;
}

/// The integer value of option `name`, within [lo, hi]; the message names the bad value.
inline long integer(const Args& a, const std::string& name, long lo, long hi, long fallback, bool required) {
  auto it = a.values.find(name);
  if (it == a.values.end()) {
    if (required) throw UsageError("option " + name + " is required");
    return fallback;
  }
  const std::string& s = it->second;
  errno = 0;
  char* end = nullptr;
  long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || errno == ERANGE || s.find_first_of(" \t") != std::string::npos)
    throw UsageError(name + " must be an integer, got '" + s + "'");
  if (v < lo || v > hi)
    throw UsageError(name + " must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + s);
  return v;
}

/// The rational value ("p" or "p/q") of option `name`, within [lo, hi] and with denominator at
/// most max_den; the message names the bad value.
inline std::string rational_text(const Args& a, const std::string& name, long lo, long hi, long max_den) {
  auto it = a.values.find(name);
  if (it == a.values.end()) throw UsageError("option " + name + " is required");
  const std::string& s = it->second;
  std::size_t slash = s.find('/');
  auto digits = [](const std::string& t, bool sign) {
    if (t.empty()) return false;
    std::size_t k = (sign && t[0] == '-') ? 1 : 0;
    if (k == t.size() || t.size() - k > 9) return false;
    for (; k < t.size(); ++k)
      if (t[k] < '0' || t[k] > '9') return false;
    return true;
  };
  std::string num = s.substr(0, slash), den = slash == std::string::npos ? "1" : s.substr(slash + 1);
  if (!digits(num, true) || !digits(den, false) || std::stol(den) == 0)
    throw UsageError(name + " must be an integer or a fraction p/q, got '" + s + "'");
  long p = std::stol(num), q = std::stol(den);
  if (q > max_den) throw UsageError(name + " denominator must be at most " + std::to_string(max_den) + ", got '" + s + "'");
  if (p < lo * q || p > hi * q)
    throw UsageError(name + " must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + s);
  return s;
}

/// The value of option `name`, one of `allowed`.
inline std::string choice(const Args& a, const std::string& name, const std::vector<std::string>& allowed,
                          const std::string& fallback) {
  auto it = a.values.find(name);
  if (it == a.values.end()) return fallback;
  for (const std::string& x : allowed)
    if (x == it->second) return x;
  std::string list;
  for (const std::string& x : allowed) list += (list.empty() ? "" : "|") + x;
  throw UsageError(name + " must be one of " + list + ", got '" + it->second + "'");
}

/// Writes every (name, content) into `dir` only after all of them are computed: each goes to a
/// temporary file first and is renamed into place, so no half-written file is ever visible.
inline void write_files(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) throw UsageError("cannot create output directory '" + dir + "'");
  std::vector<std::pair<fs::path, fs::path>> staged;
  for (const auto& [name, content] : files) {
    fs::path final_path = fs::path(dir) / name;
    fs::path tmp = fs::path(dir) / ("." + name + ".tmp");
    std::ofstream out(tmp, std::ios::binary);
    out << content;
    out.close();
    if (!out) {
      for (auto& s : staged) fs::remove(s.first, ec);
      fs::remove(tmp, ec);
      throw UsageError("cannot write '" + final_path.string() + "'");
    }
    staged.emplace_back(tmp, final_path);
  }
  for (auto& [tmp, final_path] : staged) fs::rename(tmp, final_path);
}

/// write_files, then one "wrote DIR/NAME" line per file on standard output.
inline void write_files_and_report(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  write_files(dir, files);
  for (const auto& f : files) std::cout << "wrote " << dir << "/" << f.first << "\n";
}

/// Runs a command body; maps a usage error to exit 2 with "<prog>: <message>", an internal
/// error (a violated exact invariant) to exit 2 with "internal error".
template <class Body>
int run(const std::string& prog, Body body) {
  keep_freed_memory();
  try {
    return body();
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
