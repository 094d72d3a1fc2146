#include "cubemono/exact/quaternion.h"
#include "test_support.h"

using namespace cubemono;
using Q = Quaternion<QSqrt2>;

TEST_CASE("Hamilton's relations i^2 = j^2 = k^2 = ijk = -1", "[exact][quaternion]") {
  Q one{1, 0, 0, 0}, i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
  CHECK(i * i == -one);
  CHECK(j * j == -one);
  CHECK(k * k == -one);
  CHECK(i * j * k == -one);
  CHECK(i * j == k);
  CHECK(j * i == -k);
}

TEST_CASE("quaternion product is associative and the norm multiplicative on random inputs", "[exact][quaternion]") {
  auto rq = [] { return Q{test::random_qsqrt2(), test::random_qsqrt2(), test::random_qsqrt2(), test::random_qsqrt2()}; };
  for (int n = 0; n < test::trials(100); ++n) {
    Q a = rq(), b = rq(), c = rq();
    CHECK((a * b) * c == a * (b * c));
    CHECK((a * b).norm2() == a.norm2() * b.norm2());
    CHECK((a * b).conj() == b.conj() * a.conj());
    // q q^* = |q|^2, written out componentwise a second way.
    Q p = a * a.conj();
    CHECK(p == Q{a.norm2(), 0, 0, 0});
  }
}
