#pragma once
// The eigenvalue files the oracle reads: numbers separated by blanks, commas or newlines, '#'
// starting a comment. A bad number is a usage error naming the file, line and word.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"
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
  std::ifstream in(path);
  if (!in) throw UsageError("cannot read eigenvalue file '" + path + "'");
  std::vector<double> values;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    line = line.substr(0, line.find('#'));
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream words(line);
    for (std::string word; words >> word;) {
      char* end = nullptr;
      errno = 0;
      double v = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        throw UsageError(path + ":" + std::to_string(number) + ": '" + word + "' is not a number");
      values.push_back(v);
    }
  }
  if (values.empty()) throw UsageError("'" + path + "' holds no eigenvalues");
  return values;
}

}  // namespace cubemono::cli
