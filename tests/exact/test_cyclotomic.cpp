// Q(zeta_N) (exact/cyclotomic.h) against what is known of cyclotomic fields, and against Q(sqrt2)
// and Q(zeta8) (qsqrt2.h, cyclotomic8.h), whose arithmetic is written out by hand: an independent
// code path for the same field.
#include <cmath>
#include <numeric>

#include "cubemono/exact/cyclotomic.h"
#include "cubemono/exact/cyclotomic8.h"
#include "cubemono/exact/matrix.h"
#include "test_support.h"

using namespace cubemono;

namespace {

// The Moebius function, by trial division.
int moebius(int n) {
  int mu = 1;
  for (int p = 2; p <= n; ++p)
    if (n % p == 0) {
      n /= p;
      if (n % p == 0) return 0;
      mu = -mu;
    }
  return mu;
}

template <int N>
Cyclotomic<N> random_element() {
  std::vector<Rational> c(Cyclotomic<N>::degree());
  for (Rational& x : c) x = test::random_rational(9);
  return Cyclotomic<N>::from_power_coefficients(c);
}

// Q(zeta8) as Cyc8 writes it, (a + b sqrt2) + i (c + d sqrt2), in the power basis of Q(zeta_8).
Cyclotomic<8> from_cyc8(const Cyc8& z) {
  using C = Cyclotomic<8>;
  auto part = [](const QSqrt2& q) { return C(q.rational_part()) + C(q.sqrt2_part()) * C::sqrt2(); };
  return part(z.real()) + C::i() * part(z.imag());
}

template <int N>
void check_roots_of_unity() {
  using C = Cyclotomic<N>;
  INFO("N = " << N);
  CHECK(C::degree() == static_cast<std::size_t>(cyclotomic_detail::cyclotomic_polynomial(N).size() - 1));
  const C z = C::zeta();
  C power(1), primitive_sum(0);
  for (int k = 1; k <= N; ++k) {
    power *= z;
    if (k < N) CHECK(power != C(1));
    if (std::gcd(k, N) == 1) primitive_sum += power;
    CHECK(std::abs(power.to_complex() - std::polar(1.0, 2 * M_PI * k / N)) < 1e-12);
  }
  CHECK(power == C(1));
  // The sum of the primitive N-th roots of unity is mu(N) (Ramanujan's sum c_N(1)).
  CHECK(primitive_sum == C(moebius(N)));
  CHECK(z * z.conj() == C(1));
  CHECK(z.inverse() == z.conj());
}

}  // namespace

TEST_CASE("Q(zeta_N): degrees phi(N), roots of unity, sums of primitive roots mu(N)", "[cyclotomic]") {
  const int phi[] = {1, 1, 2, 2, 4, 2, 6, 4, 6, 4, 10, 4, 12, 6, 8, 8, 16, 6, 18, 8};
  for (int n = 1; n <= 20; ++n) CHECK(cyclotomic_detail::euler_phi(n) == phi[n - 1]);
  // Phi_12 = x^4 - x^2 + 1, Phi_20 = x^8 - x^6 + x^4 - x^2 + 1.
  const std::vector<Rational> phi12 = {1, 0, -1, 0, 1}, phi20 = {1, 0, -1, 0, 1, 0, -1, 0, 1};
  CHECK(cyclotomic_detail::cyclotomic_polynomial(12) == phi12);
  CHECK(cyclotomic_detail::cyclotomic_polynomial(20) == phi20);
  check_roots_of_unity<3>();
  check_roots_of_unity<5>();
  check_roots_of_unity<8>();
  check_roots_of_unity<12>();
  check_roots_of_unity<20>();
  check_roots_of_unity<24>();
  check_roots_of_unity<30>();
}

