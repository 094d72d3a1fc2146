#include "cubemono/io/npy.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "cubemono/io/bounded_file.h"

namespace cubemono {

namespace {

// NumPy refuses headers longer than this when it reads (numpy.lib.format, max_header_size).
constexpr std::size_t kMaxNpyHeaderBytes = 10000;

[[noreturn]] void bad_npy(const std::string& path, const std::string& what) {
  throw std::invalid_argument(path + ": not a usable .npy file: " + what);
}

// The header of a .npy file: its dtype, order and shape, and where its data begins; the stream is
// left there.
struct NpyHeader {
  std::string descr;
  bool fortran = false;
  std::vector<std::uint64_t> shape;
  std::uint64_t data_start = 0;
};

// The position just after `'key':` (blanks allowed around the colon) in a header dict, or npos.
std::size_t value_of(const std::string& header, const std::string& key) {
  const std::size_t at = header.find("'" + key + "'");
  if (at == std::string::npos) return at;
  std::size_t i = at + key.size() + 2;
  while (i < header.size() && (header[i] == ' ' || header[i] == '\t')) ++i;
  if (i >= header.size() || header[i] != ':') return std::string::npos;
  ++i;
  while (i < header.size() && (header[i] == ' ' || header[i] == '\t')) ++i;
  return i;
}

NpyHeader read_header(std::istream& in, const std::string& path) {
  char lead[12] = {};
  in.read(lead, 10);
  if (in.gcount() != 10 || std::memcmp(lead, "\x93NUMPY", 6) != 0) bad_npy(path, "no .npy magic string");
  const unsigned major = static_cast<unsigned char>(lead[6]);
  std::size_t header_len = 0, start = 10;
  if (major == 1) {
    header_len = static_cast<unsigned char>(lead[8]) | static_cast<std::size_t>(static_cast<unsigned char>(lead[9])) << 8;
  } else if (major == 2 || major == 3) {
    in.read(lead + 10, 2);
    if (in.gcount() != 2) bad_npy(path, "truncated header");
    for (int i = 3; i >= 0; --i) header_len = header_len << 8 | static_cast<unsigned char>(lead[8 + i]);
    start = 12;
  } else {
    bad_npy(path, "format version " + std::to_string(major) + " is not 1, 2 or 3");
  }
  if (header_len > kMaxNpyHeaderBytes)
    bad_npy(path, "a header of " + std::to_string(header_len) + " bytes (NumPy reads at most " + std::to_string(kMaxNpyHeaderBytes) + ")");
  std::string header(header_len, '\0');
  in.read(header.data(), static_cast<std::streamsize>(header_len));
  if (static_cast<std::size_t>(in.gcount()) != header_len) bad_npy(path, "truncated header");

  NpyHeader h;
  h.data_start = start + header_len;
  std::size_t i = value_of(header, "descr");
  if (i == std::string::npos || header[i] != '\'') bad_npy(path, "no 'descr' in the header");
  const std::size_t close = header.find('\'', i + 1);
  if (close == std::string::npos) bad_npy(path, "no 'descr' in the header");
  h.descr = header.substr(i + 1, close - i - 1);
  i = value_of(header, "fortran_order");
  if (i != std::string::npos && header.compare(i, 4, "True") == 0) h.fortran = true;
  else if (i == std::string::npos || header.compare(i, 5, "False") != 0) bad_npy(path, "no 'fortran_order' in the header");
  i = value_of(header, "shape");
  if (i == std::string::npos || header[i] != '(') bad_npy(path, "no 'shape' in the header");
  const std::size_t end = header.find(')', i);
  if (end == std::string::npos) bad_npy(path, "no 'shape' in the header");
  std::string entry;
  for (std::size_t k = i + 1; k <= end; ++k) {
    const char c = header[k];
    if (c == ',' || c == ')') {
      if (!entry.empty()) {
        if (entry.size() > 12) bad_npy(path, "shape entry '" + entry + "'");
        h.shape.push_back(std::stoull(entry));
      }
      entry.clear();
    } else if (c >= '0' && c <= '9') {
      entry += c;
    } else if (c != ' ' && c != '\t') {
      bad_npy(path, "shape entry '" + entry + c + "'");
    }
  }
  return h;
}

// The data bytes the shape asks for, checked without overflow against what the file holds.
std::uint64_t data_bytes(const NpyHeader& h, std::size_t element_size, std::uintmax_t file_size, const std::string& path) {
  std::uint64_t bytes = element_size;
  for (std::uint64_t d : h.shape)
    if (__builtin_mul_overflow(bytes, d, &bytes)) bad_npy(path, "a shape whose size overflows");
  const std::uint64_t held = file_size > h.data_start ? file_size - h.data_start : 0;
  if (held != bytes) bad_npy(path, std::to_string(held) + " data bytes, but the shape needs " + std::to_string(bytes));
  return bytes;
}

// Reads `bytes` bytes into `to`.
void read_data(std::istream& in, void* to, std::uint64_t bytes, const std::string& path) {
  in.read(static_cast<char*>(to), static_cast<std::streamsize>(bytes));
  if (static_cast<std::uint64_t>(in.gcount()) != bytes) bad_npy(path, "the data could not be read in full");
}

std::ifstream open(const std::string& path, std::uintmax_t& size) {
  size = checked_input_size(path, kMaxNpyInputBytes, ".npy file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read '" + path + "'");
  return in;
}

}  // namespace

Eigen::VectorXd read_npy_real(const std::string& path) {
  std::uintmax_t size = 0;
  std::ifstream in = open(path, size);
  const NpyHeader h = read_header(in, path);
  if (h.descr != "<f8") bad_npy(path, "dtype '" + h.descr + "' is not float64 ('<f8')");
  if (h.shape.size() > 2 || (h.shape.size() == 2 && h.shape[0] != 1 && h.shape[1] != 1)) bad_npy(path, "not a vector");
  const std::uint64_t bytes = data_bytes(h, 8, size, path);
  Eigen::VectorXd v(static_cast<Eigen::Index>(bytes / 8));
  read_data(in, v.data(), bytes, path);
  return v;
}

Eigen::MatrixXcd read_npy_complex(const std::string& path) {
  std::uintmax_t size = 0;
  std::ifstream in = open(path, size);
  const NpyHeader h = read_header(in, path);
  if (h.descr != "<c16") bad_npy(path, "dtype '" + h.descr + "' is not complex128 ('<c16')");
  if (h.shape.empty() || h.shape.size() > 2) bad_npy(path, "not a 1-D or 2-D array");
  const std::uint64_t bytes = data_bytes(h, 16, size, path);
  const auto rows = static_cast<Eigen::Index>(h.shape[0]), cols = static_cast<Eigen::Index>(h.shape.size() == 2 ? h.shape[1] : 1);
  // Eigen stores by columns: Fortran order reads in place, C order as the transpose (one copy).
  if (h.fortran) {
    Eigen::MatrixXcd out(rows, cols);
    read_data(in, out.data(), bytes, path);
    return out;
  }
  Eigen::MatrixXcd t(cols, rows);
  read_data(in, t.data(), bytes, path);
  return t.transpose();
}

std::string npy_bytes(const Eigen::MatrixXcd& m) {
  std::string header = "{'descr': '<c16', 'fortran_order': False, 'shape': (" + std::to_string(m.rows()) + ", " +
                       std::to_string(m.cols()) + "), }";
  // Magic (6) + version (2) + length (2) + header + '\n' is padded to a multiple of 64.
  const std::size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header += '\n';
  std::string out = std::string("\x93NUMPY", 6) + '\x01' + '\x00';
  out += static_cast<char>(header.size() & 0xff);
  out += static_cast<char>(header.size() >> 8);
  out += header;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      const std::complex<double> z = m(i, j);
      out.append(reinterpret_cast<const char*>(&z), sizeof z);
    }
  return out;
}

}  // namespace cubemono
