#include <algorithm>
#include <set>

#include "cubemono/group/cube_groups.h"
#include "test_support.h"

using namespace cubemono;

TEST_CASE("2O: 48 elements, group axioms, centre {+1,-1}, classes as in Table II", "[group]") {
  const CubeGroup& g = cached_binary_octahedral();
  REQUIRE(g.table.order() == 48);
  CHECK(check_group_axioms(g.table).holds());
  std::vector<int> z = centre(g.table);
  REQUIRE(z.size() == 2);
  std::set<std::string> centre_text;
  for (int e : z) centre_text.insert(to_string(g.lifts[e]));
  CHECK(centre_text == std::set<std::string>{"1 0 0 0", "-1 0 0 0"});
  std::vector<std::size_t> sizes;
  for (const auto& c : g.classes) sizes.push_back(c.size());
  CHECK(sizes == std::vector<std::size_t>{1, 1, 8, 8, 6, 6, 6, 12});
  CHECK(g.class_names == std::vector<std::string>{"E", "Ebar", "8C3", "8C3bar", "6C4", "6C4bar", "6C2", "12C2p"});
  // Element orders by class: the SU(2) half-angle theta/2 is 0, pi, pi/3, 2pi/3, pi/4, 3pi/4, pi/2, pi/2.
  std::vector<int> orders = element_orders(g.table);
  const std::vector<int> expected{1, 2, 6, 3, 8, 8, 4, 4};
  for (std::size_t c = 0; c < g.classes.size(); ++c)
    for (int e : g.classes[c]) CHECK(orders[e] == expected[c]);
}

TEST_CASE("O: 24 rotations in classes 1, 8, 6, 3, 6 and the covering map 2O -> O", "[group]") {
  const CubeGroup& o = cached_octahedral();
  REQUIRE(o.table.order() == 24);
  CHECK(check_group_axioms(o.table).holds());
  std::vector<std::size_t> sizes;
  for (const auto& c : o.classes) sizes.push_back(c.size());
  CHECK(sizes == std::vector<std::size_t>{1, 8, 6, 3, 6});
  CHECK(centre(o.table).size() == 1);
  CHECK(check_covering_map(cached_binary_octahedral(), o).holds());
  for (const RotationMatrix& r : o.rotations) {
    // Each is a proper rotation: R R^T = I computed entrywise.
    RotationMatrix rt(3, 3);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) rt(i, j) = r(j, i);
    CHECK(r * rt == RotationMatrix::identity(3));
  }
}

TEST_CASE("the generators act as stated: q4 is pi/2 about z, q3 is 2pi/3 about (1,1,1)", "[group]") {
  RotationMatrix r4 = rotation_matrix(generator_q4());
  // x -> y, y -> -x, z -> z
  CHECK(r4(1, 0) == 1);
  CHECK(r4(0, 1) == -1);
  CHECK(r4(2, 2) == 1);
  RotationMatrix r3 = rotation_matrix(generator_q3());
  // cyclic x -> y -> z -> x
  CHECK(r3(1, 0) == 1);
  CHECK(r3(2, 1) == 1);
  CHECK(r3(0, 2) == 1);
  CHECK(class_name_2O(generator_q4()) == "6C4");
  CHECK(class_name_2O(generator_q3()) == "8C3");
  CHECK(class_name_O(r4) == "6C4");
}

TEST_CASE("class naming tells face from edge pi-rotations", "[group]") {
  Quat i{0, 1, 0, 0};
  QSqrt2 h(Rational(0), make_rational(1, 2));
  Quat edge{0, h, h, 0};  // pi about (1,1,0)/sqrt2
  CHECK(class_name_2O(i) == "6C2");
  CHECK(class_name_2O(edge) == "12C2p");
  CHECK(class_name_O(rotation_matrix(i)) == "3C2");
  CHECK(class_name_O(rotation_matrix(edge)) == "6C2p");
}

TEST_CASE("generate_by_closure refuses an infinite group", "[group]") {
  // Rotation by 1 radian has infinite order; use the integer translation group as a stand-in.
  auto add = [](long a, long b) { return a + b; };
  CHECK_THROWS_AS(generate_by_closure(0L, {1L}, add, 100), std::runtime_error);
}

TEST_CASE("the Cayley tables built from words agree with direct products on every pair", "[group]") {
  const CubeGroup& two_o = cached_binary_octahedral();
  for (std::size_t a = 0; a < 48; ++a)
    for (std::size_t b = 0; b < 48; ++b)
      REQUIRE(two_o.lifts[two_o.table.multiply(a, b)] == two_o.lifts[a] * two_o.lifts[b]);
  const CubeGroup& o = cached_octahedral();
  for (std::size_t a = 0; a < 24; ++a)
    for (std::size_t b = 0; b < 24; ++b)
      REQUIRE(o.rotations[o.table.multiply(a, b)] == o.rotations[a] * o.rotations[b]);
  // A non-abelian stand-in through the generic template: permutations of three points.
  using Perm = std::vector<int>;
  auto after = [](const Perm& p, const Perm& q) { return Perm{p[q[0]], p[q[1]], p[q[2]]}; };
  auto [s3, table] = generate_by_closure(Perm{0, 1, 2}, {Perm{1, 0, 2}, Perm{1, 2, 0}}, after, 100);
  REQUIRE(s3.size() == 6);
  for (std::size_t a = 0; a < 6; ++a)
    for (std::size_t b = 0; b < 6; ++b) CHECK(s3[table.multiply(a, b)] == after(s3[a], s3[b]));
  CHECK(check_group_axioms(table).holds());
}
