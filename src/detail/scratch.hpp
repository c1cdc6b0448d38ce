// Internal scratch memory of a Workspace.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "ardl/spatial/spatial.hpp"

namespace ardl::detail {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Regressors: every body's force block in base coordinates, as a structure of arrays over the
/// bodies (padded to a multiple of 8 so that the loop building them runs in full SIMD lanes).
/// Row e of an array holds entry e of every body: element (e, i) is at e * stride + i.
struct BodyForceBlocks {
  explicit BodyForceBlocks(int nb)
      : stride((nb + 7) / 8 * 8),
        kinematics(Eigen::VectorXd::Zero(kKinematicsRows * stride)),
        K(Eigen::VectorXd::Zero(kBlockRows * stride)),
        angle(Eigen::VectorXd::Zero(stride)), sin_angle(stride), cos_angle(stride) {}
  /// R (9, column-major), p, V (angular, linear), W (angular), A (angular, linear) (3 each):
  /// see src/regressors/base_frame_blocks.cpp.
  static constexpr int kKinematicsRows = 27;
  /// Columns m, hx, hy, hz (moment and force, 6 each), then Ixx, Ixy, Iyy, Ixz, Iyz, Izz (moment
  /// only, 3 each: rotational inertia produces no force).
  static constexpr int kBlockRows = 42;
  Eigen::Index stride;
  Eigen::VectorXd kinematics;
  Eigen::VectorXd K;
  Eigen::VectorXd angle, sin_angle, cos_angle;  // joint angles of the bodies, sin and cos
};

struct Scratch {
  explicit Scratch(int nb)
      : X(nb), S(nb), v(nb), a(nb), w(nb), Sd(nb), f(nb), f2(nb), f3(nb), U(nb),
        composite(10 * static_cast<Eigen::Index>(nb)), D(nb), u(nb), D_removed(nb), IA(nb), BCtop(nb), BCbottom(nb),
        world(nb), Xw(nb), Sw(nb, 6), Sdw(nb, 6), blocks(nb),
        row_buffer(2 * static_cast<Eigen::Index>(nb)) {}

  std::vector<Transform> X;      // parent -> body at the current q
  std::vector<Motion> S;         // joint motion subspace (body coordinates)
  std::vector<Motion> v, a, w;   // velocities, accelerations, reference velocities
  std::vector<Motion> Sd;        // v x S
  std::vector<Force> f, f2, f3;  // body forces
  std::vector<Force> U;          // ABA: IA S
  Eigen::VectorXd composite;     // composite inertias, 10 per body
  std::vector<double> D, u;      // ABA
  std::vector<double> D_removed; // ABA: bound on the inertia about the joint that the children's projections removed
  std::vector<Matrix6d> IA;      // articulated inertias
  std::vector<Eigen::Matrix3d> BCtop, BCbottom;  // Coriolis composites B = [top, 0; bottom, 0]
  std::vector<Pose> world;       // body poses in the base frame
  std::vector<Transform> Xw;     // base -> body transforms
  Eigen::Matrix<double, Eigen::Dynamic, 6> Sw;            // regressors: joint motion axes in base coordinates, nv x 6
  Eigen::Matrix<double, Eigen::Dynamic, 6> Sdw;           // filtered regressor: v_j x S_j in base coordinates
  BodyForceBlocks blocks;        // regressors: body force blocks in base coordinates
  Eigen::VectorXd row_buffer;    // Coriolis: two rows of dot products
};

}  // namespace ardl::detail
