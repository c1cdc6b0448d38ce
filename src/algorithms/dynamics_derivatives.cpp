// Analytical derivatives of the recursive Newton-Euler algorithm with respect to q and qd
// (Carpentier & Mansard 2018), in base coordinates (docs/algorithms.md §3.5).
//
// In base coordinates a change of q_k moves only the bodies of subtree(k), by the twist S_k:
// every vector attached to such a body changes by S_k x (S_k x* for forces), its inertia by
// S_k x* I - I S_k x, while the velocity v_p and acceleration a_p of k's parent p stay. With
// u_k = S_k x v_p and w_k = u_k x v_p - S_k x a_p (the same for all bodies of subtree(k)):
//   d v_i / d q_k = S_k x v_i - u_k,          d a_i / d q_k = S_k x a_i + w_k - u_k x v_i,
//   d v_i / d qd_k = S_k,                     d a_i / d qd_k = S_k x v_i - 2 u_k,
// and, with P_i = v_i x* I_i - I_i v_i x + (I_i v_i) bar x* (so that the change of
// f_i = I_i a_i + v_i x* I_i v_i under a change dv of v_i with I_i (dv x v_i) removed is P_i dv),
//   d f_i / d q_k = S_k x* f_i + I_i w_k - P_i u_k,   d f_i / d qd_k = P_i S_k - 2 I_i u_k.
// Summed over subtree(j) with the composites IC_j = sum I_i, PC_j = sum P_i, F_j = sum f_i, and
// tau_j = S_j . F_j (the change of S_j cancels the S_k x* F_j term when k is j or an ancestor):
//   k = j or an ancestor of j:  d tau_j / d q_k  = (IC_j S_j) . w_k - (PC_j^T S_j) . u_k,
//                               d tau_j / d qd_k = (PC_j^T S_j) . S_k - 2 (IC_j S_j) . u_k,
//                               M_jk             = (IC_j S_j) . S_k;
//   k a descendant of j:        d tau_j / d q_k  = S_j . (S_k x* F_k + IC_k w_k - PC_k u_k),
//                               d tau_j / d qd_k = S_j . (PC_k S_k - 2 IC_k u_k),
//                               M_jk             = S_j . (IC_k S_k).
// One forward pass (v, a, u, w, f, P), one backward pass (the composites and the four vectors
// per joint), then O(1) per pair of a joint and an ancestor. Bodies are numbered depth-first
// (Model), so subtree(k) is the index range [k, last_k], and each joint has one
// velocity coordinate at its body index (idx_v = i).
//
// Two implementations of these equations: rnea_derivatives_reference (Eigen spatial types, one
// 6 x 6 P per body; the first one, kept for the tests to compare with entry by entry and for
// bench_dynamics' ARDL-reference rows) and the fast pass the entry points run (P in a reduced
// form, plain scalars; see "The fast pass" below).
#include "ardl/algorithms/dynamics_derivatives.hpp"

#include <algorithm>
#include <cmath>
#ifdef __AVX512F__
#include <immintrin.h>
#endif

#include "../kernels/joint_rotation.hpp"
#include "../kernels/lane_sincos.hpp"
#include "common.hpp"
#include "dynamics_derivatives_reference.hpp"
#include "multi_dof_dynamics.hpp"
#include "rnea_derivatives.hpp"

