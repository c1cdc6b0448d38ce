// The analytical inverse-dynamics derivatives (Carpentier & Mansard 2018) over joints with any
// number of coordinates, in base coordinates: the equations of dynamics_derivatives.cpp, one
// column per velocity coordinate instead of one per body.
//
// A change along coordinate k of body b's joint (the tangent direction of integrate():
// R exp(e_k h) for a spherical joint, T exp(e_k h) for a floating one) moves b and its subtree
// rigidly by the base-coordinates twist S_k h, and with them the axes of b's own joint, while
// the body-frame joint velocities stay. So the single-coordinate equations hold column by
// column, with two points that a single coordinate hides (S_k x S_k = 0 there):
// - u_k = S_k x v_p and w_k = u_k x v_p - S_k x a_p take v_p and a_p of b's parent p, not of b;
// - in the qd derivatives u_k becomes S_k x (v_p + v_b) / 2: the bias acceleration of b is
//   v_p x (S_b qd_b), whose derivative along qd_k is -u_k where the single-coordinate form
//   S_k x v_b - 2 u_k would add S_k x (S_b qd_b).
// And "k = j or an ancestor of j" becomes "b is j's body or an ancestor of it": the axes of b's
// own joint move with a change of any of its coordinates. Textbook form (Eigen spatial types,
// one 6 x 6 P per body), O(nv d) entries.
#include <algorithm>

#include "common.hpp"
#include "dynamics_derivatives_reference.hpp"
#include "multi_dof_dynamics.hpp"

namespace ardl::detail {

void multi_dof_rnea_derivatives(const Model& model, Scratch& s, const double* q, const double* qd,
                                const double* qdd, const double* theta,
                                Eigen::Ref<Eigen::MatrixXd> dq, Eigen::Ref<Eigen::MatrixXd> dqd,
                                Eigen::Ref<Eigen::MatrixXd>* M, double* tau) {
  const int nb = model.num_bodies();
  const auto& parents = model.parents();
  DerivativeScratch& d = s.derivatives;
  const Motion a0 = base_acceleration(model);
  double* IC = s.composite.data();

  // Forward pass: poses, velocities and accelerations in base coordinates, the columns S_k, u_k,
  // the mean form of u_k and w_k, each body's force and P.
  for (int i = 0; i < nb; ++i) {
    const JointModel& J = model.joint_model(i);
    const int p = parents[i], n = J.nv(), iv = J.idx_v();
    s.X[i] = J.transform(q);
    s.Xw[i] = p >= 0 ? s.X[i] * s.Xw[p] : s.X[i];
    MultiDofBody& B = s.multi_dof[i];
    const JointSubspace S = J.subspace();
    const Motion vp = p >= 0 ? d.v[p] : Motion{};
    const Motion ap = p >= 0 ? d.a[p] : a0;
    B.Sw.resize(6, n);
    Motion vJ{}, aJ{};
    for (int c = 0; c < n; ++c) {
      const Motion Sk = s.Xw[i].apply_inverse(Motion::from_vector(S.col(c)));
      B.Sw.col(c) = Sk.vector();
      vJ += Sk * qd[iv + c];
      aJ += Sk * qdd[iv + c];
    }
    d.v[i] = vp + vJ;
    d.a[i] = ap + aJ + cross(vp, vJ);
    const Motion v_mean = vp + vJ * 0.5;
    B.U.resize(6, n);
    B.U_mean.resize(6, n);
    B.W.resize(6, n);
    for (int c = 0; c < n; ++c) {
      const Motion Sk = Motion::from_vector(B.Sw.col(c));
      const Motion u = cross(Sk, vp);
      B.U.col(c) = u.vector();
      B.U_mean.col(c) = cross(Sk, v_mean).vector();
      B.W.col(c) = (cross(u, vp) - cross(Sk, ap)).vector();
    }
    double* pw = IC + 10 * i;
    inertia_to_parent(s.Xw[i], theta + 10 * i, pw);
    const Force h = inertia_times(pw, d.v[i]);
    s.f[i] = inertia_times(pw, d.a[i]) + cross(d.v[i], h);
    d.P[i] = coriolis_body_matrix(pw, d.v[i], h);
  }

  // Backward pass: composites (IC, PC, F) and per column IC S, PC^T S, D and E; the torque.
  for (int j = nb - 1; j >= 0; --j) {
    const JointModel& J = model.joint_model(j);
    const int n = J.nv();
    MultiDofBody& B = s.multi_dof[j];
    const double* ic = IC + 10 * j;
    const Matrix6d& PC = d.P[j];
    B.R1.resize(6, n);
    B.R2.resize(6, n);
    B.D.resize(6, n);
    B.E.resize(6, n);
    for (int c = 0; c < n; ++c) {
      const Motion Sk = Motion::from_vector(B.Sw.col(c));
      const Motion w = Motion::from_vector(B.W.col(c));
      const Motion u_mean = Motion::from_vector(B.U_mean.col(c));
      B.R1.col(c) = inertia_times(ic, Sk).vector();
      B.R2.col(c) = PC.transpose() * B.Sw.col(c);
      B.D.col(c) = (cross(Sk, s.f[j]) + inertia_times(ic, w)).vector() - PC * B.U.col(c);
      B.E.col(c) = PC * B.Sw.col(c) - 2.0 * inertia_times(ic, u_mean).vector();
      if (tau) tau[J.idx_v() + c] = B.Sw.col(c).dot(s.f[j].vector());
    }
    const int p = parents[j];
    if (p >= 0) {
      for (int e = 0; e < 10; ++e) IC[10 * p + e] += ic[e];
      d.P[p] += PC;
      s.f[p] += s.f[j];
    }
  }

  // Entries: column k (body b) against the rows of b's subtree (b's own joint included), then
  // against the rows of b's ancestors.
  dq.setZero();
  dqd.setZero();
  if (M) M->setZero();
  const auto& ends = model.subtree_ends();
  for (int b = 0; b < nb; ++b) {
    const JointModel& Jb = model.joint_model(b);
    const MultiDofBody& Bb = s.multi_dof[b];
    for (int ck = 0; ck < Jb.nv(); ++ck) {
      const int k = Jb.idx_v() + ck;
      for (int j = b; j < ends[b]; ++j) {
        const JointModel& Jj = model.joint_model(j);
        const MultiDofBody& Bj = s.multi_dof[j];
        for (int cj = 0; cj < Jj.nv(); ++cj) {
          const int r = Jj.idx_v() + cj;
          dq(r, k) = Bj.R1.col(cj).dot(Bb.W.col(ck)) - Bj.R2.col(cj).dot(Bb.U.col(ck));
          dqd(r, k) = Bj.R2.col(cj).dot(Bb.Sw.col(ck)) - 2.0 * Bj.R1.col(cj).dot(Bb.U_mean.col(ck));
          if (M) (*M)(r, k) = Bj.R1.col(cj).dot(Bb.Sw.col(ck));
        }
      }
      for (int j = parents[b]; j >= 0; j = parents[j]) {
        const JointModel& Jj = model.joint_model(j);
        const MultiDofBody& Bj = s.multi_dof[j];
        for (int cj = 0; cj < Jj.nv(); ++cj) {
          const int r = Jj.idx_v() + cj;
          dq(r, k) = Bj.Sw.col(cj).dot(Bb.D.col(ck));
          dqd(r, k) = Bj.Sw.col(cj).dot(Bb.E.col(ck));
          if (M) (*M)(r, k) = Bj.Sw.col(cj).dot(Bb.R1.col(ck));
        }
      }
    }
  }
}

}  // namespace ardl::detail
