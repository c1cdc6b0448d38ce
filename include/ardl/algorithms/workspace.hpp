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
  /// by the regressors, not here.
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
  int num_regressor_columns() const { return static_cast<int>(Y.cols()); }

  // Results (sizes fixed at construction).
  /// inverse_dynamics, coriolis_times_velocity, slotine_li_torques and the regressor products
  /// Y theta: nv
  Eigen::VectorXd tau;
  Eigen::VectorXd qdd;           ///< forward_dynamics: nv
  Eigen::VectorXd g;             ///< gravity_torques: nv
  Eigen::VectorXd ctqd;          ///< coriolis_transpose_times_velocity: nv
  Eigen::MatrixXd M;             ///< mass_matrix: nv x nv
  Eigen::MatrixXd C;             ///< coriolis_matrix: nv x nv
  /// frame_jacobian (and frame_jacobian_time_derivative for ReferenceFrame::Local): 6 x nv,
  /// [angular; linear] rows
  Eigen::MatrixXd jacobian;
  Eigen::MatrixXd jacobian_dot;  ///< frame_jacobian_time_derivative: 6 x nv
  std::vector<Pose> body_poses;          ///< forward_kinematics: pose of each body in the base
  std::vector<Motion> body_velocities;   ///< body_velocities: nb, each in body coordinates
  /// regressors: nv x layout.size(). Its entries outside the regressors' structure (the blocks
  /// of bodies outside a joint's subtree, the off-diagonal joint columns) are zeroed here once
  /// and never rewritten, so treat Y as read-only; the *_into variants write every entry of a
  /// caller's matrix.
  Eigen::MatrixXd Y;
  Eigen::VectorXd regressor_product;  ///< Y^T s products: layout.size()

  /// Internal scratch (not part of the API: its type is declared in the library's sources).
  detail::Scratch& scratch() { return *scratch_; }

 private:
  int nv_ = 0;
  int nb_ = 0;
  bool check_finite_ = true;
  std::unique_ptr<detail::Scratch> scratch_;
};

}  // namespace ardl
