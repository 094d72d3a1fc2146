// Explicit irreps of 2T and 2I: isotypic projectors on symmetric powers of the SU(2) representation.
#include "cubemono/group/polyhedral_representation.h"

#include <stdexcept>

#include "cubemono/group/polyhedral_groups.h"

namespace cubemono {

namespace {

template <int N>
using Mat = Matrix<Cyclotomic<N>>;

template <int N>
Mat<N> su2(const GoldenQuat& q) {
  using F = Cyclotomic<N>;
  const F i = F::i();
  const F w = in_field<N>(q.w), x = in_field<N>(q.x), y = in_field<N>(q.y), z = in_field<N>(q.z);
  Mat<N> u(2, 2);
  u(0, 0) = w + x * i;
  u(0, 1) = y + z * i;
  u(1, 0) = -y + z * i;
  u(1, 1) = w - x * i;
  return u;
}

// Sym^n of a 2x2 matrix on the polynomials of degree n in (u, v), basis u^(n-k) v^k: p(u, v) ->
// p((u, v) U), so that Sym^n(U V) = Sym^n(U) Sym^n(V).
template <int N>
Mat<N> symmetric_power(const Mat<N>& m, long n) {
  using F = Cyclotomic<N>;
  using Poly = std::vector<F>;  // coefficients by the power of v
  auto mul = [](const Poly& p, const Poly& q) {
    Poly r(p.size() + q.size() - 1, F(0));
    for (std::size_t a = 0; a < p.size(); ++a)
      for (std::size_t b = 0; b < q.size(); ++b) r[a + b] += p[a] * q[b];
    return r;
  };
  const Poly u_image{m(0, 0), m(1, 0)}, v_image{m(0, 1), m(1, 1)};
  const auto size = static_cast<std::size_t>(n + 1);
  Mat<N> out(size, size);
  for (long k = 0; k <= n; ++k) {
    Poly image{F(1)};
    for (long a = 0; a < n - k; ++a) image = mul(image, u_image);
    for (long a = 0; a < k; ++a) image = mul(image, v_image);
    for (std::size_t r = 0; r < size; ++r) out(r, static_cast<std::size_t>(k)) = image[r];
  }
  return out;
}

template <int N, int C>
std::vector<PolyhedralRepresentation<N>> irreps_of(const PolyhedralGroup& g, const PolyhedralCharacterTable<C>& t) {
  using F = Cyclotomic<N>;
  const std::size_t order = g.table.order();
  std::vector<Mat<N>> u;
  for (const GoldenQuat& q : g.lifts) u.push_back(su2<N>(q));
  std::vector<PolyhedralRepresentation<N>> out;
  for (std::size_t i = 0; i < t.irr.size(); ++i) {
    const bool spin = t.irr[i][1] == -t.irr[i][0];
    long n = spin ? 1 : 0;
    for (; n <= 61; n += 2)
      if (polyhedral_branching(g, t, n)[i] == 1) break;
    if (n > 61) throw std::logic_error(g.name + ": " + t.irrep_names[i] + " occurs once in no D^(n/2), n <= 61");
    std::vector<Mat<N>> rho;
    for (const Mat<N>& m : u) rho.push_back(symmetric_power<N>(m, n));
    const long d = t.irr[i][0].coefficients()[0].get_num().get_si();
    const auto size = static_cast<std::size_t>(n + 1);
    Mat<N> p(size, size);
    for (std::size_t e = 0; e < order; ++e)
      p = p + rho[e].scaled(embed<N, C>(t.irr[i][static_cast<std::size_t>(g.class_of[e])].conj()));
    p = p.scaled(F(make_rational(d, static_cast<long>(order))));
    const Mat<N> basis = column_space_basis(p);
    if (static_cast<long>(basis.cols()) != d) throw std::logic_error(g.name + ": the projector of " + t.irrep_names[i] + " has the wrong rank");
    Mat<N> bt(basis.cols(), basis.rows());
    for (std::size_t r = 0; r < basis.rows(); ++r)
      for (std::size_t c = 0; c < basis.cols(); ++c) bt(c, r) = basis(r, c);
    const std::vector<std::size_t> rows = row_reduce(bt);
    const Mat<N> left = inverse(select_rows(basis, rows));
    PolyhedralRepresentation<N> r{t.irrep_names[i], n, {}};
    for (const Mat<N>& m : rho) r.images.push_back(left * select_rows(m * basis, rows));
    out.push_back(std::move(r));
  }
  return out;
}

template <int N>
Check homomorphism(const PolyhedralGroup& g, const PolyhedralRepresentation<N>& rho) {
  const std::size_t n = g.table.order();
  std::string failure;
  for (std::size_t a = 0; a < n && failure.empty(); ++a)
    for (std::size_t b = 0; b < n; ++b)
      if (rho.images[a] * rho.images[b] != rho.images[g.table.multiply(a, b)]) {
        failure = rho.name + ": rho(g) rho(h) != rho(gh) for elements " + std::to_string(a) + ", " + std::to_string(b);
        break;
      }
  return check_from_failure(g.name + " " + rho.name + ": rho(g) rho(h) = rho(gh) on all pairs", failure);
}

template <int N>
Check by_generators(const PolyhedralGroup& g, const PolyhedralRepresentation<N>& rho) {
  const GoldenQuat q3 = golden_generator_q3();
  const GoldenQuat second = g.name == "2T" ? GoldenQuat{GoldenField(0), GoldenField(1), GoldenField(0), GoldenField(0)} : generator_q5();
  std::vector<std::size_t> generators;
  for (std::size_t e = 0; e < g.lifts.size(); ++e)
    if (g.lifts[e] == q3 || g.lifts[e] == second) generators.push_back(e);
  std::string failure = generators.size() == 2 ? "" : "the generators are not both elements";
  for (std::size_t a = 0; a < g.table.order() && failure.empty(); ++a)
    for (std::size_t s : generators)
      if (rho.images[a] * rho.images[s] != rho.images[g.table.multiply(a, s)]) {
        failure = rho.name + ": rho(g s) != rho(g) rho(s) for element " + std::to_string(a) + " and generator " + std::to_string(s);
        break;
      }
  return check_from_failure(g.name + " " + rho.name + ": rho(g s) = rho(g) rho(s) for every g and both generators s", failure);
}

template <int N, int C>
Check character(const PolyhedralGroup& g, const PolyhedralCharacterTable<C>& t, std::size_t irrep, const PolyhedralRepresentation<N>& rho) {
  std::string failure;
  for (std::size_t e = 0; e < g.table.order() && failure.empty(); ++e)
    if (rho.images[e].trace() != embed<N, C>(t.irr[irrep][static_cast<std::size_t>(g.class_of[e])]))
      failure = "the trace at element " + std::to_string(e);
  return check_from_failure(g.name + " " + rho.name + ": tr rho(g) = chi(g) on every element", failure);
}

}  // namespace

std::vector<PolyhedralRepresentation<12>> binary_tetrahedral_irreps() {
  return irreps_of<12, 3>(polyhedral_group_named("2T"), cached_binary_tetrahedral_table());
}

std::vector<PolyhedralRepresentation<20>> binary_icosahedral_irreps() {
  return irreps_of<20, 5>(polyhedral_group_named("2I"), cached_binary_icosahedral_table());
}

Check check_polyhedral_homomorphism(const PolyhedralGroup& g, const PolyhedralRepresentation<12>& rho) { return homomorphism<12>(g, rho); }
Check check_polyhedral_homomorphism(const PolyhedralGroup& g, const PolyhedralRepresentation<20>& rho) { return homomorphism<20>(g, rho); }

Check check_polyhedral_homomorphism_by_generators(const PolyhedralGroup& g, const PolyhedralRepresentation<12>& rho) {
  return by_generators<12>(g, rho);
}
Check check_polyhedral_homomorphism_by_generators(const PolyhedralGroup& g, const PolyhedralRepresentation<20>& rho) {
  return by_generators<20>(g, rho);
}

Check check_polyhedral_character(const PolyhedralGroup& g, const PolyhedralCharacterTable<3>& t, std::size_t irrep,
                                 const PolyhedralRepresentation<12>& rho) {
  return character<12, 3>(g, t, irrep, rho);
}

Check check_polyhedral_character(const PolyhedralGroup& g, const PolyhedralCharacterTable<5>& t, std::size_t irrep,
                                 const PolyhedralRepresentation<20>& rho) {
  return character<20, 5>(g, t, irrep, rho);
}

}  // namespace cubemono
