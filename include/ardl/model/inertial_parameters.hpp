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

/// The 10 inertial parameters of one body, [m, m cx, m cy, m cz, Ixx, Ixy, Iyy, Ixz, Iyz, Izz]:
/// body frame, rotational inertia about the body origin (docs/conventions.md).
using Vector10d = Eigen::Matrix<double, 10, 1>;

/// Suffixes naming the 10 entries: "m", "mcx", "mcy", "mcz", "Ixx", "Ixy", "Iyy", "Ixz", "Iyz",
/// "Izz" (a static array: no allocation after the first call).
const std::array<std::string, 10>& inertial_parameter_suffixes();

/// Mass, centre of mass and rotational inertia about the centre of mass, all in body axes.
struct RigidBodyInertia {
  double mass = 0.0;                                     ///< m, kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();         ///< c, m, in the body frame
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();  ///< I_com, kg m^2, symmetric
};

/// Parameters of a body whose inertia about the COM is given in a frame rotated by `R`
/// relative to the body frame (URDF `<inertial><origin rpy>`): I = R I_frame R^T is applied
/// first, then the parallel-axis shift to the body origin. The COM is in body axes. No checks
/// (any values convert), O(1).
Vector10d parameters_from_inertia(const RigidBodyInertia& inertia,
                                  const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity());

/// Inverse of parameters_from_inertia (with R = identity): mass pi[0], COM h / m, inertia about
/// the COM. Requires m != 0: it is not checked, and m = 0 gives a non-finite COM and inertia.
RigidBodyInertia inertia_from_parameters(const Vector10d& pi);

/// Rotational inertia about the body origin (symmetric 3x3), from the parameters.
Eigen::Matrix3d inertia_about_origin(const Vector10d& pi);

/// The 6x6 spatial inertia [Ibar, h x; (h x)^T, m 1] about the body origin (acting on motion
/// 6-vectors [angular; linear]), with Ibar = inertia_about_origin(pi), h = m c.
Eigen::Matrix<double, 6, 6> spatial_inertia_matrix(const Vector10d& pi);

/// Parameters of a body given in frame F, expressed in frame B (the inertia transforms as
/// X^T I X with X = F_X_B). Linear in pi_F, O(1).
/// @param F_rotation_in_B orientation of F in B (columns: F's axes in B-coordinates)
/// @param F_origin_in_B origin of F in B-coordinates
/// @param pi_F the parameters in F (about F's origin, F's axes)
/// @return the same body's parameters about B's origin, in B's axes
Vector10d transform_parameters(const Eigen::Matrix3d& F_rotation_in_B,
                               const Eigen::Vector3d& F_origin_in_B, const Vector10d& pi_F);

/// URDF/RBDyn order [m, mcx, mcy, mcz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz] (inertia about the origin):
/// entries 6 and 7 (Iyy and Ixz of ARDL's order) swapped.
Vector10d to_urdf_order(const Vector10d& pi);
/// Inverse of to_urdf_order.
Vector10d from_urdf_order(const Vector10d& urdf);

/// Pseudo-inertia J = [Sigma, h; h^T, m] (4x4 symmetric, linear in pi) with
/// Sigma = tr(Ibar)/2 1 - Ibar (Wensing et al. 2017). A real mass distribution has pi exactly
/// when J is positive definite (positive semi-definite for point masses and thin rods).
Eigen::Matrix4d pseudo_inertia(const Vector10d& pi);
/// Inverse of pseudo_inertia: reads m, h and Ibar = tr(Sigma) 1 - Sigma from a symmetric J.
Vector10d from_pseudo_inertia(const Eigen::Matrix4d& J);

/// True when pi is finite, m > 0 and the smallest eigenvalue of the pseudo-inertia J is above
/// -tolerance * max(1, ||J||_F): J positive semi-definite up to that tolerance, so that the inertia
/// about the COM is positive semi-definite and obeys the triangle inequality (point masses and
/// thin rods pass). O(1) (a 4x4 symmetric eigenvalue problem).
bool is_physically_consistent(const Vector10d& pi, double tolerance = 1e-12);

}  // namespace ardl
