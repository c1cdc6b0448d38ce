#include "ardl/model/inertial_parameters.hpp"

#include <Eigen/Eigenvalues>

#include "../spatial/body_inertia.hpp"
#include "ardl/spatial/spatial.hpp"

namespace ardl {

const std::array<std::string, 10>& inertial_parameter_suffixes() {
  static const std::array<std::string, 10> names = {"m",   "mcx", "mcy", "mcz", "Ixx",
                                                    "Ixy", "Iyy", "Ixz", "Iyz", "Izz"};
  return names;
}

Eigen::Matrix3d inertia_about_origin(const Vector10d& pi) {
  Eigen::Matrix3d I;
  I << pi[4], pi[5], pi[7],  //
      pi[5], pi[6], pi[8],   //
      pi[7], pi[8], pi[9];
  return I;
}

Vector10d parameters_from_inertia(const RigidBodyInertia& in, const Eigen::Matrix3d& R) {
  // Rotate the COM inertia into body axes first, then shift it to the origin (parallel axes).
  const Eigen::Matrix3d c_x = skew(in.com);
  const Eigen::Matrix3d I = R * in.inertia_com * R.transpose() + in.mass * c_x * c_x.transpose();
  const Eigen::Vector3d h = in.mass * in.com;
  Vector10d pi;
  pi << in.mass, h, I(0, 0), I(0, 1), I(1, 1), I(0, 2), I(1, 2), I(2, 2);
  return pi;
}

RigidBodyInertia inertia_from_parameters(const Vector10d& pi) {
  RigidBodyInertia out;
  out.mass = pi[0];
  out.com = pi.segment<3>(1) / pi[0];
  const Eigen::Matrix3d c_x = skew(out.com);
  out.inertia_com = inertia_about_origin(pi) - out.mass * c_x * c_x.transpose();
  return out;
}

Eigen::Matrix<double, 6, 6> spatial_inertia_matrix(const Vector10d& pi) {
  Eigen::Matrix<double, 6, 6> I;
  const Eigen::Matrix3d h_x = skew(pi.segment<3>(1));
  I << inertia_about_origin(pi), h_x, h_x.transpose(), pi[0] * Eigen::Matrix3d::Identity();
  return I;
}

Vector10d transform_parameters(const Eigen::Matrix3d& R, const Eigen::Vector3d& p,
                               const Vector10d& pi_F) {
  Vector10d out;
  detail::inertia_to_parent(Transform::from_pose(R, p), pi_F.data(), out.data());
  return out;
}

Vector10d to_urdf_order(const Vector10d& pi) {
  Vector10d u;
  u << pi.head<4>(), pi[4], pi[5], pi[7], pi[6], pi[8], pi[9];
  return u;
}

Vector10d from_urdf_order(const Vector10d& u) {
  Vector10d pi;
  pi << u.head<4>(), u[4], u[5], u[7], u[6], u[8], u[9];
  return pi;
}

Eigen::Matrix4d pseudo_inertia(const Vector10d& pi) {
  const Eigen::Matrix3d I = inertia_about_origin(pi);
  Eigen::Matrix4d J;
  J.topLeftCorner<3, 3>() = 0.5 * I.trace() * Eigen::Matrix3d::Identity() - I;
  J.topRightCorner<3, 1>() = pi.segment<3>(1);
  J.bottomLeftCorner<1, 3>() = pi.segment<3>(1).transpose();
  J(3, 3) = pi[0];
  return J;
}

Vector10d from_pseudo_inertia(const Eigen::Matrix4d& J) {
  const Eigen::Matrix3d S = J.topLeftCorner<3, 3>();
  const Eigen::Matrix3d I = S.trace() * Eigen::Matrix3d::Identity() - S;
  Vector10d pi;
  pi << J(3, 3), J.topRightCorner<3, 1>(), I(0, 0), I(0, 1), I(1, 1), I(0, 2), I(1, 2), I(2, 2);
  return pi;
}

bool is_physically_consistent(const Vector10d& pi, double tolerance) {
  if (!pi.allFinite() || !(pi[0] > 0.0)) return false;
  const Eigen::Matrix4d J = pseudo_inertia(pi);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(J, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()(0) > -tolerance * std::max(1.0, J.norm());
}

}  // namespace ardl
