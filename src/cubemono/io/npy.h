#pragma once
/// \file npy.h
/// NumPy .npy files (format versions 1.0-3.0), read and written: little-endian float64 ('<f8')
/// vectors and complex128 ('<c16') matrices, C or Fortran order. Strict and bounded: a file that
/// is not a regular file or is over 4 GiB, a header over NumPy's own limit of 10000 bytes, any
/// other dtype, a shape whose size overflows or does not match the data, a truncated file or
/// trailing bytes is an std::invalid_argument naming the file and what is wrong. The data are read
/// straight into the result (a C-order matrix through one transposed copy): at most twice the
/// file's size in memory.
#include <string>

#include <Eigen/Dense>

namespace cubemono {

/// A 1-D float64 array (a 2-D one with a single column or row is accepted too).
Eigen::VectorXd read_npy_real(const std::string& path);
/// A 2-D complex128 array, rows x columns as stored (a 1-D one is one column).
Eigen::MatrixXcd read_npy_complex(const std::string& path);
/// The bytes of a version 1.0 .npy file holding m as complex128 in C order.
std::string npy_bytes(const Eigen::MatrixXcd& m);

}  // namespace cubemono
