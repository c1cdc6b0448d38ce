// Fixed-size spatial algebra (Featherstone 2008), angular part first: motion [w; v], force [n; f].
// Only 3-vectors and 3x3 matrices are stored, so the layouts of these types do not depend on the
// compiler's SIMD flags (see docs/conventions.md, "ABI").
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ardl {

/// Spatial motion vector [angular; linear] (linear = velocity of the body point at the frame origin).
struct Motion {
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();

  Motion() = default;
  Motion(const Eigen::Vector3d& w, const Eigen::Vector3d& v) : angular(w), linear(v) {}

  Motion operator+(const Motion& o) const { return {angular + o.angular, linear + o.linear}; }
  Motion operator-(const Motion& o) const { return {angular - o.angular, linear - o.linear}; }
  Motion operator*(double s) const { return {angular * s, linear * s}; }
  Motion& operator+=(const Motion& o) {
    angular += o.angular;
    linear += o.linear;
    return *this;
  }
  Eigen::Matrix<double, 6, 1> vector() const {
    Eigen::Matrix<double, 6, 1> x;
    x << angular, linear;
    return x;
  }
  static Motion from_vector(const Eigen::Matrix<double, 6, 1>& x) {
    return {x.head<3>(), x.tail<3>()};
  }
};

/// Spatial force vector [moment about the frame origin; force].
struct Force {
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();

  Force() = default;
  Force(const Eigen::Vector3d& n, const Eigen::Vector3d& f) : angular(n), linear(f) {}

  Force operator+(const Force& o) const { return {angular + o.angular, linear + o.linear}; }
  Force operator-(const Force& o) const { return {angular - o.angular, linear - o.linear}; }
  Force operator*(double s) const { return {angular * s, linear * s}; }
  Force& operator+=(const Force& o) {
    angular += o.angular;
    linear += o.linear;
    return *this;
  }
  Eigen::Matrix<double, 6, 1> vector() const {
    Eigen::Matrix<double, 6, 1> x;
    x << angular, linear;
    return x;
  }
  static Force from_vector(const Eigen::Matrix<double, 6, 1>& x) {
    return {x.head<3>(), x.tail<3>()};
  }
};

/// Power pairing m . f.
inline double dot(const Motion& m, const Force& f) {
  return m.angular.dot(f.angular) + m.linear.dot(f.linear);
}

/// Motion cross product v x m.
inline Motion cross(const Motion& v, const Motion& m) {
  return {v.angular.cross(m.angular), v.angular.cross(m.linear) + v.linear.cross(m.angular)};
}

/// Force cross product v x* f.
inline Force cross(const Motion& v, const Force& f) {
  return {v.angular.cross(f.angular) + v.linear.cross(f.linear), v.angular.cross(f.linear)};
}

/// Skew-symmetric matrix with skew(a) b = a x b.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

/// Plücker transform B_X_A from frame A to frame B. `rotation` maps A-coordinates to
/// B-coordinates (it is the transpose of B's orientation in A), `translation` is the origin of B
/// in A-coordinates. Motions transform with apply(), forces from B back to A with
/// apply_transpose() (B_X_A^T = A_X_B^*).
struct Transform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Transform() = default;
  Transform(const Eigen::Matrix3d& E, const Eigen::Vector3d& r) : rotation(E), translation(r) {}

  /// The transform into a frame with orientation R (columns: its axes in A) at position p in A.
  static Transform from_pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
    return {R.transpose(), p};
  }

  Motion apply(const Motion& m) const {
    return {rotation * m.angular, rotation * (m.linear - translation.cross(m.angular))};
  }
  Force apply(const Force& f) const {
    return {rotation * (f.angular - translation.cross(f.linear)), rotation * f.linear};
  }
  /// X^T f: a force in B expressed in A.
  Force apply_transpose(const Force& f) const {
    const Eigen::Vector3d fl = rotation.transpose() * f.linear;
    return {rotation.transpose() * f.angular + translation.cross(fl), fl};
  }
  /// X^{-1} m: a motion in B expressed in A.
  Motion apply_inverse(const Motion& m) const {
    const Eigen::Vector3d w = rotation.transpose() * m.angular;
    return {w, rotation.transpose() * m.linear + translation.cross(w)};
  }
  /// (this * other) maps like other, then this.
  Transform operator*(const Transform& b) const {
    return {rotation * b.rotation, b.translation + b.rotation.transpose() * translation};
  }
  Transform inverse() const {
    return {rotation.transpose(), -(rotation * translation)};
  }
  Eigen::Matrix<double, 6, 6> matrix() const {
    Eigen::Matrix<double, 6, 6> X;
    X << rotation, Eigen::Matrix3d::Zero(), -rotation * skew(translation), rotation;
    return X;
  }
};

/// Pose of a frame in a reference frame: orientation (columns = frame axes) and position.
struct Pose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d operator*(const Eigen::Vector3d& p) const { return rotation * p + translation; }
  Pose operator*(const Pose& o) const {
    return {rotation * o.rotation, rotation * o.translation + translation};
  }
  Eigen::Matrix4d homogeneous() const {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = rotation;
    T.topRightCorner<3, 1>() = translation;
    return T;
  }
};

}  // namespace ardl
