// Internal scratch memory of a Workspace.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "ardl/spatial/spatial.hpp"
#include "../kernels/joint_sines.hpp"
#include "articulated_body_scratch.hpp"
#include "multi_dof_scratch.hpp"
#include "../spatial/matrix6.hpp"

namespace ardl::detail {


/// Regressors: every body's force block in base coordinates, as a structure of arrays over the
/// bodies (padded to a multiple of 8 so that the loop building them runs in full SIMD lanes).
/// Row e of an array holds entry e of every body: element (e, i) is at e * stride + i.
struct BodyForceBlocks {
  explicit BodyForceBlocks(int nb)
      : stride((nb + 7) / 8 * 8),
        kinematics(Eigen::VectorXd::Zero(kKinematicsRows * stride)),
        K(Eigen::VectorXd::Zero(kBlockRows * stride)) {}
  /// R (9, column-major), p, V (angular, linear), W (angular), A (angular, linear) (3 each):
  /// see src/regressors/base_frame_blocks.cpp.
  static constexpr int kKinematicsRows = 27;
  /// Columns m, hx, hy, hz (moment and force, 6 each), then Ixx, Ixy, Iyy, Ixz, Iyz, Izz (moment
  /// only, 3 each: rotational inertia produces no force).
  static constexpr int kBlockRows = 42;
  Eigen::Index stride;
  Eigen::VectorXd kinematics;
  Eigen::VectorXd K;
};

/// Fast inverse-dynamics derivatives: a body's pose and motion about the base origin, in base
/// coordinates (R: body -> base, p: body origin; velocity (w, v), acceleration (al, a0)).
struct DerivativeKinematics {
  double R[3][3];
  double p[3], w[3], v[3], al[3], a0[3];
};

/// Fast inverse-dynamics derivatives: what a body adds to the composites of its ancestors, in base
/// coordinates about the base origin: inertia (m, first moment c, rotational inertia I as xx, xy,
/// yy, xz, yz, zz), force f and momentum h ([angular, linear]), and the symmetric 3 x 3 block T
/// (same order as I) of P = [T - [h_angular]x, 0; -2 [h_linear]x, 0].
struct DerivativeComposite {
  double m, c[3], I[6], f[6], h[6], T[6];
};

/// Fast inverse-dynamics derivatives: per joint k, S_k, u_k, w_k, IC_k S_k, D_k and E_k.
struct DerivativeJoint {
  double S[6], u[6], w[6], R1[6], D[6], E[6];
};

/// Inverse-dynamics derivatives (src/algorithms/dynamics_derivatives.cpp): per-body quantities in
/// base coordinates. The nv x 6 arrays hold one 6-vector [angular, linear] per row (joint).
struct DerivativeScratch {
  /// For nb bodies and up to `coordinates` velocity coordinates (the torque of
  /// regressor_times_derivatives).
  DerivativeScratch(int nb, int coordinates)
      : v(nb), a(nb), S(nb, 6), U(nb, 6), W(nb, 6), R1(nb, 6), R2(nb, 6), D(nb, 6), E(nb, 6),
        P(nb), last(nb), stride((nb + 7) / 8 * 8), kinematics(nb), composite(nb), joint(nb),
        columns(Eigen::VectorXd::Zero(15 * stride)), tau(Eigen::VectorXd::Zero(nb)), tau_out(Eigen::VectorXd::Zero(coordinates)) {}
  std::vector<Motion> v, a;  // body velocities and accelerations (a from the base acceleration -a_g)
  Eigen::Matrix<double, Eigen::Dynamic, 6> S;  // joint axes
  Eigen::Matrix<double, Eigen::Dynamic, 6> U;  // u_k = S_k x v_parent
  Eigen::Matrix<double, Eigen::Dynamic, 6> W;  // w_k = u_k x v_parent - S_k x a_parent
  Eigen::Matrix<double, Eigen::Dynamic, 6> R1;  // IC_j S_j
  Eigen::Matrix<double, Eigen::Dynamic, 6> R2;  // PC_j^T S_j
  Eigen::Matrix<double, Eigen::Dynamic, 6> D;   // S_k x* F_k + IC_k w_k - PC_k u_k
  Eigen::Matrix<double, Eigen::Dynamic, 6> E;   // PC_k S_k - 2 IC_k u_k
  std::vector<Matrix6d> P;   // composite PC of P_i = v_i x* I_i - I_i v_i x + (I_i v_i) bar x*
  std::vector<int> last;     // last body of each subtree (bodies are numbered depth-first)
  // The fast pass (the members above are the reference's).
  Eigen::Index stride;       // nb padded to a multiple of 8
  std::vector<DerivativeKinematics> kinematics;
  std::vector<DerivativeComposite> composite;  // own, then (backward pass) subtree sums
  std::vector<DerivativeJoint> joint;
  /// Column-major over the joints, stride apart: S (6 columns), IC_j S_j (6), PC_j^T S_j (3: its
  /// linear part is zero); the padding rows stay zero.
  Eigen::VectorXd columns;
  Eigen::VectorXd tau;      // per body: S_j^T f_j of the fast pass (the joint torque)
  Eigen::VectorXd tau_out;  // the torque of regressor_times_derivatives when the caller wants none (head nv)
};

/// Mass matrix (src/algorithms/mass_matrix_base_frame.cpp): per body in base coordinates, as a
/// structure of arrays over the bodies padded to a multiple of 8 (element (e, i) of an array at
/// e * stride + i; the padding columns stay zero).
struct MassMatrixScratch {
  explicit MassMatrixScratch(int nb)
      : stride((nb + 7) / 8 * 8), pose(Eigen::VectorXd::Zero(kPoseRows * stride)),
        parameters(Eigen::VectorXd::Zero(10 * stride)), composite(Eigen::VectorXd::Zero(10 * stride)),
        S(Eigen::VectorXd::Zero(6 * stride)), F(Eigen::VectorXd::Zero(6 * stride)) {}
  static constexpr int kPoseRows = 12;  ///< R (body -> base, column-major), then p
  Eigen::Index stride;
  Eigen::VectorXd pose;
  Eigen::VectorXd parameters;  // the body's 10 inertial parameters (body frame, about its origin)
  Eigen::VectorXd composite;   // m, c, I (xx, xy, yy, xz, yz, zz) about the base origin: own, then subtree sums
  Eigen::VectorXd S, F;        // joint axis S_i and F_i = IC_i S_i, [angular, linear]
};

/// The base-frame Coriolis matrix's rows beside MassMatrixScratch's stage (same stride): the body
/// velocity v_i and v_i x S_i, the Coriolis block B_i = [top, 0; bottom, 0] (top then bottom,
/// each row-major), and the forces f1, f2, f3 of coriolis_base_frame.cpp, [angular, linear].
struct CoriolisScratch {
  explicit CoriolisScratch(int nb)
      : stride((nb + 7) / 8 * 8), v(Eigen::VectorXd::Zero(6 * stride)), Sd(Eigen::VectorXd::Zero(6 * stride)),
        B(Eigen::VectorXd::Zero(18 * stride)), F1(Eigen::VectorXd::Zero(6 * stride)),
        F2(Eigen::VectorXd::Zero(6 * stride)), F3(Eigen::VectorXd::Zero(6 * stride)) {}
  Eigen::Index stride;
  Eigen::VectorXd v, Sd, B, F1, F2, F3;
};

struct Scratch {
  /// Scratch for a model of nb bodies; `multi_dof`: it has Spherical or Floating joints.
  Scratch(int nb, bool multi_dof)
      : X(nb), S(nb), v(nb), a(nb), w(nb), Sd(nb), f(nb), f2(nb), f3(nb), U(nb),
        composite(10 * static_cast<Eigen::Index>(nb)), D(nb), u(nb), D_removed(nb), IA(nb), BCtop(nb), BCbottom(nb),
        world(nb), Xw(nb), Sw(nb, 6), Sdw(nb, 6), blocks(nb), gravity_blocks(nb),
        row_buffer(2 * static_cast<Eigen::Index>(nb)), derivatives(nb, multi_dof ? 6 * nb : nb), sines(nb), crba(nb),
        coriolis(nb), articulated(nb), multi_dof(multi_dof ? nb : 0) {}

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
  BodyForceBlocks gravity_blocks;  // filtered regressor: the blocks of gravity alone (K only)
  Eigen::VectorXd row_buffer;    // Coriolis: two rows of dot products
  DerivativeScratch derivatives; // inverse-dynamics derivatives
  JointSines sines;              // sin and cos of the joint angles, for the pass that fills them
  MassMatrixScratch crba;        // mass matrix; its stage also serves the Coriolis matrix
  CoriolisScratch coriolis;      // Coriolis matrix
  ArticulatedBodyScratch articulated;  // fast forward dynamics
  std::vector<MultiDofBody> multi_dof;  // models with Spherical or Floating joints only
};

}  // namespace ardl::detail
