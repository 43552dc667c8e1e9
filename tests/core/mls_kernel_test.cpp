#include "core/mls_kernel.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using mlslice::MlsKernel;

TEST_CASE("the kernel is the paper's Gaussian inside 2.5 h", "[kernel]") {
  MlsKernel k{0.7};
  for (double r : {0.0, 0.3, 1.0, 1.7, 2.5 * 0.7}) {
    const auto v = k.evaluate<double>(r * r);
    CHECK(v.theta == Approx(std::exp(-r * r / (0.7 * 0.7))).epsilon(1e-15));
    CHECK(v.dtheta == Approx(-std::exp(-r * r / 0.49) / 0.49).epsilon(1e-14));
  }
}

TEST_CASE("the kernel reaches zero at 3 h with zero first and second derivatives", "[kernel]") {
  MlsKernel k{1.3};
  const double s_end = 9.0 * 1.3 * 1.3;
  const auto at = k.evaluate<long double>(s_end);
  CHECK(at.theta == 0);
  const auto before = k.evaluate<long double>(s_end * (1 - 1e-7L));
  CHECK(std::abs(static_cast<double>(before.theta)) < 1e-20);
  CHECK(std::abs(static_cast<double>(before.dtheta)) < 1e-12);
  CHECK(std::abs(static_cast<double>(before.d2theta)) < 1e-5);
}

TEST_CASE("kernel derivatives match central differences through the taper", "[kernel]") {
  MlsKernel k{1.0};
  for (long double s = 0.1L; s < 9.0L; s += 0.137L) {
    const long double e = 1e-6L;
    const auto v = k.evaluate<long double>(s);
    const auto p = k.evaluate<long double>(s + e), m = k.evaluate<long double>(s - e);
    const long double d1 = (p.theta - m.theta) / (2 * e);
    const long double d2 = (p.dtheta - m.dtheta) / (2 * e);
    CHECK(static_cast<double>(std::abs(d1 - v.dtheta)) <= 1e-9 * (1 + std::abs(static_cast<double>(v.dtheta))));
    CHECK(static_cast<double>(std::abs(d2 - v.d2theta)) <= 1e-8 * (1 + std::abs(static_cast<double>(v.d2theta))));
  }
}
