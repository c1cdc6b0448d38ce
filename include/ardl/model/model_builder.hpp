// Building a Model in code (the URDF loader uses the same builder, so both are validated alike).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ardl/model/model.hpp"

namespace ardl {

/// One link as the builder receives it (URDF `<link>`).
struct LinkSpec {
  std::string name;               ///< unique, non-empty
  bool has_inertia = false;       ///< false: a massless link (URDF link without `<inertial>`)
  RigidBodyInertia inertia;       ///< about the COM, in the axes given by inertia_rotation
  /// Rotation of the axes of `inertia` relative to the link frame (URDF
  /// `<inertial><origin rpy>`); the COM itself is in link axes.
  Eigen::Matrix3d inertia_rotation = Eigen::Matrix3d::Identity();
  int line = -1;                  ///< source line, for error messages
};

/// A joint whose coordinate follows another joint's (URDF `<mimic>`):
/// q = multiplier * q_joint + offset.
struct JointMimic {
  std::string joint;        ///< the name of the joint it follows
  double multiplier = 1.0;  ///< finite
  double offset = 0.0;      ///< finite
};

/// One joint as the builder receives it (URDF `<joint>`).
struct JointSpec {
  std::string name;                      ///< unique, non-empty
  JointType type = JointType::Revolute;  ///< Fixed merges the child into the parent's body
  std::string parent;                    ///< name of the parent link
  std::string child;                     ///< name of the child link (the child of one joint only)
  Pose origin;                    ///< joint frame in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< in the joint frame; normalised by build()
  /// Position, velocity and effort limits (checked for moving joints: no NaN, lower <= upper,
  /// velocity and effort >= 0); build() replaces the position limits of a continuous joint by
  /// +-infinity.
  JointLimits limits;
  JointDynamics dynamics;         ///< damping and friction (moving joints: finite and >= 0)
  /// The coupling of a mimic joint; empty for an independent joint. build() handles it as
  /// ModelCheckOptions::mimic_joints says.
  std::optional<JointMimic> mimic;
  int line = -1;                  ///< source line, for error messages
};

/// What build() does with a mimic joint (JointSpec::mimic): the coupling q = m q_j + o is not
/// part of the model's dynamics yet.
enum class MimicJoints {
  /// ModelError naming the joint: the model would otherwise have a coordinate the robot does not.
  Reject,
  /// The joint loads as an independent coordinate (as Pinocchio and KDL load it by default),
  /// with a MimicJoint diagnostic: the caller keeps q and qd of the pair coupled.
  Independent,
};

/// How strictly build() (and the loaders) treat inertial data no real body can have.
struct ModelCheckOptions {
  /// false (default): load physically impossible nominal inertias (triangle inequality violated,
  /// negative principal moments, inertia without mass) and record each as a ModelDiagnostic;
  /// true: refuse them with PhysicalConsistencyError. Non-finite values and negative masses are
  /// errors in both modes.
  bool strict = false;
  /// Mimic joints: refused by default, or loaded as independent coordinates with a diagnostic.
  MimicJoints mimic_joints = MimicJoints::Reject;
  /// How the root link moves relative to the world. Fixed (default): it is the fixed base, and
  /// its inertia is not part of the dynamics (Model::base_mass()). Floating or Spherical: build()
  /// adds a base link "world" and a joint "root_joint" of that kind from it to the root link
  /// (names suffixed with "_" while taken), so the root link becomes the first moving body, with
  /// its inertia. Any other kind is a ModelError.
  JointType root_joint = JointType::Fixed;
  /// Called once for every diagnostic as it is found (e.g. a logging hook); may be empty.
  std::function<void(const ModelDiagnostic&)> on_diagnostic;
};

/// Collects links and joints, then build() validates and returns an immutable Model.
/// build() throws ModelError (names, topology, zero or non-finite axes, limits) or
/// PhysicalConsistencyError (non-finite or negative mass, asymmetric inertia; in strict mode also
/// impossible inertias) naming the offending link or joint. The loading policy is documented in
/// docs/loading_models.md.
class ModelBuilder {
 public:
  /// An empty builder. `model_name` becomes Model::name(); `source_file` names the file in the
  /// messages of ModelError and in ModelDiagnostic::file (empty: a model built in code).
  explicit ModelBuilder(std::string model_name = "model", std::string source_file = {});

  /// Appends a link (checked only by build()). Links may be added in any order.
  ModelBuilder& add_link(const LinkSpec& link);
  /// Convenience: a link with mass, COM and inertia about the COM in link axes.
  ModelBuilder& add_link(const std::string& name, double mass, const Eigen::Vector3d& com,
                         const Eigen::Matrix3d& inertia_com);
  /// Appends a joint (checked only by build()); children are visited in the order their joints
  /// were added, which decides the body numbering.
  ModelBuilder& add_joint(const JointSpec& joint);
  /// Gravity acceleration in the base frame (default (0, 0, -9.81)); must be finite.
  ModelBuilder& set_gravity(const Eigen::Vector3d& gravity);

  /// Validates everything and builds the model: exactly one root link, every link reachable,
  /// fixed joints merged (the child's inertia added to its body, its link kept as a Frame),
  /// bodies numbered depth-first, joint axes normalised. Diagnostics (ModelDiagnostic) are
  /// passed to options.on_diagnostic as they are found and kept in Model::diagnostics(). The
  /// builder is left unchanged, so build() may be called again. O((links + joints) log links),
  /// allocates.
  /// @throws ModelError for non-finite gravity, no links, empty or duplicate names, a joint
  ///         naming a missing link, a link that is the child of two joints, links not forming
  ///         one tree (two roots, cycles), a non-finite origin or one whose rotation is not a
  ///         rotation, and on a moving joint a non-finite axis or one of norm below 1e-6, NaN
  ///         limits, lower > upper, negative velocity or effort limits, negative or non-finite
  ///         damping or friction.
  /// @throws PhysicalConsistencyError for non-finite inertial values, a negative mass or an
  ///         asymmetric inertia matrix, and with options.strict for a physically impossible
  ///         inertia on a moving body.
  Model build(const ModelCheckOptions& options = {}) const;

 private:
  /// A copy with a world link and a root joint of `type` above the root link (unchanged when the
  /// links do not have exactly one root: build() reports that).
  ModelBuilder with_root_joint(JointType type) const;
  std::string name_;
  std::string source_;
  std::vector<LinkSpec> links_;
  std::vector<JointSpec> joints_;
  Eigen::Vector3d gravity_ = Eigen::Vector3d(0, 0, -9.81);
};

}  // namespace ardl
