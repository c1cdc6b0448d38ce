#include "ardl/core/workspace.hpp"

#include "../workspace/scratch.hpp"

namespace ardl {

Workspace::Workspace(const Model& model) : Workspace(model, model.num_parameters()) {}

Workspace::Workspace(const Model& model, int regressor_columns)
    : tau_(Eigen::VectorXd::Zero(model.nv())),
      qdd_(Eigen::VectorXd::Zero(model.nv())),
      g_(Eigen::VectorXd::Zero(model.nv())),
      ctqd_(Eigen::VectorXd::Zero(model.nv())),
      M_(Eigen::MatrixXd::Zero(model.nv(), model.nv())),
      C_(Eigen::MatrixXd::Zero(model.nv(), model.nv())),
      jacobian_(Eigen::MatrixXd::Zero(6, model.nv())),
      jacobian_dot_(Eigen::MatrixXd::Zero(6, model.nv())),
      body_poses_(model.num_bodies()),
      body_velocities_(model.num_bodies()),
      Y_(Eigen::MatrixXd::Zero(model.nv(), regressor_columns)),
      regressor_product_(Eigen::VectorXd::Zero(regressor_columns)),
      nv_(model.nv()),
      nb_(model.num_bodies()),
      scratch_(std::make_unique<detail::Scratch>(model.num_bodies(), model.has_multi_dof_joints())) {}

Workspace::~Workspace() = default;
Workspace::Workspace(Workspace&&) noexcept = default;
Workspace& Workspace::operator=(Workspace&&) noexcept = default;

Workspace::Workspace(const Workspace& o)
    : tau_(o.tau_), qdd_(o.qdd_), g_(o.g_), ctqd_(o.ctqd_), M_(o.M_), C_(o.C_), jacobian_(o.jacobian_),
      jacobian_dot_(o.jacobian_dot_), body_poses_(o.body_poses_), body_velocities_(o.body_velocities_),
      Y_(o.Y_), regressor_product_(o.regressor_product_),
      nv_(o.nv_), nb_(o.nb_), check_finite_(o.check_finite_),
      scratch_(std::make_unique<detail::Scratch>(*o.scratch_)) {}

Workspace& Workspace::operator=(const Workspace& o) {
  if (this != &o) *this = Workspace(o);
  return *this;
}

}  // namespace ardl
