#include "cubemono/exact/cyclotomic8.h"
#include "test_support.h"

using namespace cubemono;

TEST_CASE("zeta8 = (1+i)/sqrt2 is a primitive 8th root of unity", "[exact][cyclotomic8]") {
  QSqrt2 h(Rational(0), make_rational(1, 2));
  Cyc8 zeta(h, h);
  Cyc8 p = 1;
  for (int k = 1; k <= 8; ++k) {
    p *= zeta;
    if (k == 2) CHECK(p == Cyc8::i());
    if (k == 4) CHECK(p == Cyc8(-1));
    if (k < 8) CHECK(p != Cyc8(1));
  }
  CHECK(p == Cyc8(1));
}

TEST_CASE("Q(zeta8) field identities on random inputs, computed two ways", "[exact][cyclotomic8]") {
  for (int n = 0; n < test::trials(200); ++n) {
    Cyc8 x = test::random_cyc8(), y = test::random_cyc8(), z = test::random_cyc8();
    INFO("x = " << to_string(x) << ", y = " << to_string(y));
    CHECK(x * (y + z) == x * y + x * z);
    CHECK((x * y).conj() == x.conj() * y.conj());
    CHECK((x * y).abs2() == x.abs2() * y.abs2());
    CHECK(x * x.conj() == Cyc8(x.abs2()));
    if (!y.is_zero()) CHECK((x / y) * y == x);
    CHECK(parse_cyc8(to_string(x)) == x);
  }
  CHECK_THROWS_AS(Cyc8(1) / Cyc8(), std::domain_error);
  CHECK_THROWS_AS(parse_cyc8("1|2|3"), std::invalid_argument);
}

TEST_CASE("Cyc8 is a view of Cyclotomic<8>: its coordinates x + iy follow the Q(sqrt2) formulas", "[exact][cyclotomic8]") {
  // The products computed in the cube's coordinates with QSqrt2 alone, (a + ib)(c + id) =
  // (ac - bd) + i(ad + bc), against the view's product in the power basis of Q(zeta8).
  for (int n = 0; n < test::trials(200); ++n) {
    const Cyc8 x = test::random_cyc8(), y = test::random_cyc8();
    INFO("x = " << to_string(x) << ", y = " << to_string(y));
    const Cyc8 p = x * y;
    CHECK(p.real() == x.real() * y.real() - x.imag() * y.imag());
    CHECK(p.imag() == x.real() * y.imag() + x.imag() * y.real());
    CHECK(Cyc8(x.real(), x.imag()) == x);
    CHECK(x.abs2() == x.real() * x.real() + x.imag() * x.imag());
  }
  CHECK(Cyc8(QSqrt2::sqrt2()).cyclotomic() == Cyclotomic<8>::sqrt2());
  CHECK(Cyc8::i().cyclotomic() == Cyclotomic<8>::i());
  CHECK(Cyc8(Cyclotomic<8>::zeta(1)) == Cyc8(QSqrt2(Rational(0), make_rational(1, 2)), QSqrt2(Rational(0), make_rational(1, 2))));
}
