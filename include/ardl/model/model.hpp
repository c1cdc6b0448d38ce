// The immutable kinematic tree: bodies, joints, placements, nominal inertial parameters, limits.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ardl/model/inertial_parameters.hpp"
#include "ardl/model/joint.hpp"
#include "ardl/model/joint_model.hpp"
#include "ardl/spatial/spatial.hpp"

namespace ardl {

/// A moving body and the joint that connects it to its parent. Bodies are numbered 0..nb-1 in
/// depth-first order, so parent < child; parent -1 is the base (the world; a floating robot's
/// root body sits on it through a Floating joint).
struct Body {
  std::string name;          ///< the link name (of the URDF link that carries the joint)
  std::string joint_name;    ///< name of the joint from the parent body to this one
  /// Revolute, Continuous, Prismatic, Spherical or Floating (fixed joints are merged away by the
  /// builder).
  JointType joint_type = JointType::Revolute;
  int parent = -1;           ///< index of the parent body (< this body's index); -1: the base
  /// Constant transform from the parent body frame to the joint frame at q = 0 (URDF joint
  /// origin, composed with any fixed joints merged on the way). The body frame is the joint
  /// frame moved by q.
  Transform joint_placement;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit joint axis in the body frame
  JointLimits limits;        ///< the file's limits (positions +-infinity for continuous joints)
  /// The file's damping and friction; not part of the rigid-body torques (see JointDynamics).
  JointDynamics dynamics;
  std::vector<int> children;  ///< indices of the child bodies, in the order they were declared
  /// One past the last body of this body's subtree: the subtree is [index, subtree_end).
  int subtree_end = 0;
};

/// A named frame fixed to a body (body -1: the base). Every link has one: moving links with an
/// identity placement, links merged through fixed joints with their placement in the body.
struct Frame {
  std::string name;  ///< the link name
  int body = -1;     ///< index of the body the frame is fixed to; -1: the base
  Pose placement;  ///< the frame's pose in the body frame
};

/// Something a loader or the builder accepted but a user should know: a physically impossible
/// nominal inertia (kept as the prior that identification corrects), a moving subtree without
/// mass (M is singular there; forward dynamics raises at call time), a joint axis that was
/// normalised. Never silent: kept on the model, passed to ModelCheckOptions::on_diagnostic and
/// printed by `ardl info`.
struct ModelDiagnostic {
  /// What was remarked.
  enum class Kind {
    /// triangle inequality violated, negative principal moment, or inertia without mass
    ImpossibleInertia,
    MasslessSubtree,    ///< a moving body that carries no mass at all: M is singular
    NormalizedAxis,     ///< a joint axis that was not of unit length (normalised)
    ZeroWidthLimits,    ///< lower = upper: read as "no position limits" where a range is sampled
    /// a mimic joint loaded as an independent coordinate (MimicJoints::Independent)
    MimicJoint,
  };
  Kind kind = Kind::ImpossibleInertia;  ///< what was remarked
  std::string file;     ///< the model file (the builder's source_file); may be empty
  std::string element;  ///< "link 'name'" or "joint 'name'"
  int line = -1;        ///< -1 when unknown
  std::string message;  ///< what was found and how it was loaded, without the location
  /// "file:line: element: message" (the parts that are known).
  std::string to_string() const;
};

/// "impossible inertia", "massless subtree", "normalized axis", "zero-width limits", "mimic joint" ("unknown"
/// for a value outside the enum).
const char* to_string(ModelDiagnostic::Kind kind);

class ModelBuilder;

/// The immutable kinematic tree of a robot on a fixed base or (a Floating root joint) a floating
/// one: moving bodies in depth-first order (Body), named frames (Frame), nominal inertial
/// parameters (10 per body), limits, gravity and the loading diagnostics. Made by ModelBuilder::build() or the URDF loader; a
/// default-constructed Model has no bodies. Safe to read from any number of threads at once
/// (docs/conventions.md, "Threads"); copying copies everything (it allocates).
class Model {
 public:
  /// The model name (URDF robot name, or ModelBuilder's model_name).
  const std::string& name() const { return name_; }
  ///@{
  /// Number of position coordinates (nq) and of velocity coordinates (nv): the sums of the
  /// joints' JointModel::nq() and nv(). Equal to the number of bodies when every joint has one
  /// coordinate; a spherical joint adds 4 and 3, a floating one 7 and 6.
  int nq() const { return nq_; }
  int nv() const { return nv_; }
  ///@}
  /// True when some joint is Spherical or Floating (several coordinates). Such models run the
  /// algorithms that docs/conventions.md, "Floating base", lists; the others throw ModelError.
  bool has_multi_dof_joints() const { return multi_dof_; }
  /// Number of moving bodies nb (fixed-joint children merged).
  int num_bodies() const { return static_cast<int>(bodies_.size()); }
  /// Number of inertial parameters, 10 per body.
  int num_parameters() const { return 10 * num_bodies(); }

