#include "cubemono/exact/matrix.h"
#include "test_support.h"

using namespace cubemono;

namespace {
Matrix<QSqrt2> random_matrix(std::size_t r, std::size_t c) {
  Matrix<QSqrt2> m(r, c);
  for (std::size_t i = 0; i < r; ++i)
    for (std::size_t j = 0; j < c; ++j) m(i, j) = test::random_qsqrt2();
  return m;
}
}  // namespace

TEST_CASE("inverse, null space and rank over Q(sqrt2) on random matrices", "[exact][matrix]") {
  for (int n = 0; n < test::trials(20); ++n) {
    Matrix<QSqrt2> m = random_matrix(4, 4);
    if (rank(m) == 4) {
      CHECK(m * inverse(m) == Matrix<QSqrt2>::identity(4));
      CHECK(inverse(m) * m == Matrix<QSqrt2>::identity(4));
    }
    // A 3x5 matrix has a null space of dimension 5 - rank, and m * basis = 0.
    Matrix<QSqrt2> w = random_matrix(3, 5);
    Matrix<QSqrt2> k = null_space(w);
    CHECK(k.cols() == 5 - rank(w));
    CHECK(w * k == Matrix<QSqrt2>(3, k.cols()));
  }
  Matrix<Rational> singular(2, 2);
  singular(0, 0) = 1;
  singular(0, 1) = 2;
  singular(1, 0) = 2;
  singular(1, 1) = 4;
  CHECK_THROWS_AS(inverse(singular), std::domain_error);
}

TEST_CASE("characteristic polynomial: companion matrix and Cayley-Hamilton", "[exact][matrix]") {
  // The companion matrix of x^3 - 6x^2 + 11x - 6 = (x-1)(x-2)(x-3).
  Matrix<Rational> c(3, 3);
  c(1, 0) = 1;
  c(2, 1) = 1;
  c(0, 2) = 6;
  c(1, 2) = -11;
  c(2, 2) = 6;
  std::vector<Rational> p = characteristic_polynomial(c);
  CHECK(p == std::vector<Rational>{-6, 11, -6, 1});
  for (int n = 0; n < test::trials(10); ++n) {
    Matrix<QSqrt2> m = random_matrix(4, 4);
    std::vector<QSqrt2> q = characteristic_polynomial(m);
    Matrix<QSqrt2> sum(4, 4), power = Matrix<QSqrt2>::identity(4);
    for (const QSqrt2& coeff : q) {
      sum = sum + power.scaled(coeff);
      power = power * m;
    }
    CHECK(sum == Matrix<QSqrt2>(4, 4));  // p(M) = 0
  }
}

TEST_CASE("Kronecker product: (a x b)(c x d) = ac x bd", "[exact][matrix]") {
  Matrix<QSqrt2> a = random_matrix(2, 2), b = random_matrix(3, 3), c = random_matrix(2, 2), d = random_matrix(3, 3);
  CHECK(kronecker(a, b) * kronecker(c, d) == kronecker(a * c, b * d));
  CHECK(kronecker(a, b).trace() == a.trace() * b.trace());
}
