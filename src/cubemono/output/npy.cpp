#include "cubemono/output/npy.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace cubemono {

namespace {

struct NpyArray {
  std::string descr;
  bool fortran = false;
  std::vector<long long> shape;
  std::string data;  // the raw element bytes
};

[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw std::invalid_argument(path + ": not a usable .npy file: " + what);
}

NpyArray read_npy(const std::string& path, std::size_t element_size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read '" + path + "'");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0) bad(path, "no .npy magic string");
  const unsigned major = static_cast<unsigned char>(bytes[6]);
  std::size_t header_len = 0, start = 0;
  if (major == 1) {
    header_len = static_cast<unsigned char>(bytes[8]) | static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8;
    start = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) bad(path, "truncated header");
    for (int i = 3; i >= 0; --i) header_len = header_len << 8 | static_cast<unsigned char>(bytes[8 + i]);
    start = 12;
  } else {
    bad(path, "format version " + std::to_string(major) + " is not 1, 2 or 3");
  }
  if (start + header_len > bytes.size()) bad(path, "truncated header");
  const std::string header = bytes.substr(start, header_len);
  NpyArray a;
  std::smatch m;
  if (!std::regex_search(header, m, std::regex("'descr'\\s*:\\s*'([^']*)'"))) bad(path, "no 'descr' in the header");
  a.descr = m[1];
  if (!std::regex_search(header, m, std::regex("'fortran_order'\\s*:\\s*(True|False)"))) bad(path, "no 'fortran_order' in the header");
  a.fortran = m[1] == "True";
  if (!std::regex_search(header, m, std::regex("'shape'\\s*:\\s*\\(([^)]*)\\)"))) bad(path, "no 'shape' in the header");
  std::stringstream dims(m[1].str());
  for (std::string d; std::getline(dims, d, ',');) {
    d.erase(0, d.find_first_not_of(" \t"));
    d.erase(d.find_last_not_of(" \t\n") + 1);
    if (d.empty()) continue;
    if (d.find_first_not_of("0123456789") != std::string::npos || d.size() > 12) bad(path, "shape entry '" + d + "'");
    a.shape.push_back(std::stoll(d));
  }
  long long count = 1;
  for (long long d : a.shape) count *= d;
  const std::size_t data_start = start + header_len;
  if (bytes.size() - data_start != static_cast<std::size_t>(count) * element_size)
    bad(path, std::to_string(bytes.size() - data_start) + " data bytes, but the shape needs " +
                  std::to_string(static_cast<std::size_t>(count) * element_size));
  a.data = bytes.substr(data_start);
  return a;
}

}  // namespace

Eigen::VectorXd read_npy_real(const std::string& path) {
  const NpyArray a = read_npy(path, 8);
  if (a.descr != "<f8") bad(path, "dtype '" + a.descr + "' is not float64 ('<f8')");
  if (a.shape.size() > 2 || (a.shape.size() == 2 && a.shape[0] != 1 && a.shape[1] != 1)) bad(path, "not a vector");
  Eigen::VectorXd v(static_cast<Eigen::Index>(a.data.size() / 8));
  std::memcpy(v.data(), a.data.data(), a.data.size());
  return v;
}

Eigen::MatrixXcd read_npy_complex(const std::string& path) {
  const NpyArray a = read_npy(path, 16);
  if (a.descr != "<c16") bad(path, "dtype '" + a.descr + "' is not complex128 ('<c16')");
  if (a.shape.empty() || a.shape.size() > 2) bad(path, "not a 1-D or 2-D array");
  const Eigen::Index rows = a.shape[0], cols = a.shape.size() == 2 ? a.shape[1] : 1;
  Eigen::MatrixXcd out(rows, cols);
  const auto* z = reinterpret_cast<const std::complex<double>*>(a.data.data());
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) out(i, j) = a.fortran ? z[j * rows + i] : z[i * cols + j];
  return out;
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
