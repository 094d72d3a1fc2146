// The .npy reader against files written by hand (as NumPy lays them out) and hostile headers.
#include <filesystem>
#include <fstream>

#include "cubemono/io/npy.h"
#include "test_support.h"

using namespace cubemono;

namespace {

std::string path_in_temp(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("cubemono_npy_" + std::to_string(test::rng()()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// A version 1.0 file with the given header dict (padded as NumPy pads it) and data bytes.
std::string npy_file(const std::string& dict, const std::string& data) {
  std::string header = dict;
  header.append((64 - (10 + header.size() + 1) % 64) % 64, ' ');
  header += '\n';
  std::string out = std::string("\x93NUMPY", 6) + '\x01' + '\x00';
  out += static_cast<char>(header.size() & 0xff);
  out += static_cast<char>(header.size() >> 8);
  return out + header + data;
}

std::string write(const std::string& name, const std::string& bytes) {
  const std::string path = path_in_temp(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string complex_bytes(const std::vector<std::complex<double>>& z) {
  return std::string(reinterpret_cast<const char*>(z.data()), z.size() * sizeof(std::complex<double>));
}

}  // namespace

TEST_CASE("a complex .npy is read in C and in Fortran order", "[npy]") {
  // The 2 x 3 matrix A(i, j) = (i + 1) + i (j + 1), laid out by rows (C) and by columns (Fortran).
  std::vector<std::complex<double>> by_rows, by_columns;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j) by_rows.emplace_back(i + 1, j + 1);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 2; ++i) by_columns.emplace_back(i + 1, j + 1);
  const Eigen::MatrixXcd c = read_npy_complex(
      write("c.npy", npy_file("{'descr': '<c16', 'fortran_order': False, 'shape': (2, 3), }", complex_bytes(by_rows))));
  const Eigen::MatrixXcd f = read_npy_complex(
      write("f.npy", npy_file("{'descr': '<c16', 'fortran_order': True, 'shape': (2, 3), }", complex_bytes(by_columns))));
  REQUIRE(c.rows() == 2);
  REQUIRE(c.cols() == 3);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j) CHECK(c(i, j) == std::complex<double>(i + 1, j + 1));
  CHECK(c == f);
  // The writer's bytes read back.
  CHECK(read_npy_complex(write("w.npy", npy_bytes(c))) == c);
}

TEST_CASE("hostile .npy headers are refused at once, without reading their data", "[npy]") {
  const std::string bytes8(8, '\0');
  // A header of 30 kB in a version 2.0 file (NumPy reads at most 10000 bytes): once a stack
  // overflow in std::regex.
  std::string v2 = std::string("\x93NUMPY", 6) + '\x02' + '\x00';
  const std::string dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }" + std::string(30000, ' ') + "\n";
  for (int i = 0; i < 4; ++i) v2 += static_cast<char>((dict.size() >> (8 * i)) & 0xff);
  CHECK_THROWS_WITH(read_npy_real(write("big.npy", v2 + dict + bytes8)), Catch::Contains("NumPy reads at most 10000"));
  // A shape whose element count wraps to 0 in 64 bits: 2^33 x 2^31 x 16 bytes.
  CHECK_THROWS_WITH(read_npy_complex(write("wrap.npy", npy_file("{'descr': '<c16', 'fortran_order': False, 'shape': (8589934592, 2147483648), }", ""))),
                    Catch::Contains("overflows"));
  CHECK_THROWS_WITH(read_npy_complex(write("short.npy", npy_file("{'descr': '<c16', 'fortran_order': False, 'shape': (4, 4), }", ""))),
                    Catch::Contains("needs 256"));
  CHECK_THROWS_WITH(read_npy_real(write("dtype.npy", npy_file("{'descr': '<f4', 'fortran_order': False, 'shape': (2,), }", bytes8))),
                    Catch::Contains("'<f4'"));
  CHECK_THROWS_WITH(read_npy_real(write("noshape.npy", npy_file("{'descr': '<f8', 'fortran_order': False, }", bytes8))),
                    Catch::Contains("no 'shape'"));
  CHECK_THROWS_WITH(read_npy_real(write("badshape.npy", npy_file("{'descr': '<f8', 'fortran_order': False, 'shape': (1x,), }", bytes8))),
                    Catch::Contains("shape entry"));
  CHECK_THROWS_WITH(read_npy_real(write("magic.npy", "not numpy at all")), Catch::Contains("magic"));
  CHECK_THROWS_WITH(read_npy_real("/dev/zero"), Catch::Contains("not a regular file"));
  const Eigen::VectorXd one = read_npy_real(write("one.npy", npy_file("{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }", bytes8)));
  CHECK(one.size() == 1);
}
