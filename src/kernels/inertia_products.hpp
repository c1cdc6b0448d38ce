// Products of a body's spatial inertia with motions and forces on plain 6-arrays [angular;
// linear], for the scalar recursions (inverse dynamics, the Slotine-Li pass). pi = [m, h, Ixx,
// Ixy, Iyy, Ixz, Iyz, Izz]: the body's ten parameters in its own frame, about its origin.
#pragma once

#include "joint_motion.hpp"

namespace ardl::detail {

/// y = I(pi) x = [Ibar w + h x u; m u - h x w] for x = [w; u].
__attribute__((always_inline)) inline void inertia_times(const double* pi, const double* x,
                                                         double* y) {
  const double* w = x;
  const double* u = x + 3;
  const double* h = pi + 1;
  double hu[3], hw[3];
  cross3(h, u, hu);
  cross3(h, w, hw);
  y[0] = pi[4] * w[0] + pi[5] * w[1] + pi[7] * w[2] + hu[0];
  y[1] = pi[5] * w[0] + pi[6] * w[1] + pi[8] * w[2] + hu[1];
  y[2] = pi[7] * w[0] + pi[8] * w[1] + pi[9] * w[2] + hu[2];
  for (int e = 0; e < 3; ++e) y[3 + e] = pi[0] * u[e] - hw[e];
}

/// y = v x m for motions v = [w; u], m: [w x m_w; w x m_u + u x m_w].
__attribute__((always_inline)) inline void motion_cross(const double* v, const double* m,
                                                        double* y) {
  double um[3];
  cross3(v, m, y);
  cross3(v, m + 3, y + 3);
  cross3(v + 3, m, um);
  for (int e = 0; e < 3; ++e) y[3 + e] += um[e];
}

/// y = v x* f for a motion v = [w; u] and a force f = [n; l]: [w x n + u x l; w x l].
__attribute__((always_inline)) inline void force_cross(const double* v, const double* f,
                                                       double* y) {
  double ul[3];
  cross3(v, f, y);
  cross3(v + 3, f + 3, ul);
  cross3(v, f + 3, y + 3);
  for (int e = 0; e < 3; ++e) y[e] += ul[e];
}

/// r += scale A(x)^T y, with A(x) pi = I(pi) x (x = [w; u] a motion, y = [y1; y2] a force):
/// the coefficients of y . I(pi) x in the ten parameters, [u . y2, u x y1 - w x y2,
/// w_x y1_x, w_y y1_x + w_x y1_y, w_y y1_y, w_z y1_x + w_x y1_z, w_z y1_y + w_y y1_z, w_z y1_z].
__attribute__((always_inline)) inline void add_inertia_transpose(const double* x, const double* y,
                                                                 double scale, double* r) {
  const double* w = x;
  const double* u = x + 3;
  const double* y1 = y;
  const double* y2 = y + 3;
  double uy[3], wy[3];
  cross3(u, y1, uy);
  cross3(w, y2, wy);
  r[0] += scale * (u[0] * y2[0] + u[1] * y2[1] + u[2] * y2[2]);
  for (int e = 0; e < 3; ++e) r[1 + e] += scale * (uy[e] - wy[e]);
  r[4] += scale * (w[0] * y1[0]);
  r[5] += scale * (w[1] * y1[0] + w[0] * y1[1]);
  r[6] += scale * (w[1] * y1[1]);
  r[7] += scale * (w[2] * y1[0] + w[0] * y1[2]);
  r[8] += scale * (w[2] * y1[1] + w[1] * y1[2]);
  r[9] += scale * (w[2] * y1[2]);
}

}  // namespace ardl::detail
