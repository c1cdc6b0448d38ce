// MuJoCo as the oracle for floating robots: M and the bias forces C qd + g of MJCF models with
// free and ball joints, loaded by load_mjcf() and compiled by MuJoCo itself, at random states.
// MuJoCo's free joint moves with (world linear, body angular) velocity, ARDL's with the body
// twist (angular, linear): v_ardl = A v_mujoco, so M_mujoco = A^T M A and
// bias_mujoco = A^T (M dA/dt v_mujoco + bias), with dA/dt v_mujoco = (0, -w x v) on the free
// joint's block (the body-frame linear velocity turns with the body). The models are in
// tests/data/mjcf/.
#include <mujoco/mujoco.h>

#include <memory>
#include <random>

#include "ardl/sim/mjcf.hpp"
#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

/// A model of tests/data/mjcf/ (shared with bench/bench_floating_base.cpp).
std::string mjcf_path(const std::string& name) { return std::string(ARDL_TEST_DATA_DIR) + "/mjcf/" + name; }

/// MuJoCo's state of an ARDL state, and the matrix A with v_ardl = A v_mujoco.
struct MujocoState {
  Eigen::VectorXd qpos, qvel, Adot_v;  // Adot_v: dA/dt v_mujoco, in ARDL's velocity coordinates
  Eigen::MatrixXd A;
};

MujocoState to_mujoco(const Model& model, const mjModel* m, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& v) {
  MujocoState s{Eigen::VectorXd::Zero(m->nq), Eigen::VectorXd::Zero(m->nv),
                Eigen::VectorXd::Zero(model.nv()), Eigen::MatrixXd::Zero(model.nv(), m->nv)};
  for (int i = 0; i < model.num_bodies(); ++i) {
    const JointModel& J = model.joint_model(i);
    const int j = mj_name2id(m, mjOBJ_JOINT, model.body(i).joint_name.c_str());
    EXPECT_GE(j, 0) << model.body(i).joint_name;
    const int qa = m->jnt_qposadr[j], da = m->jnt_dofadr[j], iq = J.idx_q(), iv = J.idx_v();
    auto quaternion = [&](int from, int to) {  // (x, y, z, w) -> (w, x, y, z)
      s.qpos[to] = q[from + 3];
      for (int k = 0; k < 3; ++k) s.qpos[to + 1 + k] = q[from + k];
    };
    switch (J.type()) {
      case JointType::Spherical:
        quaternion(iq, qa);
        s.qvel.segment<3>(da) = v.segment<3>(iv);
        s.A.block<3, 3>(iv, da).setIdentity();
        break;
      case JointType::Floating: {
        s.qpos.segment<3>(qa) = q.segment<3>(iq);
        quaternion(iq + 3, qa + 3);
        const Eigen::Matrix3d R =
            Eigen::Quaterniond(q[iq + 6], q[iq + 3], q[iq + 4], q[iq + 5]).toRotationMatrix();
        s.qvel.segment<3>(da) = R * v.segment<3>(iv + 3);
        s.qvel.segment<3>(da + 3) = v.segment<3>(iv);
        s.A.block<3, 3>(iv, da + 3).setIdentity();
        s.A.block<3, 3>(iv + 3, da) = R.transpose();
        s.Adot_v.segment<3>(iv + 3) = -v.segment<3>(iv).cross(v.segment<3>(iv + 3));
        break;
      }
      default:
        s.qpos[qa] = q[iq];
        s.qvel[da] = v[iv];
        s.A(iv, da) = 1.0;
    }
  }
  return s;
}

/// `subtree`: whether the model runs the single-coordinate passes on its floating-base subtree.
void expect_mujoco_dynamics(const std::string& name, int expected_nv, bool subtree) {
  const std::string path = mjcf_path(name);
  const Model model = sim::load_mjcf(path);
  ASSERT_TRUE(model.has_multi_dof_joints());
  ASSERT_EQ(model.floating_base_subtree() != nullptr, subtree);
  ASSERT_EQ(model.nv(), expected_nv);
  char error[1000] = "";
  std::unique_ptr<mjModel, void (*)(mjModel*)> m(mj_loadXML(path.c_str(), nullptr, error, sizeof error),
                                                  mj_deleteModel);
  ASSERT_TRUE(m) << error;
  ASSERT_EQ(m->nv, model.nv());
  ASSERT_EQ(m->nq, model.nq());
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m.get()), mj_deleteData);
  Workspace ws(model);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  double M_error = 0.0, bias_error = 0.0;
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::VectorXd q = random_configuration(model, rng);
    Eigen::VectorXd v(model.nv());
    for (Eigen::Index k = 0; k < v.size(); ++k) v[k] = u(rng);
    const MujocoState s = to_mujoco(model, m.get(), q, v);
    mju_copy(d->qpos, s.qpos.data(), m->nq);
    mju_copy(d->qvel, s.qvel.data(), m->nv);
    mj_forward(m.get(), d.get());
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M_mj(m->nv, m->nv);
    mj_fullM(m.get(), M_mj.data(), d->qM);
    const Eigen::VectorXd bias_mj = Eigen::Map<const Eigen::VectorXd>(d->qfrc_bias, m->nv);

    const Eigen::MatrixXd M = mass_matrix(model, ws, q);
    const Eigen::VectorXd bias = inverse_dynamics(model, ws, q, v, Eigen::VectorXd::Zero(model.nv()));
    const Eigen::MatrixXd M_expected = s.A.transpose() * M * s.A;
    const Eigen::VectorXd bias_expected = s.A.transpose() * (M * s.Adot_v + bias);
    M_error = std::max(M_error, relative_error(M_expected, M_mj));
    bias_error = std::max(bias_error, relative_error(bias_expected, bias_mj));
  }
  EXPECT_LT(M_error, 1e-9) << name;
  EXPECT_LT(bias_error, 1e-9) << name;
  std::printf("[ %s ] vs MuJoCo: M %.1e, bias %.1e\n", name.c_str(), M_error, bias_error);
}

TEST(FloatingBaseMujoco, HumanoidWithFreeAndBallJoints) {
  expect_mujoco_dynamics("floating_humanoid.xml", 6 + 3 + 1 + 3 + 1 + 1 + 1, false);
}

TEST(FloatingBaseMujoco, QuadrupedWithFreeRootAndHinges) {
  expect_mujoco_dynamics("floating_quadruped.xml", 6 + 3 + 2 + 1, true);
}

TEST(FloatingBaseMujoco, FixedChainOfBallJoints) {
  expect_mujoco_dynamics("ball_chain.xml", 3 + 3 + 1, false);
}

}  // namespace
}  // namespace ardl::test
