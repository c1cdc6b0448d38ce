// Building a Model in code (the URDF loader uses the same builder, so both are validated alike).
#pragma once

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
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< in the joint frame, must be unit
  JointLimits limits;
  JointDynamics dynamics;
  int line = -1;
};

/// Collects links and joints, then build() validates and returns an immutable Model.
/// build() throws ModelError (names, topology, axes, limits) or PhysicalConsistencyError
/// (mass, inertia) naming the offending link or joint.
class ModelBuilder {
 public:
  explicit ModelBuilder(std::string model_name = "model", std::string source_file = {});

  ModelBuilder& add_link(const LinkSpec& link);
  /// Convenience: a link with mass, COM and inertia about the COM in link axes.
  ModelBuilder& add_link(const std::string& name, double mass, const Eigen::Vector3d& com,
                         const Eigen::Matrix3d& inertia_com);
  ModelBuilder& add_joint(const JointSpec& joint);
  ModelBuilder& set_gravity(const Eigen::Vector3d& gravity);

  Model build() const;

 private:
  std::string name_;
  std::string source_;
  std::vector<LinkSpec> links_;
  std::vector<JointSpec> joints_;
  Eigen::Vector3d gravity_ = Eigen::Vector3d(0, 0, -9.81);
};

}  // namespace ardl