  /// The bodies, index = body index (depth-first, parents first).
  const std::vector<Body>& bodies() const { return bodies_; }
  /// Body i. @throws InvalidArgumentError for i outside [0, num_bodies()).
  const Body& body(int i) const;
  /// The joint of every body (index = body index): kind, axis, placement, q and v addresses,
  /// and the joint computations (JointModel).
  const std::vector<JointModel>& joint_models() const { return joints_; }
  /// The joint of body i (unchecked: i in [0, num_bodies())).
  const JointModel& joint_model(int i) const { return joints_[static_cast<std::size_t>(i)]; }
  ///@{
  /// Per body (index = body index), computed once at build: the first coordinate of its joint
  /// in q and in the velocity vectors, and how many it has (Pinocchio's idx_q/idx_v/nq/nv).
  const std::vector<int>& idx_qs() const { return idx_qs_; }
  const std::vector<int>& idx_vs() const { return idx_vs_; }
  const std::vector<int>& nqs() const { return nqs_; }
  const std::vector<int>& nvs() const { return nvs_; }
  ///@}
  ///@{
  /// Topology, computed once at build: each body's parent (-1: the base), its depth (number of
  /// moving ancestors: 0 for a child of the base), and one past the last body of its subtree
  /// (the subtree of i is [i, subtree_ends()[i]): bodies are numbered depth-first).
  const std::vector<int>& parents() const { return parents_; }
  const std::vector<int>& depths() const { return depths_; }
  const std::vector<int>& subtree_ends() const { return subtree_ends_; }
  ///@}
  /// The number of leading bodies that form a serial chain from the base: bodies 0..k-1 with
  /// parent(i) = i - 1 (their ancestors are exactly 0..i-1). num_bodies() for a chain.
  int chain_prefix() const { return chain_prefix_; }
  /// True when every body's parent is the one before it (a serial chain from the base).
  bool is_chain() const { return chain_prefix_ == num_bodies(); }
  /// Every named frame: one per link of the file, in depth-first order.
  const std::vector<Frame>& frames() const { return frames_; }
  /// Frame i. @throws InvalidArgumentError for i outside [0, frames().size()).
  const Frame& frame(int i) const;
  /// The link fixed to the world (URDF root link).
  const std::string& base_name() const { return base_name_; }

  ///@{
  /// Index lookups by name, O(number of bodies or frames), no allocation on success. The
  /// *_index versions throw InvalidArgumentError naming the valid names; the find_* versions
  /// return std::nullopt instead. Only moving bodies and joints have a body index (a link merged
  /// through a fixed joint is a frame); a joint's index is its body's index, and its first
  /// velocity coordinate is idx_vs()[index] (the same number while every joint has one
  /// coordinate).
  int body_index(const std::string& link_name) const;
  int joint_index(const std::string& joint_name) const;
  int frame_index(const std::string& frame_name) const;
  std::optional<int> find_body(const std::string& link_name) const;
  std::optional<int> find_joint(const std::string& joint_name) const;
  std::optional<int> find_frame(const std::string& frame_name) const;
  ///@}
  /// Body::joint_name of every body (size num_bodies(), body order); allocates.
  std::vector<std::string> joint_names() const;

