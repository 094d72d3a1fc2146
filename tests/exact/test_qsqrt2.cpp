#include <cmath>

#include "cubemono/exact/qsqrt2.h"
#include "test_support.h"

using namespace cubemono;

TEST_CASE("Q(sqrt2) field identities hold on random inputs, computed two ways", "[exact][qsqrt2]") {
  for (int n = 0; n < test::trials(300); ++n) {
    QSqrt2 x = test::random_qsqrt2(), y = test::random_qsqrt2(), z = test::random_qsqrt2();
    INFO("x = " << to_string(x) << ", y = " << to_string(y) << ", z = " << to_string(z));
    CHECK(x * (y + z) == x * y + x * z);
    CHECK((x * y) * z == x * (y * z));
    CHECK(x * x.galois_conjugate() == QSqrt2(x.norm()));
    CHECK((x * y).norm() == x.norm() * y.norm());  // the norm is multiplicative
    if (!y.is_zero()) {
      CHECK((x / y) * y == x);
      CHECK(x / y == x * (QSqrt2(1) / y));
    }
    CHECK(parse_qsqrt2(to_string(x)) == x);
    // The exact sign agrees with floating point wherever |x| is far above double rounding.
    if (std::fabs(x.to_double()) > 1e-6) CHECK(x.sign() == (x.to_double() > 0 ? 1 : -1));
  }
}

TEST_CASE("QSqrt2 sign is exact next to sqrt2's best rational approximations", "[exact][qsqrt2]") {
  // 99/70 > sqrt2 > 140/99; the differences are below 1e-4 and decided exactly.
  CHECK((QSqrt2(make_rational(99, 70)) - QSqrt2::sqrt2()).sign() == 1);
  CHECK((QSqrt2(make_rational(140, 99)) - QSqrt2::sqrt2()).sign() == -1);
  // 665857/470832 - sqrt2 is about 1.6e-12: near the limit of double, still exact here.
  CHECK((QSqrt2(make_rational(665857, 470832)) - QSqrt2::sqrt2()).sign() == 1);
  CHECK(QSqrt2().sign() == 0);
  CHECK(QSqrt2::sqrt2() * QSqrt2::sqrt2() == QSqrt2(2));
  CHECK(-QSqrt2::sqrt2() < QSqrt2(-1));
}

TEST_CASE("QSqrt2 text form", "[exact][qsqrt2]") {
  CHECK(to_string(QSqrt2::sqrt2()) == "sqrt2");
  CHECK(to_string(-QSqrt2::sqrt2()) == "-sqrt2");
  CHECK(to_string(QSqrt2(make_rational(1, 2), make_rational(-3, 2))) == "1/2-3/2*sqrt2");
  CHECK(parse_qsqrt2("-1/2*sqrt2") == QSqrt2(Rational(0), make_rational(-1, 2)));
  CHECK(parse_qsqrt2("1+sqrt2") == QSqrt2(Rational(1), Rational(1)));
  CHECK_THROWS_AS(parse_qsqrt2("sqrt3"), std::invalid_argument);
  CHECK_THROWS_AS(parse_qsqrt2("1*sqrt2x"), std::invalid_argument);
  CHECK_THROWS_AS(QSqrt2(1) / QSqrt2(), std::domain_error);
}
