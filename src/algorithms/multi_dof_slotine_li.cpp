// The Slotine-Li forms over joints with any number of coordinates (docs/algorithms.md §3.2-§3.4):
// the torques M qdd_r + C(q, qd) qd_r + g with the Christoffel C, the regressor Y_SL whose
// inertial columns give them, its product Y_SL^T s, and the Christoffel C itself. S_i is constant
// in body coordinates for every joint kind, so the joint's own velocity product is v_i x S_i.
// Eigen spatial types throughout, for the models the fast passes do not take.
#include <Eigen/Core>

#include "common.hpp"
#include "multi_dof_dynamics.hpp"

namespace ardl::detail {

namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using ForceBlock = Eigen::Matrix<double, 6, 10>;
using Segment = Eigen::Map<const Eigen::VectorXd>;

Motion motion_of(const Vector6d& x) { return Motion::from_vector(x); }

/// A(v) with I v = A(v) pi for the 10 parameters pi = [m, h, Ixx, Ixy, Iyy, Ixz, Iyz, Izz] about
/// the body origin (h = m c): I v = [I_o w + h x v_o; m v_o + w x h].
ForceBlock inertia_times_matrix(const Motion& v) {
  const Eigen::Vector3d& w = v.angular;
  const Eigen::Vector3d& o = v.linear;
  ForceBlock A = ForceBlock::Zero();
  A.block<3, 1>(3, 0) = o;
  A.block<3, 3>(0, 1) = -skew(o);
  A.block<3, 3>(3, 1) = skew(w);
  A(0, 4) = w.x();
  A(0, 5) = w.y(), A(1, 5) = w.x();
  A(1, 6) = w.y();
  A(0, 7) = w.z(), A(2, 7) = w.x();
  A(1, 8) = w.z(), A(2, 8) = w.y();
  A(2, 9) = w.z();
  return A;
}

/// v x* applied to each force column of F.
template <class Columns>
void add_force_cross(const Motion& v, const Columns& F, double scale, ForceBlock& out) {
  for (Eigen::Index c = 0; c < F.cols(); ++c)
    out.col(c) += scale * cross(v, Force::from_vector(F.col(c))).vector();
}


/// The forward pass: s.v (actual velocity), s.w (reference velocity), s.a (alpha, from the base
/// acceleration -a_g), and with u_coordinates the virtual velocity u_i = X_i u_parent + S_i s_i in
/// s.Sd. Also s.X and s.multi_dof[i].S.
void slotine_li_forward(const Model& model, Scratch& s, const double* q, const double* qd,
                        const double* qd_r, const double* qdd_r, const double* u_coordinates) {
  const Motion a0 = base_acceleration(model);
  for (int i = 0; i < model.num_bodies(); ++i) {
    const JointModel& J = model.joint_model(i);
    const int p = model.parents()[i];
    s.X[i] = J.transform(q);
    s.multi_dof[i].S = J.subspace();
    const Motion vJ = J.velocity(qd), wJ = J.velocity(qd_r);
    s.v[i] = p >= 0 ? s.X[i].apply(s.v[p]) + vJ : vJ;
    s.w[i] = p >= 0 ? s.X[i].apply(s.w[p]) + wJ : wJ;
    s.a[i] = s.X[i].apply(p >= 0 ? s.a[p] : a0) + J.velocity(qdd_r) + cross(s.v[i], wJ);
    if (u_coordinates) {
      const Motion uJ = J.velocity(u_coordinates);
      s.Sd[i] = p >= 0 ? s.X[i].apply(s.Sd[p]) + uJ : uJ;
    }
  }
}

/// The 6 x 6 matrix of w -> w x* h (h = [n; f]): [-[n]x, -[f]x; -[f]x, 0].
Matrix6d bar_force_cross(const Force& h) {
  Matrix6d B = Matrix6d::Zero();
  B.topLeftCorner<3, 3>() = -skew(h.angular);
  B.topRightCorner<3, 3>() = -skew(h.linear);
  B.bottomLeftCorner<3, 3>() = -skew(h.linear);
  return B;
}

/// The motion cross-product matrix (v x) = [[w]x, 0; [v_o]x, [w]x].
Matrix6d motion_cross(const Motion& v) {
  Matrix6d X = Matrix6d::Zero();
  X.topLeftCorner<3, 3>() = skew(v.angular);
  X.bottomLeftCorner<3, 3>() = skew(v.linear);
  X.bottomRightCorner<3, 3>() = skew(v.angular);
  return X;
}

/// v x applied to each motion column of S.
JointSubspace motion_cross_columns(const Motion& v, const JointSubspace& S) {
  JointSubspace out(6, S.cols());
  for (Eigen::Index c = 0; c < S.cols(); ++c) out.col(c) = cross(v, motion_of(S.col(c))).vector();
  return out;
}

/// The velocity pass: s.X, s.multi_dof[i].S and the body velocities s.v at (q, qd).
void velocity_pass(const Model& model, Scratch& s, const double* q, const double* qd) {
  for (int i = 0; i < model.num_bodies(); ++i) {
    const JointModel& J = model.joint_model(i);
    const int p = model.parents()[i];
    s.X[i] = J.transform(q);
    s.multi_dof[i].S = J.subspace();
    const Motion vJ = J.velocity(qd);
    s.v[i] = p >= 0 ? s.X[i].apply(s.v[p]) + vJ : vJ;
  }
}

}  // namespace

