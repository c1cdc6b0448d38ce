#include "ardl/sim/simulation.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>

#include "../model/check_inputs.hpp"
#include "ardl/model/configuration.hpp"
#include "mujoco_capture.hpp"

namespace ardl::sim {
namespace {

std::string text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", x);
  return buf;
}

bool finite_non_negative(double x) { return std::isfinite(x) && x >= 0.0; }

/// Whether MuJoCo's collision detection could find a contact: an explicit <pair>, or two geoms
/// g1, g2 with contype[g1] & conaffinity[g2] non-zero. Without either, every pair is filtered
/// out after the broad phase, which still costs about a microsecond per step (on the LWR IV,
/// a fifth of the step).
bool some_geoms_can_collide(const mjModel* m) {
  if (m->npair > 0) return true;
  int contype = 0, conaffinity = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    contype |= m->geom_contype[g];
    conaffinity |= m->geom_conaffinity[g];
  }
  return (contype & conaffinity) != 0;
}

void check_size(const char* fn, const char* what, Eigen::Index size, int expected) {
  if (size != expected)
    throw DimensionError(std::string(fn) + ": " + what + " has size " + std::to_string(size) +
                         ", expected " + std::to_string(expected));
}

/// The joint that owns entry i of a position-sized (`position`) or velocity-sized vector.
const std::string& joint_of_coordinate(const Model& model, Eigen::Index i, bool position) {
  for (int b = model.num_bodies() - 1; b > 0; --b) {
    const JointModel& J = model.joint_model(b);
    if (i >= (position ? J.idx_q() : J.idx_v())) return model.body(b).joint_name;
  }
  return model.body(0).joint_name;
}

void check_finite(const char* fn, const char* what, const Eigen::Ref<const Eigen::VectorXd>& x,
                  const Model& model, bool position = false) {
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw NonFiniteError(std::string(fn) + ": " + what + "[" + std::to_string(i) + "] (" +
                           joint_of_coordinate(model, i, position) + ") is " + text(x[i]));
}

int mujoco_joint_type(JointType type) {
  switch (type) {
    case JointType::Floating: return mjJNT_FREE;
    case JointType::Spherical: return mjJNT_BALL;
    case JointType::Prismatic: return mjJNT_SLIDE;
    default: return mjJNT_HINGE;
  }
}

Eigen::Map<Eigen::Vector3d> vector3(double* c) { return Eigen::Map<Eigen::Vector3d>(c); }

/// The rotation of MuJoCo's quaternion (w, x, y, z) at c.
Eigen::Matrix3d mujoco_rotation(const double* c) {
  return Eigen::Quaterniond(c[0], c[1], c[2], c[3]).normalized().toRotationMatrix();
}

const char* mujoco_joint_kind(int type) {
  switch (type) {
    case mjJNT_FREE: return "free";
    case mjJNT_BALL: return "ball";
    case mjJNT_SLIDE: return "slide";
    default: return "hinge";
  }
}

}  // namespace

