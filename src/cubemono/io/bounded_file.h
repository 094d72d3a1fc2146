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
#include <streambuf>
#include <stdexcept>
#include <string>

namespace cubemono {

/// Size limits of the readers, in bytes (stated in the commands' --help).
constexpr std::uintmax_t kMaxTextInputBytes = std::uintmax_t{64} << 20;  // eigenvalue lists, claims
constexpr std::uintmax_t kMaxNpyInputBytes = std::uintmax_t{4} << 30;    // one manifold's vectors
// Certificates: 8 MiB, six times the largest certificate make-certificates writes (branching for
// M = 0..10000, 1.4 MB). They are read in parts (io/certificate_file.h), within twice their file.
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

/// A regular file read through a 64 KiB window, never more than max_bytes in all: the one reader
/// under every input format (whole files, the eigenvalue lists and the claims' JSON events), so
/// that the size rule and its messages are written once. The size is checked when the file is
/// opened (checked_input_size) and again while reading, for files such as those in /proc that
/// report 0. Errors are std::invalid_argument naming `what` and the path, thrown from the reads
/// themselves (sgetn, sbumpc): read the buffer with those (as nlohmann's stream adapter does), not
/// with std::istream's own reads, which would swallow them into its badbit.
class BoundedFileBuffer : public std::streambuf {
 public:
  BoundedFileBuffer(const std::string& path, std::uintmax_t max_bytes, const std::string& what)
      : path_(path), what_(what), limit_(max_bytes), left_(max_bytes) {
    checked_input_size(path, max_bytes, what);
    in_.open(path, std::ios::binary);
    if (!in_) throw std::invalid_argument("cannot read " + what + " '" + path + "'");
  }

  /// Back to the start of the same open file, for another reading (with the same limit).
  void rewind() {
    in_.clear();
    in_.seekg(0);
    if (!in_) throw std::invalid_argument("cannot read " + what_ + " '" + path_ + "' again");
    left_ = limit_;
    setg(buffer_, buffer_, buffer_);
  }

 protected:
  int_type underflow() override {
    in_.read(buffer_, sizeof buffer_);
    if (in_.bad()) throw std::invalid_argument("cannot read " + what_ + " '" + path_ + "': a read failed");
    const auto n = static_cast<std::uintmax_t>(in_.gcount());
    if (n == 0) return traits_type::eof();
    if (n > left_) throw std::invalid_argument(what_ + " '" + path_ + "' is longer than the limit of " + byte_limit_text(limit_));
    left_ -= n;
    setg(buffer_, buffer_, buffer_ + n);
    return traits_type::to_int_type(buffer_[0]);
  }

 private:
  std::string path_, what_;
  std::uintmax_t limit_, left_;
  std::ifstream in_;
  char buffer_[1 << 16];
};

/// The whole content of the regular file at `path`, at most max_bytes long.
/// \throws std::invalid_argument as checked_input_size, or if reading fails or yields more than
///         max_bytes.
inline std::string read_bounded_file(const std::string& path, std::uintmax_t max_bytes, const std::string& what) {
  BoundedFileBuffer file(path, max_bytes, what);
  std::string out;
  char chunk[1 << 16];
  for (std::streamsize n; (n = file.sgetn(chunk, sizeof chunk)) > 0;) out.append(chunk, static_cast<std::size_t>(n));
  return out;
}

}  // namespace cubemono
