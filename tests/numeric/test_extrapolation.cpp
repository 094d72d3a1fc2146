#include <cmath>

#include "cubemono/numeric/extrapolation.h"
#include "test_support.h"

using namespace cubemono;

namespace {

// The default continuum ladder's mesh sizes, h = 1/(N_d - 1) for N_d - 1 = 16..80.
std::vector<double> ladder_h() {
  std::vector<double> h;
  for (int n : {16, 20, 24, 32, 40, 48, 64, 80}) h.push_back(1.0 / n);
  return h;
}

template <class F>
std::vector<double> sample(const std::vector<double>& h, F f) {
  std::vector<double> v;
  for (double x : h) v.push_back(f(x));
  return v;
}

}  // namespace

TEST_CASE("local orders of a pure power law are its exponent", "[extrapolation]") {
  const auto h = ladder_h();
  for (double p : {1.0, 1.5, 2.0, 8.0 / 3.0}) {
    const auto orders = local_orders(h, sample(h, [p](double x) { return 4 - 3 * std::pow(x, p); }));
    REQUIRE(orders.size() == h.size() - 2);
    // Bisection to 1e-12 on exact data; the differences of values lose a few digits.
    for (double o : orders) CHECK(o == Approx(p).margin(1e-6));
  }
}

TEST_CASE("a polynomial error h^2, h^3, h^4 is removed exactly", "[extrapolation]") {
  const auto h = ladder_h();
  const Extrapolation e = extrapolate_to_zero(h, sample(h, [](double x) { return 3 + 2 * x * x - 5 * std::pow(x, 3) + 7 * std::pow(x, 4); }));
  REQUIRE(e.ok);
  CHECK(e.model == "h^2, h^3, h^4");
  // The model is exact for these data: what is left is rounding (values ~3, conditioning ~1e4).
  CHECK(std::abs(e.value - 3) < 1e-10);
  CHECK(e.error < 1e-9);
  CHECK(e.order == Approx(2).margin(0.2));
}

TEST_CASE("an h^2 log h error is recognised and its limit found", "[extrapolation]") {
  const auto h = ladder_h();
  const auto v = sample(h, [](double x) { return 1 + x * x * std::log(x) + 0.5 * x * x - 2 * std::pow(x, 3); });
  const Extrapolation e = extrapolate_to_zero(h, v);
  REQUIRE(e.ok);
  CHECK(e.model.rfind("h^2 log h", 0) == 0);
  CHECK(std::abs(e.value - 1) <= e.error);
  CHECK(std::abs(e.value - 1) < 1e-10);
  // The local orders creep up towards 2 from below, as the file comment says.
  for (std::size_t i = 1; i < e.local_orders.size(); ++i) CHECK(e.local_orders[i] > e.local_orders[i - 1]);
  CHECK(e.local_orders.back() < 2);
}

TEST_CASE("a fractional order is observed, not assumed", "[extrapolation]") {
  const auto h = ladder_h();
  const Extrapolation e = extrapolate_to_zero(h, sample(h, [](double x) { return 2 + 0.7 * std::pow(x, 1.5); }));
  REQUIRE(e.ok);
  CHECK(e.order == Approx(1.5).margin(1e-6));
  CHECK(e.model.rfind("h^1.5", 0) == 0);
  CHECK(std::abs(e.value - 2) <= e.error);
  CHECK(std::abs(e.value - 2) < 1e-8);
}

TEST_CASE("terms beyond every model stay inside the error bar", "[extrapolation]") {
  // Higher powers than the three-term models carry, with large coefficients: the value is biased,
  // and the error bar (stability and model spread) must cover the bias.
  const auto h = ladder_h();
  for (double c : {10.0, -40.0, 100.0}) {
    const Extrapolation e =
        extrapolate_to_zero(h, sample(h, [c](double x) { return 5 + x * x + c * std::pow(x, 5) + 3 * c * std::pow(x, 6); }));
    REQUIRE(e.ok);
    INFO("c = " << c << ", value " << e.value << " +- " << e.error);
    CHECK(std::abs(e.value - 5) <= e.error);
  }
}

TEST_CASE("too few points or bad mesh sizes are reported, not fitted", "[extrapolation]") {
  const std::vector<double> h = {0.1, 0.05, 0.025, 0.0125};
  const Extrapolation e = extrapolate_to_zero(h, {1, 2, 3, 4});
  CHECK_FALSE(e.ok);
  CHECK(std::isnan(e.value));
  CHECK(e.detail.find("4 points") != std::string::npos);
  CHECK_THROWS_AS(extrapolate_to_zero({0.1, 0.2, 0.05, 0.02, 0.01}, {1, 1, 1, 1, 1}), std::invalid_argument);
  CHECK_THROWS_AS(extrapolate_to_zero({0.1, 0.05}, {1}), std::invalid_argument);
  CHECK_THROWS_AS(extrapolate_to_zero({1.5, 0.5, 0.2, 0.1, 0.05}, {1, 1, 1, 1, 1}), std::invalid_argument);
  const Extrapolation nan = extrapolate_to_zero(ladder_h(), {1, 1, 1, NAN, 1, 1, 1, 1});
  CHECK_FALSE(nan.ok);
}

TEST_CASE("data zero within their bounds are not fitted; data above them are", "[extrapolation]") {
  const auto h = ladder_h();
  // Rounding errors of either sign, each below its bound: zero to rounding.
  const std::vector<double> noise = {1e-12, -3e-12, 2e-12, -1e-12, 4e-12, -2e-12, 1e-12, -5e-12};
  const std::vector<double> bounds(h.size(), 5e-12);
  const Extrapolation z = extrapolate_to_zero(h, noise, bounds);
  REQUIRE(z.ok);
  CHECK(z.zero_to_rounding);
  CHECK(z.value == 0);
  CHECK(z.error == Approx(1e-11));  // max |v| + bound
  CHECK(!std::isfinite(z.order));
  // One value beyond its bound: a real quantity, fitted as before (the same as the scalar bound).
  std::vector<double> one_out = noise;
  one_out[3] = -6e-12;
  const Extrapolation f = extrapolate_to_zero(h, one_out, bounds);
  CHECK(!f.zero_to_rounding);
  CHECK(f.value == extrapolate_to_zero(h, one_out, 5e-12).value);
  // A smooth quantity far above its bounds is never zero to rounding.
  const auto v = sample(h, [](double x) { return 2 + x * x; });
  CHECK(!extrapolate_to_zero(h, v, bounds).zero_to_rounding);
  CHECK_THROWS_AS(extrapolate_to_zero(h, v, std::vector<double>(3, 0.0)), std::invalid_argument);
  CHECK_THROWS_AS(extrapolate_to_zero(h, v, std::vector<double>(h.size(), -1.0)), std::invalid_argument);
}