Simulation::Simulation(const Model& model, const std::string& mujoco_file,
                       const SimulationOptions& options)
    : model_(model), options_(options) {
  const int nv = model.nv();
  if (!(options.control_rate_hz > 0.0 && std::isfinite(options.control_rate_hz)))
    throw InvalidArgumentError("Simulation: control_rate_hz (" + text(options.control_rate_hz) +
                               ") must be positive and finite");
  if (!finite_non_negative(options.timestep))
    throw InvalidArgumentError("Simulation: timestep (" + text(options.timestep) +
                               ") must be 0 (the file's) or positive");
  if (!finite_non_negative(options.q_noise_std) || !finite_non_negative(options.qd_noise_std) ||
      !finite_non_negative(options.tau_noise_std))
    throw InvalidArgumentError("Simulation: noise standard deviations must be finite and >= 0");

  detail::install_mujoco_handlers();
  detail::WarningCapture capture(warnings_);
  char error[1000] = "";
  m_ = mj_loadXML(mujoco_file.c_str(), nullptr, error, sizeof(error));
  if (!m_) throw ModelError(std::string("MuJoCo could not load the file: ") + error, mujoco_file);
  if (error[0]) warnings_ += std::string(error) + "\n";  // compiler warnings of a loaded model
  d_ = mj_makeData(m_);
  if (!d_) {
    mj_deleteModel(m_);
    throw ModelError("MuJoCo could not allocate its data", mujoco_file);
  }
  try {
    // ARDL joint i -> MuJoCo joint of the same name and kind.
    for (const Body& b : model.bodies()) {
      const int j = mj_name2id(m_, mjOBJ_JOINT, b.joint_name.c_str());
      if (j < 0)
        throw ModelError("the MuJoCo model has no joint \"" + b.joint_name + "\" of the ARDL model",
                         mujoco_file, b.joint_name);
      if (m_->jnt_type[j] != mujoco_joint_type(b.joint_type))
        throw ModelError(std::string("joint \"") + b.joint_name + "\" is a MuJoCo " +
                             mujoco_joint_kind(m_->jnt_type[j]) + " joint, the ARDL model has a " +
                             to_string(b.joint_type) + " joint",
                         mujoco_file, b.joint_name);
      dof_.push_back(m_->jnt_dofadr[j]);
      qpos_.push_back(m_->jnt_qposadr[j]);
    }
    if (m_->nv != nv) {
      std::string extra;
      for (int j = 0; j < m_->njnt; ++j) {
        const char* name = mj_id2name(m_, mjOBJ_JOINT, j);
        if (!name || !model.find_joint(name)) extra += std::string(extra.empty() ? "" : ", ") + (name ? name : "(unnamed)");
      }
      throw ModelError("the MuJoCo model has " + std::to_string(m_->nv) + " DOFs, the ARDL model " +
                           std::to_string(nv) + "; joints not in the ARDL model: " + extra,
                       mujoco_file);
    }

    if (options.timestep > 0.0) m_->opt.timestep = options.timestep;
    period_ = 1.0 / options.control_rate_hz;
    const double ratio = period_ / m_->opt.timestep;
    substeps_ = static_cast<int>(std::llround(ratio));
    if (substeps_ < 1 || std::abs(substeps_ * m_->opt.timestep - period_) > 1e-9 * period_)
      throw InvalidArgumentError("Simulation: the control period 1 / " +
                                 text(options.control_rate_hz) + " Hz is not a whole " +
                                 "number of MuJoCo timesteps (" + text(m_->opt.timestep) + " s)");

    if (!options.joint_damping)
      for (int i = 0; i < m_->nv; ++i) m_->dof_damping[i] = 0.0;
    if (!options.joint_friction)
      for (int i = 0; i < m_->nv; ++i) m_->dof_frictionloss[i] = 0.0;
    detects_contacts_ = options.contacts && some_geoms_can_collide(m_) &&
                        !(m_->opt.disableflags & mjDSBL_CONTACT);
    if (!detects_contacts_) m_->opt.disableflags |= mjDSBL_CONTACT;
    m_->opt.disableflags |= mjDSBL_ACTUATION;
    // Constants derived from friction loss and armature (dof_invweight0, ...) must be recomputed
    // after changing them, else the friction constraint keeps its stale regularisation.
    mj_setConst(m_, d_);
  } catch (...) {
    mj_deleteData(d_);
    mj_deleteModel(m_);
    throw;
  }

  effort_ = options.clip_torque ? model.effort_limits()
                                : Eigen::VectorXd::Constant(nv, std::numeric_limits<double>::infinity());
  qd_ = applied_ = qacc_ = qd_measured_ = tau_measured_ = noise_ = Eigen::VectorXd::Zero(nv);
  q_ = q_measured_ = Eigen::VectorXd::Zero(model.nq());
  qpos_before_ = Eigen::VectorXd::Zero(m_->nq);
  qvel_before_ = Eigen::VectorXd::Zero(m_->nv);
  Eigen::VectorXd q0(model.nq());
  to_ardl(m_->qpos0, qvel_before_.data(), q0, noise_);
  reset(q0, Eigen::VectorXd::Zero(nv));
}

Simulation::~Simulation() {
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

double Simulation::timestep() const { return m_->opt.timestep; }
double Simulation::time() const { return d_->time; }

void Simulation::reset(const Eigen::Ref<const Eigen::VectorXd>& q0,
                       const Eigen::Ref<const Eigen::VectorXd>& qd0) {
  const char* fn = "Simulation::reset";
  check_size(fn, "q0", q0.size(), model_.nq());
  check_size(fn, "qd0", qd0.size(), nv());
  check_finite(fn, "q0", q0, model_, true);
  check_finite(fn, "qd0", qd0, model_);
  ardl::detail::check_quaternions(fn, "q0", q0.data(), model_);
  detail::WarningCapture capture(warnings_);
  mj_resetData(m_, d_);
  to_mujoco(q0, qd0);
  mj_forward(m_, d_);
  applied_.setZero();
  for (int s = 0; s < 3; ++s) {
    std::seed_seq seq{options_.seed & 0xffffffffu, options_.seed >> 32, std::uint64_t(s)};
    rng_[s].seed(seq);
    normal_[s].reset();
  }
  measure();
  mju_copy(qpos_before_.data(), d_->qpos, m_->nq);
  mju_copy(qvel_before_.data(), d_->qvel, m_->nv);
  measure_acceleration();
}

void Simulation::step(const Eigen::Ref<const Eigen::VectorXd>& tau) {
  const char* fn = "Simulation::step";
  check_size(fn, "tau", tau.size(), nv());
  check_finite(fn, "tau", tau, model_);
  applied_ = tau.cwiseMax(-effort_).cwiseMin(effort_);
  detail::WarningCapture capture(warnings_);
  for (int s = 0; s < substeps_; ++s) {
    const double t_before = d_->time;
    apply_torque();  // a floating joint's wrench stays fixed in the body as it turns
    for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC}) d_->warning[w].number = 0;
    if (s + 1 == substeps_) {  // the state qacc is taken at
      mju_copy(qpos_before_.data(), d_->qpos, m_->nq);
      mju_copy(qvel_before_.data(), d_->qvel, m_->nv);
    }
    mj_step(m_, d_);
    check_state(t_before, s);
  }
  measure_acceleration();
  measure();
}

