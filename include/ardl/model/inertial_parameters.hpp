// The 10 inertial parameters of one rigid body and their converters.
//
// ARDL's order (Pinocchio's), in the body frame, about the body frame origin:
//   [m, m*cx, m*cy, m*cz, Ixx, Ixy, Iyy, Ixz, Iyz, Izz]
// where I = I_com + m (c x)(c x)^T is the rotational inertia about the origin (tensor entries,
// Ixy = -sum x y dm). Everything in ARDL that is linear in the parameters uses this order.
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

namespace ardl {

using Vector10d = Eigen::Matrix<double, 10, 1>;

/// Suffixes naming the 10 entries: "m", "mcx", "mcy", "mcz", "Ixx", "Ixy", "Iyy", "Ixz", "Iyz", "Izz".
const std::array<std::string, 10>& inertial_parameter_suffixes();

/// Mass, centre of mass and rotational inertia about the centre of mass, all in body axes.
struct RigidBodyInertia {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();
};

/// Parameters of a body whose inertia about the COM is given in a frame rotated by `R`
/// relative to the body frame (URDF <inertial><origin rpy>): I = R I_frame R^T is applied first.
Vector10d parameters_from_inertia(const RigidBodyInertia& inertia,
                                  const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity());

/// Inverse of parameters_from_inertia (with R = identity). Requires m != 0.
RigidBodyInertia inertia_from_parameters(const Vector10d& pi);

/// Rotational inertia about the body origin, from the parameters.
Eigen::Matrix3d inertia_about_origin(const Vector10d& pi);

/// The 6x6 spatial inertia [Ibar, h x; (h x)^T, m 1] about the body origin.
Eigen::Matrix<double, 6, 6> spatial_inertia_matrix(const Vector10d& pi);

/// Parameters of a body given in frame F, expressed in frame B, where `F_in_B` is F's pose in B
/// (the inertia transforms as X^T I X with X = F_X_B).
Vector10d transform_parameters(const Eigen::Matrix3d& F_rotation_in_B,
                               const Eigen::Vector3d& F_origin_in_B, const Vector10d& pi_F);

/// URDF/RBDyn order [m, mcx, mcy, mcz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz] (inertia about the origin).
Vector10d to_urdf_order(const Vector10d& pi);
Vector10d from_urdf_order(const Vector10d& urdf);

/// Pseudo-inertia J = [Sigma, h; h^T, m] with Sigma = tr(Ibar)/2 1 - Ibar (Wensing et al. 2017).
/// pi is physically consistent iff J is positive definite.
Eigen::Matrix4d pseudo_inertia(const Vector10d& pi);
Vector10d from_pseudo_inertia(const Eigen::Matrix4d& J);

/// True when m > 0 and the inertia about the COM is positive definite and obeys the triangle
/// inequality (equivalently: the pseudo-inertia is positive definite), up to relative tolerance.
bool is_physically_consistent(const Vector10d& pi, double tolerance = 1e-12);

}  // namespace ardl
