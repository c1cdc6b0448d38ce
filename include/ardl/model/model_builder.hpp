// Building a Model in code (the URDF loader uses the same builder, so both are validated alike).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "ardl/model/model.hpp"

namespace ardl {

struct LinkSpec {
  std::string name;
  bool has_inertia = false;       ///< false: a massless link (URDF link without <inertial>)
  RigidBodyInertia inertia;       ///< about the COM, in the axes given by inertia_rotation
  Eigen::Matrix3d inertia_rotation = Eigen::Matrix3d::Identity();  ///< URDF <inertial><origin rpy>
  int line = -1;                  ///< source line, for error messages
};

struct JointSpec {
  std::string name;
  JointType type = JointType::Revolute;
  std::string parent;
  std::string child;
  Pose origin;                    ///< joint frame in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< in the joint frame; normalised by build()
  JointLimits limits;
  JointDynamics dynamics;
  int line = -1;
};

/// How strictly build() (and the loaders) treat inertial data no real body can have.
struct ModelCheckOptions {
  /// false (default): load physically impossible nominal inertias (triangle inequality violated,
  /// negative principal moments, inertia without mass) and record each as a ModelDiagnostic;
  /// true: refuse them with PhysicalConsistencyError. Non-finite values and negative masses are
  /// errors in both modes.
  bool strict = false;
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
  explicit ModelBuilder(std::string model_name = "model", std::string source_file = {});

  ModelBuilder& add_link(const LinkSpec& link);
  /// Convenience: a link with mass, COM and inertia about the COM in link axes.
  ModelBuilder& add_link(const std::string& name, double mass, const Eigen::Vector3d& com,
                         const Eigen::Matrix3d& inertia_com);
  ModelBuilder& add_joint(const JointSpec& joint);
  ModelBuilder& set_gravity(const Eigen::Vector3d& gravity);

  Model build(const ModelCheckOptions& options = {}) const;

 private:
  std::string name_;
  std::string source_;
  std::vector<LinkSpec> links_;
  std::vector<JointSpec> joints_;
  Eigen::Vector3d gravity_ = Eigen::Vector3d(0, 0, -9.81);
};

}  // namespace ardl
