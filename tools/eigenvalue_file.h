#pragma once
// The eigenvalue files the oracle reads: numbers separated by blanks, commas or newlines, '#'
// starting a comment, in a regular file of at most 64 MiB (a .npy vector: 4 GiB). A bad number is
// a usage error naming the file, line and word.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli.h"
#include "cubemono/core/bounded_file.h"
#include "cubemono/output/npy.h"

namespace cubemono::cli {

inline std::vector<double> read_eigenvalues(const std::string& path) {
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".npy") == 0) {
    const Eigen::VectorXd v = read_npy_real(path);  // throws std::invalid_argument naming the file
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i])) throw UsageError(path + ": entry " + std::to_string(i) + " is not a finite number");
    if (v.size() == 0) throw UsageError("'" + path + "' holds no eigenvalues");
    return std::vector<double>(v.data(), v.data() + v.size());
  }
  // Parsed in place, line by line: no second copy of the text.
  const std::string text = read_bounded_file(path, kMaxTextInputBytes, "eigenvalue file");
  std::vector<double> values;
  std::string word;
  std::size_t begin = 0;
  for (int number = 1; begin < text.size(); ++number) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const auto hash = std::find(text.begin() + static_cast<std::ptrdiff_t>(begin), text.begin() + static_cast<std::ptrdiff_t>(end), '#');
    const std::size_t stop = static_cast<std::size_t>(hash - text.begin());
    for (std::size_t i = begin; i <= stop; ++i) {
      const char c = i < stop ? text[i] : ' ';
      if (c != ' ' && c != '\t' && c != '\r' && c != '\v' && c != '\f' && c != ',') {
        word += c;
        continue;
      }
      if (word.empty()) continue;
      char* tail = nullptr;
      errno = 0;
      const double v = std::strtod(word.c_str(), &tail);
      // An embedded NUL would end the number early and hide what follows; a subnormal (4.9e-324)
      // sets ERANGE but is a number; an overflow is not.
      const bool overflow = errno == ERANGE && std::abs(v) == HUGE_VAL;
      if (tail == word.c_str() || tail != word.c_str() + word.size() || overflow || !std::isfinite(v)) {
        std::string shown;
        for (char w : word) shown += w == '\0' ? std::string("\\0") : std::string(1, w);
        throw UsageError(path + ":" + std::to_string(number) + ": '" + shown + "' is not a number");
      }
      values.push_back(v);
      word.clear();
    }
    begin = end + 1;
  }
  if (values.empty()) throw UsageError("'" + path + "' holds no eigenvalues");
  return values;
}

}  // namespace cubemono::cli