/// MuJoCo replaces a NaN, Inf or huge (> mjMAXVAL) qpos, qvel or qacc by a reset to qpos0 and a
/// warning, and would go on from there: that is a failure of the simulation here.
void Simulation::check_state(double t_before, int substep) {
  static const char* const names[] = {"qpos", "qvel", "qacc"};
  const int kinds[] = {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC};
  const int num_joints = model_.num_bodies();
  for (int k = 0; k < 3; ++k) {
    if (d_->warning[kinds[k]].number == 0) continue;
    const int index = d_->warning[kinds[k]].lastinfo;  // a qpos index for qpos, else a DOF
    std::string joint = "DOF " + std::to_string(index);
    for (int i = 0; i < num_joints; ++i) {
      const int first = k == 0 ? qpos_[i] : dof_[i];
      const JointModel& J = model_.joint_model(i);
      if (index >= first && index < first + (k == 0 ? J.nq() : J.nv())) joint = model_.body(i).joint_name;
    }
    throw NonFiniteError("Simulation::step: MuJoCo met a NaN, Inf or huge value in " +
                         std::string(names[k]) + " (" + joint + ") in the step from t = " +
                         text(t_before) + " s (substep " + std::to_string(substep) +
                         "); MuJoCo has reset its state: call reset()");
  }
  for (int i = 0; i < num_joints; ++i) {
    const JointModel& J = model_.joint_model(i);
    bool finite = true;
    for (int c = 0; c < J.nq(); ++c) finite = finite && std::isfinite(d_->qpos[qpos_[i] + c]);
    for (int c = 0; c < J.nv(); ++c) finite = finite && std::isfinite(d_->qvel[dof_[i] + c]);
    if (!finite)
      throw NonFiniteError("Simulation::step: non-finite state of joint " + model_.body(i).joint_name +
                           " after the step from t = " + text(t_before) + " s");
  }
}

// Coordinates. ARDL's spherical joint: quaternion (x, y, z, w), body angular velocity; MuJoCo's
// ball: (w, x, y, z), the same velocity. ARDL's floating joint: position and quaternion
// (x, y, z, w) of the body in the joint frame, and the body twist (angular; linear),
// v = A qvel with A = [0 I; R^T 0], R the body's rotation in the world; MuJoCo's free joint (a
// child of the world): the body's position and (w, x, y, z) in the world, world linear velocity
// and body angular velocity. Generalised forces
// map with A^T (the same power tau^T v), accelerations with d/dt (A qvel) = A qacc + dA/dt qvel,
// whose linear part is R^T a_world - w x (R^T v_world).

void Simulation::to_ardl(const double* qpos, const double* qvel, Eigen::Ref<Eigen::VectorXd> q,
                         Eigen::Ref<Eigen::VectorXd> v) const {
  for (int i = 0; i < model_.num_bodies(); ++i) {
    const JointModel& J = model_.joint_model(i);
    const double* p = qpos + qpos_[i];
    const double* w = qvel + dof_[i];
    const int iq = J.idx_q(), iv = J.idx_v();
    switch (J.type()) {
      case JointType::Floating: {
        // MuJoCo's pose is the body's in the world, ARDL's the body's in the joint frame (the
        // joint's placement in the world): T = P^-1 T_world.
        const Transform& P = J.placement();  // rotation R_P^T, translation t_P
        const Eigen::Quaterniond Q_world(p[3], p[4], p[5], p[6]);
        const Eigen::Quaterniond Q = (Eigen::Quaterniond(P.rotation) * Q_world).normalized();
        q.segment<3>(iq) = P.rotation * (Eigen::Map<const Eigen::Vector3d>(p) - P.translation);
        q.segment<4>(iq + 3) = Q.coeffs();
        v.segment<3>(iv) = Eigen::Map<const Eigen::Vector3d>(w + 3);
        v.segment<3>(iv + 3) = mujoco_rotation(p + 3).transpose() * Eigen::Map<const Eigen::Vector3d>(w);
        break;
      }
      case JointType::Spherical:
        q.segment<3>(iq) = Eigen::Map<const Eigen::Vector3d>(p + 1);
        q[iq + 3] = p[0];
        v.segment<3>(iv) = Eigen::Map<const Eigen::Vector3d>(w);
        break;
      default:
        q[iq] = p[0];
        v[iv] = w[0];
    }
  }
}

