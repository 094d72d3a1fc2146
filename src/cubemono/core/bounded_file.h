#pragma once
/// \file bounded_file.h
/// Reading an input file the way a hostile or mistaken user can not exploit: a regular file only
/// (a directory, device, pipe or socket is bad input, so `/dev/zero` or a folder cannot be read
/// forever), at most a stated number of bytes (checked on the size the file system reports and
/// again while reading, for files such as those in /proc that report 0), and every read failure
/// an std::invalid_argument naming the file, for the command line to answer as bad input (exit 2).
#include <sys/stat.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace cubemono {

/// Size limits of the readers, in bytes (stated in the commands' --help).
constexpr std::uintmax_t kMaxTextInputBytes = std::uintmax_t{64} << 20;  // eigenvalue lists, claims
constexpr std::uintmax_t kMaxNpyInputBytes = std::uintmax_t{4} << 30;    // one manifold's vectors
// Certificates: the checker works on a JSON document tree, which takes up to 14 times the text
// (measured: 762 MB for 56 MB of short strings), so their limit is lower: 8 MiB, six times the
// largest certificate make-certificates writes (branching for M = 0..10000, 1.4 MB), which keeps a
// hostile certificate's tree near 120 MB. The other readers stream into their results and stay
// within twice their file.
constexpr std::uintmax_t kMaxCertificateBytes = std::uintmax_t{8} << 20;

/// "64 MiB", "4 GiB": a limit as the messages and --help print it.
inline std::string byte_limit_text(std::uintmax_t bytes) {
  if (bytes >= (std::uintmax_t{1} << 30) && bytes % (std::uintmax_t{1} << 30) == 0) return std::to_string(bytes >> 30) + " GiB";
  if (bytes >= (std::uintmax_t{1} << 20) && bytes % (std::uintmax_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

/// The size of the regular file at `path` (symbolic links followed), checked against max_bytes.
/// \throws std::invalid_argument naming `what` and the path if it cannot be inspected, is not a
///         regular file, or is larger than max_bytes.
inline std::uintmax_t checked_input_size(const std::string& path, std::uintmax_t max_bytes, const std::string& what) {
  struct stat st {};
  if (path.empty()) throw std::invalid_argument(what + ": the file name is empty");
  if (::stat(path.c_str(), &st) != 0)
    throw std::invalid_argument("cannot read " + what + " '" + path + "': " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw std::invalid_argument(what + " '" + path + "' is a directory, not a file");
  if (!S_ISREG(st.st_mode))
    throw std::invalid_argument(what + " '" + path + "' is not a regular file (a device, pipe or socket)");
  const auto size = static_cast<std::uintmax_t>(st.st_size);
  if (size > max_bytes)
    throw std::invalid_argument(what + " '" + path + "' is " + std::to_string(size) + " bytes, above the limit of " +
                                byte_limit_text(max_bytes));
  return size;
}

/// The whole content of the regular file at `path`, at most max_bytes long.
/// \throws std::invalid_argument as checked_input_size, or if reading fails or yields more than
///         max_bytes.
inline std::string read_bounded_file(const std::string& path, std::uintmax_t max_bytes, const std::string& what) {
  checked_input_size(path, max_bytes, what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read " + what + " '" + path + "'");
  std::string out;
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof buffer);
    if (in.bad()) throw std::invalid_argument("cannot read " + what + " '" + path + "': a read failed");
    out.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (out.size() > max_bytes)
      throw std::invalid_argument(what + " '" + path + "' is longer than the limit of " + byte_limit_text(max_bytes));
  }
  if (in.bad()) throw std::invalid_argument("cannot read " + what + " '" + path + "': a read failed");
  return out;
}

}  // namespace cubemono