Eigen::Matrix<double, 6, 10> slotine_li_force_block(const Motion& v, const Motion& w,
                                                    const Motion& alpha) {
  ForceBlock K = inertia_times_matrix(alpha) - 0.5 * inertia_times_matrix(cross(v, w));
  add_force_cross(v, inertia_times_matrix(w), 0.5, K);
  add_force_cross(w, inertia_times_matrix(v), 0.5, K);
  return K;
}

void multi_dof_slotine_li(const Model& model, Scratch& s, const double* q, const double* qd,
                          const double* qd_r, const double* qdd_r, const double* theta, double* tau,
                          const double* u, double* ys) {
  const int nb = model.num_bodies();
  slotine_li_forward(model, s, q, qd, qd_r, qdd_r, u);
  for (int i = 0; i < nb; ++i) {
    if (ys) {
      const ForceBlock K = slotine_li_force_block(s.v[i], s.w[i], s.a[i]);
      Eigen::Map<Eigen::Matrix<double, 10, 1>>(ys + 10 * i).noalias() = K.transpose() * s.Sd[i].vector();
    }
    if (tau) {
      // f = I alpha + [v x* (I w) - I (v x w) + w x* (I v)] / 2.
      const double* pi = theta + 10 * i;
      const Force Iw = inertia_times(pi, s.w[i]), Iv = inertia_times(pi, s.v[i]);
      s.f[i] = inertia_times(pi, s.a[i]) +
               (cross(s.v[i], Iw) - inertia_times(pi, cross(s.v[i], s.w[i])) + cross(s.w[i], Iv)) * 0.5;
    }
  }
  if (tau) multi_dof_backward_pass(model, s, tau);
}

void multi_dof_slotine_li_regressor(const Model& model, Scratch& s, const double* q,
                                    const double* qd, const double* qd_r, const double* qdd_r,
                                    Eigen::Ref<Eigen::MatrixXd> Y) {
  slotine_li_forward(model, s, q, qd, qd_r, qdd_r, nullptr);
  Y.leftCols(model.num_parameters()).setZero();
  for (int i = 0; i < model.num_bodies(); ++i) {
    // Body i's block in the rows of joint j (i or an ancestor): S_j^T jX_i^* K_i.
    ForceBlock F = slotine_li_force_block(s.v[i], s.w[i], s.a[i]);
    for (int j = i; j >= 0; j = model.parents()[j]) {
      const JointModel& J = model.joint_model(j);
      Y.block(J.idx_v(), 10 * i, J.nv(), 10).noalias() = s.multi_dof[j].S.transpose() * F;
      forces_to_parent(s.X[j], F);
    }
  }
}

void multi_dof_coriolis_transpose_times_velocity(const Model& model, Scratch& s, const double* q,
                                                 const double* qd, const double* theta,
                                                 double* out) {
  const int nb = model.num_bodies();
  velocity_pass(model, s, q, qd);
  for (int i = 0; i < nb; ++i) s.f[i] = inertia_times(theta + 10 * i, s.v[i]);
  for (int i = nb - 1; i >= 0; --i) {
    const JointModel& J = model.joint_model(i);
    const JointSubspace Sd = motion_cross_columns(s.v[i], s.multi_dof[i].S);
    Eigen::Map<Eigen::VectorXd>(out + J.idx_v(), J.nv()).noalias() = Sd.transpose() * s.f[i].vector();
    const int p = model.parents()[i];
    if (p >= 0) s.f[p] += s.X[i].apply_transpose(s.f[i]);
  }
}

