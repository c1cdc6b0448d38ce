// Kernels for the "base-frame" trick: with every joint axis S_j and every body force f_i in base
// coordinates, the entry of joint j and body i is one 6-term dot product S_j . f_i. For a run of
// consecutive joints these are written with one vectorisable loop over the rows.
#pragma once

#include <Eigen/Core>

namespace ardl::detail {

/// Joint axes (or their derivatives) in base coordinates, one row per joint: [angular, linear].
using AxisMatrix = Eigen::Matrix<double, Eigen::Dynamic, 6>;

/// y[r] = sum_k axes(r0 + r, k) f[k] for r in [0, rows): axes is nv x 6, column-major.
inline void axis_dot_rows(const AxisMatrix& axes, Eigen::Index r0, Eigen::Index rows,
                          const double* f, double* y) {
  const double* a0 = axes.col(0).data() + r0;
  const double* a1 = axes.col(1).data() + r0;
  const double* a2 = axes.col(2).data() + r0;
  const double* a3 = axes.col(3).data() + r0;
  const double* a4 = axes.col(4).data() + r0;
  const double* a5 = axes.col(5).data() + r0;
  const double f0 = f[0], f1 = f[1], f2 = f[2], f3 = f[3], f4 = f[4], f5 = f[5];
  for (Eigen::Index r = 0; r < rows; ++r)
    y[r] = a0[r] * f0 + a1[r] * f1 + a2[r] * f2 + a3[r] * f3 + a4[r] * f4 + a5[r] * f5;
}

/// Single entry: axes.row(r) . f.
inline double axis_dot(const AxisMatrix& axes, Eigen::Index r, const double* f) {
  const Eigen::Index n = axes.rows();
  const double* a = axes.data() + r;
  return a[0] * f[0] + a[n] * f[1] + a[2 * n] * f[2] + a[3 * n] * f[3] + a[4 * n] * f[4] +
         a[5 * n] * f[5];
}

}  // namespace ardl::detail
