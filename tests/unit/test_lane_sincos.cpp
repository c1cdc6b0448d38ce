// The eight-lane sin/cos of the regressor pass against libm (an independent implementation).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "../../src/kernels/lane_sincos.hpp"

namespace ardl::test {
namespace {

// Distance in units in the last place of the libm value (libm is within 1 ulp itself).
double ulps(double value, double reference) {
  if (value == reference) return 0.0;
  const double ulp = std::nextafter(std::abs(reference), INFINITY) - std::abs(reference);
  return std::abs(value - reference) / ulp;
}

void check(const detail::Lanes& q, double& worst_sin, double& worst_cos) {
  detail::Lanes s, c;
  detail::lane_sincos(q, s, c);
  for (int l = 0; l < 8; ++l) {
    const double es = ulps(s[l], std::sin(q[l])), ec = ulps(c[l], std::cos(q[l]));
    if (es > 2.0 || ec > 2.0)
      std::printf("q = %.17g: sin %.17g (libm %.17g), cos %.17g (libm %.17g)\n", q[l], s[l],
                  std::sin(q[l]), c[l], std::cos(q[l]));
    worst_sin = std::max(worst_sin, es);
    worst_cos = std::max(worst_cos, ec);
  }
}

TEST(LaneSinCos, WithinTwoUlpOfLibmFromSmallToLargeAngles) {
  std::mt19937_64 rng(7);
  double worst_sin = 0.0, worst_cos = 0.0;
  for (double range : {1.0, 4.0, 100.0, 1e4, 5e5}) {
    std::uniform_real_distribution<double> u(-range, range);
    for (int n = 0; n < 20000; ++n) {
      detail::Lanes q;
      for (int l = 0; l < 8; ++l) q[l] = u(rng);
      check(q, worst_sin, worst_cos);
    }
  }
  // Quadrant edges and exact values.
  for (int k = -64; k <= 64; ++k) {
    detail::Lanes q;
    const double edge = k * M_PI / 4;
    q << edge, std::nextafter(edge, -INFINITY), std::nextafter(edge, INFINITY), 0.0, -0.0, 1e-300,
        k * M_PI / 2, 2e6 + k;  // the last one through libm
    check(q, worst_sin, worst_cos);
  }
  std::printf("[ figures  ] worst error vs libm: sin %.2f ulp, cos %.2f ulp\n", worst_sin, worst_cos);
  EXPECT_LE(worst_sin, 2.0);
  EXPECT_LE(worst_cos, 2.0);
}

TEST(LaneSinCos, NonFiniteAnglesGiveNaN) {
  detail::Lanes q;
  q << std::numeric_limits<double>::quiet_NaN(), INFINITY, -INFINITY, 0.5, 1.0, 2.0, 3.0, 4.0;
  detail::Lanes s, c;
  detail::lane_sincos(q, s, c);
  for (int l = 0; l < 3; ++l) EXPECT_TRUE(std::isnan(s[l]) && std::isnan(c[l])) << l;
  for (int l = 3; l < 8; ++l) EXPECT_LE(ulps(s[l], std::sin(q[l])), 2.0);
}

}  // namespace
}  // namespace ardl::test
