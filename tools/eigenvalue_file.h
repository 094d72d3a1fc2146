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

namespace cubemono::cli {

inline std::vector<double> read_eigenvalues(const std::string& path) {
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