void Simulation::to_mujoco(const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& v) {
  for (int i = 0; i < model_.num_bodies(); ++i) {
    const JointModel& J = model_.joint_model(i);
    double* p = d_->qpos + qpos_[i];
    double* w = d_->qvel + dof_[i];
    const int iq = J.idx_q(), iv = J.idx_v();
    switch (J.type()) {
      case JointType::Floating: {
        // T_world = P T, P the joint's placement in the world (see to_ardl()).
        const Transform& P = J.placement();
        const Eigen::Quaterniond Q =
            Eigen::Quaterniond(q[iq + 6], q[iq + 3], q[iq + 4], q[iq + 5]).normalized();
        const Eigen::Quaterniond Q_world =
            (Eigen::Quaterniond(Eigen::Matrix3d(P.rotation.transpose())) * Q).normalized();
        vector3(p) = P.rotation.transpose() * q.segment<3>(iq) + P.translation;
        p[3] = Q_world.w();
        vector3(p + 4) = Q_world.vec();
        vector3(w) = Q_world.toRotationMatrix() * v.segment<3>(iv + 3);
        vector3(w + 3) = v.segment<3>(iv);
        break;
      }
      case JointType::Spherical: {
        const Eigen::Quaterniond Q =
            Eigen::Quaterniond(q[iq + 3], q[iq], q[iq + 1], q[iq + 2]).normalized();
        p[0] = Q.w();
        vector3(p + 1) = Q.vec();
        vector3(w) = v.segment<3>(iv);
        break;
      }
      default:
        p[0] = q[iq];
        w[0] = v[iv];
    }
  }
}

void Simulation::apply_torque() {
  for (int i = 0; i < model_.num_bodies(); ++i) {
    const JointModel& J = model_.joint_model(i);
    double* f = d_->qfrc_applied + dof_[i];
    const int iv = J.idx_v();
    if (J.type() == JointType::Floating) {
      vector3(f) = mujoco_rotation(d_->qpos + qpos_[i] + 3) * applied_.segment<3>(iv + 3);
      vector3(f + 3) = applied_.segment<3>(iv);
    } else {
      for (int c = 0; c < J.nv(); ++c) f[c] = applied_[iv + c];
    }
  }
}

void Simulation::measure_acceleration() {
  for (int i = 0; i < model_.num_bodies(); ++i) {
    const JointModel& J = model_.joint_model(i);
    const double* a = d_->qacc + dof_[i];
    const int iv = J.idx_v();
    if (J.type() == JointType::Floating) {
      const Eigen::Matrix3d R = mujoco_rotation(qpos_before_.data() + qpos_[i] + 3);
      const Eigen::Vector3d w = qvel_before_.segment<3>(dof_[i] + 3);
      const Eigen::Vector3d v_body = R.transpose() * qvel_before_.segment<3>(dof_[i]);
      qacc_.segment<3>(iv) = Eigen::Map<const Eigen::Vector3d>(a + 3);
      qacc_.segment<3>(iv + 3) = R.transpose() * Eigen::Map<const Eigen::Vector3d>(a) - w.cross(v_body);
    } else {
      for (int c = 0; c < J.nv(); ++c) qacc_[iv + c] = a[c];
    }
  }
}

void Simulation::measure() {
  to_ardl(d_->qpos, d_->qvel, q_, qd_);
  auto add_noise = [&](int stream, double std_dev, Eigen::VectorXd& x) {
    if (std_dev > 0.0)
      for (int i = 0; i < nv(); ++i) x[i] += std_dev * normal_[stream](rng_[stream]);
  };
  // The position noise is a velocity-sized draw n: q (+) n (integrate()), so that quaternions
  // stay unit; on single-coordinate joints that is q + n.
  noise_.setZero();
  add_noise(0, options_.q_noise_std, noise_);
  if (model_.has_multi_dof_joints())
    integrate_into(model_, q_, noise_, 1.0, q_measured_);
  else
    q_measured_ = q_ + noise_;
  qd_measured_ = qd_;
  add_noise(1, options_.qd_noise_std, qd_measured_);
  tau_measured_ = applied_;
  add_noise(2, options_.tau_noise_std, tau_measured_);
}

}  // namespace ardl::sim
