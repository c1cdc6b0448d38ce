#include "ardl/sim/simulation.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>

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

void check_size(const char* fn, const char* what, Eigen::Index size, int nv) {
  if (size != nv)
    throw DimensionError(std::string(fn) + ": " + what + " has size " + std::to_string(size) +
                         ", expected " + std::to_string(nv));
}

void check_finite(const char* fn, const char* what, const Eigen::Ref<const Eigen::VectorXd>& x,
                  const Model& model) {
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw NonFiniteError(std::string(fn) + ": " + what + "[" + std::to_string(i) + "] (" +
                           model.body(static_cast<int>(i)).joint_name + ") is " + text(x[i]));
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
  if (model.has_multi_dof_joints())
    throw ModelError("Simulation: models with spherical or floating joints are not simulated yet "
                     "(model \"" + model.name() + "\")");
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
      const int expected = b.joint_type == JointType::Prismatic ? mjJNT_SLIDE : mjJNT_HINGE;
      if (m_->jnt_type[j] != expected)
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
  q_ = qd_ = applied_ = qacc_ = q_measured_ = qd_measured_ = tau_measured_ = Eigen::VectorXd::Zero(nv);
  Eigen::VectorXd q0(nv);
  for (int i = 0; i < nv; ++i) q0[i] = m_->qpos0[qpos_[i]];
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
  check_size(fn, "q0", q0.size(), nv());
  check_size(fn, "qd0", qd0.size(), nv());
  check_finite(fn, "q0", q0, model_);
  check_finite(fn, "qd0", qd0, model_);
  detail::WarningCapture capture(warnings_);
  mj_resetData(m_, d_);
  for (int i = 0; i < nv(); ++i) {
    d_->qpos[qpos_[i]] = q0[i];
    d_->qvel[dof_[i]] = qd0[i];
  }
  mj_forward(m_, d_);
  applied_.setZero();
  for (int i = 0; i < nv(); ++i) qacc_[i] = d_->qacc[dof_[i]];
  for (int s = 0; s < 3; ++s) {
    std::seed_seq seq{options_.seed & 0xffffffffu, options_.seed >> 32, std::uint64_t(s)};
    rng_[s].seed(seq);
    normal_[s].reset();
  }
  measure();
}

void Simulation::step(const Eigen::Ref<const Eigen::VectorXd>& tau) {
  const char* fn = "Simulation::step";
  check_size(fn, "tau", tau.size(), nv());
  check_finite(fn, "tau", tau, model_);
  applied_ = tau.cwiseMax(-effort_).cwiseMin(effort_);
  for (int i = 0; i < nv(); ++i) d_->qfrc_applied[dof_[i]] = applied_[i];
  detail::WarningCapture capture(warnings_);
  for (int s = 0; s < substeps_; ++s) {
    const double t_before = d_->time;
    for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC}) d_->warning[w].number = 0;
    mj_step(m_, d_);
    check_state(t_before, s);
  }
  for (int i = 0; i < nv(); ++i) qacc_[i] = d_->qacc[dof_[i]];
  measure();
}

/// MuJoCo replaces a NaN, Inf or huge (> mjMAXVAL) qpos, qvel or qacc by a reset to qpos0 and a
/// warning, and would go on from there: that is a failure of the simulation here.
void Simulation::check_state(double t_before, int substep) {
  static const char* const names[] = {"qpos", "qvel", "qacc"};
  const int kinds[] = {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC};
  for (int k = 0; k < 3; ++k) {
    if (d_->warning[kinds[k]].number == 0) continue;
    const int dof = d_->warning[kinds[k]].lastinfo;
    std::string joint = "DOF " + std::to_string(dof);
    for (int i = 0; i < nv(); ++i)
      if (dof_[i] == dof || (k == 0 && qpos_[i] == dof)) joint = model_.body(i).joint_name;
    throw NonFiniteError("Simulation::step: MuJoCo met a NaN, Inf or huge value in " +
                         std::string(names[k]) + " (" + joint + ") in the step from t = " +
                         text(t_before) + " s (substep " + std::to_string(substep) +
                         "); MuJoCo has reset its state: call reset()");
  }
  for (int i = 0; i < nv(); ++i)
    if (!std::isfinite(d_->qpos[qpos_[i]]) || !std::isfinite(d_->qvel[dof_[i]]))
      throw NonFiniteError("Simulation::step: non-finite state of joint " + model_.body(i).joint_name +
                           " after the step from t = " + text(t_before) + " s");
}

void Simulation::measure() {
  for (int i = 0; i < nv(); ++i) {
    q_[i] = d_->qpos[qpos_[i]];
    qd_[i] = d_->qvel[dof_[i]];
  }
  const Eigen::VectorXd* exact[3] = {&q_, &qd_, &applied_};
  Eigen::VectorXd* measured[3] = {&q_measured_, &qd_measured_, &tau_measured_};
  const double std_dev[3] = {options_.q_noise_std, options_.qd_noise_std, options_.tau_noise_std};
  for (int s = 0; s < 3; ++s) {
    *measured[s] = *exact[s];
    if (std_dev[s] > 0.0)
      for (int i = 0; i < nv(); ++i) (*measured[s])[i] += std_dev[s] * normal_[s](rng_[s]);
  }
}

}  // namespace ardl::sim
