#include "numdiff.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>
#include <sstream>

namespace cubemono::test {
namespace {

struct Number {
  double value, unit;
  std::string text;
};

struct Tokens {
  std::string skeleton;         // the field with each number taken out replaced by '#'
  std::vector<Number> numbers;
};

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; }

std::string latex_as_plain(const std::string& s) {
  static const std::regex with_error(R"(\((-?[0-9]+(?:\.[0-9]+)?) \\pm ([0-9]+(?:\.[0-9]+)?)\)\\times 10\^\{(-?[0-9]+)\})");
  static const std::regex power(R"(([0-9]+(?:\.[0-9]+)?)\\times 10\^\{(-?[0-9]+)\})");
  return std::regex_replace(std::regex_replace(s, with_error, "($1e$3 \\pm $2e$3)"), power, "$1e$2");
}

Tokens tokenize(const std::string& field, FieldKind kind) {
  Tokens t;
  const std::string s = latex_as_plain(field);
  std::size_t i = 0;
  while (i < s.size()) {
    std::size_t j = i;
    if ((s[j] == '-' || s[j] == '+') && j + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[j + 1]))) ++j;
    const bool starts = std::isdigit(static_cast<unsigned char>(s[j])) && (i == 0 || !word_char(s[i - 1]));
    if (!starts) {
      t.skeleton += s[i++];
      continue;
    }
    std::size_t k = j;
    while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) ++k;
    int decimals = 0;
    bool floating = false;
    if (k < s.size() && s[k] == '.') {
      floating = true;
      ++k;
      while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) ++k, ++decimals;
    }
    int exponent = 0;
    if (k + 1 < s.size() && (s[k] == 'e' || s[k] == 'E')) {
      std::size_t e = k + 1;
      if (s[e] == '+' || s[e] == '-') ++e;
      if (e < s.size() && std::isdigit(static_cast<unsigned char>(s[e]))) {
        std::size_t end = e;
        while (end < s.size() && std::isdigit(static_cast<unsigned char>(s[end]))) ++end;
        exponent = std::atoi(s.substr(k + 1, end - k - 1).c_str());
        floating = true;
        k = end;
      }
    }
    // "2nd", "3x": digits that are part of a word are text.
    const bool word_follows = k < s.size() && (std::isalpha(static_cast<unsigned char>(s[k])) || s[k] == '_');
    if (word_follows || (kind == FieldKind::Mixed && !floating)) {
      t.skeleton += s.substr(i, k - i);
      i = k;
      continue;
    }
    const std::string text = s.substr(i, k - i);
    t.numbers.push_back({std::strtod(text.c_str(), nullptr), std::pow(10.0, exponent - decimals), text});
    t.skeleton += '#';
    i = k;
  }
  return t;
}

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> out;
  if (separator == 0) return {line};
  std::string field;
  for (char c : line) {
    if (c == separator) {
      out.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  out.push_back(field);
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string g(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

double largest_number(const std::vector<std::string>& fields, int index) {
  if (index < 0 || static_cast<std::size_t>(index) >= fields.size()) return 0;
  double m = 0;
  for (const Number& n : tokenize(fields[static_cast<std::size_t>(index)], FieldKind::Number).numbers) m = std::max(m, std::abs(n.value));
  return m;
}

}  // namespace

std::vector<std::string> numdiff(const std::string& expected, const std::string& actual, const NumdiffRules& rules) {
  std::vector<std::string> diffs;
  const auto a = lines_of(expected), b = lines_of(actual);
  if (a.size() != b.size()) diffs.push_back(std::to_string(a.size()) + " lines vs " + std::to_string(b.size()));
  for (std::size_t l = 0; l < std::min(a.size(), b.size()); ++l) {
    const auto fa = split(a[l], rules.separator), fb = split(b[l], rules.separator);
    const std::string where = "line " + std::to_string(l + 1);
    if (fa.size() != fb.size()) {
      diffs.push_back(where + ": " + std::to_string(fa.size()) + " fields vs " + std::to_string(fb.size()) + ": " + a[l] + " | " + b[l]);
      continue;
    }
    for (std::size_t f = 0; f < fa.size(); ++f) {
      const FieldRule& rule = f < rules.fields.size() ? rules.fields[f] : rules.other;
      const std::string at = where + ", field " + std::to_string(f + 1) + ": ";
      if (rule.kind == FieldKind::Text) {
        if (fa[f] != fb[f]) diffs.push_back(at + "'" + fa[f] + "' vs '" + fb[f] + "'");
        continue;
      }
      const Tokens ta = tokenize(fa[f], rule.kind), tb = tokenize(fb[f], rule.kind);
      if (ta.skeleton != tb.skeleton || ta.numbers.size() != tb.numbers.size()) {
        diffs.push_back(at + "'" + fa[f] + "' vs '" + fb[f] + "' (text differs)");
        continue;
      }
      const double from = rule.abs_factor * std::max(largest_number(fa, rule.abs_from), largest_number(fb, rule.abs_from));
      for (std::size_t k = 0; k < ta.numbers.size(); ++k) {
        const Number &x = ta.numbers[k], &y = tb.numbers[k];
        const double allowed = rule.abs + rule.rel * std::max(std::abs(x.value), std::abs(y.value)) +
                               (rule.last_digit ? std::max(x.unit, y.unit) : 0.0) + from;
        if (!(std::abs(x.value - y.value) <= allowed))
          diffs.push_back(at + x.text + " vs " + y.text + " (allowed " + g(allowed) + ")");
      }
    }
  }
  return diffs;
}

}  // namespace cubemono::test
