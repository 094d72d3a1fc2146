#pragma once
/// \file finite_group.h
/// FiniteGroup: a finite group as its Cayley table (elements are indices 0..n-1), with the
/// structure every later module reads off it: inverses, orders, centre and conjugacy classes.
/// Build one from any exact element type with generate_by_closure().
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <vector>
#include <utility>

#include "cubemono/core/verdict.h"

namespace cubemono {

struct FiniteGroup {
  std::vector<std::vector<int>> product;  // product[a][b] = index of a*b
  int identity = 0;                       // index of the identity element

  std::size_t order() const { return product.size(); }
  int multiply(int a, int b) const { return product[a][b]; }
};

/// The inverse of every element, read from the table.
std::vector<int> inverses(const FiniteGroup& g);
/// The order of every element.
std::vector<int> element_orders(const FiniteGroup& g);
/// The elements that commute with every element.
std::vector<int> centre(const FiniteGroup& g);
/// Conjugacy classes, each a sorted list of element indices; classes are ordered by their
/// smallest element, so the class of the identity comes first when the identity is index 0.
std::vector<std::vector<int>> conjugacy_classes(const FiniteGroup& g);
/// For each element, the index of its class in `classes`.
std::vector<int> class_of_elements(const std::vector<std::vector<int>>& classes, std::size_t order);

/// The class multiplication coefficients a[r][s][t] = #{x in C_r : x^-1 z in C_s} for a fixed z
/// in C_t, read as the matrices A_r = (a[r][s][t])_{s,t} whose common eigenvectors give the
/// characters (Burnside's algorithm).
std::vector<std::vector<std::vector<long>>> class_multiplication_coefficients(const FiniteGroup& g, const std::vector<std::vector<int>>& classes,
                                                                              const std::vector<int>& class_of);

/// Checks the group axioms on the table exactly (closure is implied by the table's type;
/// associativity on all triples, identity, inverses). Returns an empty string when they hold,
/// else a sentence naming the first failure.
Check check_group_axioms(const FiniteGroup& g);

/// Closes `generators` under `multiply` (breadth first, identity first) and returns the
/// elements with their Cayley table. Elements are compared with ==. Throws std::runtime_error if
/// more than `limit` elements appear (the generators do not generate a small finite group).
/// Only the products x*s with a generator s are evaluated (|G| |S| of them): every element b other
/// than the identity is reached as b = p*s from an earlier p, so a*b = (a*p)*s, read from the
/// table already built. This needs `multiply` to be associative, which it is for the quaternion
/// and matrix products used here; tests compare the table with direct products on all pairs.
template <class T, class Mul>
std::pair<std::vector<T>, FiniteGroup> generate_by_closure(const T& identity, const std::vector<T>& generators,
                                                           Mul multiply, std::size_t limit) {
  std::vector<T> elements{identity};
  auto index_of = [&](const T& x) -> int {
    for (std::size_t i = 0; i < elements.size(); ++i)
      if (elements[i] == x) return static_cast<int>(i);
    return -1;
  };
  std::vector<std::vector<int>> times_generator;  // [x][s] = index of x * generators[s]
  std::vector<std::pair<int, int>> word;          // element b = elements[first] * generators[second]
  word.push_back({-1, -1});
  for (std::size_t next = 0; next < elements.size(); ++next) {
    times_generator.emplace_back();
    for (std::size_t s = 0; s < generators.size(); ++s) {
      T y = multiply(elements[next], generators[s]);
      int at = index_of(y);
      if (at < 0) {
        at = static_cast<int>(elements.size());
        elements.push_back(std::move(y));
        word.push_back({static_cast<int>(next), static_cast<int>(s)});
        if (elements.size() > limit) throw std::runtime_error("generate_by_closure: more elements than the limit");
      }
      times_generator[next].push_back(at);
    }
  }
  const std::size_t n = elements.size();
  FiniteGroup g;
  g.identity = 0;
  g.product.assign(n, std::vector<int>(n, -1));
  for (std::size_t a = 0; a < n; ++a) {
    g.product[a][0] = static_cast<int>(a);
    // Breadth-first order: the prefix of b comes before b.
    for (std::size_t b = 1; b < n; ++b) g.product[a][b] = times_generator[g.product[a][word[b].first]][word[b].second];
  }
  return {elements, g};
}

}  // namespace cubemono
