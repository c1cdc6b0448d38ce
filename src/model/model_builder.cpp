#include "ardl/model/model_builder.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "ardl/core/errors.hpp"
#include "../spatial/body_inertia.hpp"
#include "../core/format_number.hpp"

namespace ardl {

ModelBuilder::ModelBuilder(std::string model_name, std::string source_file)
    : name_(std::move(model_name)), source_(std::move(source_file)) {}

ModelBuilder& ModelBuilder::add_link(const LinkSpec& link) {
  links_.push_back(link);
  return *this;
}

ModelBuilder& ModelBuilder::add_link(const std::string& name, double mass,
                                     const Eigen::Vector3d& com,
                                     const Eigen::Matrix3d& inertia_com) {
  LinkSpec l;
  l.name = name;
  l.has_inertia = true;
  l.inertia = {mass, com, inertia_com};
  return add_link(l);
}

ModelBuilder& ModelBuilder::add_joint(const JointSpec& joint) {
  joints_.push_back(joint);
  return *this;
}

ModelBuilder& ModelBuilder::set_gravity(const Eigen::Vector3d& gravity) {
  gravity_ = gravity;
  return *this;
}

namespace {

using detail::format_number;

/// Errors in every mode: values that are not numbers, a negative mass, an asymmetric tensor.
void check_link_values(const LinkSpec& l, const std::string& file) {
  if (!l.has_inertia) return;
  auto fail = [&](const std::string& why) {
    throw PhysicalConsistencyError(why, file, "link '" + l.name + "'", l.line);
  };
  const auto& in = l.inertia;
  if (!std::isfinite(in.mass) || !in.com.allFinite() || !in.inertia_com.allFinite() ||
      !l.inertia_rotation.allFinite())
    fail("inertial values are not finite");
  if (in.mass < 0.0) fail("mass " + format_number(in.mass) + " is negative");
  const Eigen::Matrix3d& I = in.inertia_com;
  const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    fail("inertia matrix is not symmetric");
}

/// Why no real body can have this inertia, or "" if one can. Positive semi-definite inertias
/// (point masses, thin rods: the triangle inequality holds with equality) are physical; mass 0
/// with zero inertia is the same as no <inertial> at all.
std::string impossible_inertia(const LinkSpec& l) {
  if (!l.has_inertia) return {};
  const auto& in = l.inertia;
  const Eigen::Matrix3d& I = in.inertia_com;
  const double scale = I.cwiseAbs().maxCoeff();
  if (in.mass == 0.0)
    return scale == 0.0 ? std::string()
                        : "mass 0 with a non-zero rotational inertia (largest entry " +
                              format_number(scale) + ")";
  if (scale == 0.0) return {};  // a point mass
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d p = eig.eigenvalues();  // ascending
  const std::string moments = "(" + format_number(p[0]) + ", " + format_number(p[1]) + ", " +
                              format_number(p[2]) + ")";
  // Rounding of a semi-definite tensor leaves eigenvalues of order 1e-16 * scale either side of 0.
  if (p[0] < -1e-12 * scale)
    return "inertia about the COM is not positive semi-definite: principal moments " + moments;
  if (p[0] + p[1] < p[2] * (1.0 - 1e-9))
    return "principal moments " + moments + " violate the triangle inequality (" +
           format_number(p[0]) + " + " + format_number(p[1]) + " < " + format_number(p[2]) + ")";
  return {};
}

/// Joint errors (every mode); an axis that is not of unit length is normalised with a remark.
void check_joint(const JointSpec& j, const std::string& file,
                 const std::function<void(ModelDiagnostic::Kind, const std::string&)>& remark) {
  const std::string element = "joint '" + j.name + "'";
  auto fail = [&](const std::string& why) { throw ModelError(why, file, element, j.line); };
  if (!j.origin.rotation.allFinite() || !j.origin.translation.allFinite())
    fail("origin is not finite");
  const Eigen::Matrix3d RtR = j.origin.rotation.transpose() * j.origin.rotation;
  if ((RtR - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9 ||
      j.origin.rotation.determinant() < 0)
    fail("origin rotation is not a rotation matrix");
  if (j.type == JointType::Fixed) return;
  const auto& L = j.limits;
  if (std::isnan(L.velocity) || std::isnan(L.effort)) fail("limits contain NaN");
  if (L.velocity < 0 || L.effort < 0) fail("velocity and effort limits must be non-negative");
  if (!std::isfinite(j.dynamics.damping) || !std::isfinite(j.dynamics.friction) ||
      !std::isfinite(j.dynamics.armature) || j.dynamics.damping < 0 || j.dynamics.friction < 0 ||
      j.dynamics.armature < 0)
    fail("damping, friction and armature must be finite and non-negative");
  // Spherical and floating joints have no axis and no position limits (an axis or position
  // limits, if given, are not used); their velocity and effort limits and dynamics apply to each
  // coordinate.
  if (!is_single_dof(j.type)) return;
  const double n = j.axis.norm();
  const std::string axis = "axis (" + format_number(j.axis.x()) + ", " + format_number(j.axis.y()) +
                           ", " + format_number(j.axis.z()) + ")";
  if (!std::isfinite(n)) fail(axis + " is not finite");
  if (n < 1e-6) fail(axis + " has no direction (norm " + format_number(n) + ")");
  // CAD exports write unit axes to 6-8 decimals: normalise those silently, remark on the rest.
  if (std::abs(n - 1.0) > 1e-6)
    remark(ModelDiagnostic::Kind::NormalizedAxis,
           axis + " has norm " + format_number(n) + "; normalised to unit length");
  if (std::isnan(L.lower) || std::isnan(L.upper)) fail("limits contain NaN");
  if (L.lower > L.upper)
    fail("lower limit " + format_number(L.lower) + " is above upper limit " + format_number(L.upper));
  if (L.lower == L.upper && j.type != JointType::Continuous)
    remark(ModelDiagnostic::Kind::ZeroWidthLimits,
           "lower = upper = " + format_number(L.lower) +
               " (an exporter's placeholder?): read as no position limits where states are sampled "
               "(base parameters, excitation)");
}

/// A mimic joint: refused (MimicJoints::Reject), or kept as an independent coordinate with a
/// MimicJoint remark. Either way the joint it follows must exist and move, and the coupling's
/// figures must be finite.
void check_mimic(const JointSpec& j, const std::vector<JointSpec>& joints,
                 const std::map<std::string, int>& joint_names, MimicJoints policy,
                 const std::string& file,
                 const std::function<void(ModelDiagnostic::Kind, const std::string&, int,
                                          const std::string&)>& remark) {
  const std::string element = "joint '" + j.name + "'";
  const JointMimic& m = *j.mimic;
  auto fail = [&](const std::string& why) { throw ModelError(why, file, element, j.line); };
  const auto followed = joint_names.find(m.joint);
  if (followed == joint_names.end()) fail("<mimic> names joint '" + m.joint + "', which does not exist");
  if (m.joint == j.name) fail("<mimic> names the joint itself");
  if (j.type == JointType::Fixed || joints[followed->second].type == JointType::Fixed)
    fail("<mimic> couples a fixed joint ('" + (j.type == JointType::Fixed ? j.name : m.joint) + "')");
  if (!is_single_dof(j.type) || !is_single_dof(joints[followed->second].type))
    fail("<mimic> couples a joint with several coordinates ('" +
         (!is_single_dof(j.type) ? j.name : m.joint) + "')");
  if (!std::isfinite(m.multiplier) || !std::isfinite(m.offset))
    fail("<mimic> multiplier " + format_number(m.multiplier) + " and offset " +
         format_number(m.offset) + " must be finite");
  const std::string coupling = "q = " + format_number(m.multiplier) + " q('" + m.joint + "') + " +
                               format_number(m.offset);
  if (policy == MimicJoints::Reject)
    fail("mimic joint (" + coupling +
         "): coupled coordinates are not supported; load with ModelCheckOptions::mimic_joints = "
         "MimicJoints::Independent (ardl info/check: --mimic independent) to keep it as an "
         "independent coordinate");
  remark(ModelDiagnostic::Kind::MimicJoint, element, j.line,
         "mimic joint (" + coupling +
             "): loaded as an independent coordinate; the coupling is not enforced (keep q, qd "
             "and qdd of the pair coupled, or identify the pair's columns together)");
}

}  // namespace

ModelBuilder ModelBuilder::with_root_joint(JointType type) const {
  if (type != JointType::Floating && type != JointType::Spherical)
    throw ModelError(std::string("root joint '") + to_string(type) +
                         "' is not a choice (fixed, floating or spherical)",
                     source_);
  // The root link: the one link that is no joint's child (build() reports any other topology).
  std::set<std::string> children;
  for (const JointSpec& j : joints_) children.insert(j.child);
  std::vector<std::string> roots;
  for (const LinkSpec& l : links_)
    if (!children.count(l.name)) roots.push_back(l.name);
  if (roots.size() != 1) return *this;
  auto taken = [&](const std::string& name, auto member) {
    for (const auto& x : member) if (x.name == name) return true;
    return false;
  };
  std::string world = "world", joint = "root_joint";
  while (taken(world, links_)) world += "_";
  while (taken(joint, joints_)) joint += "_";
  ModelBuilder b = *this;
  LinkSpec base;
  base.name = world;
  b.add_link(base);
  JointSpec root;
  root.name = joint;
  root.type = type;
  root.parent = world;
  root.child = roots.front();
  b.add_joint(root);
  return b;
}

Model ModelBuilder::build(const ModelCheckOptions& options) const {
  if (options.root_joint != JointType::Fixed) {
    ModelCheckOptions fixed = options;
    fixed.root_joint = JointType::Fixed;
    return with_root_joint(options.root_joint).build(fixed);
  }
  const std::string& file = source_;
  std::vector<ModelDiagnostic> diagnostics;
  auto remark = [&](ModelDiagnostic::Kind kind, const std::string& element, int line,
                    const std::string& message) {
    ModelDiagnostic d{kind, file, element, line, message};
    if (options.on_diagnostic) options.on_diagnostic(d);
    diagnostics.push_back(std::move(d));
  };
  if (!gravity_.allFinite()) throw ModelError("gravity is not finite", file);
  if (links_.empty()) throw ModelError("model has no links", file);

  // Names are unique, and every joint names existing links.
  std::map<std::string, int> link_index;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const auto& l = links_[i];
    if (l.name.empty()) throw ModelError("a link has an empty name", file, "link", l.line);
    if (!link_index.emplace(l.name, static_cast<int>(i)).second)
      throw ModelError("duplicate link name", file, "link '" + l.name + "'", l.line);
    check_link_values(l, file);
  }
  std::map<std::string, int> joint_names;
  std::vector<int> parent_joint(links_.size(), -1);
  std::vector<std::vector<int>> child_joints(links_.size());
  for (std::size_t k = 0; k < joints_.size(); ++k) {
    const auto& j = joints_[k];
    const std::string element = "joint '" + j.name + "'";
    if (j.name.empty()) throw ModelError("a joint has an empty name", file, "joint", j.line);
    if (!joint_names.emplace(j.name, static_cast<int>(k)).second)
      throw ModelError("duplicate joint name", file, element, j.line);
    auto p = link_index.find(j.parent);
    if (p == link_index.end())
      throw ModelError("parent link '" + j.parent + "' not found", file, element, j.line);
    auto c = link_index.find(j.child);
    if (c == link_index.end())
      throw ModelError("child link '" + j.child + "' not found", file, element, j.line);
    if (parent_joint[c->second] >= 0)
      throw ModelError("link '" + j.child + "' is the child of two joints ('" +
                           joints_[parent_joint[c->second]].name + "' and '" + j.name + "')",
                       file, element, j.line);
    check_joint(j, file, [&](ModelDiagnostic::Kind kind, const std::string& message) {
      remark(kind, element, j.line, message);
    });
    parent_joint[c->second] = static_cast<int>(k);
    child_joints[p->second].push_back(static_cast<int>(k));
  }
  for (const JointSpec& j : joints_)
    if (j.mimic) check_mimic(j, joints_, joint_names, options.mimic_joints, file, remark);

