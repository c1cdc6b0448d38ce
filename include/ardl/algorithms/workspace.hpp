// Per-thread scratch memory and results of the algorithms, sized once for a model.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "ardl/model/model.hpp"
#include "ardl/spatial/spatial.hpp"

namespace ardl {

namespace detail {
struct Scratch;
}
class ParameterLayout;

/// Everything the algorithms write. Construct one per model and thread; after construction no
/// algorithm allocates. The algorithms return const references to the members below, which stay
/// valid until the next call that writes the same member.
class Workspace {
 public:
  /// Workspace for the dynamics and for regressors with the inertial layout (10 per body).
  explicit Workspace(const Model& model);
  /// Workspace whose regressor results have the columns of `layout`.
  Workspace(const Model& model, const ParameterLayout& layout);
  ~Workspace();
  Workspace(const Workspace& other);
  Workspace& operator=(const Workspace& other);
  Workspace(Workspace&&) noexcept;
  Workspace& operator=(Workspace&&) noexcept;

  /// Non-finite inputs (NaN, inf) raise NonFiniteError unless this is switched off; switch it
  /// off only in a real-time loop whose inputs are validated upstream. Sizes are always checked.
  void set_check_finite(bool on) { check_finite_ = on; }
  bool check_finite() const { return check_finite_; }

  int nv() const { return nv_; }
  int num_bodies() const { return nb_; }
  /// Number of regressor columns this workspace was sized for.
  int num_regressor_columns() const { return static_cast<int>(Y.cols()); }

  // Results (sizes fixed at construction).
  Eigen::VectorXd tau;           ///< inverse_dynamics, coriolis_times_velocity, ...: nv
  Eigen::VectorXd qdd;           ///< forward_dynamics: nv
  Eigen::VectorXd g;             ///< gravity_torques: nv
  Eigen::VectorXd ctqd;          ///< coriolis_transpose_times_velocity: nv
  Eigen::MatrixXd M;             ///< mass_matrix: nv x nv
  Eigen::MatrixXd C;             ///< coriolis_matrix: nv x nv
  Eigen::MatrixXd jacobian;      ///< frame_jacobian: 6 x nv, [angular; linear] rows
  Eigen::MatrixXd jacobian_dot;  ///< frame_jacobian_time_derivative: 6 x nv
  std::vector<Pose> body_poses;          ///< forward_kinematics: pose of each body in the base
  std::vector<Motion> body_velocities;   ///< body_velocities: in body coordinates
  /// regressors: nv x layout.size(). Its entries outside the regressors' structure (the blocks
  /// of bodies outside a joint's subtree, the off-diagonal joint columns) are zeroed here once
  /// and never rewritten, so treat Y as read-only; the *_into variants write every entry of a
  /// caller's matrix.
  Eigen::MatrixXd Y;
  Eigen::VectorXd regressor_product;  ///< Y^T s products: layout.size()

  /// Internal scratch (not part of the API).
  detail::Scratch& scratch() { return *scratch_; }

 private:
  int nv_ = 0;
  int nb_ = 0;
  bool check_finite_ = true;
  std::unique_ptr<detail::Scratch> scratch_;
};

}  // namespace ardl
