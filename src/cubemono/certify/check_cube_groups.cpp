// The cube_groups certificate: 2O and O from their stored elements, by recomputed products.
#include "cubemono/certify/checker_support.h"

namespace cubemono::checker {

void check_cube_groups(const Json& data, Report& rep) {
  std::vector<Q> elements;
  for (const Json& e : data.at("elements_2O")) elements.push_back(parse_quaternion(e.get<std::string>()));
  const Q one{QSqrt2(1), QSqrt2(), QSqrt2(), QSqrt2()};
  const Q q4{QSqrt2(Rational(0), make_rational(1, 2)), QSqrt2(), QSqrt2(), QSqrt2(Rational(0), make_rational(1, 2))};
  const Q q3{QSqrt2(make_rational(1, 2)), QSqrt2(make_rational(1, 2)), QSqrt2(make_rational(1, 2)), QSqrt2(make_rational(1, 2))};
  rep.add(elements.size() == 48, "2O has 48 stored elements");
  const Json& generators = data.at("generators");
  rep.add(parse_quaternion(generators[0].get<std::string>()) == q4 && parse_quaternion(generators[1].get<std::string>()) == q3,
          "the stored generators are q4 = (1+k)/sqrt2 and q3 = (1+i+j+k)/2");
  bool unit = true;
  for (const Q& q : elements) unit = unit && q.norm2() == QSqrt2(1);
  rep.add(unit, "every element is a unit quaternion");
  auto key = [](const Q& q) { return to_string(q); };
  auto table = product_table(elements, key, rep);
  // Every element is a word in q4, q3: breadth-first search from 1 reaches all of them.
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < elements.size(); ++i) index[key(elements[i])] = static_cast<int>(i);
  std::set<std::string> reached{key(one)};
  std::vector<Q> frontier{one};
  while (!frontier.empty()) {
    std::vector<Q> next;
    for (const Q& x : frontier)
      for (const Q& s : {q4, q3}) {
        Q y = x * s;
        if (reached.insert(key(y)).second) next.push_back(y);
      }
    frontier = next;
  }
  bool generated = reached.size() == elements.size();
  for (const std::string& r : reached) generated = generated && index.count(r);
  rep.add(generated, "q4 and q3 generate exactly the stored 48 elements");
  std::vector<Q> centre;
  for (const Q& z : elements) {
    bool central = true;
    for (const Q& g : elements) central = central && z * g == g * z;
    if (central) centre.push_back(z);
  }
  rep.add(centre.size() == 2 && ((centre[0] == one && centre[1] == -one) || (centre[0] == -one && centre[1] == one)),
            "the centre is {+1, -1}");
  // Classes: each stored class is one conjugation orbit, the orbits partition the group, and
  // the naming rule (SU(2) trace, axis direction) and orders hold on every element.
  const std::map<std::string, QSqrt2> traces = {{"E", QSqrt2(2)},     {"Ebar", QSqrt2(-2)}, {"8C3", QSqrt2(1)},
                                                {"8C3bar", QSqrt2(-1)}, {"6C4", QSqrt2::sqrt2()}, {"6C4bar", -QSqrt2::sqrt2()},
                                                {"6C2", QSqrt2()},    {"12C2p", QSqrt2()}};
  const std::map<std::string, std::size_t> sizes = {{"E", 1},   {"Ebar", 1},   {"8C3", 8}, {"8C3bar", 8},
                                                    {"6C4", 6}, {"6C4bar", 6}, {"6C2", 6}, {"12C2p", 12}};
  const std::map<std::string, int> orders = {{"E", 1},   {"Ebar", 2},   {"8C3", 6}, {"8C3bar", 3},
                                             {"6C4", 8}, {"6C4bar", 8}, {"6C2", 4}, {"12C2p", 4}};
  std::vector<int> stored_orders = data.at("element_orders_2O").get<std::vector<int>>();
  std::set<int> covered;
  bool orbits = true, names = true, order_ok = true;
  for (const Json& cls : data.at("classes_2O")) {
    std::string name = cls.at("name").get<std::string>();
    std::vector<int> members = cls.at("elements").get<std::vector<int>>();
    std::set<std::string> orbit;
    const Q& x = elements.at(members.at(0));
    for (const Q& g : elements) orbit.insert(key(g * x * g.conj()));
    std::set<std::string> stored;
    for (int m : members) stored.insert(key(elements.at(m)));
    orbits = orbits && orbit == stored;
    names = names && traces.count(name) && members.size() == sizes.at(name);
    for (int m : members) {
      covered.insert(m);
      const Q& q = elements.at(m);
      if (traces.count(name)) names = names && QSqrt2(2) * q.w == traces.at(name);
      if (name == "6C2" || name == "12C2p") {
        int nonzero = !q.x.is_zero() + !q.y.is_zero() + !q.z.is_zero();
        names = names && (nonzero == 1) == (name == "6C2");
      }
      Q p = q;
      int n = 1;
      while (p != one && n <= 48) {
        p = p * q;
        ++n;
      }
      order_ok = order_ok && orders.count(name) && n == orders.at(name) && stored_orders.at(m) == n;
    }
  }
  rep.add(orbits && covered.size() == elements.size(), "the eight stored classes are the conjugation orbits");
  rep.add(names, "class names follow the SU(2) trace and axis rule, with the stated sizes");
  rep.add(order_ok, "stored element orders are the orders (1, 2, 6, 3, 8, 8, 4, 4 by class)");
  // O: the rotations v -> q v q^*.
  std::map<std::string, Matrix<Rational>> image;
  std::size_t kernel = 0;
  for (const Q& q : elements) {
    Matrix<Rational> r = rotation_by_action(q);
    std::string s;
    for (int i = 0; i < 9; ++i) s += to_string(r(i / 3, i % 3)) + " ";
    image[s] = r;
    if (r == Matrix<Rational>::identity(3)) ++kernel;
  }
  rep.add(image.size() == 24 && kernel == 2, "the image O has 24 rotations and the kernel has 2 elements");
  std::vector<Matrix<Rational>> rots;
  for (auto& kv : image) rots.push_back(kv.second);
  // Each class of O named by its rotations: trace 3 (E), 0 (8C3), 1 (6C4), -1 about a coordinate
  // axis (3C2, a diagonal matrix) or about a face diagonal (6C2p).
  auto o_class_name = [](const Matrix<Rational>& r) {
    const Rational tr = r(0, 0) + r(1, 1) + r(2, 2);
    if (tr == 3) return std::string("E");
    if (tr == 0) return std::string("8C3");
    if (tr == 1) return std::string("6C4");
    const bool diagonal = r(0, 1) == 0 && r(0, 2) == 0 && r(1, 2) == 0 && r(1, 0) == 0 && r(2, 0) == 0 && r(2, 1) == 0;
    return std::string(tr == -1 ? (diagonal ? "3C2" : "6C2p") : "?");
  };
  std::multiset<std::pair<std::string, std::size_t>> classes_o;
  std::multiset<std::size_t> class_sizes;
  std::set<std::string> seen;
  for (const auto& kv : image) {
    if (seen.count(kv.first)) continue;
    std::set<std::string> orbit;
    for (const auto& g : rots) {
      Matrix<Rational> c = g * kv.second;
      Matrix<Rational> gt(3, 3);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) gt(i, j) = g(j, i);  // g^-1 = g^T for a rotation
      c = c * gt;
      std::string s;
      for (int i = 0; i < 9; ++i) s += to_string(c(i / 3, i % 3)) + " ";
      orbit.insert(s);
    }
    seen.insert(orbit.begin(), orbit.end());
    class_sizes.insert(orbit.size());
    classes_o.insert({o_class_name(kv.second), orbit.size()});
  }
  std::multiset<std::pair<std::string, std::size_t>> stored_o;
  for (const Json& c : data.at("class_sizes_O")) stored_o.insert({c.at("name").get<std::string>(), c.at("size").get<std::size_t>()});
  rep.add(class_sizes == std::multiset<std::size_t>{1, 3, 6, 6, 8} && classes_o == stored_o,
          "O has five classes E, 8C3, 6C4, 3C2, 6C2p of sizes 1, 8, 6, 3, 6, named by their rotations as stored");
}

}  // namespace cubemono::checker
