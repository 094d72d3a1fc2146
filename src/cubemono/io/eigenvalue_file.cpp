#include "cubemono/io/eigenvalue_file.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "cubemono/io/bounded_file.h"
#include "cubemono/io/npy.h"

namespace cubemono {

std::vector<double> read_eigenvalues(const std::string& path) {
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".npy") == 0) {
    const Eigen::VectorXd v = read_npy_real(path);  // throws std::invalid_argument naming the file
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i])) throw std::invalid_argument(path + ": entry " + std::to_string(i) + " is not a finite number");
    if (v.size() == 0) throw std::invalid_argument("'" + path + "' holds no eigenvalues");
    return std::vector<double>(v.data(), v.data() + v.size());
  }
  // Streamed twice in 64 KiB pieces, never held whole: the first pass counts the numbers, the
  // second parses them into storage reserved once. Memory: 8 bytes per number (at most the file's
  // size for numbers of 8 characters or more, as solvers print them; 4 times it for numbers of one
  // digit each), and no copy of the text.
  std::vector<double> values;
  std::size_t count = 0;
  for (const bool parse : {false, true}) {
    if (parse) values.reserve(count);
    BoundedFileBuffer file(path, kMaxTextInputBytes, "eigenvalue file");
    std::string word;
    bool comment = false;
    int line = 1;
    auto finish_word = [&] {
      if (word.empty()) return;
      ++count;
      if (parse) {
        char* tail = nullptr;
        errno = 0;
        const double v = std::strtod(word.c_str(), &tail);
        // An embedded NUL would end the number early and hide what follows; a subnormal (4.9e-324)
        // sets ERANGE but is a number; an overflow is not.
        const bool overflow = errno == ERANGE && std::abs(v) == HUGE_VAL;
        if (tail == word.c_str() || tail != word.c_str() + word.size() || overflow || !std::isfinite(v)) {
          std::string shown;
          for (char w : word) shown += w == '\0' ? std::string("\\0") : std::string(1, w);
          throw std::invalid_argument(path + ":" + std::to_string(line) + ": '" + shown + "' is not a number");
        }
        values.push_back(v);
      }
      word.clear();
    };
    if (parse) count = 0;
    char buffer[1 << 16];
    for (std::streamsize got; (got = file.sgetn(buffer, sizeof buffer)) > 0;) {
      const auto n = static_cast<std::size_t>(got);
      for (std::size_t i = 0; i < n; ++i) {
        const char c = buffer[i];
        if (c == '\n') {
          finish_word();
          comment = false;
          ++line;
        } else if (comment) {
        } else if (c == '#') {
          finish_word();
          comment = true;
        } else if (c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' || c == ',') {
          finish_word();
        } else if (word.size() < 256) {
          word += c;
        } else {
          throw std::invalid_argument(path + ":" + std::to_string(line) + ": a word of more than 256 characters is not a number");
        }
      }
    }
    finish_word();
  }
  if (values.empty()) throw std::invalid_argument("'" + path + "' holds no eigenvalues");
  return values;
}

}  // namespace cubemono
