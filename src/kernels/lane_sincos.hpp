// sin and cos of eight angles at once (one SIMD register with AVX-512): the joint angles of a
// chain all at the start of a pass instead of one libm call per joint.
//
// Method (fdlibm's): q = k pi/2 + r with |r| <= pi/4, the reduction in three steps with pi/2
// split into three short doubles (exact products, no cancellation error for |q| < 2^19), then
// fdlibm's minimax polynomials for sin and cos on [-pi/4, pi/4] (Sun Microsystems, freely
// distributable; the coefficients are the published figures) and the quadrant. Within 2 ulp of
// libm's values (tests/unit/test_lane_sincos.cpp). Angles of magnitude 2^19 and above, inf and
// NaN go to libm.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace ardl::detail {

using Lanes = Eigen::Array<double, 8, 1>;

/// Round to nearest by adding and removing 1.5 * 2^52 (exact for |x| < 2^51; no rint/floor
/// intrinsics, whose AVX-512 forms make GCC 12 warn about its own headers).
inline Lanes round_to_nearest(const Lanes& x) {
  static constexpr double kRound = 6755399441055744.0;
  return (x + kRound) - kRound;
}

inline void lane_sincos(const Lanes& q, Lanes& s, Lanes& c) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  // pi/2 = kPiO2A + kPiO2B + kPiO2C + kPiO2D (+ 1e-47), the first three with at most 33
  // significant bits, so that k kPiO2{A,B,C} is exact for |k| < 2^20 and the differences
  // cancel exactly (Sterbenz) even when q is close to a multiple of pi/2.
  constexpr double kPiO2A = 1.57079632673412561417e+00;
  constexpr double kPiO2B = 6.07710050630396597660e-11;
  constexpr double kPiO2C = 2.02226624871116645580e-21;
  constexpr double kPiO2D = 8.47842766036889956997e-32;
  constexpr double kLargest = 524288.0;  // 2^19: |k| < 2^19 below it
  const Lanes k = round_to_nearest(q * kTwoOverPi);
  Lanes r = q - k * kPiO2A;
  r -= k * kPiO2B;
  r -= k * kPiO2C;
  r -= k * kPiO2D;
  const Lanes z = r * r;
  // sin r = r + r^3 (S1 + z (S2 + ... + z S6))
  const Lanes ps = -1.66666666666666324348e-01 +
                   z * (8.33333333332248946124e-03 +
                        z * (-1.98412698298579493134e-04 +
                             z * (2.75573137070700676789e-06 +
                                  z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10))));
  const Lanes sin_r = r + (r * z) * ps;
  // cos r = 1 - z / 2 + z^2 (C1 + z (C2 + ... + z C6)), with fdlibm's compensation of 1 - z / 2.
  const Lanes pc = 4.16666666666666019037e-02 +
                   z * (-1.38888888888741095749e-03 +
                        z * (2.48015872894767294178e-05 +
                             z * (-2.75573143513906633035e-07 +
                                  z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11))));
  const Lanes hz = 0.5 * z;
  const Lanes w = 1.0 - hz;
  const Lanes cos_r = w + (((1.0 - w) - hz) + (z * z) * pc);
  // Quadrant k mod 4 and the swap and signs it implies, in arithmetic on the lanes (Eigen's
  // comparisons and select() run lane by lane); products with 0 and 1 and signs are exact.
  const Lanes k_mod = k - 4.0 * round_to_nearest(0.25 * k);  // in {-2, ..., 2}
  const Lanes quadrant = k_mod + 4.0 * round_to_nearest(0.375 - 0.25 * k_mod);  // in {0, ..., 3}
  const Lanes odd = (quadrant - 2.0 * round_to_nearest(0.5 * quadrant)).abs();  // 1, 3 -> 1
  const Lanes upper = round_to_nearest(0.5 * quadrant - 0.25);                   // 2, 3 -> 1
  const Lanes g = round_to_nearest(0.5 * quadrant + 0.25);                       // 0, 1, 1, 2
  const Lanes middle = g * (2.0 - g);                                           // 1, 2 -> 1
  s = (1.0 - 2.0 * upper) * ((1.0 - odd) * sin_r + odd * cos_r);
  c = (1.0 - 2.0 * middle) * ((1.0 - odd) * cos_r + odd * sin_r);
  // NaN and inf give NaN above; large angles (and, to be safe, any NaN) go to libm.
  if (!(q.abs().maxCoeff() < kLargest))
    for (int l = 0; l < 8; ++l)
      if (!(std::abs(q[l]) < kLargest)) s[l] = std::sin(q[l]), c[l] = std::cos(q[l]);
}

}  // namespace ardl::detail
