#include "ardl/sim/mjcf.hpp"

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "ardl/core/errors.hpp"

namespace ardl::sim {

namespace {

using ModelPtr = std::unique_ptr<mjModel, void (*)(mjModel*)>;

std::string name_of(const mjModel* m, mjtObj type, int id, const std::string& fallback) {
  const char* name = mj_id2name(m, type, id);
  return name && *name ? std::string(name) : fallback;
}

/// MuJoCo's quaternion (w, x, y, z) at q as a rotation matrix.
Eigen::Matrix3d rotation(const mjtNum* q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

Eigen::Vector3d vector(const mjtNum* v) { return {v[0], v[1], v[2]}; }

/// What ARDL cannot represent, refused by name before anything is built.
void check_representable(const mjModel* m, const std::string& file) {
  if (m->ntendon > 0)
    throw ModelError("tendons are not supported (coupled joints)", file,
                     "tendon '" + name_of(m, mjOBJ_TENDON, 0, "0") + "'");
  if (m->neq > 0)
    throw ModelError("equality constraints are not supported (closed loops, coupled joints)", file,
                     "equality '" + name_of(m, mjOBJ_EQUALITY, 0, "0") + "'");
}

JointType joint_type(const mjModel* m, int j) {
  switch (m->jnt_type[j]) {
    case mjJNT_FREE: return JointType::Floating;
    case mjJNT_BALL: return JointType::Spherical;
    case mjJNT_SLIDE: return JointType::Prismatic;
    default: return m->jnt_limited[j] ? JointType::Revolute : JointType::Continuous;
  }
}

}  // namespace

Model load_mjcf(const std::string& path, const ModelCheckOptions& options) {
  char error[1000] = "";
  ModelPtr m(mj_loadXML(path.c_str(), nullptr, error, sizeof error), mj_deleteModel);
  if (!m) throw ModelError(std::string("MuJoCo could not load the file: ") + error, path);
  check_representable(m.get(), path);

  ModelBuilder builder(m->names[0] ? std::string(m->names) : std::string("mjcf"), path);
  builder.set_gravity(vector(m->opt.gravity));
  // anchor[b]: the link frame of body b in MuJoCo's body frame (its last joint's anchor).
  std::vector<Eigen::Vector3d> anchor(static_cast<std::size_t>(m->nbody), Eigen::Vector3d::Zero());
  std::vector<std::string> link(static_cast<std::size_t>(m->nbody));
  link[0] = name_of(m.get(), mjOBJ_BODY, 0, "world");
  LinkSpec world;
  world.name = link[0];
  builder.add_link(world);
  // Bodies are numbered parents first.
  for (int b = 1; b < m->nbody; ++b) {
    const std::string body = name_of(m.get(), mjOBJ_BODY, b, "body" + std::to_string(b));
    const int parent = m->body_parentid[b];
    // The body frame in the parent's link frame.
    Pose placement;
    placement.rotation = rotation(m->body_quat + 4 * b);
    placement.translation = vector(m->body_pos + 3 * b) - anchor[static_cast<std::size_t>(parent)];
    std::string from = link[static_cast<std::size_t>(parent)];
    Eigen::Vector3d at = Eigen::Vector3d::Zero();  // the current link frame in the body frame
    const int first = m->body_jntadr[b], count = m->body_jntnum[b];
    for (int k = 0; k < count; ++k) {
      const int j = first + k;
      const int dof = m->jnt_dofadr[j];
      const std::string joint = name_of(m.get(), mjOBJ_JOINT, j, body + "_joint" + std::to_string(k));
      // A free joint's anchor does not move its body (MuJoCo ignores it in the kinematics).
      const Eigen::Vector3d joint_anchor =
          m->jnt_type[j] == mjJNT_FREE ? Eigen::Vector3d::Zero() : vector(m->jnt_pos + 3 * j);
      JointSpec spec;
      spec.name = joint;
      spec.type = joint_type(m.get(), j);
      spec.parent = from;
      spec.child = k + 1 == count ? body : body + "/" + joint;
      spec.origin.rotation = k == 0 ? placement.rotation : Eigen::Matrix3d::Identity();
      spec.origin.translation = k == 0 ? Eigen::Vector3d(placement.translation + placement.rotation * joint_anchor)
                                       : Eigen::Vector3d(joint_anchor - at);
      if (spec.type == JointType::Floating) {
        // The body frame is the free joint's pose in the world (MuJoCo's qpos; its compiler
        // allows free joints only alone in a child of the world, at most 6 dofs per body).
        spec.origin = Pose{};
        placement = Pose{};
      }
      spec.axis = vector(m->jnt_axis + 3 * j);
      // A ball joint's range bounds its rotation angle: not a coordinate's window (not carried).
      if (m->jnt_limited[j] && is_single_dof(spec.type)) {
        spec.limits.lower = m->jnt_range[2 * j];
        spec.limits.upper = m->jnt_range[2 * j + 1];
      }
      spec.dynamics = {m->dof_damping[dof], m->dof_frictionloss[dof], m->dof_armature[dof]};
      if (k + 1 < count) {
        LinkSpec massless;
        massless.name = spec.child;
        builder.add_link(massless);
      }
      builder.add_joint(spec);
      from = spec.child;
      at = joint_anchor;
    }
    LinkSpec l;
    l.name = body;
    l.has_inertia = m->body_mass[b] > 0.0;
    l.inertia.mass = m->body_mass[b];
    l.inertia.com = vector(m->body_ipos + 3 * b) - at;
    l.inertia.inertia_com = vector(m->body_inertia + 3 * b).asDiagonal();
    l.inertia_rotation = rotation(m->body_iquat + 4 * b);
    builder.add_link(l);
    if (count == 0) {
      JointSpec weld;
      weld.name = body + "_weld";
      weld.type = JointType::Fixed;
      weld.parent = from;
      weld.child = body;
      weld.origin = placement;
      builder.add_joint(weld);
    }
    link[static_cast<std::size_t>(b)] = body;
    anchor[static_cast<std::size_t>(b)] = at;
  }
  for (int s = 0; s < m->nsite; ++s) {
    const int b = m->site_bodyid[s];
    LinkSpec site;
    site.name = name_of(m.get(), mjOBJ_SITE, s, "site" + std::to_string(s));
    builder.add_link(site);
    JointSpec weld;
    weld.name = site.name + "_weld";
    weld.type = JointType::Fixed;
    weld.parent = link[static_cast<std::size_t>(b)];
    weld.child = site.name;
    weld.origin.rotation = rotation(m->site_quat + 4 * s);
    weld.origin.translation = vector(m->site_pos + 3 * s) - anchor[static_cast<std::size_t>(b)];
    builder.add_joint(weld);
  }
  return builder.build(options);
}

}  // namespace ardl::sim
