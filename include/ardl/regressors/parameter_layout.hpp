// Which columns a regressor has, and the matching parameter vector theta.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "ardl/model/model.hpp"

namespace ardl {

/// Per-joint columns appended after the 10 inertial parameters of every body, in this order
/// for each joint: viscous Fv (tau = Fv qd), Coulomb Fc (tau = Fc tanh(qd / coulomb_width)),
/// offset Fo (tau = Fo), armature Ia (tau = Ia qdd).
struct JointParameterOptions {
  bool viscous = false;
  bool coulomb = false;
  bool offset = false;
  bool armature = false;
  /// Width of the smooth sign tanh(qd / width) of the Coulomb column, in rad/s (m/s).
  double coulomb_width = 0.01;
  /// One width per joint instead (size model.nv(), joint order): the best-fit width of real
  /// joints differs several times between joints. Empty: coulomb_width for every joint.
  std::vector<double> coulomb_widths;
};

/// The columns of a regressor: [10 per body (Model::parameters() order)] then the selected
/// per-joint parameters, joint by joint. Every column has a name ("lwr_link_3.Ixz",
/// "lwr_joint_2.Fv"); Y has exactly these columns and Y * parameters(model) is the torque.
class ParameterLayout {
 public:
  /// Inertial parameters only (10 per body).
  static ParameterLayout inertial(const Model& model);
  /// Inertial parameters and the chosen per-joint friction/armature columns.
  static ParameterLayout with_joint_parameters(const Model& model, const JointParameterOptions& options);

  int size() const { return static_cast<int>(names_.size()); }
  int num_inertial() const { return 10 * nb_; }
  int per_joint() const { return per_joint_; }
  const JointParameterOptions& options() const { return options_; }
  const std::vector<std::string>& names() const { return names_; }
  /// Column of a name; throws InvalidArgumentError if it is not a column.
  int column(const std::string& name) const;
  /// Column of a per-joint parameter ("Fv", "Fc", "Fo", "Ia") of joint j, or -1 if not in the layout.
  /// @throws InvalidArgumentError for j outside [0, nv()) or an unknown parameter.
  int joint_column(int joint, const char* which) const;
  /// Width of joint j's smooth Coulomb sign (options().coulomb_widths[j] or coulomb_width).
  /// @throws InvalidArgumentError for j outside [0, nv()).
  double coulomb_width(int joint) const {
    if (joint < 0 || joint >= nv_) throw_joint_index("ParameterLayout::coulomb_width", joint);
    return widths_[static_cast<std::size_t>(joint)];
  }

  /// theta for this layout: the model's inertial parameters, Fv = damping and Fc = friction from
  /// the model file, Fo = 0, Ia = 0.
  Eigen::VectorXd parameters(const Model& model) const;

  /// True if this layout was made for a model of this shape.
  bool fits(const Model& model) const { return model.num_bodies() == nb_ && model.nv() == nv_; }
  int nv() const { return nv_; }

 private:
  int nb_ = 0;
  int nv_ = 0;
  int per_joint_ = 0;
  int offset_[4] = {-1, -1, -1, -1};  // position of Fv, Fc, Fo, Ia within a joint's group
  JointParameterOptions options_;
  std::vector<std::string> names_;
  std::vector<double> widths_;  // per joint
  [[noreturn]] void throw_joint_index(const char* function, int joint) const;
};

}  // namespace ardl
