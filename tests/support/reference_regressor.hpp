// The inverse-dynamics regressor in its textbook form (Atkeson, An & Hollerbach 1986; Featherstone
// 2008 §9.4), body frames and 6 x 6 matrices throughout: the plain reference the library's
// base-frame regressor is compared with entry by entry. Independent of the library's kinematics:
// joint rotations come from Eigen::AngleAxisd, transforms are formed as matrices.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ardl/model/model.hpp"

namespace ardl::test {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Block = Eigen::Matrix<double, 6, 10>;

inline Eigen::Matrix3d skew(const Eigen::Vector3d& x) {
  Eigen::Matrix3d s;
  s << 0, -x.z(), x.y(), x.z(), 0, -x.x(), -x.y(), x.x(), 0;
  return s;
}

/// B_X_A as a motion transform [E 0; -E [r]x E] for B's axes E (A to B) and origin r (in A).
inline Matrix6 motion_transform(const Eigen::Matrix3d& E, const Eigen::Vector3d& r) {
  Matrix6 X = Matrix6::Zero();
  X.topLeftCorner<3, 3>() = E;
  X.bottomRightCorner<3, 3>() = E;
  X.bottomLeftCorner<3, 3>() = -E * skew(r);
  return X;
}

/// Forward step: the transform from the parent body to body i at q_i and the joint axis S_i.
inline void joint_step(const Body& b, double qi, Matrix6& X, Vector6& S) {
  const Eigen::Matrix3d& ET = b.joint_placement.rotation;
  const Eigen::Vector3d& rT = b.joint_placement.translation;
  S.setZero();
  if (b.joint_type == JointType::Prismatic) {
    X = motion_transform(ET, rT + ET.transpose() * (qi * b.axis));
    S.tail<3>() = b.axis;
  } else {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(qi, b.axis).toRotationMatrix();
    X = motion_transform(R.transpose() * ET, rT);
    S.head<3>() = b.axis;
  }
}

/// A(v) with I v = A(v) pi for the 10 parameters pi = [m, h, Ixx, Ixy, Iyy, Ixz, Iyz, Izz]
/// (rotational inertia about the frame origin, h = m c): I v = [I_o w + h x v_o; m v_o + w x h].
inline Block inertia_times_matrix(const Vector6& v) {
  const Eigen::Vector3d w = v.head<3>(), vo = v.tail<3>();
  Block A = Block::Zero();
  A.block<3, 1>(3, 0) = vo;
  A.block<3, 3>(0, 1) = -skew(vo);
  A.block<3, 3>(3, 1) = skew(w);
  A(0, 4) = w.x();                   // Ixx
  A(0, 5) = w.y(), A(1, 5) = w.x();  // Ixy
  A(1, 6) = w.y();                   // Iyy
  A(0, 7) = w.z(), A(2, 7) = w.x();  // Ixz
  A(1, 8) = w.z(), A(2, 8) = w.y();  // Iyz
  A(2, 9) = w.z();                   // Izz
  return A;
}

/// v x* for a motion v = [w; v_o]: [[w]x [v_o]x; 0 [w]x].
inline Matrix6 force_cross(const Vector6& v) {
  Matrix6 c = Matrix6::Zero();
  c.topLeftCorner<3, 3>() = skew(v.head<3>());
  c.topRightCorner<3, 3>() = skew(v.tail<3>());
  c.bottomRightCorner<3, 3>() = skew(v.head<3>());
  return c;
}

/// Y (nv x 10 nb) with Y theta = tau(q, qd, qdd; theta), for one coordinate per body (q[i]):
/// forward step (velocities and
/// accelerations with gravity as a base acceleration), per body the block K_i = A(a_i) +
/// v_i x* A(v_i) (f_i = K_i pi_i), backward step (K_i carried to each ancestor j by X^T, row
/// j = S_j^T X^T K_i).
inline Eigen::MatrixXd reference_regressor(const Model& m, const Eigen::VectorXd& q,
                                           const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  const int nb = m.num_bodies();
  std::vector<Matrix6> X(nb);
  std::vector<Vector6> S(nb), v(nb), a(nb);
  Vector6 a0 = Vector6::Zero();
  a0.tail<3>() = -m.gravity();
  for (int i = 0; i < nb; ++i) {  // forward step
    const Body& b = m.body(i);
    joint_step(b, q[i], X[i], S[i]);
    const Vector6 vp = b.parent >= 0 ? v[b.parent] : Vector6::Zero();
    const Vector6 ap = b.parent >= 0 ? a[b.parent] : a0;
    v[i] = X[i] * vp + S[i] * qd[i];
    Vector6 vJ = S[i] * qd[i];
    Vector6 v_cross_vJ;  // v x vJ (motion cross product)
    v_cross_vJ << v[i].head<3>().cross(vJ.head<3>()),
        v[i].head<3>().cross(vJ.tail<3>()) + v[i].tail<3>().cross(vJ.head<3>());
    a[i] = X[i] * ap + S[i] * qdd[i] + v_cross_vJ;
  }
  Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(m.nv(), 10 * nb);
  for (int i = 0; i < nb; ++i) {  // backward step, one body's block at a time
    Block F = inertia_times_matrix(a[i]) + force_cross(v[i]) * inertia_times_matrix(v[i]);
    for (int j = i; j >= 0; j = m.body(j).parent) {
      Y.block<1, 10>(j, 10 * i) = S[j].transpose() * F;
      F = X[j].transpose() * F;
    }
  }
  return Y;
}

}  // namespace ardl::test
