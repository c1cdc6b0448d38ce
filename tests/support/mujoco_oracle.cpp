#include "mujoco_oracle.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "ardl/model/inertial_parameters.hpp"

namespace ardl::test {

MujocoOracle::MujocoOracle(const std::string& source, bool is_text) {
  std::string path = source;
  if (is_text) {
    char name[] = "/tmp/ardl_mjcf_XXXXXX";
    const int fd = mkstemp(name);
    if (fd < 0) throw std::runtime_error("cannot create a temporary file");
    close(fd);
    path = std::string(name) + ".xml";
    std::rename(name, path.c_str());
    std::ofstream(path) << source;
  }
  char error[1000] = "";
  m_ = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (is_text) std::remove(path.c_str());
  if (!m_) throw std::runtime_error("MuJoCo could not load " + source.substr(0, 200) + ": " + error);
  d_ = mj_makeData(m_);
}

MujocoOracle::~MujocoOracle() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

int MujocoOracle::nv() const { return m_->nv; }

std::vector<int> MujocoOracle::dof_of(const Model& model) const {
  std::vector<int> dof;
  for (const auto& b : model.bodies()) {
    const int j = mj_name2id(m_, mjOBJ_JOINT, b.joint_name.c_str());
    if (j < 0) throw std::runtime_error("MuJoCo model has no joint " + b.joint_name);
    dof.push_back(m_->jnt_dofadr[j]);
  }
  return dof;
}

Eigen::VectorXd MujocoOracle::parameters_for(const Model& model) const {
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(model.num_parameters());
  for (int b = 1; b < m_->nbody; ++b) {
    const char* name = mj_id2name(m_, mjOBJ_BODY, b);
    if (!name) continue;
    auto frame = model.find_frame(name);
    if (!frame) continue;
    const Frame& f = model.frames()[*frame];
    if (f.body < 0) continue;  // welded to the base: does not enter the dynamics
    const mjtNum* iq = m_->body_iquat + 4 * b;
    RigidBodyInertia in;
    in.mass = m_->body_mass[b];
    in.com = Eigen::Vector3d(m_->body_ipos + 3 * b);
    in.inertia_com = Eigen::Vector3d(m_->body_inertia + 3 * b).asDiagonal();
    const Eigen::Matrix3d R = Eigen::Quaterniond(iq[0], iq[1], iq[2], iq[3]).normalized().toRotationMatrix();
    const Vector10d local = parameters_from_inertia(in, R);
    theta.segment<10>(10 * f.body) +=
        transform_parameters(f.placement.rotation, f.placement.translation, local);
  }
  return theta;
}

void MujocoOracle::evaluate(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            Eigen::MatrixXd& M, Eigen::VectorXd& bias) {
  const std::vector<int> dof = dof_of(model);
  for (int i = 0; i < model.nv(); ++i) {
    // One-DOF joints: qpos address equals the DOF address for hinge/slide-only models.
    d_->qpos[dof[i]] = q[i];
    d_->qvel[dof[i]] = qd[i];
  }
  mj_forward(m_, d_);
  std::vector<mjtNum> full(m_->nv * m_->nv);
  mj_fullM(m_, full.data(), d_->qM);
  M.resize(model.nv(), model.nv());
  bias.resize(model.nv());
  for (int i = 0; i < model.nv(); ++i) {
    bias[i] = d_->qfrc_bias[dof[i]];
    for (int j = 0; j < model.nv(); ++j) M(i, j) = full[dof[i] * m_->nv + dof[j]];
  }
}

}  // namespace ardl::test
