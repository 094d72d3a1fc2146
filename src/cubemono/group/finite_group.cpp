#include "cubemono/group/finite_group.h"

#include <algorithm>
#include <string>

namespace cubemono {

std::vector<int> inverses(const FiniteGroup& g) {
  std::vector<int> inv(g.order(), -1);
  for (std::size_t a = 0; a < g.order(); ++a)
    for (std::size_t b = 0; b < g.order(); ++b)
      if (g.product[a][b] == g.identity) inv[a] = static_cast<int>(b);
  return inv;
}

std::vector<int> generated_subgroup(const FiniteGroup& g, const std::vector<int>& generators) {
  std::vector<char> in(g.order(), 0);
  std::vector<int> members{g.identity};
  in[static_cast<std::size_t>(g.identity)] = 1;
  for (std::size_t i = 0; i < members.size(); ++i)
    for (int a : generators) {
      const int p = g.multiply(a, members[i]);
      if (!in[static_cast<std::size_t>(p)]) in[static_cast<std::size_t>(p)] = 1, members.push_back(p);
    }
  std::sort(members.begin(), members.end());
  return members;
}

std::vector<int> generating_set(const FiniteGroup& g, int first) {
  std::vector<int> set{first};
  while (true) {
    const std::vector<int> h = generated_subgroup(g, set);
    if (h.size() == g.order()) return set;
    int next = 0;
    while (std::binary_search(h.begin(), h.end(), next)) ++next;
    set.push_back(next);
  }
}

std::vector<int> element_orders(const FiniteGroup& g) {
  std::vector<int> orders(g.order());
  for (std::size_t a = 0; a < g.order(); ++a) {
    int x = static_cast<int>(a), n = 1;
    while (x != g.identity) {
      x = g.product[x][a];
      ++n;
    }
    orders[a] = n;
  }
  return orders;
}

std::vector<int> centre(const FiniteGroup& g) {
  std::vector<int> z;
  for (std::size_t a = 0; a < g.order(); ++a) {
    bool central = true;
    for (std::size_t b = 0; b < g.order() && central; ++b) central = g.product[a][b] == g.product[b][a];
    if (central) z.push_back(static_cast<int>(a));
  }
  return z;
}

std::vector<std::vector<int>> conjugacy_classes(const FiniteGroup& g) {
  std::vector<int> inv = inverses(g);
  std::vector<bool> seen(g.order(), false);
  std::vector<std::vector<int>> classes;
  for (std::size_t a = 0; a < g.order(); ++a) {
    if (seen[a]) continue;
    std::vector<int> cls;
    for (std::size_t h = 0; h < g.order(); ++h) {
      int c = g.product[g.product[h][a]][inv[h]];
      if (!seen[c]) {
        seen[c] = true;
        cls.push_back(c);
      }
    }
    std::sort(cls.begin(), cls.end());
    classes.push_back(cls);
  }
  return classes;
}

std::vector<int> class_of_elements(const std::vector<std::vector<int>>& classes, std::size_t order) {
  std::vector<int> of(order, -1);
  for (std::size_t c = 0; c < classes.size(); ++c)
    for (int e : classes[c]) of[e] = static_cast<int>(c);
  return of;
}

namespace {
std::string check_group_axioms_failure(const FiniteGroup& g) {
  const std::size_t n = g.order();
  for (std::size_t a = 0; a < n; ++a) {
    if (g.product[a].size() != n) return "the Cayley table is not square";
    if (g.product[g.identity][a] != static_cast<int>(a) || g.product[a][g.identity] != static_cast<int>(a))
      return "element " + std::to_string(a) + " is moved by the identity";
  }
  std::vector<int> inv = inverses(g);
  for (std::size_t a = 0; a < n; ++a)
    if (inv[a] < 0 || g.product[inv[a]][a] != g.identity) return "element " + std::to_string(a) + " has no inverse";
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b)
      for (std::size_t c = 0; c < n; ++c)
        if (g.product[g.product[a][b]][c] != g.product[a][g.product[b][c]])
          return "associativity fails at (" + std::to_string(a) + "," + std::to_string(b) + "," + std::to_string(c) + ")";
  return "";
}
}  // namespace

Check check_group_axioms(const FiniteGroup& g) {
  return check_from_failure("group axioms (associativity, identity, inverses) on the Cayley table", check_group_axioms_failure(g));
}

std::vector<std::vector<std::vector<long>>> class_multiplication_coefficients(const FiniteGroup& g, const std::vector<std::vector<int>>& classes,
                                                                              const std::vector<int>& class_of) {
  const std::size_t k = classes.size();
  const std::vector<int> inv = inverses(g);
  std::vector<std::vector<std::vector<long>>> a(k, std::vector<std::vector<long>>(k, std::vector<long>(k, 0)));
  for (std::size_t t = 0; t < k; ++t) {
    const int z = classes[t].front();
    for (std::size_t r = 0; r < k; ++r)
      for (int x : classes[r]) ++a[r][static_cast<std::size_t>(class_of[static_cast<std::size_t>(g.multiply(inv[static_cast<std::size_t>(x)], z))])][t];
  }
  return a;
}

}  // namespace cubemono