  // Exactly one root, and every link reachable from it (no cycles, no loose parts).
  int root = -1;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (parent_joint[i] >= 0) continue;
    if (root >= 0)
      throw ModelError("the links are not connected into one tree: '" + links_[root].name +
                           "' and '" + links_[i].name + "' both have no parent joint",
                       file, "link '" + links_[i].name + "'", links_[i].line);
    root = static_cast<int>(i);
  }
  if (root < 0) throw ModelError("the joints form a cycle: no link is without a parent joint", file);

  Model model;
  model.name_ = name_;
  model.base_name_ = links_[root].name;
  model.gravity_ = gravity_;
  std::vector<Vector10d> params;
  std::size_t visited = 0;

  // Depth-first walk. Each link is rigidly part of a "host": the moving body it belongs to (-1:
  // the base) at a pose in that body's frame. Fixed joints extend the host, moving joints start a
  // new body; children are visited in declaration order.
  std::function<void(int, int, const Pose&)> visit = [&](int li, int host, const Pose& in_host) {
    ++visited;
    const LinkSpec& link = links_[li];
    model.frames_.push_back({link.name, host, in_host});
    // Links welded to the fixed base never enter the dynamics: only their values were checked.
    if (host >= 0) {
      const std::string why = impossible_inertia(link);
      if (!why.empty() && options.strict)
        throw PhysicalConsistencyError(why, file, "link '" + link.name + "'", link.line);
      if (!why.empty())
        remark(ModelDiagnostic::Kind::ImpossibleInertia, "link '" + link.name + "'", link.line,
               why + "; loaded as the nominal prior (strict loading refuses it)");
    }
    if (host < 0 && link.has_inertia) model.base_mass_ += link.inertia.mass;
    if (host >= 0 && link.has_inertia) {
      const Vector10d local = parameters_from_inertia(link.inertia, link.inertia_rotation);
      Vector10d in_body;
      detail::inertia_to_parent(Transform::from_pose(in_host.rotation, in_host.translation),
                                local.data(), in_body.data());
      params[host] += in_body;
    }
    for (int k : child_joints[li]) {
      const JointSpec& j = joints_[k];
      const int child = link_index.at(j.child);
      const Pose joint_pose = in_host * j.origin;  // joint frame in the host body frame
      if (j.type == JointType::Fixed) {
        visit(child, host, joint_pose);
        continue;
      }
      Body b;
      b.name = j.child;
      b.joint_name = j.name;
      b.joint_type = j.type;
      b.parent = host;
      b.joint_placement = Transform::from_pose(joint_pose.rotation, joint_pose.translation);
      b.axis = is_single_dof(j.type) ? Eigen::Vector3d(j.axis.normalized()) : Eigen::Vector3d::UnitZ();
      b.limits = j.limits;
      if (j.type != JointType::Revolute && j.type != JointType::Prismatic) {
        b.limits.lower = -std::numeric_limits<double>::infinity();
        b.limits.upper = std::numeric_limits<double>::infinity();
      }
      b.dynamics = j.dynamics;
      const int index = static_cast<int>(model.bodies_.size());
      model.bodies_.push_back(b);
      params.push_back(Vector10d::Zero());
      if (host >= 0) model.bodies_[host].children.push_back(index);
      visit(child, index, Pose{});
      model.bodies_[index].subtree_end = static_cast<int>(model.bodies_.size());
    }
  };
  visit(root, -1, Pose{});
  if (visited != links_.size())
    throw ModelError("the joints form a cycle: " + std::to_string(links_.size() - visited) +
                         " link(s) are not reachable from the root link '" + links_[root].name + "'",
                     file);
  // A moving body that carries no mass at all (itself and its subtree) makes M singular. Such
  // models (kinematics-only files, massless fingers) are where identification starts: Y is
  // defined; forward dynamics raises at call time.
  std::vector<double> subtree_mass(params.size());
  for (int i = static_cast<int>(params.size()) - 1; i >= 0; --i) {
    subtree_mass[i] += params[i][0];
    const int p = model.bodies_[i].parent;
    if (p >= 0) subtree_mass[p] += subtree_mass[i];
  }
  for (std::size_t i = 0; i < params.size(); ++i) {
    const int p = model.bodies_[i].parent;
    // Report the top of each massless subtree only.
    if (subtree_mass[i] > 0.0 || (p >= 0 && !(subtree_mass[p] > 0.0))) continue;
    const std::string& n = model.bodies_[i].name;
    remark(ModelDiagnostic::Kind::MasslessSubtree, "link '" + n + "'", links_[link_index.at(n)].line,
           "the link and everything it carries is massless: the mass matrix is singular (forward "
           "dynamics raises; regressors and identification work)");
  }
  model.diagnostics_ = std::move(diagnostics);
  model.index_joints();

  model.parameters_.resize(10 * static_cast<Eigen::Index>(params.size()));
  for (std::size_t i = 0; i < params.size(); ++i)
    model.parameters_.segment<10>(10 * static_cast<Eigen::Index>(i)) = params[i];
  model.index_floating_base();
  return model;
}

}  // namespace ardl
