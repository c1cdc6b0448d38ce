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
struct WorkspaceResults;
}
class ParameterLayout;

/// Everything the algorithms write. Construct one per model and thread; after construction no
/// algorithm allocates. The algorithms return const references to the results below, which stay
/// valid until the next call that writes the same result.
///
/// A workspace fits every model with its nv and number of bodies (the algorithms check this and
/// throw DimensionError otherwise); the regressors also need its column count to be the
/// layout's (Workspace(model, layout)). It holds no reference to the model.
class Workspace {
 public:
  /// Workspace for the dynamics and for regressors with the inertial layout (10 per body):
  /// Y is nv x 10 nb. Allocates O(nv^2 + nv nb) once; all results start at zero.
  explicit Workspace(const Model& model);
  /// Workspace whose regressor results have the columns of `layout`: Y is nv x layout.size(),
  /// regressor_product has layout.size() entries. Whether the layout fits the model is checked
  /// by the regressors, not here. (Defined with ParameterLayout: the workspace itself knows only
  /// the column count.)
  Workspace(const Model& model, const ParameterLayout& layout);
  ~Workspace();
  /// A deep copy, results, scratch and the finiteness switch included (allocates).
  Workspace(const Workspace& other);
  /// Copy assignment: as the copy constructor (allocates).
  Workspace& operator=(const Workspace& other);
  /// Moves without allocating; the moved-from workspace may only be assigned to or destroyed.
  Workspace(Workspace&&) noexcept;
  /// Move assignment: as the move constructor.
  Workspace& operator=(Workspace&&) noexcept;

  /// Non-finite inputs (NaN, inf) raise NonFiniteError unless this is switched off; switch it
  /// off only in a real-time loop whose inputs are validated upstream. Sizes are always checked.
  void set_check_finite(bool on) { check_finite_ = on; }
  /// Whether the algorithms check their inputs for NaN and infinity (true after construction).
  bool check_finite() const { return check_finite_; }

  /// nv of the model this workspace was sized for.
  int nv() const { return nv_; }
  /// Number of bodies of the model this workspace was sized for.
  int num_bodies() const { return nb_; }
  /// Number of regressor columns this workspace was sized for.
  int num_regressor_columns() const { return static_cast<int>(Y_.cols()); }

  /// @name Results
  /// Read-only: each is written by the functions named and stays valid until the next call that
  /// writes it (sizes fixed at construction). The *_into variants write into a caller's buffer.
  ///@{
  /// inverse_dynamics, coriolis_times_velocity, slotine_li_torques and the regressor products
  /// Y theta: nv.
  const Eigen::VectorXd& tau() const { return tau_; }
  const Eigen::VectorXd& qdd() const { return qdd_; }    ///< forward_dynamics: nv
  const Eigen::VectorXd& g() const { return g_; }        ///< gravity_torques: nv
  const Eigen::VectorXd& ctqd() const { return ctqd_; }  ///< coriolis_transpose_times_velocity: nv
  const Eigen::MatrixXd& M() const { return M_; }        ///< mass_matrix: nv x nv
  const Eigen::MatrixXd& C() const { return C_; }        ///< coriolis_matrix: nv x nv
  /// frame_jacobian (and frame_jacobian_time_derivative for ReferenceFrame::Local): 6 x nv,
  /// [angular; linear] rows.
  const Eigen::MatrixXd& jacobian() const { return jacobian_; }
  /// frame_jacobian_time_derivative: 6 x nv.
  const Eigen::MatrixXd& jacobian_dot() const { return jacobian_dot_; }
  /// forward_kinematics: the pose of each body in the base frame (nb).
  const std::vector<Pose>& body_poses() const { return body_poses_; }
  /// body_velocities: nb, each in body coordinates.
  const std::vector<Motion>& body_velocities() const { return body_velocities_; }
  /// The regressors: nv x layout.size(). Its entries outside the regressors' structure (the
  /// blocks of bodies outside a joint's subtree, the off-diagonal joint columns) are zeroed once
  /// at construction and never rewritten, which is why it is read-only.
  const Eigen::MatrixXd& Y() const { return Y_; }
  /// The regressor products Y^T s: layout.size().
  const Eigen::VectorXd& regressor_product() const { return regressor_product_; }
  ///@}

  /// Internal scratch (not part of the API: its type is declared in the library's sources).
  detail::Scratch& scratch() { return *scratch_; }

 private:
  friend struct detail::WorkspaceResults;  // the algorithms' write access (src/detail)
  /// Sized for `regressor_columns` regressor columns (both public constructors end here).
  Workspace(const Model& model, int regressor_columns);
  Eigen::VectorXd tau_, qdd_, g_, ctqd_;
  Eigen::MatrixXd M_, C_, jacobian_, jacobian_dot_;
  std::vector<Pose> body_poses_;
  std::vector<Motion> body_velocities_;
  Eigen::MatrixXd Y_;
  Eigen::VectorXd regressor_product_;
  int nv_ = 0;
  int nb_ = 0;
  bool check_finite_ = true;
  std::unique_ptr<detail::Scratch> scratch_;
};

}  // namespace ardl