  /// Nominal inertial parameters theta (size 10 nb: ARDL order, body frame, about its origin;
  /// fixed-joint children merged). Every dynamics function also accepts a caller's theta.
  const Eigen::VectorXd& parameters() const { return parameters_; }
  /// The 10 parameters of one body: `parameters().segment<10>(10 * body)`.
  /// @throws InvalidArgumentError for a body outside [0, num_bodies()).
  Vector10d body_parameters(int body) const;
  /// "link.m", "link.mcx", ... for each entry of parameters() (size 10 nb); allocates.
  std::vector<std::string> parameter_names() const;
  /// A copy of this model with other nominal parameters (size 10 nb, finite; not required to be
  /// physical). The diagnostics are copied unchanged. Allocates (a whole copy).
  /// @throws DimensionError if theta does not have 10 * num_bodies() entries, NonFiniteError
  ///         for NaN or infinity in theta.
  Model with_parameters(const Eigen::Ref<const Eigen::VectorXd>& theta) const;

  /// Gravity acceleration in the base frame (default (0, 0, -9.81)).
  const Eigen::Vector3d& gravity() const { return gravity_; }

  ///@{
  /// Read from Body::limits: position limits per position coordinate (size nq; +-infinity where
  /// there are none, for continuous joints and for the coordinates of spherical and floating
  /// joints), velocity and effort limits per velocity coordinate (size nv; +infinity where there
  /// are none; a multi-coordinate joint's value on each of its coordinates). Each call allocates
  /// the returned vector.
  Eigen::VectorXd lower_position_limits() const;
  Eigen::VectorXd upper_position_limits() const;
  Eigen::VectorXd velocity_limits() const;
  Eigen::VectorXd effort_limits() const;
  ///@}
  ///@{
  /// The file's joint damping, Coulomb friction and armature per velocity coordinate (size nv,
  /// from Body::dynamics; zero where none is given; a multi-coordinate joint's value on each of
  /// its coordinates). Each call allocates the returned vector.
  Eigen::VectorXd damping() const;
  Eigen::VectorXd friction() const;
  Eigen::VectorXd armature() const;
  ///@}

  /// Total mass of the moving bodies (the sum of the nominal masses; links welded to the base
  /// do not count). O(nb).
  double total_mass() const;
  /// The nominal mass of the root link and of the links welded to it by fixed joints: the fixed
  /// base's own mass, which is not part of the dynamics (it would be on a floating base). 0 for a
  /// model built without masses there.
  double base_mass() const { return base_mass_; }

  /// What the builder accepted with a remark (see ModelDiagnostic), in the order found.
  const std::vector<ModelDiagnostic>& diagnostics() const { return diagnostics_; }

  /// For a floating-base robot (body 0 on a Floating joint, carrying every other body, whose
  /// joints all have one coordinate): the fixed-base model of bodies 1.. with body 0 as the base,
  /// same order, same parameters (its q, qd are q.tail(nq - 7), qd.tail(nv - 6)); nullptr for any
  /// other model. The algorithms run their single-coordinate passes on it and add the root's six
  /// rows.
  const Model* floating_base_subtree() const { return floating_base_subtree_.get(); }

 private:
  friend class ModelBuilder;
  /// Sets floating_base_subtree_ from bodies_ and parameters_ (after index_joints()).
  void index_floating_base();
  std::shared_ptr<const Model> floating_base_subtree_;
  std::string name_;
  std::string base_name_;
  /// Fills joints_, the address arrays and the topology from bodies_ (ModelBuilder::build()).
  void index_joints();
  std::vector<Body> bodies_;
  std::vector<JointModel> joints_;
  std::vector<int> idx_qs_, idx_vs_, nqs_, nvs_;
  std::vector<int> parents_, depths_, subtree_ends_;
  int chain_prefix_ = 0;
  int nq_ = 0;
  int nv_ = 0;
  bool multi_dof_ = false;
  std::vector<Frame> frames_;
  Eigen::VectorXd parameters_;
  double base_mass_ = 0.0;
  std::vector<ModelDiagnostic> diagnostics_;
  Eigen::Vector3d gravity_ = Eigen::Vector3d(0, 0, -9.81);
};

}  // namespace ardl
