#include "ardl/regressors/parameter_layout.hpp"

#include <cmath>
#include <cstring>

#include "ardl/core/errors.hpp"
#include "ardl/core/workspace.hpp"
#include "../model/check_inputs.hpp"

namespace ardl {

// Beside ParameterLayout: the workspace (below the regressors) knows only the column count.
Workspace::Workspace(const Model& model, const ParameterLayout& layout) : Workspace(model, layout.size()) {}

ParameterLayout ParameterLayout::inertial(const Model& model) {
  return with_joint_parameters(model, {});
}

ParameterLayout ParameterLayout::with_joint_parameters(const Model& model,
                                                       const JointParameterOptions& o) {
  const char* fn = "ParameterLayout::with_joint_parameters()";
  if (o.coulomb && !(o.coulomb_width > 0.0 && std::isfinite(o.coulomb_width)))
    throw InvalidArgumentError(std::string(fn) + ": coulomb_width must be positive and finite");
  if (!o.coulomb_widths.empty() && static_cast<int>(o.coulomb_widths.size()) != model.nv())
    throw DimensionError(std::string(fn) + ": coulomb_widths has size " +
                         std::to_string(o.coulomb_widths.size()) + ", expected model.nv() = " +
                         std::to_string(model.nv()) + " (model \"" + model.name() + "\")");
  for (std::size_t j = 0; j < o.coulomb_widths.size(); ++j)
    if (!(o.coulomb_widths[j] > 0.0 && std::isfinite(o.coulomb_widths[j])))
      throw InvalidArgumentError(std::string(fn) + ": coulomb_widths[" + std::to_string(j) + "] (joint '" +
                                 model.body(detail::body_of_coordinate(model, static_cast<int>(j))).joint_name +
                                 "') must be positive and finite");
  ParameterLayout l;
  l.widths_ = o.coulomb_widths.empty() ? std::vector<double>(model.nv(), o.coulomb_width) : o.coulomb_widths;
  l.nb_ = model.num_bodies();
  l.nv_ = model.nv();
  l.options_ = o;
  const bool on[4] = {o.viscous, o.coulomb, o.offset, o.armature};
  for (int k = 0; k < 4; ++k)
    if (on[k]) l.offset_[k] = l.per_joint_++;
  l.names_ = model.parameter_names();
  static const char* suffix[4] = {"Fv", "Fc", "Fo", "Ia"};
  for (int i = 0; i < model.num_bodies(); ++i) {
    const JointModel& J = model.joint_model(i);
    for (int c = 0; c < J.nv(); ++c)
      for (int k = 0; k < 4; ++k)
        if (on[k]) l.names_.push_back(model.body(i).joint_name + "." + suffix[k] + detail::coordinate_suffix(J, c));
  }
  return l;
}

int ParameterLayout::column(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<int>(i);
  throw InvalidArgumentError("ParameterLayout::column(): no column named '" + name + "'");
}

void ParameterLayout::throw_joint_index(const char* function, int joint) const {
  throw InvalidArgumentError(std::string(function) + "(): joint index " + std::to_string(joint) +
                             " outside [0, " + std::to_string(nv_) + ")");
}

int ParameterLayout::joint_column(int joint, const char* which) const {
  static const char* suffix[4] = {"Fv", "Fc", "Fo", "Ia"};
  if (joint < 0 || joint >= nv_) throw_joint_index("ParameterLayout::joint_column", joint);
  for (int k = 0; k < 4; ++k)
    if (std::strcmp(which, suffix[k]) == 0)
      return offset_[k] < 0 ? -1 : 10 * nb_ + per_joint_ * joint + offset_[k];
  throw InvalidArgumentError(std::string("ParameterLayout::joint_column(): unknown parameter '") +
                             which + "' (expected Fv, Fc, Fo or Ia)");
}

Eigen::VectorXd ParameterLayout::parameters(const Model& model) const {
  if (!fits(model))
    throw DimensionError("ParameterLayout::parameters(): the layout was made for another model "
                         "than \"" + model.name() + "\"");
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(size());
  theta.head(num_inertial()) = model.parameters();
  // Per velocity coordinate: each coordinate of a joint has the joint's damping and friction.
  if (offset_[0] >= 0) {
    const Eigen::VectorXd damping = model.damping();
    for (int v = 0; v < nv_; ++v) theta[joint_column(v, JointParameter::Viscous)] = damping[v];
  }
  if (offset_[1] >= 0) {
    const Eigen::VectorXd friction = model.friction();
    for (int v = 0; v < nv_; ++v) theta[joint_column(v, JointParameter::Coulomb)] = friction[v];
  }
  return theta;
}

}  // namespace ardl