void multi_dof_momentum_and_gravity_regressors(const Model& model, Scratch& s, const double* q,
                                               const double* qd, Eigen::Ref<Eigen::MatrixXd> Y1,
                                               Eigen::Ref<Eigen::MatrixXd> Yg,
                                               Eigen::Ref<Eigen::MatrixXd> Y3, const int* columns) {
  const int nb = model.num_bodies();
  const Motion a0 = base_acceleration(model);
  velocity_pass(model, s, q, qd);
  for (int i = 0; i < nb; ++i) {  // s.a: the base's acceleration -a_g seen in body i
    const int p = model.parents()[i];
    s.a[i] = s.X[i].apply(p >= 0 ? s.a[p] : a0);
  }
  for (int i = 0; i < nb; ++i) {
    // Body i's momentum I v_i = F pi_i and gravity force I (-a_g) = G pi_i, carried to joint j
    // (i or an ancestor): rows S_j^T F, S_j^T G and (v_j x S_j)^T F.
    ForceBlock F = inertia_times_matrix(s.v[i]), G = inertia_times_matrix(s.a[i]);
    for (int j = i; j >= 0; j = model.parents()[j]) {
      const JointModel& J = model.joint_model(j);
      const JointSubspace& S = s.multi_dof[j].S;
      const JointSubspace Sd = motion_cross_columns(s.v[j], S);
      for (int c = 0; c < 10; ++c) {
        const int column = columns ? columns[10 * i + c] : 10 * i + c;
        if (column < 0) continue;
        Y1.col(column).segment(J.idx_v(), J.nv()).noalias() = S.transpose() * F.col(c);
        Yg.col(column).segment(J.idx_v(), J.nv()).noalias() = S.transpose() * G.col(c);
        Y3.col(column).segment(J.idx_v(), J.nv()).noalias() = Sd.transpose() * F.col(c);
      }
      forces_to_parent(s.X[j], F);
      forces_to_parent(s.X[j], G);
    }
  }
}

void multi_dof_coriolis_matrix(const Model& model, Scratch& s, const double* q, const double* qd,
                               const double* theta, Eigen::Ref<Eigen::MatrixXd> C) {
  const int nb = model.num_bodies();
  C.setZero();
  velocity_pass(model, s, q, qd);
  for (int i = 0; i < nb; ++i) {
    // IC_i starts at I_i (s.IA), BC_i at B(I_i, v_i) = [(v x*) I - I (v x) + (I v) bar x*] / 2.
    const Matrix6d I = spatial_inertia_matrix(Segment(theta + 10 * i, 10));
    const Force Iv = inertia_times(theta + 10 * i, s.v[i]);
    const Matrix6d vx = motion_cross(s.v[i]);
    s.IA[i] = I;
    s.derivatives.P[i] = 0.5 * (-vx.transpose() * I - I * vx + bar_force_cross(Iv));
  }
  for (int j = nb - 1; j >= 0; --j) {
    const JointModel& Jj = model.joint_model(j);
    const JointSubspace& Sj = s.multi_dof[j].S;
    const JointSubspace Sdj = motion_cross_columns(s.v[j], Sj);
    JointSubspace f1 = s.IA[j] * Sdj + s.derivatives.P[j] * Sj;
    JointSubspace f2 = s.IA[j] * Sj;
    JointSubspace f3 = s.derivatives.P[j].transpose() * Sj;
    C.block(Jj.idx_v(), Jj.idx_v(), Jj.nv(), Jj.nv()).noalias() = Sj.transpose() * f1;
    for (int k = j; model.parents()[k] >= 0;) {
      forces_to_parent(s.X[k], f1);
      forces_to_parent(s.X[k], f2);
      forces_to_parent(s.X[k], f3);
      k = model.parents()[k];
      const JointModel& Ji = model.joint_model(k);
      const JointSubspace& Si = s.multi_dof[k].S;
      const JointSubspace Sdi = motion_cross_columns(s.v[k], Si);
      C.block(Ji.idx_v(), Jj.idx_v(), Ji.nv(), Jj.nv()).noalias() = Si.transpose() * f1;
      auto Cji = C.block(Jj.idx_v(), Ji.idx_v(), Jj.nv(), Ji.nv());
      Cji.noalias() = f2.transpose() * Sdi;
      Cji.noalias() += f3.transpose() * Si;
    }
    const int p = model.parents()[j];
    if (p < 0) continue;
    const Matrix6d X = s.X[j].matrix();
    add_symmetric_congruence(s.X[j], s.IA[j], s.IA[p]);
    s.derivatives.P[p].noalias() += X.transpose() * s.derivatives.P[j] * X;
  }
}

}  // namespace ardl::detail