namespace ardl {

namespace detail {
namespace {

/// The 6 x 6 matrix of the spatial inertia with parameters pi (Motion -> Force).
Matrix6d inertia_matrix(const double* pi) {
  Matrix6d I;
  const Eigen::Matrix3d H = skew(Eigen::Vector3d(pi[1], pi[2], pi[3]));
  I.topLeftCorner<3, 3>() << pi[4], pi[5], pi[7], pi[5], pi[6], pi[8], pi[7], pi[8], pi[9];
  I.topRightCorner<3, 3>() = H;
  I.bottomLeftCorner<3, 3>() = -H;
  I.bottomRightCorner<3, 3>() = pi[0] * Eigen::Matrix3d::Identity();
  return I;
}

using Vector6d = Eigen::Matrix<double, 6, 1>;

inline Motion motion_row(const Eigen::Matrix<double, Eigen::Dynamic, 6>& A, int i) {
  return {A.row(i).head<3>().transpose(), A.row(i).tail<3>().transpose()};
}
template <class V>
inline void set_row(Eigen::Matrix<double, Eigen::Dynamic, 6>& A, int i, const V& x) {
  A.row(i) << x.angular.transpose(), x.linear.transpose();
}

}  // namespace

// P = v x* I - I v x + (I v) bar x* for v = [w; vl], h = I v = [n; fl]. Since v x = -(v x*)^T
// and I is symmetric, P = A + A^T + h bar x* with A = (v x*) I, and
// h bar x* = [-n x, -fl x; -fl x, 0].
Matrix6d coriolis_body_matrix(const double* pi, const Motion& v, const Force& h) {
  Matrix6d crf = Matrix6d::Zero();
  const Eigen::Matrix3d Sw = skew(v.angular);
  crf.topLeftCorner<3, 3>() = Sw;
  crf.topRightCorner<3, 3>() = skew(v.linear);
  crf.bottomRightCorner<3, 3>() = Sw;
  Matrix6d A;
  A.noalias() = crf * inertia_matrix(pi);
  Matrix6d P = A + A.transpose();
  const Eigen::Matrix3d Fl = skew(h.linear);
  P.topLeftCorner<3, 3>() -= skew(h.angular);
  P.topRightCorner<3, 3>() -= Fl;
  P.bottomLeftCorner<3, 3>() -= Fl;
  return P;
}

/// The reference: the passes and the entries with 6 x 6 composites. M (when not null) receives
/// M(q; theta).
void rnea_derivatives_reference(const Model& model, Scratch& s, const VectorRef& q,
                                const VectorRef& qd, const VectorRef& qdd, const double* theta,
                                Eigen::Ref<Eigen::MatrixXd> dq, Eigen::Ref<Eigen::MatrixXd> dqd,
                                Eigen::Ref<Eigen::MatrixXd>* M) {
  const auto& bodies = model.bodies();
  const int nb = model.num_bodies();
  DerivativeScratch& d = s.derivatives;
  const Motion a0 = base_acceleration(model);
  double* IC = s.composite.data();

  // Forward pass: kinematics, body forces and P_i in base coordinates.
  compute_joint_sines(model, s.sines, q.data());
  for (int i = 0; i < nb; ++i) {
    const Body& b = bodies[i];
    const JointModel& J = model.joint_model(i);
    const int p = b.parent;
    s.X[i] = joint_transform(J, s.sines, i, q.data());
    s.Xw[i] = p >= 0 ? s.X[i] * s.Xw[p] : s.X[i];
    const Motion S = s.Xw[i].apply_inverse(J.motion_subspace());
    const Motion vp = p >= 0 ? d.v[p] : Motion{};
    const Motion& ap = p >= 0 ? d.a[p] : a0;
    const double qdi = qd[J.idx_v()];
    d.v[i] = vp + S * qdi;
    d.a[i] = ap + S * qdd[J.idx_v()] + cross(d.v[i], S) * qdi;
    const Motion u = cross(S, vp);
    const Motion w = cross(u, vp) - cross(S, ap);
    set_row(d.S, i, S);
    set_row(d.U, i, u);
    set_row(d.W, i, w);
    double* pw = IC + 10 * i;
    inertia_to_parent(s.Xw[i], theta + 10 * i, pw);
    const Force h = inertia_times(pw, d.v[i]);
    s.f[i] = inertia_times(pw, d.a[i]) + cross(d.v[i], h);
    d.P[i] = coriolis_body_matrix(pw, d.v[i], h);
    d.last[i] = i;
  }

  // Backward pass: composites, and per joint IC S, PC^T S and the two descendant vectors.
  for (int j = nb - 1; j >= 0; --j) {
    const double* ic = IC + 10 * j;
    const Matrix6d& PC = d.P[j];
    const Motion S = motion_row(d.S, j), u = motion_row(d.U, j), w = motion_row(d.W, j);
    const Vector6d Sv = S.vector(), uv = u.vector();
    set_row(d.R1, j, inertia_times(ic, S));
    d.R2.row(j) = (PC.transpose() * Sv).transpose();
    const Force Dk = cross(S, s.f[j]) + inertia_times(ic, w) - Force::from_vector(PC * uv);
    set_row(d.D, j, Dk);
    const Force Ek = Force::from_vector(PC * Sv) - inertia_times(ic, u) * 2.0;
    set_row(d.E, j, Ek);
    const int p = bodies[j].parent;
    if (p >= 0) {
      for (int c = 0; c < 10; ++c) IC[10 * p + c] += ic[c];
      d.P[p] += PC;
      s.f[p] += s.f[j];
      d.last[p] = std::max(d.last[p], d.last[j]);
    }
  }

  // Entries, column by column: rows of subtree(k), then the ancestors of k.
  dq.setZero();
  dqd.setZero();
  if (M) M->setZero();
  const double* R1[6];
  const double* R2[6];
  const double* Sc[6];
  for (int c = 0; c < 6; ++c) {
    R1[c] = d.R1.col(c).data();
    R2[c] = d.R2.col(c).data();
    Sc[c] = d.S.col(c).data();
  }
  for (int k = 0; k < nb; ++k) {
    const bool prefix_chain = k < model.chain_prefix();  // the ancestors of k are exactly 0 .. k-1
    double w[6], u[6], u2[6], sk[6], Dk[6], Ek[6], R1k[6];
    for (int c = 0; c < 6; ++c) {
      w[c] = d.W(k, c);
      u[c] = d.U(k, c);
      u2[c] = 2.0 * u[c];
      sk[c] = d.S(k, c);
      Dk[c] = d.D(k, c);
      Ek[c] = d.E(k, c);
      R1k[c] = d.R1(k, c);
    }
    double* cq = dq.col(k).data();
    double* cqd = dqd.col(k).data();
    double* cm = M ? M->col(k).data() : nullptr;
    const int last = d.last[k];
    for (int j = k; j <= last; ++j) {
      double a = 0, b = 0;
      for (int c = 0; c < 6; ++c) {
        a += R1[c][j] * w[c] - R2[c][j] * u[c];
        b += R2[c][j] * sk[c] - R1[c][j] * u2[c];
      }
      cq[j] = a;
      cqd[j] = b;
    }
    if (cm) {
      for (int j = k; j <= last; ++j) {
        double m = 0;
        for (int c = 0; c < 6; ++c) m += R1[c][j] * sk[c];
        cm[j] = m;
      }
    }
    if (prefix_chain) {
      for (int j = 0; j < k; ++j) {
        double a = 0, b = 0;
        for (int c = 0; c < 6; ++c) {
          a += Sc[c][j] * Dk[c];
          b += Sc[c][j] * Ek[c];
        }
        cq[j] = a;
        cqd[j] = b;
      }
      if (cm) {
        for (int j = 0; j < k; ++j) {
          double m = 0;
          for (int c = 0; c < 6; ++c) m += Sc[c][j] * R1k[c];
          cm[j] = m;
        }
      }
    } else {
      for (int j = bodies[k].parent; j >= 0; j = bodies[j].parent) {
        double a = 0, b = 0, m = 0;
        for (int c = 0; c < 6; ++c) {
          a += Sc[c][j] * Dk[c];
          b += Sc[c][j] * Ek[c];
          m += Sc[c][j] * R1k[c];
        }
        cq[j] = a;
        cqd[j] = b;
        if (cm) cm[j] = m;
      }
    }
  }
}

// ---- The fast pass ---------------------------------------------------------------------------
//
// The same equations in plain scalars, with P in its reduced form. For a body with inertia
// I = [Ibar, [c]x; -[c]x, m 1] (about the base origin), velocity v = (w, v0) and momentum
// h = I v = (n, l), P = A + A^T + h bar x* with A = (v x*) I gives
//   A + A^T = [T, [w x c + m v0]x; -[w x c + m v0]x, 0],
//   T = [w]x Ibar - Ibar [w]x - c v0^T - v0 c^T + 2 (v0 . c) 1,
// and since l = m v0 + w x c, P = [T - [n]x, 0; -2 [l]x, 0]: P x = (T xa + xa x n, 2 xa x l)
// and P^T y = (T ya + n x ya + 2 l x yl, 0). A composite PC is then TC (6 numbers) and the
// composite momentum (6), and PC^T S has no linear part.
namespace {

__attribute__((always_inline)) inline void cross3(const double* a, const double* b, double* r) {
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}

/// y = S x for S symmetric stored as xx, xy, yy, xz, yz, zz.
__attribute__((always_inline)) inline void sym3(const double* s, const double* x, double* y) {
  y[0] = s[0] * x[0] + s[1] * x[1] + s[3] * x[2];
  y[1] = s[1] * x[0] + s[2] * x[1] + s[4] * x[2];
  y[2] = s[3] * x[0] + s[4] * x[1] + s[5] * x[2];
}

/// y = IC x for a composite inertia (m, c, I): (I xa + c x xl, m xl - c x xa).
__attribute__((always_inline)) inline void inertia_apply(const DerivativeComposite& C,
                                                         const double* x, double* y) {
  double t[3], cl[3], ca[3];
  sym3(C.I, x, t);
  cross3(C.c, x + 3, cl);
  cross3(C.c, x, ca);
  for (int r = 0; r < 3; ++r) y[r] = t[r] + cl[r], y[3 + r] = C.m * x[3 + r] - ca[r];
}

/// y = PC x = (T xa + xa x n, 2 xa x l).
__attribute__((always_inline)) inline void p_apply(const DerivativeComposite& C, const double* x,
                                                   double* y) {
  double t[3], xn[3], xl[3];
  sym3(C.T, x, t);
  cross3(x, C.h, xn);
  cross3(x, C.h + 3, xl);
  for (int r = 0; r < 3; ++r) y[r] = t[r] + xn[r], y[3 + r] = 2.0 * xl[r];
}

/// Lanes l >= first from `from`, the others from `to` (0 <= first < 8).
__attribute__((always_inline)) inline Lanes blend_lanes(const Lanes& from, const Lanes& to,
                                                        int first) {
#ifdef __AVX512F__
  const __mmask8 m = static_cast<__mmask8>(0xFFu << first);
  Lanes r;
  _mm512_storeu_pd(r.data(), _mm512_mask_blend_pd(m, _mm512_loadu_pd(to.data()),
                                                  _mm512_loadu_pd(from.data())));
  return r;
#else
  Lanes r = to;
  for (int l = first; l < 8; ++l) r[l] = from[l];
  return r;
#endif
}

/// p[0 .. rows) = x[0 .. rows) (rows <= 8).
__attribute__((always_inline)) inline void store_lanes(double* p, const Lanes& x, Eigen::Index rows) {
#ifdef __AVX512F__
  _mm512_mask_storeu_pd(p, static_cast<__mmask8>((1u << rows) - 1u), _mm512_loadu_pd(x.data()));
#else
  for (Eigen::Index l = 0; l < rows; ++l) p[l] = x[l];
#endif
}

/// What a body with kinematics x (pose, velocity, acceleration in base coordinates) and
/// parameters pi adds to its ancestors' composites: its inertia about the base origin, momentum,
/// force and T.
__attribute__((always_inline)) inline void body_terms(const DerivativeKinematics& x, const double* pi,
                                                      DerivativeComposite& C) {
  // Inertia about the base origin: c = m p + R h_b, I = R Ibar_b R^T + 2 (p . cr) 1 - cr p^T -
  // p cr^T + m ((p . p) 1 - p p^T), cr = R h_b.
  const double m = pi[0];
  const double* Ib = pi + 4;  // xx, xy, yy, xz, yz, zz
  const double Ibf[3][3] = {{Ib[0], Ib[1], Ib[3]}, {Ib[1], Ib[2], Ib[4]}, {Ib[3], Ib[4], Ib[5]}};
  double cr[3], B[3][3];
  for (int r = 0; r < 3; ++r) {
    cr[r] = x.R[r][0] * pi[1] + x.R[r][1] * pi[2] + x.R[r][2] * pi[3];
    for (int col = 0; col < 3; ++col)
      B[r][col] = x.R[r][0] * Ibf[0][col] + x.R[r][1] * Ibf[1][col] + x.R[r][2] * Ibf[2][col];
  }
  const double pc = x.p[0] * cr[0] + x.p[1] * cr[1] + x.p[2] * cr[2];
  const double pp = x.p[0] * x.p[0] + x.p[1] * x.p[1] + x.p[2] * x.p[2];
  static constexpr int kRow[6] = {0, 0, 1, 0, 1, 2}, kCol[6] = {0, 1, 1, 2, 2, 2};
  C.m = m;
  for (int k = 0; k < 3; ++k) C.c[k] = m * x.p[k] + cr[k];
  for (int e = 0; e < 6; ++e) {
    const int r = kRow[e], col = kCol[e];
    double I = B[r][0] * x.R[col][0] + B[r][1] * x.R[col][1] + B[r][2] * x.R[col][2];
    I -= cr[r] * x.p[col] + x.p[r] * cr[col] + m * x.p[r] * x.p[col];
    if (r == col) I += 2.0 * pc + m * pp;
    C.I[e] = I;
  }
  // Momentum h = I v, force f = I a + v x* h.
  double* n = C.h;
  double* l = C.h + 3;
  {
    double Iw[3], cv[3], wc[3];
    sym3(C.I, x.w, Iw);
    cross3(C.c, x.v, cv);
    cross3(x.w, C.c, wc);
    for (int k = 0; k < 3; ++k) n[k] = Iw[k] + cv[k], l[k] = m * x.v[k] + wc[k];
  }
  {
    double Ia[3], ca[3], calpha[3], wn[3], vl[3], wl[3];
    sym3(C.I, x.al, Ia);
    cross3(C.c, x.a0, ca);
    cross3(C.c, x.al, calpha);
    cross3(x.w, n, wn);
    cross3(x.v, l, vl);
    cross3(x.w, l, wl);
    for (int k = 0; k < 3; ++k) {
      C.f[k] = (Ia[k] + ca[k]) + (wn[k] + vl[k]);
      C.f[3 + k] = (m * x.a0[k] - calpha[k]) + wl[k];
    }
  }
  // T = K + K^T - c v^T - v c^T + 2 (v . c) 1 with K = [w]x I.
  {
    const double Ifull[3][3] = {{C.I[0], C.I[1], C.I[3]},
                                {C.I[1], C.I[2], C.I[4]},
                                {C.I[3], C.I[4], C.I[5]}};
    double K[3][3];
    for (int col = 0; col < 3; ++col) {
      const double ic[3] = {Ifull[0][col], Ifull[1][col], Ifull[2][col]};
      double wi[3];
      cross3(x.w, ic, wi);
      for (int r = 0; r < 3; ++r) K[r][col] = wi[r];
    }
    const double vc = x.v[0] * C.c[0] + x.v[1] * C.c[1] + x.v[2] * C.c[2];
    for (int e = 0; e < 6; ++e) {
      const int r = kRow[e], col = kCol[e];
      double T = (K[r][col] + K[col][r]) - (C.c[r] * x.v[col] + x.v[r] * C.c[col]);
      if (r == col) T += 2.0 * vc;
      C.T[e] = T;
    }
  }
}


/// One body of the forward pass: pose, axis, motion, u, w, and its own composite terms.
__attribute__((always_inline)) inline void forward_body(const JointModel& joint, const DerivativeKinematics& P,
                                                        double q, double c, double s, double qd,
                                                        double qdd, const double* pi,
                                                        DerivativeKinematics& x,
                                                        DerivativeJoint& J,
                                                        DerivativeComposite& C) {
  double z[3];
  detail::compose_joint_pose(joint, P.R, P.p, q, c, s, x.R, x.p, z);
  const bool revolute = joint.rotational();
  double* Sa = J.S;
  double* Sl = J.S + 3;
  if (revolute) {
    for (int k = 0; k < 3; ++k) Sa[k] = z[k];
    cross3(x.p, z, Sl);
  } else {
    for (int k = 0; k < 3; ++k) Sa[k] = 0.0, Sl[k] = z[k];
  }
  // u = S x v_p; v = v_p + S qd; a = a_p + S qdd - u qd; w = u x v_p - S x a_p.
  double t0[3], t1[3];
  cross3(Sa, P.w, J.u);
  cross3(Sa, P.v, t0);
  cross3(Sl, P.w, t1);
  for (int k = 0; k < 3; ++k) J.u[3 + k] = t0[k] + t1[k];
  const double* ua = J.u;
  const double* ul = J.u + 3;
  {
    double a[3], b2[3], c2[3], d[3], e[3];
    cross3(ua, P.w, a);
    cross3(Sa, P.al, b2);
    cross3(ua, P.v, c2);
    cross3(ul, P.w, d);
    cross3(Sa, P.a0, e);
    cross3(Sl, P.al, t0);
    for (int k = 0; k < 3; ++k) {
      J.w[k] = a[k] - b2[k];
      J.w[3 + k] = (c2[k] + d[k]) - (e[k] + t0[k]);
    }
  }
  for (int k = 0; k < 3; ++k) {
    x.w[k] = P.w[k] + Sa[k] * qd;
    x.v[k] = P.v[k] + Sl[k] * qd;
    x.al[k] = P.al[k] + Sa[k] * qdd - ua[k] * qd;
    x.a0[k] = P.a0[k] + Sl[k] * qdd - ul[k] * qd;
  }
  body_terms(x, pi, C);
}

/// Joint j of the backward pass (its composite complete): IC S, PC^T S, D, E.
__attribute__((always_inline)) inline void backward_joint(const DerivativeComposite& C,
                                                          DerivativeJoint& J, double* R2) {
  const double* S = J.S;
  inertia_apply(C, S, J.R1);
  {
    double t[3], ns[3], ls[3];
    sym3(C.T, S, t);
    cross3(C.h, S, ns);
    cross3(C.h + 3, S + 3, ls);
    for (int k = 0; k < 3; ++k) R2[k] = t[k] + ns[k] + 2.0 * ls[k];
  }
  double Iw[6], Pu[6], Iu[6], PS[6], sf[3], sl[3], saf[3];
  inertia_apply(C, J.w, Iw);
  p_apply(C, J.u, Pu);
  inertia_apply(C, J.u, Iu);
  p_apply(C, S, PS);
  cross3(S, C.f, sf);
  cross3(S + 3, C.f + 3, sl);
  cross3(S, C.f + 3, saf);
  for (int k = 0; k < 3; ++k) {
    J.D[k] = (sf[k] + sl[k]) + Iw[k] - Pu[k];
    J.D[3 + k] = saf[k] + Iw[3 + k] - Pu[3 + k];
  }
  for (int k = 0; k < 6; ++k) J.E[k] = PS[k] - 2.0 * Iu[k];
}

__attribute__((always_inline)) inline void add_composite(const DerivativeComposite& from,
                                                         DerivativeComposite& to) {
  const double* a = &from.m;
  double* b = &to.m;
  for (int e = 0; e < 28; ++e) b[e] += a[e];
}

/// The passes and the entries (kM: M(q; theta) into *M too). The base is fixed with the
/// acceleration -a_g, or (moving_base not null) has that motion: the root of a floating model,
/// with the subtree as `model`.
template <bool kM>
void rnea_derivatives_fast(const Model& model, Scratch& s, const double* q, const double* qd,
                           const double* qdd, const double* theta, Eigen::Ref<Eigen::MatrixXd>& dq,
                           Eigen::Ref<Eigen::MatrixXd>& dqd, Eigen::Ref<Eigen::MatrixXd>* M,
                           const DerivativeKinematics* moving_base = nullptr) {
  static_assert(sizeof(DerivativeComposite) == 28 * sizeof(double), "composite layout");
  const auto& bodies = model.bodies();
  const int nb = model.num_bodies();
  DerivativeScratch& d = s.derivatives;
  const Eigen::Index n = d.stride;
  double* cols = d.columns.data();
  double* colS = cols;            // 6 columns
  double* colR1 = cols + 6 * n;   // 6 columns
  double* colR2 = cols + 12 * n;  // 3 columns

  compute_joint_sines(model, s.sines, q);

  DerivativeKinematics base{};
  for (int k = 0; k < 3; ++k) base.R[k][k] = 1.0, base.a0[k] = -model.gravity()[k];
  if (moving_base) base = *moving_base;
  for (int i = 0; i < nb; ++i) {
    const Body& b = bodies[i];
    const JointModel& J = model.joint_model(i);
    const int v = J.idx_v();
    const DerivativeKinematics& P = b.parent >= 0 ? d.kinematics[b.parent] : base;
    forward_body(J, P, q[J.idx_q()], s.sines.cos[i], s.sines.sin[i], qd[v], qdd[v], theta + 10 * i,
                 d.kinematics[i], d.joint[i], d.composite[i]);
    for (int c = 0; c < 6; ++c) colS[c * n + i] = d.joint[i].S[c];
    d.last[i] = i;
  }
  for (int j = nb - 1; j >= 0; --j) {
    DerivativeJoint& J = d.joint[j];
    double R2[3];
    backward_joint(d.composite[j], J, R2);
    double torque = 0.0;  // S_j^T f_j of the subtree: the joint torque, as RNEA gives it
    for (int c = 0; c < 6; ++c) torque += J.S[c] * d.composite[j].f[c];
    d.tau[j] = torque;
    for (int c = 0; c < 6; ++c) colR1[c * n + j] = J.R1[c];
    for (int c = 0; c < 3; ++c) colR2[c * n + j] = R2[c];
    const int p = bodies[j].parent;
    if (p >= 0) {
      add_composite(d.composite[j], d.composite[p]);
      d.last[p] = std::max(d.last[p], d.last[j]);
    }
  }

  if (model.is_chain()) {
    // Every entry is written: rows j >= k from the composites of j, rows j < k from those of k,
    // eight rows at a time (the padding rows of the columns are zero and are not stored).
    for (int k = 0; k < nb; ++k) {
      const DerivativeJoint& J = d.joint[k];
      double* cq = dq.col(k).data();
      double* cqd = dqd.col(k).data();
      double* cm = kM ? M->col(k).data() : nullptr;
      for (Eigen::Index j0 = 0; j0 < nb; j0 += 8) {
        Lanes aq, aqd, am, bq, bqd, bm;
        const bool below = j0 + 7 >= k, above = j0 < k;
        if (below) {
          aq = Lanes::Zero(), aqd = Lanes::Zero(), am = Lanes::Zero();
          for (int c = 0; c < 6; ++c) {
            const Lanes r1 = Eigen::Map<const Lanes>(colR1 + c * n + j0);
            aq += r1 * J.w[c];
            aqd -= r1 * (2.0 * J.u[c]);
            if (kM) am += r1 * J.S[c];
          }
          for (int c = 0; c < 3; ++c) {
            const Lanes r2 = Eigen::Map<const Lanes>(colR2 + c * n + j0);
            aq -= r2 * J.u[c];
            aqd += r2 * J.S[c];
          }
        }
        if (above) {
          bq = Lanes::Zero(), bqd = Lanes::Zero(), bm = Lanes::Zero();
          for (int c = 0; c < 6; ++c) {
            const Lanes sc = Eigen::Map<const Lanes>(colS + c * n + j0);
            bq += sc * J.D[c];
            bqd += sc * J.E[c];
            if (kM) bm += sc * J.R1[c];
          }
        }
        if (below && above) {
          const int first = static_cast<int>(k - j0);
          aq = blend_lanes(aq, bq, first);
          aqd = blend_lanes(aqd, bqd, first);
          if (kM) am = blend_lanes(am, bm, first);
        } else if (above) {
          aq = bq, aqd = bqd;
          if (kM) am = bm;
        }
        const Eigen::Index rows = std::min<Eigen::Index>(8, nb - j0);
        if (rows == 8) {
          Eigen::Map<Lanes>(cq + j0) = aq;
          Eigen::Map<Lanes>(cqd + j0) = aqd;
          if (kM) Eigen::Map<Lanes>(cm + j0) = am;
        } else {
          store_lanes(cq + j0, aq, rows);
          store_lanes(cqd + j0, aqd, rows);
          if (kM) store_lanes(cm + j0, am, rows);
        }
      }
    }
    return;
  }

  // Trees: the rows of subtree(k), then the ancestors of k; the rest is zero.
  dq.setZero();
  dqd.setZero();
  if (kM) M->setZero();
  for (int k = 0; k < nb; ++k) {
    const DerivativeJoint& J = d.joint[k];
    double* cq = dq.col(k).data();
    double* cqd = dqd.col(k).data();
    double* cm = kM ? M->col(k).data() : nullptr;
    const int last = d.last[k];
    for (int j = k; j <= last; ++j) {
      double a = 0, b = 0, mm = 0;
      for (int c = 0; c < 6; ++c) {
        const double r1 = colR1[c * n + j];
        a += r1 * J.w[c];
        b -= r1 * (2.0 * J.u[c]);
        if (kM) mm += r1 * J.S[c];
      }
      for (int c = 0; c < 3; ++c) {
        const double r2 = colR2[c * n + j];
        a -= r2 * J.u[c];
        b += r2 * J.S[c];
      }
      cq[j] = a;
      cqd[j] = b;
      if (kM) cm[j] = mm;
    }
    for (int j = bodies[k].parent; j >= 0; j = bodies[j].parent) {
      double a = 0, b = 0, mm = 0;
      for (int c = 0; c < 6; ++c) {
        const double sc = colS[c * n + j];
        a += sc * J.D[c];
        b += sc * J.E[c];
        if (kM) mm += sc * J.R1[c];
      }
      cq[j] = a;
      cqd[j] = b;
      if (kM) cm[j] = mm;
    }
  }
}

// A floating root over single-coordinate joints (Model::floating_base_subtree()). In the inertial
// frame that coincides with the root's frame at this instant, the root's velocity is its body
// twist and its acceleration the twist's rate, so the subtree runs the fast pass above with the
// root as a moving base (acceleration qdd_root - a_g in root coordinates). A change of the root
// along its coordinate r (integrate: T exp(e_r h)) moves everything rigidly by S_r = e_r with the
// world, at rest, as its parent: u_r = 0 and w_r = -e_r x a_world, so only gravity turns (the
// linear coordinates give zero columns). In the qd derivatives the root's own coordinates take
// u_r = e_r x (v_world + v_root) / 2 = e_r x v_root / 2 (docs/algorithms.md §3.5, "Spherical and
// floating joints"). The six root coordinates are ancestors of every joint of the subtree, so
//   root rows, column k of the subtree:  D_k, E_k and IC_k S_k (all six components);
//   rows j of the subtree, root column r: R1_j . w_r, R2_j . e_r - 2 R1_j . u_r, (R1_j)_r;
//   the root's 6 x 6 block:               IC w_r, PC e_r - 2 IC u_r, IC e_r,
// with IC and PC the composites of the whole tree (the root body's own terms added to those of
// its children's subtrees).
template <bool kM>
void floating_base_rnea_derivatives(const Model& model, Scratch& s, const double* q, const double* qd,
                                    const double* qdd, const double* theta,
                                    Eigen::Ref<Eigen::MatrixXd>& dq, Eigen::Ref<Eigen::MatrixXd>& dqd,
                                    Eigen::Ref<Eigen::MatrixXd>* M, double* tau) {
  const Model& sub = *model.floating_base_subtree();
  const int n = sub.nv();
  DerivativeScratch& d = s.derivatives;
  const Motion a_world = model.joint_model(0).transform(q).apply(base_acceleration(model));
  DerivativeKinematics root{};
  for (int k = 0; k < 3; ++k) {
    root.R[k][k] = 1.0;
    root.w[k] = qd[k], root.v[k] = qd[3 + k];
    root.al[k] = qdd[k] + a_world.angular[k];
    root.a0[k] = qdd[3 + k] + a_world.linear[k];
  }
  Eigen::Ref<Eigen::MatrixXd> dq_sub = dq.bottomRightCorner(n, n), dqd_sub = dqd.bottomRightCorner(n, n);
  if constexpr (kM) {
    Eigen::Ref<Eigen::MatrixXd> M_sub = M->bottomRightCorner(n, n);
    rnea_derivatives_fast<true>(sub, s, q + 7, qd + 6, qdd + 6, theta + 10, dq_sub, dqd_sub, &M_sub, &root);
  } else {
    rnea_derivatives_fast<false>(sub, s, q + 7, qd + 6, qdd + 6, theta + 10, dq_sub, dqd_sub, nullptr, &root);
  }
  DerivativeComposite C;  // of the whole tree
  body_terms(root, theta, C);
  for (int c = 0; c < n; ++c)
    if (sub.parents()[c] < 0) add_composite(d.composite[c], C);
  for (int k = 0; k < n; ++k) {
    const DerivativeJoint& J = d.joint[k];
    for (int r = 0; r < 6; ++r) {
      dq(r, 6 + k) = J.D[r];
      dqd(r, 6 + k) = J.E[r];
      if constexpr (kM) (*M)(r, 6 + k) = J.R1[r];
    }
  }
  const double* colR2 = d.columns.data() + 12 * d.stride;  // PC_j^T S_j, angular part
  for (int r = 0; r < 6; ++r) {
    double e[6] = {}, w[6] = {}, u[6] = {};
    e[r] = 1.0;
    const double* axis = e + (r < 3 ? 0 : 3);
    if (r < 3) {
      double t[3];
      cross3(axis, a_world.linear.data(), t);
      for (int k = 0; k < 3; ++k) w[3 + k] = -t[k];
      cross3(axis, root.w, u);
      cross3(axis, root.v, u + 3);
    } else {
      cross3(axis, root.w, u + 3);
    }
    for (double& x : u) x *= 0.5;
    for (int j = 0; j < n; ++j) {
      const double* R1 = d.joint[j].R1;
      double a = 0.0, b = r < 3 ? colR2[r * d.stride + j] : 0.0;
      for (int c = 0; c < 6; ++c) a += R1[c] * w[c], b -= 2.0 * R1[c] * u[c];
      dq(6 + j, r) = a;
      dqd(6 + j, r) = b;
      if constexpr (kM) (*M)(6 + j, r) = R1[r];
    }
    double Iw[6], Pe[6], Iu[6], Ie[6];
    inertia_apply(C, w, Iw);
    p_apply(C, e, Pe);
    inertia_apply(C, u, Iu);
    inertia_apply(C, e, Ie);
    for (int k = 0; k < 6; ++k) {
      dq(k, r) = Iw[k];
      dqd(k, r) = Pe[k] - 2.0 * Iu[k];
      if constexpr (kM) (*M)(k, r) = Ie[k];
    }
  }
  if (tau) {
    for (int k = 0; k < 6; ++k) tau[k] = C.f[k];
    for (int j = 0; j < n; ++j) tau[6 + j] = d.tau[j];
  }
}

}  // namespace

/// The argument checks both entry points share (theta is checked by the caller).
void check_state_and_outputs(const char* fn, const Model& model, Workspace& ws, const VectorRef& q,
                             const VectorRef& qd, const VectorRef& qdd,
                             const Eigen::Ref<Eigen::MatrixXd>& dq,
                             const Eigen::Ref<Eigen::MatrixXd>& dqd) {
  check_workspace_any_joints(fn, model, ws);
  check_q(fn, q, model, ws);
  check_v(fn, "qd", qd, model, ws);
  check_v(fn, "qdd", qdd, model, ws);
  check_output(fn, "dtau_dq", dq.rows(), dq.cols(), model.nv(), model.nv(), model);
  check_output(fn, "dtau_dqd", dqd.rows(), dqd.cols(), model.nv(), model.nv(), model);
}

/// The fast pass (on the subtree of a floating root over single-coordinate joints too), or the
/// multi-coordinate one for other models with Spherical or Floating joints.
void rnea_derivatives(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& qdd, const double* theta, Eigen::Ref<Eigen::MatrixXd> dq,
                      Eigen::Ref<Eigen::MatrixXd> dqd, Eigen::Ref<Eigen::MatrixXd>* M, double* tau) {
  if (model.floating_base_subtree()) {
    if (M)
      floating_base_rnea_derivatives<true>(model, s, q.data(), qd.data(), qdd.data(), theta, dq, dqd, M, tau);
    else
      floating_base_rnea_derivatives<false>(model, s, q.data(), qd.data(), qdd.data(), theta, dq, dqd, M, tau);
    return;
  }
  if (model.has_multi_dof_joints()) {
    multi_dof_rnea_derivatives(model, s, q.data(), qd.data(), qdd.data(), theta, dq, dqd, M, tau);
    return;
  }
  if (M)
    rnea_derivatives_fast<true>(model, s, q.data(), qd.data(), qdd.data(), theta, dq, dqd, M);
  else
    rnea_derivatives_fast<false>(model, s, q.data(), qd.data(), qdd.data(), theta, dq, dqd, M);
  if (tau) {
    // The fast pass leaves the torque per body; each body has one coordinate, at idx_v.
    const Eigen::VectorXd& body_torque = s.derivatives.tau;
    for (int j = 0; j < model.num_bodies(); ++j) tau[model.joint_model(j).idx_v()] = body_torque[j];
  }
}

}  // namespace detail

void inverse_dynamics_derivatives(const Model& model, Workspace& ws, const VectorRef& q,
                                  const VectorRef& qd, const VectorRef& qdd, const VectorRef& theta,
                                  Eigen::Ref<Eigen::MatrixXd> dtau_dq,
                                  Eigen::Ref<Eigen::MatrixXd> dtau_dqd) {
  const char* fn = "inverse_dynamics_derivatives";
  detail::check_state_and_outputs(fn, model, ws, q, qd, qdd, dtau_dq, dtau_dqd);
  detail::check_theta(fn, theta, model, ws);
  detail::rnea_derivatives(model, ws.scratch(), q, qd, qdd, theta.data(), dtau_dq, dtau_dqd, nullptr,
                           nullptr);
}

void inverse_dynamics_derivatives(const Model& model, Workspace& ws, const VectorRef& q,
                                  const VectorRef& qd, const VectorRef& qdd,
                                  Eigen::Ref<Eigen::MatrixXd> dtau_dq,
                                  Eigen::Ref<Eigen::MatrixXd> dtau_dqd) {
  inverse_dynamics_derivatives(model, ws, q, qd, qdd, model.parameters(), dtau_dq, dtau_dqd);
}

}  // namespace ardl
