#include <gmp.h>

#include "cubemono/exact/rational.h"
#include "test_support.h"

using namespace cubemono;

TEST_CASE("Rational arithmetic agrees with raw GMP mpq_t on random inputs", "[exact][rational]") {
  for (int n = 0; n < test::trials(500); ++n) {
    Rational a = test::random_rational(1000), b = test::random_rational(1000);
    mpq_t x, y, sum, prod;
    mpq_inits(x, y, sum, prod, nullptr);
    mpq_set(x, a.get_mpq_t());
    mpq_set(y, b.get_mpq_t());
    mpq_add(sum, x, y);
    mpq_mul(prod, x, y);
    INFO("a = " << to_string(a) << ", b = " << to_string(b));
    CHECK(mpq_equal(Rational(a + b).get_mpq_t(), sum));
    CHECK(mpq_equal(Rational(a * b).get_mpq_t(), prod));
    mpq_clears(x, y, sum, prod, nullptr);
  }
}

TEST_CASE("make_rational canonicalizes and rejects a zero denominator", "[exact][rational]") {
  CHECK(to_string(make_rational(6, -4)) == "-3/2");
  CHECK(make_rational(2, 4) == make_rational(1, 2));
  CHECK_THROWS_AS(make_rational(1, 0), std::invalid_argument);
}

TEST_CASE("parse_rational reads what to_string writes and names bad text", "[exact][rational]") {
  for (int n = 0; n < test::trials(200); ++n) {
    Rational a = test::random_rational(10000);
    CHECK(parse_rational(to_string(a)) == a);
  }
  CHECK(parse_rational("4/6") == make_rational(2, 3));
  CHECK_THROWS_WITH(parse_rational("abc"), Catch::Contains("'abc'"));
  CHECK_THROWS_AS(parse_rational("1/0"), std::invalid_argument);
  CHECK_THROWS_AS(parse_rational(""), std::invalid_argument);
  CHECK(is_integer(make_rational(4, 2)));
  CHECK_FALSE(is_integer(make_rational(1, 2)));
}
