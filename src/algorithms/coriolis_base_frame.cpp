// The Coriolis matrix with every quantity in base coordinates about the base origin.
//
// The mass matrix's base-frame stage gives each body's pose, its joint axis S_i and its own
// inertia I_i about the base origin. In base coordinates the body velocities are plain sums,
// v_i = v_parent + S_i qd_i, and each body's Coriolis block B_i = B(I_i, v_i) (docs/algorithms.md
// §3.4) is computed where it is, so the composites IC_j and BC_j of a subtree are plain sums too:
// no transform between bodies. With Sd_i = v_i x S_i and, per body j,
//   f1_j = IC_j Sd_j + BC_j S_j,  f2_j = IC_j S_j,  f3_j = BC_j^T S_j,
// the entries are C(i, j) = S_i . f1_j for i = j or an ancestor of j, C(j, i) = Sd_i . f2_j +
// S_i . f3_j for i an ancestor of j, and zero for joints on different branches. Bodies are
// numbered depth-first (Model) and each joint has one coordinate, at the body's index (idx_v).
//
// Passes: (1) the stage (mass_matrix_base_frame.cpp); (2) v_i, Sd_i and B_i per body (scalar);
// (3) the subtree sums of I and B; (4) f1, f2, f3 per body (scalar); (5) the entries: on a
// chain eight ancestors at a time in lanes, on a tree one ancestor at a time.
#include "coriolis_base_frame.hpp"

#include "../kernels/lane_sincos.hpp"
#include "../workspace/scratch.hpp"
#include "mass_matrix_base_frame.hpp"

