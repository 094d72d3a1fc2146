// The representations certificates: every stored irrep matrix a homomorphism with its character.
#include <algorithm>

#include "cubemono/certify/checker_support.h"

namespace cubemono::checker {

// An SU(2) lift of each element, for the names' defining characters.
Q lift(const Q& q) { return q; }
Q lift(const Matrix<Rational>& r) { return lift_rotation(r); }

template <class T, class Key>
void check_representations_on(const std::vector<T>& elements, Key key, const Json& data, const StoredTable& t, Report& rep) {
  auto table = product_table(elements, key, rep);
  const std::vector<std::size_t> element_class = data.at("element_class").get<std::vector<std::size_t>>();
  // The names, bound by the defining characters on the first element of each class.
  std::vector<Q> representatives(data.at("irreps")[0].at("characters").size());
  std::vector<bool> represented(representatives.size(), false);
  for (std::size_t e = 0; e < elements.size(); ++e)
    if (!represented[element_class[e]]) {
      representatives[element_class[e]] = lift(elements[e]);
      represented[element_class[e]] = true;
    }
  std::vector<std::string> names;
  std::vector<std::vector<QSqrt2>> characters;
  for (const Json& irrep : data.at("irreps")) {
    names.push_back(irrep.at("name").get<std::string>());
    characters.emplace_back();
    for (const Json& v : irrep.at("characters")) characters.back().push_back(parse_qsqrt2(v.get<std::string>()));
  }
  rep.add(std::find(represented.begin(), represented.end(), false) == represented.end(), t.group + ": every class has an element");
  check_irrep_names(t.group, representatives, names, characters, nullptr, rep);
  const Json& irreps = data.at("irreps");
  for (std::size_t i = 0; i < irreps.size(); ++i) {
    const Json& irrep = irreps[i];
    const std::string& name = names[i];
    const std::vector<QSqrt2>& chi = characters[i];
    std::vector<Matrix<Cyc8>> rho;
    for (const Json& m : irrep.at("matrices")) {
      std::size_t d = m.size();
      Matrix<Cyc8> mat(d, d);
      for (std::size_t r = 0; r < d; ++r)
        for (std::size_t c = 0; c < d; ++c) mat(r, c) = parse_cyc8(m.at(r).at(c).get<std::string>());
      rho.push_back(mat);
    }
    bool hom = rho.size() == elements.size();
    for (std::size_t a = 0; a < elements.size() && hom; ++a)
      for (std::size_t b = 0; b < elements.size() && hom; ++b)
        hom = table[a][b] >= 0 && rho[a] * rho[b] == rho[table[a][b]];
    rep.add(hom, name + ": rho(g) rho(h) = rho(gh) for all pairs");
    bool traces = hom;
    Cyc8 norm;
    for (std::size_t e = 0; e < rho.size() && traces; ++e) {
      Cyc8 tr = rho[e].trace();
      traces = tr == Cyc8(chi.at(element_class.at(e)));
      norm += tr * tr.conj();
    }
    rep.add(traces, name + ": traces equal the stored character");
    rep.add(traces && norm == Cyc8(t.order), name + ": sum_g |tr rho(g)|^2 = |G| (irreducible)");
  }
}

void check_representations(const Json& data, Report& rep) {
  std::string group = data.at("group").get<std::string>();
  StoredTable t;
  t.group = group;
  t.order = static_cast<long>(data.at("elements").size());
  if (group == "2O") {
    std::vector<Q> elements;
    for (const Json& e : data.at("elements")) elements.push_back(parse_quaternion(e.get<std::string>()));
    check_representations_on(elements, [](const Q& q) { return to_string(q); }, data, t, rep);
  } else {
    std::vector<Matrix<Rational>> elements;
    for (const Json& e : data.at("elements")) elements.push_back(parse_rotation(e.get<std::string>()));
    auto key = [](const Matrix<Rational>& m) {
      std::string s;
      for (int i = 0; i < 9; ++i) s += to_string(m(i / 3, i % 3)) + " ";
      return s;
    };
    check_representations_on(elements, key, data, t, rep);
  }
}

}  // namespace cubemono::checker
