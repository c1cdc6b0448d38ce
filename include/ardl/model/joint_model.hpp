// The joint model: what every algorithm needs from a body's joint, computed in one place.
#pragma once

#include <cmath>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ardl/model/joint.hpp"
#include "ardl/spatial/spatial.hpp"

namespace ardl {

/// How far from 1 the norm of a joint's quaternion in q may be: | |q_i| - 1 | above this is an
/// InvalidArgumentError in every algorithm (normalize() or integrate() give a unit one); within
/// it the quaternion is normalised before use.
inline constexpr double kQuaternionNormTolerance = 1e-6;

/// A joint axis as ModelBuilder::build() classifies it: exactly +-e_x, +-e_y, +-e_z, or any
/// other unit vector. The classification picks the joint computation (a rotation about a
/// coordinate axis turns two rows of the placement's rotation; a general axis needs the whole
/// Rodrigues matrix); results do not depend on it.
enum class AxisAlignment : std::int8_t { X = 0, Y = 1, Z = 2, General = 3 };

/// A joint's motion subspace S: 6 x nv, rows [angular; linear], at most 6 columns (stored in
/// place, never on the heap).
using JointSubspace = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, 6>;

/// One joint of a Model: its kind and axis, where its coordinates sit in q and in the velocity
/// vectors (qd, qdd, tau), and the joint computations every algorithm calls: the transform
/// X_i(q) = X_J(q) X_T from the parent body to the body, the motion subspace S (6 x nv()), the
/// joint velocity S qd_i and the bias c_J = dS/dt qd_i. Made by ModelBuilder::build(); read
/// through Model::joint_model(). Revolute, Continuous and Prismatic joints have nq() = nv() = 1;
/// Spherical joints 4 and 3, Floating joints 7 and 6 (JointType says what the coordinates are).
class JointModel {
 public:
  JointModel() = default;
  /// A joint of `type` (not Fixed) about or along the unit `axis` (joint frame = body frame),
  /// placed at `placement` in its parent body, with its coordinates at q[idx_q] and v[idx_v].
  JointModel(JointType type, const Eigen::Vector3d& axis, const Transform& placement, int idx_q,
             int idx_v)
      : type_(type), axis_(axis), placement_(placement), idx_q_(idx_q), idx_v_(idx_v) {
    for (int k = 0; k < 3; ++k)
      if (std::abs(axis[k]) == 1.0) alignment_ = static_cast<AxisAlignment>(k), sign_ = axis[k];
    placement_rotates_ = !placement.rotation.isIdentity(0.0);
  }

  /// Revolute, Continuous, Prismatic, Spherical or Floating.
  JointType type() const { return type_; }
  /// True for the kinds with one coordinate (Revolute, Continuous, Prismatic).
  bool single_dof() const { return is_single_dof(type_); }
  /// True for the joints that turn about their axis (Revolute, Continuous).
  bool rotational() const { return type_ != JointType::Prismatic; }
  /// The unit axis in the body frame.
  const Eigen::Vector3d& axis() const { return axis_; }
  /// The axis's classification (X, Y, Z: axis = axis_sign() e_k).
  AxisAlignment alignment() const { return alignment_; }
  /// +1 or -1 for an aligned axis (axis = axis_sign() e_k), 1 for a general one.
  double axis_sign() const { return sign_; }
  /// X_T: the constant transform from the parent body frame to the joint frame at q = 0.
  const Transform& placement() const { return placement_; }
  /// Whether X_T rotates (its rotation is not exactly the identity).
  bool placement_rotates() const { return placement_rotates_; }
  ///@{
  /// The joint's first position coordinate in q and how many it has; its first velocity
  /// coordinate in qd, qdd and tau and how many it has.
  int idx_q() const { return idx_q_; }
  int nq() const { return type_ == JointType::Floating ? 7 : type_ == JointType::Spherical ? 4 : 1; }
  int idx_v() const { return idx_v_; }
  int nv() const { return type_ == JointType::Floating ? 6 : type_ == JointType::Spherical ? 3 : 1; }
  ///@}

  /// S of a single-coordinate joint in body coordinates ([axis; 0] for a rotation, [0; axis]
  /// for a translation). Constant in the body frame, so the bias c_J = dS/dt qd_i is zero.
  /// Spherical and Floating joints: see subspace().
  Motion motion_subspace() const {
    if (type_ == JointType::Prismatic) return {Eigen::Vector3d::Zero(), axis_};
    return {axis_, Eigen::Vector3d::Zero()};
  }
  /// S for every kind, 6 x nv() in body coordinates: motion_subspace() as one column; [1; 0]
  /// (6 x 3) for a Spherical joint and the 6 x 6 identity for a Floating one (the velocity
  /// coordinates are the body's relative angular velocity or twist in body coordinates). Constant
  /// in the body frame for every kind, so c_J = dS/dt qd_i = 0 throughout.
  JointSubspace subspace() const {
    switch (type_) {
      case JointType::Spherical: return Eigen::Matrix<double, 6, 3>::Identity();
      case JointType::Floating: return Eigen::Matrix<double, 6, 6>::Identity();
      default: {
        const Motion m = motion_subspace();
        JointSubspace S(6, 1);
        S << m.angular, m.linear;
        return S;
      }
    }
  }

