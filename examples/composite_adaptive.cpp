// Composite adaptive control (Slotine & Li 1989) of the KUKA LWR IV written with ARDL's building
// blocks, like listing 1 of the ARDL paper: the Slotine-Li regressor for the control law, the
// filtered regressor for the prediction error, both in base parameters. The robot is simulated
// with ARDL's own forward dynamics (no friction); the estimate starts at zero and converges.
// ardl::control::CompositeAdaptiveController is the same law, allocation-free and with options.
//
//   composite_adaptive [model.urdf]
#include <ardl/ardl.hpp>

#include <cmath>
#include <iostream>

int main(int argc, char** argv) {
  const ardl::Model robot = ardl::io::load_urdf(argc > 1 ? argv[1] : "models/kuka_lwr4.urdf");
  const int n = robot.nv();
  const auto layout = ardl::ParameterLayout::inertial(robot);
  const ardl::BaseParameters base = ardl::compute_base_parameters(robot, layout);
  const Eigen::VectorXd theta_true = base.project(layout.parameters(robot));
  const int b = base.size();

  const double dt = 1e-3, lambda = 10.0, kd = 20.0, r = 1.0;
  ardl::Workspace ws(robot, layout);
  ardl::FilteredRegressor filtered(robot, layout, base, /*cutoff_hz=*/5.0, dt);
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(b);             // the estimate, base parameters
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(b, b);           // adaptation gain
  const Eigen::VectorXd Kd = kd * ardl::mass_matrix(robot, ws, Eigen::VectorXd::Zero(n)).diagonal();

  // Desired trajectory: two sines per joint; the robot starts on it.
  Eigen::VectorXd q_d(n), qd_d(n), qdd_d(n);
  auto reference = [&](double t) {
    for (int j = 0; j < n; ++j) {
      const double w1 = 0.6 + 0.1 * j, w2 = 1.7 - 0.1 * j;
      q_d[j] = 0.4 * std::sin(w1 * t) + 0.2 * std::sin(w2 * t + j);
      qd_d[j] = 0.4 * w1 * std::cos(w1 * t) + 0.2 * w2 * std::cos(w2 * t + j);
      qdd_d[j] = -0.4 * w1 * w1 * std::sin(w1 * t) - 0.2 * w2 * w2 * std::sin(w2 * t + j);
    }
  };
  reference(0.0);
  Eigen::VectorXd q = q_d, qd = qd_d, tau_prev = Eigen::VectorXd::Zero(n);
  for (int k = 0; k <= 60000; ++k) {
    const double t = k * dt;
    reference(t);
    // Control: sliding variables, then tau = Y_SL,b theta - K_D s.
    const Eigen::VectorXd qd_r = qd_d - lambda * (q - q_d);
    const Eigen::VectorXd qdd_r = qdd_d - lambda * (qd - qd_d);
    const Eigen::VectorXd s = qd - qd_r;
    const Eigen::MatrixXd Y = base.reduce(ardl::slotine_li_regressor(robot, ws, layout, q, qd, qd_r, qdd_r));
    const Eigen::VectorXd tau = Y * theta - Kd.cwiseProduct(s);

    // Learning: filtered regressor and torque (the torque that brought the robot here).
    const Eigen::MatrixXd& W = filtered.update(q, qd);
    const Eigen::VectorXd& tau_f = filtered.filter_torque(tau_prev);
    const Eigen::VectorXd e = W * theta - tau_f;                   // prediction error
    theta -= dt * P * (Y.transpose() * s + r * W.transpose() * e);
    // d/dt P^-1 = W^T R W, by Woodbury with an n x n solve.
    const Eigen::MatrixXd PWt = P * W.transpose();
    const Eigen::MatrixXd S = Eigen::MatrixXd::Identity(n, n) / (r * dt) + W * PWt;
    P -= PWt * S.llt().solve(PWt.transpose());
    P = 0.5 * (P + P.transpose()).eval();

    if (k % 10000 == 0)
      std::cout << "t = " << t << " s: |q - q_d| = " << (q - q_d).norm()
                << " rad, parameter error = " << (theta - theta_true).norm() / theta_true.norm() << std::endl;
    // The robot: one explicit step of its true dynamics.
    const Eigen::VectorXd qdd = ardl::forward_dynamics(robot, ws, q, qd, tau);
    qd += dt * qdd;
    q += dt * qd;
    tau_prev = tau;
  }
  const double error = (theta - theta_true).norm() / theta_true.norm();
  std::cout << "final relative base-parameter error: " << error << "\n";
  return error < 0.1 ? 0 : 1;
}
