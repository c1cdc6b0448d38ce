// Every _into form writes the caller's buffer with what the workspace form returns, and leaves
// the workspace's result as it was.
#include <functional>

#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

TEST(IntoForms, EqualTheWorkspaceFormsAndLeaveTheWorkspaceResultAlone) {
  const Model m = io::load_urdf(model_path("kuka_lwr4.urdf"));
  JointParameterOptions jo;
  jo.viscous = jo.coulomb = true;
  const ParameterLayout layout = ParameterLayout::with_joint_parameters(m, jo);
  Workspace ws(m, layout);
  const int n = m.nv();
  std::mt19937 rng(11);
  Eigen::VectorXd q[2], qd[2], qdd[2], qr[2], qddr[2], sv[2];
  for (int k = 0; k < 2; ++k) {
    q[k] = random_configuration(m, rng);
    qd[k] = random_vector(rng, n), qdd[k] = random_vector(rng, n);
    qr[k] = random_vector(rng, n), qddr[k] = random_vector(rng, n), sv[k] = random_vector(rng, n);
  }
  const Eigen::VectorXd theta = 1.1 * m.parameters();
  const Eigen::VectorXd theta_l = layout.parameters(m) + Eigen::VectorXd::Constant(layout.size(), 0.01);
  using V = Eigen::VectorXd;
  using M = Eigen::MatrixXd;

  // f: the workspace form at state k (returning the workspace's result), g: the _into form at
  // state k. The workspace result of f at state 0 must survive g at state 1, and g's buffer must
  // hold what f gives at state 1.
  auto check = [&](const char* name, auto f, auto g) {
    SCOPED_TRACE(name);
    const auto& result = f(0);
    const auto at_0 = result;
    std::decay_t<decltype(at_0)> out = at_0;
    out.setConstant(1e300);
    g(1, out);
    EXPECT_EQ(result, at_0) << "the _into form wrote the workspace result";
    EXPECT_EQ(out, f(1));
  };
  auto vec = [&](const char* name, std::function<const V&(int)> f, std::function<void(int, V&)> g) {
    check(name, f, g);
  };
  auto mat = [&](const char* name, std::function<const M&(int)> f, std::function<void(int, M&)> g) {
    check(name, f, g);
  };

  vec("inverse_dynamics", [&](int k) -> const V& { return inverse_dynamics(m, ws, q[k], qd[k], qdd[k]); },
      [&](int k, V& o) { inverse_dynamics_into(m, ws, q[k], qd[k], qdd[k], o); });
  vec("inverse_dynamics(theta)",
      [&](int k) -> const V& { return inverse_dynamics(m, ws, q[k], qd[k], qdd[k], theta); },
      [&](int k, V& o) { inverse_dynamics_into(m, ws, q[k], qd[k], qdd[k], theta, o); });
  mat("mass_matrix", [&](int k) -> const M& { return mass_matrix(m, ws, q[k]); },
      [&](int k, M& o) { mass_matrix_into(m, ws, q[k], o); });
  mat("coriolis_matrix", [&](int k) -> const M& { return coriolis_matrix(m, ws, q[k], qd[k]); },
      [&](int k, M& o) { coriolis_matrix_into(m, ws, q[k], qd[k], o); });
  vec("coriolis_times_velocity",
      [&](int k) -> const V& { return coriolis_times_velocity(m, ws, q[k], qd[k]); },
      [&](int k, V& o) { coriolis_times_velocity_into(m, ws, q[k], qd[k], o); });
  vec("coriolis_times_velocity(theta)",
      [&](int k) -> const V& { return coriolis_times_velocity(m, ws, q[k], qd[k], theta); },
      [&](int k, V& o) { coriolis_times_velocity_into(m, ws, q[k], qd[k], theta, o); });
  vec("coriolis_transpose_times_velocity",
      [&](int k) -> const V& { return coriolis_transpose_times_velocity(m, ws, q[k], qd[k]); },
      [&](int k, V& o) { coriolis_transpose_times_velocity_into(m, ws, q[k], qd[k], o); });
  vec("coriolis_transpose_times_velocity(theta)",
      [&](int k) -> const V& { return coriolis_transpose_times_velocity(m, ws, q[k], qd[k], theta); },
      [&](int k, V& o) { coriolis_transpose_times_velocity_into(m, ws, q[k], qd[k], theta, o); });
  vec("gravity_torques", [&](int k) -> const V& { return gravity_torques(m, ws, q[k]); },
      [&](int k, V& o) { gravity_torques_into(m, ws, q[k], o); });
  vec("slotine_li_torques",
      [&](int k) -> const V& { return slotine_li_torques(m, ws, q[k], qd[k], qr[k], qddr[k]); },
      [&](int k, V& o) { slotine_li_torques_into(m, ws, q[k], qd[k], qr[k], qddr[k], o); });
  vec("slotine_li_torques(theta)",
      [&](int k) -> const V& { return slotine_li_torques(m, ws, q[k], qd[k], qr[k], qddr[k], theta); },
      [&](int k, V& o) { slotine_li_torques_into(m, ws, q[k], qd[k], qr[k], qddr[k], theta, o); });
  vec("forward_dynamics",
      [&](int k) -> const V& { return forward_dynamics(m, ws, q[k], qd[k], qdd[k]); },
      [&](int k, V& o) { forward_dynamics_into(m, ws, q[k], qd[k], qdd[k], o); });
  vec("inverse_dynamics_regressor_times",
      [&](int k) -> const V& {
        return inverse_dynamics_regressor_times(m, ws, layout, q[k], qd[k], qdd[k], theta_l);
      },
      [&](int k, V& o) {
        inverse_dynamics_regressor_times_into(m, ws, layout, q[k], qd[k], qdd[k], theta_l, o);
      });
  vec("slotine_li_regressor_times",
      [&](int k) -> const V& {
        return slotine_li_regressor_times(m, ws, layout, q[k], qd[k], qr[k], qddr[k], theta_l);
      },
      [&](int k, V& o) {
        slotine_li_regressor_times_into(m, ws, layout, q[k], qd[k], qr[k], qddr[k], theta_l, o);
      });
  vec("inverse_dynamics_regressor_transpose_times",
      [&](int k) -> const V& {
        return inverse_dynamics_regressor_transpose_times(m, ws, layout, q[k], qd[k], qdd[k], sv[k]);
      },
      [&](int k, V& o) {
        inverse_dynamics_regressor_transpose_times_into(m, ws, layout, q[k], qd[k], qdd[k], sv[k], o);
      });
  vec("slotine_li_regressor_transpose_times",
      [&](int k) -> const V& {
        return slotine_li_regressor_transpose_times(m, ws, layout, q[k], qd[k], qr[k], qddr[k], sv[k]);
      },
      [&](int k, V& o) {
        slotine_li_regressor_transpose_times_into(m, ws, layout, q[k], qd[k], qr[k], qddr[k], sv[k], o);
      });

  // Both products from one pass: equal to the workspace form's two results, which stay put.
  slotine_li_regressor_times_and_transpose_times(m, ws, layout, q[0], qd[0], qr[0], qddr[0], theta_l, sv[0]);
  const V tau_a = ws.tau(), ys_a = ws.regressor_product();
  V tau(n), ys(layout.size());
  slotine_li_regressor_times_and_transpose_times_into(m, ws, layout, q[1], qd[1], qr[1], qddr[1],
                                                      theta_l, sv[1], tau, ys);
  EXPECT_EQ(ws.tau(), tau_a);
  EXPECT_EQ(ws.regressor_product(), ys_a);
  slotine_li_regressor_times_and_transpose_times(m, ws, layout, q[1], qd[1], qr[1], qddr[1], theta_l, sv[1]);
  EXPECT_EQ(tau, ws.tau());
  EXPECT_EQ(ys, ws.regressor_product());
}

}  // namespace
}  // namespace ardl::test
