// The immutable kinematic tree: bodies, joints, placements, nominal inertial parameters, limits.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ardl/model/inertial_parameters.hpp"
#include "ardl/model/joint.hpp"
#include "ardl/spatial/spatial.hpp"

namespace ardl {

/// A moving body and the joint that connects it to its parent. Bodies are numbered 0..nb-1 in
/// depth-first order, so parent < child; parent -1 is the fixed base.
struct Body {
  std::string name;          ///< the link name (of the URDF link that carries the joint)
  std::string joint_name;
  JointType joint_type = JointType::Revolute;
  int parent = -1;
  /// Constant transform from the parent body frame to the joint frame at q = 0 (URDF joint
  /// origin, composed with any fixed joints merged on the way). The body frame is the joint
  /// frame moved by q.
  Transform joint_placement;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit joint axis in the body frame
  int q_index = 0;
  int v_index = 0;
  JointLimits limits;
  JointDynamics dynamics;
  std::vector<int> children;
  /// One past the last body of this body's subtree: the subtree is [index, subtree_end).
  int subtree_end = 0;
  /// Derived from axis and joint_placement (set by ModelBuilder) for the algorithms' fast
  /// paths: k when axis = axis_sign e_k, else -1; whether joint_placement rotates (URDF rpy != 0).
  int axis_index = -1;
  double axis_sign = 1.0;
  bool placement_rotates = true;
};

/// A named frame fixed to a body (body -1: the base). Every link has one: moving links with an
/// identity placement, links merged through fixed joints with their placement in the body.
struct Frame {
  std::string name;
  int body = -1;
  Pose placement;  ///< the frame's pose in the body frame
};

/// Something a loader or the builder accepted but a user should know: a physically impossible
/// nominal inertia (kept as the prior that identification corrects), a moving subtree without
/// mass (M is singular there; forward dynamics raises at call time), a joint axis that was
/// normalised. Never silent: kept on the model, passed to ModelCheckOptions::on_diagnostic and
/// printed by `ardl info`.
struct ModelDiagnostic {
  enum class Kind {
    ImpossibleInertia,  ///< triangle inequality violated, negative principal moment, or inertia without mass
    MasslessSubtree,    ///< a moving body that carries no mass at all: M is singular
    NormalizedAxis,     ///< a joint axis that was not of unit length (normalised)
    ZeroWidthLimits,    ///< lower = upper: read as "no position limits" where a range is sampled
  };
  Kind kind = Kind::ImpossibleInertia;
  std::string file;
  std::string element;  ///< "link 'name'" or "joint 'name'"
  int line = -1;        ///< -1 when unknown
  std::string message;
  /// "file:line: element: message" (the parts that are known).
  std::string to_string() const;
};

/// "impossible inertia", "massless subtree", "normalized axis", "zero-width limits".
const char* to_string(ModelDiagnostic::Kind kind);

class ModelBuilder;

class Model {
 public:
  const std::string& name() const { return name_; }
  /// Number of position coordinates (nq) and of velocity coordinates (nv). Equal for the joint
  /// kinds supported today; kept apart for the floating base to come.
  int nq() const { return static_cast<int>(bodies_.size()); }
  int nv() const { return static_cast<int>(bodies_.size()); }
  int num_bodies() const { return static_cast<int>(bodies_.size()); }
  /// Number of inertial parameters, 10 per body.
  int num_parameters() const { return 10 * num_bodies(); }

  const std::vector<Body>& bodies() const { return bodies_; }
  const Body& body(int i) const;
  const std::vector<Frame>& frames() const { return frames_; }
  const Frame& frame(int i) const;
  /// The link fixed to the world (URDF root link).
  const std::string& base_name() const { return base_name_; }

  /// Index lookups. The *_index versions throw InvalidArgumentError naming the valid names.
  int body_index(const std::string& link_name) const;
  int joint_index(const std::string& joint_name) const;  ///< = body index = velocity index
  int frame_index(const std::string& frame_name) const;
  std::optional<int> find_body(const std::string& link_name) const;
  std::optional<int> find_joint(const std::string& joint_name) const;
  std::optional<int> find_frame(const std::string& frame_name) const;
  std::vector<std::string> joint_names() const;

  /// Nominal inertial parameters theta (10 per body, ARDL order, body frame, about its origin;
  /// fixed-joint children merged). Every dynamics function also accepts a caller's theta.
  const Eigen::VectorXd& parameters() const { return parameters_; }
  /// @throws InvalidArgumentError for a body outside [0, num_bodies()).
  Vector10d body_parameters(int body) const;
  /// "link.m", "link.mcx", ... for each entry of parameters().
  std::vector<std::string> parameter_names() const;
  /// A copy of this model with other nominal parameters (size 10 nb, finite; not required to be
  /// physical).
  Model with_parameters(const Eigen::Ref<const Eigen::VectorXd>& theta) const;

  /// Gravity acceleration in the base frame (default (0, 0, -9.81)).
  const Eigen::Vector3d& gravity() const { return gravity_; }

  Eigen::VectorXd lower_position_limits() const;
  Eigen::VectorXd upper_position_limits() const;
  Eigen::VectorXd velocity_limits() const;
  Eigen::VectorXd effort_limits() const;
  Eigen::VectorXd damping() const;
  Eigen::VectorXd friction() const;

  /// Total mass of the moving bodies.
  double total_mass() const;

  /// What the builder accepted with a remark (see ModelDiagnostic), in the order found.
  const std::vector<ModelDiagnostic>& diagnostics() const { return diagnostics_; }

 private:
  friend class ModelBuilder;
  std::string name_;
  std::string base_name_;
  std::vector<Body> bodies_;
  std::vector<Frame> frames_;
  Eigen::VectorXd parameters_;
  std::vector<ModelDiagnostic> diagnostics_;
  Eigen::Vector3d gravity_ = Eigen::Vector3d(0, 0, -9.81);
};

}  // namespace ardl