TEST_CASE("Q(zeta_N): the square roots and the golden ratio the polyhedral groups need", "[cyclotomic]") {
  using C20 = Cyclotomic<20>;
  using C24 = Cyclotomic<24>;
  CHECK(C24::sqrt2() * C24::sqrt2() == C24(2));
  CHECK(C24::sqrt3() * C24::sqrt3() == C24(3));
  CHECK(C20::sqrt5() * C20::sqrt5() == C20(5));
  CHECK(std::abs(C20::sqrt5().to_complex() - std::sqrt(5.0)) < 1e-12);  // the positive root
  const C20 phi = C20::golden_ratio();
  CHECK(phi * phi == phi + C20(1));
  CHECK(phi == (C20(1) + C20::sqrt5()) / C20(2));
  CHECK((C20(1) / phi) == phi - C20(1));
  CHECK(C20::i() * C20::i() == C20(-1));
  CHECK(C20::sqrt5().conj() == C20::sqrt5());
  CHECK(to_string(C20(0)) == "0");
  CHECK(to_string(C20::zeta(5)) == "zeta20^5");
  CHECK(to_string(C20(1) - C20::zeta() / C20(2)) == "1 - 1/2*zeta20");
  CHECK_THROWS_AS(C20(1) / C20(0), std::domain_error);
}

TEST_CASE("Q(zeta_N): field axioms on random elements; inverses", "[cyclotomic]") {
  for (int t = 0; t < test::trials(40); ++t) {
    const auto x = random_element<20>(), y = random_element<20>(), z = random_element<20>();
    CHECK((x * y) * z == x * (y * z));
    CHECK(x * (y + z) == x * y + x * z);
    CHECK(x * y == y * x);
    CHECK((x * y).conj() == x.conj() * y.conj());
    if (!x.is_zero()) CHECK(x * x.inverse() == Cyclotomic<20>(1));
    CHECK(std::abs((x * y).to_complex() - x.to_complex() * y.to_complex()) < 1e-9 * (1 + std::abs(x.to_complex() * y.to_complex())));
  }
}

TEST_CASE("Q(zeta_8) agrees with Cyc8's own arithmetic under the embedding", "[cyclotomic]") {
  for (int t = 0; t < test::trials(60); ++t) {
    const Cyc8 a = test::random_cyc8(), b = test::random_cyc8();
    CHECK(from_cyc8(a * b) == from_cyc8(a) * from_cyc8(b));
    CHECK(from_cyc8(a + b) == from_cyc8(a) + from_cyc8(b));
    CHECK(from_cyc8(a.conj()) == from_cyc8(a).conj());
    if (!b.is_zero()) CHECK(from_cyc8(a / b) == from_cyc8(a) / from_cyc8(b));
  }
  // Matrices over the field: the exact linear algebra of matrix.h works unchanged.
  Matrix<Cyclotomic<8>> m(2, 2);
  m(0, 0) = Cyclotomic<8>::zeta();
  m(0, 1) = Cyclotomic<8>(1);
  m(1, 1) = Cyclotomic<8>::sqrt2();
  CHECK(m * inverse(m) == Matrix<Cyclotomic<8>>::identity(2));
}

TEST_CASE("Q(zeta_N): the Galois automorphisms zeta -> zeta^t", "[cyclotomic]") {
  using C5 = Cyclotomic<5>;
  CHECK(C5::sqrt5().galois(2) == -C5::sqrt5());
  CHECK(C5::sqrt5().galois(4) == C5::sqrt5());
  CHECK(C5::golden_ratio().galois(2) == C5(1) - C5::golden_ratio());
  for (int t = 0; t < test::trials(20); ++t) {
    const auto x = random_element<20>(), y = random_element<20>();
    for (long g : {3L, 7L, 9L, 11L, 13L, 17L, 19L}) {
      CHECK((x * y).galois(g) == x.galois(g) * y.galois(g));
      CHECK((x + y).galois(g) == x.galois(g) + y.galois(g));
    }
    CHECK(x.galois(-1) == x.conj());
  }
  CHECK_THROWS_AS(Cyclotomic<20>::zeta().galois(5), std::invalid_argument);
}
