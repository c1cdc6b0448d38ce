#include "ardl/model/model_builder.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "ardl/core/errors.hpp"
#include "../detail/body_inertia.hpp"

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

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

/// Checks the inertia of one link: finite, mass > 0, inertia about the COM symmetric positive
/// definite with the triangle inequality. Massless links (no <inertial>) are allowed.
void validate_link_inertia(const LinkSpec& l, const std::string& file) {
  const std::string element = "link '" + l.name + "'";
  auto fail = [&](const std::string& why) {
    throw PhysicalConsistencyError(why, file, element, l.line);
  };
  if (!l.has_inertia) return;
  const auto& in = l.inertia;
  if (!std::isfinite(in.mass) || !in.com.allFinite() || !in.inertia_com.allFinite() ||
      !l.inertia_rotation.allFinite())
    fail("inertial values are not finite");
  if (!(in.mass > 0.0)) fail("mass " + fmt(in.mass) + " is not positive");
  const Eigen::Matrix3d& I = in.inertia_com;
  const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    fail("inertia matrix is not symmetric");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d p = eig.eigenvalues();  // ascending
  const std::string moments = "(" + fmt(p[0]) + ", " + fmt(p[1]) + ", " + fmt(p[2]) + ")";
  if (!(p[0] > 0.0)) fail("inertia about the COM is not positive definite: principal moments " + moments);
  if (p[0] + p[1] < p[2] * (1.0 - 1e-9))
    fail("principal moments " + moments + " violate the triangle inequality (" + fmt(p[0]) +
         " + " + fmt(p[1]) + " < " + fmt(p[2]) + ")");
}

void validate_joint(const JointSpec& j, const std::string& file) {
  const std::string element = "joint '" + j.name + "'";
  auto fail = [&](const std::string& why) { throw ModelError(why, file, element, j.line); };
  if (!j.origin.rotation.allFinite() || !j.origin.translation.allFinite())
    fail("origin is not finite");
  const Eigen::Matrix3d RtR = j.origin.rotation.transpose() * j.origin.rotation;
  if ((RtR - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9 ||
      j.origin.rotation.determinant() < 0)
    fail("origin rotation is not a rotation matrix");
  if (j.type == JointType::Fixed) return;
  const double n = j.axis.norm();
  if (!std::isfinite(n) || std::abs(n - 1.0) > 1e-9)
    fail("axis (" + fmt(j.axis.x()) + ", " + fmt(j.axis.y()) + ", " + fmt(j.axis.z()) +
         ") is not a unit vector (norm " + fmt(n) + ")");
  const auto& L = j.limits;
  if (std::isnan(L.lower) || std::isnan(L.upper) || std::isnan(L.velocity) || std::isnan(L.effort))
    fail("limits contain NaN");
  if (L.lower > L.upper)
    fail("lower limit " + fmt(L.lower) + " is above upper limit " + fmt(L.upper));
  if (L.velocity < 0 || L.effort < 0) fail("velocity and effort limits must be non-negative");
  if (!std::isfinite(j.dynamics.damping) || !std::isfinite(j.dynamics.friction) ||
      j.dynamics.damping < 0 || j.dynamics.friction < 0)
    fail("damping and friction must be finite and non-negative");
}

}  // namespace

Model ModelBuilder::build() const {
  const std::string& file = source_;
  if (!gravity_.allFinite()) throw ModelError("gravity is not finite", file);
  if (links_.empty()) throw ModelError("model has no links", file);

  // Names are unique, and every joint names existing links.
  std::map<std::string, int> link_index;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const auto& l = links_[i];
    if (l.name.empty()) throw ModelError("a link has an empty name", file, "link", l.line);
    if (!link_index.emplace(l.name, static_cast<int>(i)).second)
      throw ModelError("duplicate link name", file, "link '" + l.name + "'", l.line);
    validate_link_inertia(l, file);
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
    validate_joint(j, file);
    parent_joint[c->second] = static_cast<int>(k);
    child_joints[p->second].push_back(static_cast<int>(k));
  }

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
      b.axis = j.axis.normalized();
      for (int k = 0; k < 3; ++k)
        if (std::abs(b.axis[k]) == 1.0) b.axis_index = k, b.axis_sign = b.axis[k];
      b.placement_rotates = !b.joint_placement.rotation.isIdentity(0.0);
      b.limits = j.limits;
      if (j.type == JointType::Continuous) {
        b.limits.lower = -std::numeric_limits<double>::infinity();
        b.limits.upper = std::numeric_limits<double>::infinity();
      }
      b.dynamics = j.dynamics;
      const int index = static_cast<int>(model.bodies_.size());
      b.q_index = b.v_index = index;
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
  if (model.bodies_.empty())
    throw ModelError("model has no moving joint", file);

  // A body that carries no mass at all (itself and its subtree) would make M singular.
  std::vector<double> subtree_mass(params.size());
  for (int i = static_cast<int>(params.size()) - 1; i >= 0; --i) {
    subtree_mass[i] += params[i][0];
    const int p = model.bodies_[i].parent;
    if (p >= 0) subtree_mass[p] += subtree_mass[i];
    if (!(subtree_mass[i] > 0.0)) {
      const std::string& n = model.bodies_[i].name;
      throw PhysicalConsistencyError(
          "link and everything it carries is massless, which makes the mass matrix singular", file,
          "link '" + n + "'", links_[link_index.at(n)].line);
    }
  }

  model.parameters_.resize(10 * static_cast<Eigen::Index>(params.size()));
  for (std::size_t i = 0; i < params.size(); ++i)
    model.parameters_.segment<10>(10 * static_cast<Eigen::Index>(i)) = params[i];
  return model;
}

}  // namespace ardl