namespace ardl::detail {

namespace {

/// a x b for 3-vectors.
inline void cross3(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

/// A symmetric 3 x 3 matrix from the six stored entries (xx, xy, yy, xz, yz, zz).
inline void symmetric_from(const double* e, double (&I)[3][3]) {
  I[0][0] = e[0], I[0][1] = I[1][0] = e[1], I[1][1] = e[2];
  I[0][2] = I[2][0] = e[3], I[1][2] = I[2][1] = e[4], I[2][2] = e[5];
}

/// Row e of body i of a structure of arrays with stride n.
template <class T>
struct RowsOf {
  T* data;
  Eigen::Index n;
  T& operator()(int e, int i) const { return data[e * n + i]; }
};
using Rows = RowsOf<double>;
using ConstRows = RowsOf<const double>;

/// Pass (2): v_i, Sd_i = v_i x S_i and B_i = [top, 0; bottom, 0] with (n; f) = I_i v_i,
///   top = ((w x) Ibar - Ibar (w x) - (u x)(c x) - (c x)(u x) - (n x)) / 2,  bottom = -(f x),
/// where (u x)(c x) + (c x)(u x) = c u^T + u c^T - 2 (u . c) 1.
void velocities_and_blocks(const Model& model, const MassMatrixScratch& d, CoriolisScratch& c,
                           const double* qd) {
  const auto& bodies = model.bodies();
  const ConstRows S{d.S.data(), d.stride}, inertia{d.composite.data(), d.stride};
  const Rows V{c.v.data(), c.stride}, Sd{c.Sd.data(), c.stride}, B{c.B.data(), c.stride};
  for (int i = 0; i < model.num_bodies(); ++i) {
    const int p = bodies[i].parent;
    const double q_dot = qd[model.joint_model(i).idx_v()];
    double v[6];
    for (int k = 0; k < 6; ++k) v[k] = (p >= 0 ? V(k, p) : 0.0) + S(k, i) * q_dot, V(k, i) = v[k];
    const double a[3] = {S(0, i), S(1, i), S(2, i)}, l[3] = {S(3, i), S(4, i), S(5, i)};
    const double* w = v;
    const double* u = v + 3;
    double wa[3], wl[3], ua[3];
    cross3(w, a, wa), cross3(w, l, wl), cross3(u, a, ua);
    for (int k = 0; k < 3; ++k) Sd(k, i) = wa[k], Sd(3 + k, i) = wl[k] + ua[k];

    const double m = inertia(kInertiaMass, i);
    const double h[3] = {inertia(kInertiaFirstMoment, i), inertia(kInertiaFirstMoment + 1, i),
                         inertia(kInertiaFirstMoment + 2, i)};
    double e[6], I[3][3];
    for (int k = 0; k < 6; ++k) e[k] = inertia(kInertiaRotational + k, i);
    symmetric_from(e, I);
    double hu[3], hw[3];
    cross3(h, u, hu), cross3(h, w, hw);
    double n[3], f[3];
    for (int r = 0; r < 3; ++r) {
      n[r] = I[r][0] * w[0] + I[r][1] * w[1] + I[r][2] * w[2] + hu[r];
      f[r] = m * u[r] - hw[r];
    }
    // A = (w x) Ibar: row r is w x (column r of Ibar) transposed, i.e. A[r][col] = (w x I[:, col])[r].
    double A[3][3];
    for (int col = 0; col < 3; ++col) {
      const double Ic[3] = {I[0][col], I[1][col], I[2][col]};
      double wI[3];
      cross3(w, Ic, wI);
      for (int r = 0; r < 3; ++r) A[r][col] = wI[r];
    }
    const double uh = u[0] * h[0] + u[1] * h[1] + u[2] * h[2];
    const double nx[3][3] = {{0, -n[2], n[1]}, {n[2], 0, -n[0]}, {-n[1], n[0], 0}};
    const double fx[3][3] = {{0, -f[2], f[1]}, {f[2], 0, -f[0]}, {-f[1], f[0], 0}};
    for (int r = 0; r < 3; ++r)
      for (int col = 0; col < 3; ++col) {
        double t = A[r][col] + A[col][r] - (h[r] * u[col] + u[r] * h[col]) - nx[r][col];
        if (r == col) t += 2.0 * uh;
        B(3 * r + col, i) = 0.5 * t;
        B(9 + 3 * r + col, i) = -fx[r][col];
      }
  }
}

/// Pass (4): f1 = IC Sd + BC S, f2 = IC S, f3 = BC^T S with IC x = (Ibar xa + c x xl, m xl - c x xa)
/// and BC S = (top a, bottom a), BC^T S = (top^T a + bottom^T l, 0).
void forces(const Model& model, const MassMatrixScratch& d, CoriolisScratch& c) {
  const ConstRows S{d.S.data(), d.stride}, IC{d.composite.data(), d.stride};
  const ConstRows Sd{c.Sd.data(), c.stride}, B{c.B.data(), c.stride};
  const Rows F1{c.F1.data(), c.stride}, F2{c.F2.data(), c.stride}, F3{c.F3.data(), c.stride};
  for (int j = 0; j < model.num_bodies(); ++j) {
    const double m = IC(kInertiaMass, j);
    const double h[3] = {IC(kInertiaFirstMoment, j), IC(kInertiaFirstMoment + 1, j), IC(kInertiaFirstMoment + 2, j)};
    double e[6], I[3][3];
    for (int k = 0; k < 6; ++k) e[k] = IC(kInertiaRotational + k, j);
    symmetric_from(e, I);
    auto inertia_times = [&](const double* x, double* out) {
      double hl[3], ha[3];
      cross3(h, x + 3, hl), cross3(h, x, ha);
      for (int r = 0; r < 3; ++r) {
        out[r] = I[r][0] * x[0] + I[r][1] * x[1] + I[r][2] * x[2] + hl[r];
        out[3 + r] = m * x[3 + r] - ha[r];
      }
    };
    double s[6], sd[6];
    for (int k = 0; k < 6; ++k) s[k] = S(k, j), sd[k] = Sd(k, j);
    double f1[6], f2[6];
    inertia_times(sd, f1);
    inertia_times(s, f2);
    for (int r = 0; r < 3; ++r) {
      double top_a = 0.0, bottom_a = 0.0, f3 = 0.0;
      for (int k = 0; k < 3; ++k) {
        top_a += B(3 * r + k, j) * s[k];
        bottom_a += B(9 + 3 * r + k, j) * s[k];
        f3 += B(3 * k + r, j) * s[k] + B(9 + 3 * k + r, j) * s[3 + k];
      }
      f1[r] += top_a;
      f1[3 + r] += bottom_a;
      F3(r, j) = f3;
      F3(3 + r, j) = 0.0;
    }
    for (int k = 0; k < 6; ++k) F1(k, j) = f1[k], F2(k, j) = f2[k];
  }
}

/// Rows [i0, i0 + 8) of sum_k cols[k * n + i] x[k].
inline Lanes dot_lanes(const double* cols, Eigen::Index n, Eigen::Index i0, const double* x) {
  Lanes y = Lanes::Zero();
  for (int k = 0; k < 6; ++k) y += Eigen::Map<const Lanes>(cols + k * n + i0) * x[k];
  return y;
}

/// Pass (5) on a chain (the ancestors of j are 0..j-1): column j above the diagonal and row j
/// left of it, eight ancestors at a time.
void chain_entries(int nb, const MassMatrixScratch& d, const CoriolisScratch& c,
                   Eigen::Ref<Eigen::MatrixXd>& C) {
  const Eigen::Index n = c.stride;
  const double* Scol = d.S.data();
  const double* Sdcol = c.Sd.data();
  for (int j = 0; j < nb; ++j) {
    double s[6], f1[6], f2[6], f3[6];
    for (int k = 0; k < 6; ++k)
      s[k] = Scol[k * n + j], f1[k] = c.F1[k * n + j], f2[k] = c.F2[k * n + j], f3[k] = c.F3[k * n + j];
    double diagonal = 0.0;
    for (int k = 0; k < 6; ++k) diagonal += s[k] * f1[k];
    C(j, j) = diagonal;
    double* column = C.col(j).data();
    for (Eigen::Index i0 = 0; i0 < j; i0 += 8) {
      const Lanes above = dot_lanes(Scol, n, i0, f1);
      const Lanes left = dot_lanes(Sdcol, n, i0, f2) + dot_lanes(Scol, n, i0, f3);
      // A fixed count with a condition per row (a copy of a variable count compiles to a call).
      for (int r = 0; r < 8; ++r)
        if (i0 + r < j) column[i0 + r] = above[r], C(j, i0 + r) = left[r];
    }
  }
}

/// Pass (5) on a tree: the ancestors one at a time; zero for joints on different branches.
void tree_entries(const Model& model, const MassMatrixScratch& d, const CoriolisScratch& c,
                  Eigen::Ref<Eigen::MatrixXd>& C) {
  const auto& bodies = model.bodies();
  const ConstRows S{d.S.data(), d.stride}, Sd{c.Sd.data(), c.stride};
  const Eigen::Index n = c.stride;
  C.setZero();
  for (int j = 0; j < model.num_bodies(); ++j) {
    auto dot = [&](const ConstRows& x, int i, const Eigen::VectorXd& f) {
      double y = 0.0;
      for (int k = 0; k < 6; ++k) y += x(k, i) * f[k * n + j];
      return y;
    };
    C(j, j) = dot(S, j, c.F1);
    for (int i = bodies[j].parent; i >= 0; i = bodies[i].parent) {
      C(i, j) = dot(S, i, c.F1);
      C(j, i) = dot(Sd, i, c.F2) + dot(S, i, c.F3);
    }
  }
}

}  // namespace

void coriolis_matrix_base_frame(const Model& model, Scratch& s, const double* q, const double* qd,
                                const double* theta, Eigen::Ref<Eigen::MatrixXd> C) {
  MassMatrixScratch& d = s.crba;
  CoriolisScratch& c = s.coriolis;
  base_frame_stage(model, s, q, theta);
  velocities_and_blocks(model, d, c, qd);
  subtree_sums(model, d.composite.data(), d.stride, 10);
  subtree_sums(model, c.B.data(), c.stride, 18);
  forces(model, d, c);
  if (model.is_chain())
    chain_entries(model.num_bodies(), d, c, C);
  else
    tree_entries(model, d, c, C);
}

}  // namespace ardl::detail
