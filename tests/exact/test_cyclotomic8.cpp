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
