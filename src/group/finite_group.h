#pragma once
/// \file finite_group.h
/// FiniteGroup: a finite group as its Cayley table (elements are indices 0..n-1), with the
/// structure every later module reads off it: inverses, orders, centre and conjugacy classes.
/// Build one from any exact element type with generate_by_closure().
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <vector>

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

/// Checks the group axioms on the table exactly (closure is implied by the table's type;
/// associativity on all triples, identity, inverses). Returns an empty string when they hold,
/// else a sentence naming the first failure.
std::string check_group_axioms(const FiniteGroup& g);

/// Closes `generators` under `multiply` (breadth first, identity first) and returns the
/// elements with their Cayley table. Elements are compared with ==. Throws std::runtime_error if
/// more than `limit` elements appear (the generators do not generate a small finite group).
template <class T, class Mul>
std::pair<std::vector<T>, FiniteGroup> generate_by_closure(const T& identity, const std::vector<T>& generators,
                                                           Mul multiply, std::size_t limit) {
  std::vector<T> elements{identity};
  auto index_of = [&](const T& x) -> int {
    for (std::size_t i = 0; i < elements.size(); ++i)
      if (elements[i] == x) return static_cast<int>(i);
    return -1;
  };
  for (std::size_t next = 0; next < elements.size(); ++next) {
    for (const T& s : generators) {
      T y = multiply(elements[next], s);
      if (index_of(y) < 0) {
        elements.push_back(y);
        if (elements.size() > limit) throw std::runtime_error("generate_by_closure: more elements than the limit");
      }
    }
  }
  FiniteGroup g;
  g.identity = 0;
  g.product.assign(elements.size(), std::vector<int>(elements.size(), -1));
  for (std::size_t a = 0; a < elements.size(); ++a)
    for (std::size_t b = 0; b < elements.size(); ++b) {
      int c = index_of(multiply(elements[a], elements[b]));
      if (c < 0) throw std::runtime_error("generate_by_closure: the set is not closed under the product");
      g.product[a][b] = c;
    }
  return {elements, g};
}

}  // namespace cubemono
