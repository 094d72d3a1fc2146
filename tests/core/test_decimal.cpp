// The one rule for user-typed integers (core/decimal.h), and that the readers built on it agree.
#include "cubemono/analysis/butterfly.h"
#include "cubemono/analysis/continuum.h"
#include "cubemono/core/decimal.h"
#include "test_support.h"

using namespace cubemono;

TEST_CASE("is_plain_decimal: digits only, one leading minus where allowed, a digit limit", "[decimal]") {
  for (const char* ok : {"0", "7", "0012", "123456789"}) CHECK(is_plain_decimal(ok));
  for (const char* bad : {"", "-", "+1", " 1", "1 ", "1e3", "0x10", "1.0", "1,2", "١"}) CHECK_FALSE(is_plain_decimal(bad));
  CHECK_FALSE(is_plain_decimal("-3"));
  CHECK(is_plain_decimal("-3", true));
  CHECK_FALSE(is_plain_decimal("--3", true));
  CHECK(is_plain_decimal("999", false, 3));
  CHECK_FALSE(is_plain_decimal("1000", false, 3));
  CHECK_FALSE(is_plain_decimal(std::string("1\0" "2", 3)));
}

TEST_CASE("the N_d ladder and the torus size refuse what is_plain_decimal refuses", "[decimal]") {
  CHECK(parse_nd_ladder("9,11,13,15,17") == std::vector<int>{9, 11, 13, 15, 17});
  for (const char* bad : {"9,+11,13,15,17", "9, 11,13,15,17", "9,11,13,15,1e2", "9,11,13,15,"})
    CHECK_THROWS_WITH(parse_nd_ladder(bad), Catch::Contains("integer"));
  CHECK(parse_torus_size("22x33").lx == 22);
  for (const char* bad : {"+22x33", "22x 33", "22x0x21", "22x", "x33"}) CHECK_THROWS_AS(parse_torus_size(bad), std::invalid_argument);
}