  /// v_J = S qd_i, with qd_i the joint's nv() entries from v[idx_v()] (v: a velocity-sized array).
  Motion velocity(const double* v) const {
    if (single_dof()) return motion_subspace() * v[idx_v_];
    const Eigen::Vector3d w(v[idx_v_], v[idx_v_ + 1], v[idx_v_ + 2]);
    if (type_ == JointType::Spherical) return {w, Eigen::Vector3d::Zero()};
    return {w, Eigen::Vector3d(v[idx_v_ + 3], v[idx_v_ + 4], v[idx_v_ + 5])};
  }

  /// The rotation from the body frame to the joint frame of a Spherical or Floating joint: its
  /// quaternion (x, y, z, w) at q[idx_q() + offset], normalised (the algorithms refuse one whose
  /// norm is off 1 by more than kQuaternionNormTolerance, so this removes rounding only).
  Eigen::Matrix3d quaternion_rotation(const double* q) const {
    const double* c = q + idx_q_ + (type_ == JointType::Floating ? 3 : 0);
    return Eigen::Quaterniond(c[3], c[0], c[1], c[2]).normalized().toRotationMatrix();
  }

  /// X_i(q) = X_J(q) X_T: parent body coordinates -> body coordinates, with the joint's
  /// coordinates from q[idx_q()].
  __attribute__((always_inline)) Transform transform(const double* q) const {
    if (__builtin_expect(!single_dof(), 0)) return multi_dof_transform(q);
    const double qi = q[idx_q_];
    if (type_ == JointType::Prismatic)
      return {placement_.rotation,
              placement_.translation + placement_.rotation.transpose() * (qi * axis_)};
    return rotated_placement(std::cos(qi), std::sin(qi));
  }

  /// X_J(q) X_T of a rotational joint from c = cos q_i and s = sin q_i: E = R_J(q)^T E_T, the
  /// translation that of X_T (the rotation is about the joint frame's origin).
  __attribute__((always_inline)) Transform rotated_placement(double c, double s) const {
    const Eigen::Matrix3d& ET = placement_.rotation;
    Transform X;
    X.translation = placement_.translation;
    switch (alignment_) {
      case AxisAlignment::X: turn_rows<0>(ET, c, sign_ * s, X.rotation); return X;
      case AxisAlignment::Y: turn_rows<1>(ET, c, sign_ * s, X.rotation); return X;
      case AxisAlignment::Z: turn_rows<2>(ET, c, sign_ * s, X.rotation); return X;
      case AxisAlignment::General: break;
    }
    // R_J^T = c 1 - s [a]x + (1 - c) a a^T (Rodrigues, transposed).
    const double t = 1.0 - c;
    const Eigen::Vector3d& a = axis_;
    Eigen::Matrix3d Rt;
    Rt << c + t * a.x() * a.x(), t * a.x() * a.y() + s * a.z(), t * a.x() * a.z() - s * a.y(),
        t * a.x() * a.y() - s * a.z(), c + t * a.y() * a.y(), t * a.y() * a.z() + s * a.x(),
        t * a.x() * a.z() + s * a.y(), t * a.y() * a.z() - s * a.x(), c + t * a.z() * a.z();
    X.rotation.noalias() = Rt * ET;
    return X;
  }

 private:
  /// transform() of a Spherical or Floating joint: the joint frame rotated by R (body -> joint
  /// frame) and, for Floating, moved by p (in joint-frame coordinates). Out of line (model.cpp),
  /// so that the single-coordinate transform inlined into the fast passes stays small.
  [[gnu::cold]] Transform multi_dof_transform(const double* q) const;

  /// E = R_J^T E_T for a rotation by q about sign e_k (sk = sign sin q): rows k1 and k2 of E_T
  /// turn, row k stays. k is a compile-time constant, so every index is.
  template <int k>
  __attribute__((always_inline)) static void turn_rows(const Eigen::Matrix3d& ET, double c,
                                                       double sk, Eigen::Matrix3d& E) {
    constexpr int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    for (int col = 0; col < 3; ++col) {
      E(k, col) = ET(k, col);
      E(k1, col) = c * ET(k1, col) + sk * ET(k2, col);
      E(k2, col) = c * ET(k2, col) - sk * ET(k1, col);
    }
  }

  JointType type_ = JointType::Revolute;
  Eigen::Vector3d axis_ = Eigen::Vector3d::UnitZ();
  AxisAlignment alignment_ = AxisAlignment::General;
  double sign_ = 1.0;
  Transform placement_;
  bool placement_rotates_ = true;
  int idx_q_ = 0;
  int idx_v_ = 0;
};

}  // namespace ardl
