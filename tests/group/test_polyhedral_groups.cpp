// T, 2T, I and 2I (group/polyhedral_groups.h): the closure of the two geometric generators against
// the element lists of the literature (the 24 Hurwitz units and the 120 icosians: Conway and
// Smith, "On Quaternions and Octonions", 2003, ch. 3), the orders, classes and class sizes known
// for them (2T: 7 classes 1 1 6 4 4 4 4; T: 1 3 4 4; 2I: 9 classes 1 1 12 12 12 12 20 20 30;
// I: 1 12 12 20 15), and the covering map 2G -> G.
#include <algorithm>
#include <map>

#include "cubemono/group/polyhedral_groups.h"
#include "test_support.h"

using namespace cubemono;

namespace {

// Whether two lists hold the same quaternions (each once).
bool same_set(const std::vector<GoldenQuat>& a, const std::vector<GoldenQuat>& b) {
  if (a.size() != b.size()) return false;
  for (const GoldenQuat& q : a) {
    if (std::count(a.begin(), a.end(), q) != 1) return false;
    if (std::find(b.begin(), b.end(), q) == b.end()) return false;
  }
  return true;
}

std::map<int, int> order_counts(const PolyhedralGroup& g) {
  std::map<int, int> out;
  for (int o : element_orders(g.table)) ++out[o];
  return out;
}

std::vector<std::size_t> class_sizes(const PolyhedralGroup& g) {
  std::vector<std::size_t> out;
  for (const auto& c : g.classes) out.push_back(c.size());
  return out;
}

// R is a homomorphism 2G -> G on all pairs, with kernel {1, -1}, onto G (as sets of matrices),
// and each element of G has a lift with that rotation.
void check_covering(const PolyhedralGroup& binary, const PolyhedralGroup& rotations) {
  const std::size_t n = binary.table.order();
  bool homomorphism = true;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b)
      homomorphism = homomorphism && binary.rotations[static_cast<std::size_t>(binary.table.multiply(static_cast<int>(a), static_cast<int>(b)))] ==
                                         binary.rotations[a] * binary.rotations[b];
  CHECK(homomorphism);
  std::size_t kernel = 0;
  for (const GoldenRotation& r : binary.rotations) kernel += r == GoldenRotation::identity(3) ? 1 : 0;
  CHECK(kernel == 2);
  CHECK(rotations.table.order() * 2 == n);
  for (std::size_t e = 0; e < rotations.table.order(); ++e) {
    CHECK(std::count(binary.rotations.begin(), binary.rotations.end(), rotations.rotations[e]) == 2);
    CHECK(golden_rotation_matrix(rotations.lifts[e]) == rotations.rotations[e]);
  }
}

}  // namespace

TEST_CASE("2T: the closure of q3 and i is the 24 Hurwitz units, with 2T's classes", "[polyhedral_groups]") {
  const PolyhedralGroup g = binary_tetrahedral_group();
  CHECK(g.table.order() == 24);
  CHECK(check_group_axioms(g.table).holds());
  CHECK(same_set(g.lifts, hurwitz_units()));
  for (const GoldenQuat& q : g.lifts) CHECK(q.norm2() == GoldenField(1));
  CHECK(g.class_names == std::vector<std::string>{"E", "Ebar", "6C2", "4C3", "4C3^2", "4C3bar", "4C3^2bar"});
  CHECK(class_sizes(g) == std::vector<std::size_t>{1, 1, 6, 4, 4, 4, 4});
  CHECK(order_counts(g) == std::map<int, int>{{1, 1}, {2, 1}, {3, 8}, {4, 6}, {6, 8}});
  CHECK(centre(g.table).size() == 2);  // {1, -1}
  CHECK(class_name_2T(golden_generator_q3()) == "4C3");  // 2 pi/3 about the vertex (1,1,1)
}

TEST_CASE("T: the image of 2T in SO(3), with T's classes", "[polyhedral_groups]") {
  const PolyhedralGroup t = tetrahedral_group(), two_t = binary_tetrahedral_group();
  CHECK(t.table.order() == 12);
  CHECK(check_group_axioms(t.table).holds());
  CHECK(t.class_names == std::vector<std::string>{"E", "3C2", "4C3", "4C3^2"});
  CHECK(class_sizes(t) == std::vector<std::size_t>{1, 3, 4, 4});
  CHECK(order_counts(t) == std::map<int, int>{{1, 1}, {2, 3}, {3, 8}});
  check_covering(two_t, t);
  // The two 3-fold classes are each other's inverses (T has no element reversing a vertex axis).
  const std::vector<int> inv = inverses(t.table);
  for (int e : t.classes[2]) CHECK(t.class_of[static_cast<std::size_t>(inv[static_cast<std::size_t>(e)])] == 3);
}

TEST_CASE("2I: the closure of q3 and q5 is the 120 icosians, with 2I's classes", "[polyhedral_groups]") {
  const PolyhedralGroup g = binary_icosahedral_group();
  CHECK(g.table.order() == 120);
  CHECK(check_group_axioms(g.table).holds());
  const auto listed = icosians();
  CHECK(listed.size() == 120);
  CHECK(same_set(g.lifts, listed));
  for (const GoldenQuat& q : g.lifts) CHECK(q.norm2() == GoldenField(1));
  CHECK(class_sizes(g) == std::vector<std::size_t>{1, 1, 12, 12, 12, 12, 20, 20, 30});
  CHECK(order_counts(g) == std::map<int, int>{{1, 1}, {2, 1}, {3, 20}, {4, 30}, {5, 24}, {6, 20}, {10, 24}});
  CHECK(centre(g.table).size() == 2);
  // q5 turns by 2 pi/5: its scalar part is cos(pi/5) = phi/2, and q5^10 = 1 first.
  CHECK(generator_q5().w == GoldenField::golden_ratio() / GoldenField(2));
  CHECK(class_name_2I(generator_q5()) == "12C5");
  GoldenQuat p = generator_q5();
  for (int k = 2; k <= 10; ++k) {
    p = p * generator_q5();
    CHECK((p == GoldenQuat{GoldenField(1), GoldenField(0), GoldenField(0), GoldenField(0)}) == (k == 10));
  }
}

TEST_CASE("I: the image of 2I in SO(3), with I's classes; it contains T", "[polyhedral_groups]") {
  const PolyhedralGroup i = icosahedral_group(), two_i = binary_icosahedral_group(), t = tetrahedral_group();
  CHECK(i.table.order() == 60);
  CHECK(check_group_axioms(i.table).holds());
  CHECK(class_sizes(i) == std::vector<std::size_t>{1, 12, 12, 20, 15});
  CHECK(order_counts(i) == std::map<int, int>{{1, 1}, {2, 15}, {3, 20}, {5, 24}});
  check_covering(two_i, i);
  // T < I: every rotation of T is one of I (the restriction chain I > T of issue 25, item 6).
  for (const GoldenRotation& r : t.rotations) CHECK(std::count(i.rotations.begin(), i.rotations.end(), r) == 1);
}
