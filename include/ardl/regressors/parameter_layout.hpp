// Which columns a regressor has, and the matching parameter vector theta.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "ardl/model/model.hpp"

namespace ardl {

/// Per-joint columns appended after the 10 inertial parameters of every body, in this order
/// for each velocity coordinate: viscous Fv (tau = Fv qd), Coulomb Fc (tau = Fc tanh(qd /
/// coulomb_width)), offset Fo (tau = Fo), armature Ia (tau = Ia qdd). A revolute, continuous or
/// prismatic joint has one coordinate; a spherical joint three (its body-frame angular velocity,
/// names "joint.Fv_x", "_y", "_z"), a floating joint six (its body twist, "joint.Fv_wx" ...
/// "_vz"), as MuJoCo applies damping and armature per degree of freedom.
struct JointParameterOptions {
  bool viscous = false;   ///< a column Fv per coordinate: tau = Fv qd ("joint.Fv")
  bool coulomb = false;   ///< a column Fc per coordinate: tau = Fc tanh(qd / width) ("joint.Fc")
  bool offset = false;    ///< a column Fo per coordinate: tau = Fo ("joint.Fo")
  bool armature = false;  ///< a column Ia per coordinate: tau = Ia qdd ("joint.Ia")
  /// Width of the smooth sign tanh(qd / width) of the Coulomb column, in rad/s (m/s); positive
  /// and finite when `coulomb` is set.
  double coulomb_width = 0.01;
  /// One width per coordinate instead (size model.nv(), each positive and finite): the
  /// best-fit width of real joints differs several times between joints. Empty: coulomb_width
  /// for every coordinate.
  std::vector<double> coulomb_widths;
};

/// A per-joint parameter of a layout, in the order of its columns within a joint's group.
enum class JointParameter : int {
  Viscous = 0,   ///< Fv
  Coulomb = 1,   ///< Fc
  Offset = 2,    ///< Fo
  Armature = 3,  ///< Ia
};

/// The columns of a regressor: [10 per body (Model::parameters() order)] then the selected
/// per-joint parameters, velocity coordinate by coordinate. Every column has a name
/// ("lwr_link_3.Ixz", "lwr_joint_2.Fv"); Y has exactly these columns and Y * parameters(model)
/// is the torque.
///
/// Immutable after construction (any number of threads may read one); it keeps the model's
/// shape and names, not the model. A default-constructed layout has no columns and fits only a
/// model without bodies.
class ParameterLayout {
 public:
  /// Inertial parameters only (10 per body): size() = 10 nb. Allocates the names.
  static ParameterLayout inertial(const Model& model);
  /// Inertial parameters and the chosen per-joint friction/armature columns:
  /// size() = 10 nb + per_joint() nv (one group per velocity coordinate). Allocates the names.
  /// @throws InvalidArgumentError if options.coulomb is set and options.coulomb_width is not
  ///         positive and finite, or an entry of options.coulomb_widths is not; DimensionError if
  ///         options.coulomb_widths is neither empty nor of size model.nv().
  static ParameterLayout with_joint_parameters(const Model& model, const JointParameterOptions& options);

  /// Number of columns p (the size of theta).
  int size() const { return static_cast<int>(names_.size()); }
  /// Number of inertial columns, 10 nb (the first ones).
  int num_inertial() const { return 10 * nb_; }
  /// Number of per-joint columns per velocity coordinate (0 to 4).
  int per_joint() const { return per_joint_; }
  /// The options the layout was made with (default options for inertial()).
  const JointParameterOptions& options() const { return options_; }
  /// Name of each column (size()): Model::parameter_names(), then "joint.Fv", ... per coordinate.
  const std::vector<std::string>& names() const { return names_; }
  /// Column of a name, O(size()); throws InvalidArgumentError if it is not a column.
  int column(const std::string& name) const;
  /// Column of a per-joint parameter ("Fv", "Fc", "Fo", "Ia") of velocity coordinate j (the
  /// joint index where every joint has one coordinate), or -1 if not in the layout:
  /// 10 nb + per_joint() j + the parameter's place among the selected ones. O(1).
  /// @throws InvalidArgumentError for j outside [0, nv()) or an unknown parameter.
  int joint_column(int joint, const char* which) const;
  /// The same by kind, without the name lookup (the regressors' per-step loops use it).
  /// @throws InvalidArgumentError for j outside [0, nv()).
  int joint_column(int joint, JointParameter which) const {
    if (joint < 0 || joint >= nv_) throw_joint_index("ParameterLayout::joint_column", joint);
    const int offset = offset_[static_cast<int>(which)];
    return offset < 0 ? -1 : 10 * nb_ + per_joint_ * joint + offset;
  }
  /// Width of coordinate j's smooth Coulomb sign (options().coulomb_widths[j] or coulomb_width).
  /// @throws InvalidArgumentError for j outside [0, nv()).
  double coulomb_width(int joint) const {
    if (joint < 0 || joint >= nv_) throw_joint_index("ParameterLayout::coulomb_width", joint);
    return widths_[static_cast<std::size_t>(joint)];
  }

  /// theta for this layout (size()): the model's inertial parameters, Fv = damping and
  /// Fc = friction from the model file (Model::damping(), friction(): a joint's value on each of
  /// its coordinates), Fo = 0, Ia = 0. Allocates the result.
  /// @throws DimensionError if the layout does not fit the model.
  Eigen::VectorXd parameters(const Model& model) const;

  /// True if this layout was made for a model of this shape (same nb and nv).
  bool fits(const Model& model) const { return model.num_bodies() == nb_ && model.nv() == nv_; }
  /// nv of the model the layout was made for.
  int nv() const { return nv_; }

 private:
  int nb_ = 0;
  int nv_ = 0;
  int per_joint_ = 0;
  int offset_[4] = {-1, -1, -1, -1};  // position of Fv, Fc, Fo, Ia within a joint's group
  JointParameterOptions options_;
  std::vector<std::string> names_;
  std::vector<double> widths_;  // per velocity coordinate
  [[noreturn]] void throw_joint_index(const char* function, int joint) const;
};

}  // namespace ardl
