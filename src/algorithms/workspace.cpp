#include "ardl/algorithms/workspace.hpp"

#include "../detail/scratch.hpp"
#include "ardl/regressors/parameter_layout.hpp"

namespace ardl {

Workspace::Workspace(const Model& model) : Workspace(model, ParameterLayout::inertial(model)) {}

Workspace::Workspace(const Model& model, const ParameterLayout& layout)
    : tau(Eigen::VectorXd::Zero(model.nv())),
      qdd(Eigen::VectorXd::Zero(model.nv())),
      g(Eigen::VectorXd::Zero(model.nv())),
      ctqd(Eigen::VectorXd::Zero(model.nv())),
      M(Eigen::MatrixXd::Zero(model.nv(), model.nv())),
      C(Eigen::MatrixXd::Zero(model.nv(), model.nv())),
      jacobian(Eigen::MatrixXd::Zero(6, model.nv())),
      jacobian_dot(Eigen::MatrixXd::Zero(6, model.nv())),
      body_poses(model.num_bodies()),
      body_velocities(model.num_bodies()),
      Y(Eigen::MatrixXd::Zero(model.nv(), layout.size())),
      regressor_product(Eigen::VectorXd::Zero(layout.size())),
      nv_(model.nv()),
      nb_(model.num_bodies()),
      scratch_(std::make_unique<detail::Scratch>(model.num_bodies())) {}

Workspace::~Workspace() = default;
Workspace::Workspace(Workspace&&) noexcept = default;
Workspace& Workspace::operator=(Workspace&&) noexcept = default;

Workspace::Workspace(const Workspace& o)
    : tau(o.tau), qdd(o.qdd), g(o.g), ctqd(o.ctqd), M(o.M), C(o.C), jacobian(o.jacobian),
      jacobian_dot(o.jacobian_dot), body_poses(o.body_poses), body_velocities(o.body_velocities),
      Y(o.Y), regressor_product(o.regressor_product),
      nv_(o.nv_), nb_(o.nb_), check_finite_(o.check_finite_),
      scratch_(std::make_unique<detail::Scratch>(*o.scratch_)) {}

Workspace& Workspace::operator=(const Workspace& o) {
  if (this != &o) *this = Workspace(o);
  return *this;
}

}  // namespace ardl
