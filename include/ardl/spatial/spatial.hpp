// Fixed-size spatial algebra (Featherstone 2008), angular part first: motion [w; v], force [n; f].
// Only 3-vectors and 3x3 matrices are stored, so the layouts of these types do not depend on the
// compiler's SIMD flags (see docs/conventions.md, "ABI").
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ardl {

/// Spatial motion vector [angular; linear] (linear = velocity of the body point at the frame
/// origin). Every operation is O(1) and allocates nothing.
struct Motion {
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();  ///< angular velocity w (rad/s)
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();   ///< velocity v of the point at the origin

  /// The zero motion.
  Motion() = default;
  /// [w; v].
  Motion(const Eigen::Vector3d& w, const Eigen::Vector3d& v) : angular(w), linear(v) {}

  /// Component-wise sum.
  Motion operator+(const Motion& o) const { return {angular + o.angular, linear + o.linear}; }
  /// Component-wise difference.
  Motion operator-(const Motion& o) const { return {angular - o.angular, linear - o.linear}; }
  /// Both parts scaled by s.
  Motion operator*(double s) const { return {angular * s, linear * s}; }
  /// Adds o in place.
  Motion& operator+=(const Motion& o) {
    angular += o.angular;
    linear += o.linear;
    return *this;
  }
  /// The 6-vector [angular; linear].
  Eigen::Matrix<double, 6, 1> vector() const {
    Eigen::Matrix<double, 6, 1> x;
    x << angular, linear;
    return x;
  }
  /// Inverse of vector(): angular = x[0..2], linear = x[3..5].
  static Motion from_vector(const Eigen::Matrix<double, 6, 1>& x) {
    return {x.head<3>(), x.tail<3>()};
  }
};

/// Spatial force vector [moment about the frame origin; force]. Every operation is O(1) and
/// allocates nothing.
struct Force {
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();  ///< moment n about the frame origin
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();   ///< force f

  /// The zero force.
  Force() = default;
  /// [n; f].
  Force(const Eigen::Vector3d& n, const Eigen::Vector3d& f) : angular(n), linear(f) {}

  /// Component-wise sum.
  Force operator+(const Force& o) const { return {angular + o.angular, linear + o.linear}; }
  /// Component-wise difference.
  Force operator-(const Force& o) const { return {angular - o.angular, linear - o.linear}; }
  /// Both parts scaled by s.
  Force operator*(double s) const { return {angular * s, linear * s}; }
  /// Adds o in place.
  Force& operator+=(const Force& o) {
    angular += o.angular;
    linear += o.linear;
    return *this;
  }
  /// The 6-vector [angular; linear] = [n; f].
  Eigen::Matrix<double, 6, 1> vector() const {
    Eigen::Matrix<double, 6, 1> x;
    x << angular, linear;
    return x;
  }
  /// Inverse of vector(): angular = x[0..2], linear = x[3..5].
  static Force from_vector(const Eigen::Matrix<double, 6, 1>& x) {
    return {x.head<3>(), x.tail<3>()};
  }
};

/// Power pairing m . f = w . n + v . f (both in the same coordinates).
inline double dot(const Motion& m, const Force& f) {
  return m.angular.dot(f.angular) + m.linear.dot(f.linear);
}

/// Motion cross product v x m = [w_v x w_m; w_v x v_m + v_v x w_m].
inline Motion cross(const Motion& v, const Motion& m) {
  return {v.angular.cross(m.angular), v.angular.cross(m.linear) + v.linear.cross(m.angular)};
}

/// Force cross product v x* f = [w x n + v_lin x f; w x f] (= -(v x)^T f).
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
/// apply_transpose() (B_X_A^T = A_X_B^*). As a matrix X = [E 0; -E r x, E] with E = rotation,
/// r = translation. Every operation is O(1) and allocates nothing.
struct Transform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< E: A-coordinates to B-coordinates
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   ///< r: origin of B in A-coordinates

  /// The identity transform.
  Transform() = default;
  /// X with rotation E (A to B coordinates) and translation r (B's origin in A).
  Transform(const Eigen::Matrix3d& E, const Eigen::Vector3d& r) : rotation(E), translation(r) {}

  /// The transform into a frame with orientation R (columns: its axes in A) at position p in A.
  static Transform from_pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
    return {R.transpose(), p};
  }

  /// X m: a motion in A expressed in B, [E w; E (v - r x w)].
  Motion apply(const Motion& m) const {
    return {rotation * m.angular, rotation * (m.linear - translation.cross(m.angular))};
  }
  /// X^* f: a force in A expressed in B, [E (n - r x f); E f].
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
  /// (this * other) maps like other, then this: C_X_B * B_X_A = C_X_A.
  Transform operator*(const Transform& b) const {
    return {rotation * b.rotation, b.translation + b.rotation.transpose() * translation};
  }
  /// A_X_B = X^{-1}: rotation E^T, translation -E r (A's origin in B).
  Transform inverse() const {
    return {rotation.transpose(), -(rotation * translation)};
  }
  /// The 6x6 matrix [E 0; -E r x, E] acting on motion 6-vectors (Motion::vector()).
  Eigen::Matrix<double, 6, 6> matrix() const {
    Eigen::Matrix<double, 6, 6> X;
    X << rotation, Eigen::Matrix3d::Zero(), -rotation * skew(translation), rotation;
    return X;
  }
};

/// Pose of a frame in a reference frame: orientation (columns = frame axes) and position.
/// Every operation is O(1) and allocates nothing.
struct Pose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< R: columns = the frame's axes
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   ///< p: the frame's origin

  /// The point p given in the frame, in the reference frame: rotation p + translation.
  Eigen::Vector3d operator*(const Eigen::Vector3d& p) const { return rotation * p + translation; }
  /// Composition: `o` is a pose in this frame; the result is the same pose in this pose's
  /// reference frame (R R_o, R p_o + p).
  Pose operator*(const Pose& o) const {
    return {rotation * o.rotation, rotation * o.translation + translation};
  }
  /// The reference frame's pose in this frame: (R^T, -R^T p).
  Pose inverse() const { return {rotation.transpose(), -(rotation.transpose() * translation)}; }
  /// The 4x4 homogeneous matrix [R p; 0 1].
  Eigen::Matrix4d homogeneous() const {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = rotation;
    T.topRightCorner<3, 1>() = translation;
    return T;
  }
};

}  // namespace ardl
