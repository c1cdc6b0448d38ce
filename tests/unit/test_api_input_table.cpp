// Every public function checks its inputs: one table of bad calls (a wrong size, a NaN in each
// floating input it reads, an option outside its range, an unknown name or index), each with the
// exact error type it must raise and a fragment of the message naming the function and the
// argument. ardl::sim has its own tests.
#include <functional>
#include <limits>
#include <set>
#include <typeinfo>

#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

using ::testing::HasSubstr;

const double kNaN = std::numeric_limits<double>::quiet_NaN();

enum class Expect { Dimension, NonFinite, InvalidArgument, Model, PhysicalConsistency };

const char* name_of(Expect e) {
  switch (e) {
    case Expect::Dimension: return "DimensionError";
    case Expect::NonFinite: return "NonFiniteError";
    case Expect::InvalidArgument: return "InvalidArgumentError";
    case Expect::Model: return "ModelError";
    case Expect::PhysicalConsistency: return "PhysicalConsistencyError";
  }
  return "?";
}

const std::type_info& type_of(Expect e) {
  switch (e) {
    case Expect::Dimension: return typeid(DimensionError);
    case Expect::NonFinite: return typeid(NonFiniteError);
    case Expect::InvalidArgument: return typeid(InvalidArgumentError);
    case Expect::Model: return typeid(ModelError);
    case Expect::PhysicalConsistency: return typeid(PhysicalConsistencyError);
  }
  return typeid(void);
}

struct Row {
  std::string function;  ///< the public function (overloads told apart by a suffix)
  std::function<void()> call;
  Expect expected;
  std::string fragment;  ///< part of e.what()
};

/// Every public function of include/ardl (without ardl::sim) that takes an input it can check,
/// read from the headers. Overloads: "(theta)" takes a caller's parameter vector, "(base)" base
/// parameters. Not listed: accessors without arguments, Workspace (sized from a model; a
/// workspace of another model is rejected by each algorithm), the fixed-size value converters of
/// inertial_parameters.hpp and spatial.hpp.
const std::vector<std::string>& public_functions() {
  static const std::vector<std::string> names = {
      // algorithms/dynamics.hpp
      "inverse_dynamics",
      "inverse_dynamics(theta)",
      "inverse_dynamics_into",
      "inverse_dynamics_into(theta)",
      "mass_matrix",
      "mass_matrix(theta)",
      "mass_matrix_into",
      "mass_matrix_into(theta)",
      "coriolis_matrix",
      "coriolis_matrix(theta)",
      "coriolis_matrix_into",
      "coriolis_matrix_into(theta)",
      "coriolis_times_velocity",
      "coriolis_times_velocity(theta)",
      "coriolis_times_velocity_into",
      "coriolis_times_velocity_into(theta)",
      "coriolis_transpose_times_velocity",
      "coriolis_transpose_times_velocity(theta)",
      "coriolis_transpose_times_velocity_into",
      "coriolis_transpose_times_velocity_into(theta)",
      "gravity_torques",
      "gravity_torques(theta)",
      "gravity_torques_into",
      "gravity_torques_into(theta)",
      "slotine_li_torques",
      "slotine_li_torques(theta)",
      "slotine_li_torques_into",
      "slotine_li_torques_into(theta)",
      "forward_dynamics",
      "forward_dynamics(theta)",
      "forward_dynamics_into",
      "forward_dynamics_into(theta)",
      "kinetic_energy",
      "kinetic_energy(theta)",
      "potential_energy",
      "potential_energy(theta)",
      // algorithms/dynamics_derivatives.hpp
      "inverse_dynamics_derivatives",
      "inverse_dynamics_derivatives(theta)",
      "regressor_times_derivatives",
      // algorithms/kinematics.hpp, jacobian.hpp
      "forward_kinematics",
      "frame_pose",
      "body_velocities",
      "frame_velocity",
      "frame_jacobian",
      "frame_jacobian_into",
      "frame_jacobian_time_derivative",
      "frame_jacobian_time_derivative_into",
      // regressors/regressors.hpp
      "inverse_dynamics_regressor",
      "inverse_dynamics_regressor_into",
      "slotine_li_regressor",
      "slotine_li_regressor_into",
      "inverse_dynamics_regressor_times",
      "slotine_li_regressor_times",
      "inverse_dynamics_regressor_transpose_times",
      "slotine_li_regressor_transpose_times",
      "slotine_li_regressor_times_and_transpose_times",
      "inverse_dynamics_regressor_times_into",
      "slotine_li_regressor_times_into",
      "inverse_dynamics_regressor_transpose_times_into",
      "slotine_li_regressor_transpose_times_into",
      "slotine_li_regressor_times_and_transpose_times_into",
      // regressors/base_parameters.hpp
      "compute_base_parameters",
      "BaseParameters::project",
      "BaseParameters::reduce",
      "BaseParameters::reduce_into",
      "BaseParameters::full_parameters",
      "BaseParameters::identifiable_alone",
      // regressors/parameter_layout.hpp
      "ParameterLayout::with_joint_parameters",
      "ParameterLayout::column",
      "ParameterLayout::joint_column",
      "ParameterLayout::coulomb_width",
      "ParameterLayout::parameters",
      // regressors/filtered_regressor.hpp
      "FilteredRegressor",
      "FilteredRegressor(base)",
      "FilteredRegressor::update",
      "FilteredRegressor::filter_torque",
      // identification/*.hpp
      "stack_regressors",
      "stack_filtered_regressors",
      "least_squares",
      "weighted_least_squares",
      "identify_physically_consistent",
      "FourierTrajectory::evaluate",
      "excitation_condition_number",
      "optimize_excitation",
      // control/*.hpp
      "TrackingGains::uniform",
      "FeedbackController",
      "FeedbackController::compute",
      "FeedbackController::learn",
      "ComputedTorqueController",
      "ComputedTorqueController::compute",
      "ComputedTorqueController::learn",
      "DirectAdaptiveController",
      "DirectAdaptiveController::compute",
      "DirectAdaptiveController::learn",
      "CompositeAdaptiveController",
      "CompositeAdaptiveController::compute",
      "CompositeAdaptiveController::learn",
      "BaseRegressorProducts",
      "BaseRegressorProducts::times",
      "BaseRegressorProducts::transpose_times",
      "BaseRegressorProducts::times_and_transpose_times",
      "inertia_scaled_feedback_gains",
      "mass_normalized_adaptation_gains",
      // model/*.hpp, io/urdf.hpp
      "Model::with_parameters",
      "Model::body",
      "Model::frame",
      "Model::body_index",
      "Model::joint_index",
      "Model::frame_index",
      "Model::body_parameters",
      "ModelBuilder::build",
      "io::load_urdf",
      "io::load_urdf_string",
  };
  return names;
}

/// What the rows call with: the LWR IV, its layouts, base parameters, a state and recorded data.
struct Setup {
  Model m = io::load_urdf(model_path("kuka_lwr4.urdf"));
  int n = m.nv();
  ParameterLayout layout = ParameterLayout::inertial(m);
  ParameterLayout joint_layout;  // with every per-joint column
  Model other;                   // a planar 2R arm
  ParameterLayout other_layout;
  BaseParameters base = compute_base_parameters(m, layout);
  Workspace ws{m, layout};
  Eigen::VectorXd q, qd, qdd, theta, theta_layout, theta_b;
  control::TrackingGains gains = control::TrackingGains::uniform(n, 5.0, 10.0);
  JointTrajectoryData data;   // 20 samples
  RegressionProblem problem;  // full layout
  RegressionProblem base_problem;
  FourierTrajectory trajectory;  // 3 harmonics
  FilteredRegressor filter{m, layout, 5.0, 1e-3};
  control::BaseRegressorProducts products{m, layout, base};

  Setup() {
    JointParameterOptions jo;
    jo.viscous = jo.coulomb = jo.offset = jo.armature = true;
    joint_layout = ParameterLayout::with_joint_parameters(m, jo);
    const Planar2RSpec spec{1.0,
                            1.0,
                            0.5,
                            Eigen::Vector3d(0.25, 0, 0),
                            Eigen::Vector3d(0.25, 0, 0),
                            0.01 * Eigen::Matrix3d::Identity(),
                            0.01 * Eigen::Matrix3d::Identity(),
                            Eigen::Vector3d(0, -9.81, 0)};
    other = planar_2r_model(spec);
    other_layout = ParameterLayout::inertial(other);
    std::mt19937 rng(7);
    q = random_configuration(m, rng);
    qd = random_vector(rng, n);
    qdd = random_vector(rng, n);
    theta = m.parameters();
    theta_layout = layout.parameters(m);
    theta_b = base.project(theta_layout);
    const int samples = 20;
    data.q.resize(n, samples);
    data.qd.resize(n, samples);
    data.qdd.resize(n, samples);
    data.tau.resize(n, samples);
    for (int k = 0; k < samples; ++k) {
      data.q.col(k) = random_configuration(m, rng);
      data.qd.col(k) = random_vector(rng, n);
      data.qdd.col(k) = random_vector(rng, n);
      data.tau.col(k) = inverse_dynamics(m, ws, data.q.col(k), data.qd.col(k), data.qdd.col(k));
    }
    problem = stack_regressors(m, layout, data);
    base_problem = stack_regressors(m, layout, data, &base);
    trajectory.q0 = q;
    trajectory.a = 0.1 * Eigen::MatrixXd::Ones(n, 3);
    trajectory.b = 0.2 * Eigen::MatrixXd::Ones(n, 3);
  }
};

Setup& setup() {
  static Setup s;
  return s;
}

using Args = std::vector<Eigen::VectorXd>;

/// For each vector argument of `call` (named `names`, valid values `good`): a row with the
/// argument one entry short and a row with a NaN at entry 2. `shown` is the name the messages use.
void add_vector_rows(std::vector<Row>& rows, const std::string& function, const std::string& shown,
                     const std::vector<std::string>& names, const Args& good,
                     const std::function<void(const Args&)>& call) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    Args short_args = good, nan_args = good;
    short_args[i] = good[i].head(good[i].size() - 1);
    nan_args[i][2] = kNaN;
    rows.push_back({function, [call, short_args] { call(short_args); }, Expect::Dimension,
                    shown + "(): " + names[i] + " has size " + std::to_string(good[i].size() - 1)});
    rows.push_back({function, [call, nan_args] { call(nan_args); }, Expect::NonFinite,
                    shown + "(): " + names[i] + "[2] is nan"});
  }
}

void add_vector_rows(std::vector<Row>& rows, const std::string& function,
                     const std::vector<std::string>& names, const Args& good,
                     const std::function<void(const Args&)>& call) {
  add_vector_rows(rows, function, function, names, good, call);
}

/// A copy of x with x(i, j) = value.
Eigen::MatrixXd with_entry(Eigen::MatrixXd x, Eigen::Index i, Eigen::Index j, double value) {
  x(i, j) = value;
  return x;
}

void add_dynamics_rows(std::vector<Row>& rows, Setup& s) {
  const Eigen::VectorXd &q = s.q, &qd = s.qd, &qdd = s.qdd, &theta = s.theta;
  const int n = s.n;
  add_vector_rows(rows, "inverse_dynamics", {"q", "qd", "qdd"}, {q, qd, qdd},
                  [&s](const Args& a) { inverse_dynamics(s.m, s.ws, a[0], a[1], a[2]); });
  add_vector_rows(rows, "inverse_dynamics(theta)", "inverse_dynamics", {"q", "qd", "qdd", "theta"},
                  {q, qd, qdd, theta},
                  [&s](const Args& a) { inverse_dynamics(s.m, s.ws, a[0], a[1], a[2], a[3]); });
  add_vector_rows(rows, "inverse_dynamics_into(theta)", "inverse_dynamics_into", {"q", "qd", "qdd", "theta"}, {q, qd, qdd, theta},
                  [&s](const Args& a) {
                    Eigen::VectorXd tau(s.n);
                    inverse_dynamics_into(s.m, s.ws, a[0], a[1], a[2], a[3], tau);
                  });
  rows.push_back({"inverse_dynamics_into(theta)",
                  [&s] {
                    Eigen::VectorXd tau(s.n - 1);
                    inverse_dynamics_into(s.m, s.ws, s.q, s.qd, s.qdd, s.theta, tau);
                  },
                  Expect::Dimension, "inverse_dynamics_into(): tau is 6 x 1, expected 7 x 1"});

  add_vector_rows(rows, "mass_matrix", {"q"}, {q},
                  [&s](const Args& a) { mass_matrix(s.m, s.ws, a[0]); });
  add_vector_rows(rows, "mass_matrix(theta)", "mass_matrix", {"q", "theta"}, {q, theta},
                  [&s](const Args& a) { mass_matrix(s.m, s.ws, a[0], a[1]); });
  add_vector_rows(rows, "mass_matrix_into(theta)", "mass_matrix_into", {"q", "theta"}, {q, theta}, [&s](const Args& a) {
    Eigen::MatrixXd M(s.n, s.n);
    mass_matrix_into(s.m, s.ws, a[0], a[1], M);
  });
  rows.push_back({"mass_matrix_into(theta)",
                  [&s] {
                    Eigen::MatrixXd M(s.n, s.n - 1);
                    mass_matrix_into(s.m, s.ws, s.q, s.theta, M);
                  },
                  Expect::Dimension, "mass_matrix_into(): M is 7 x 6, expected 7 x 7"});

  add_vector_rows(rows, "coriolis_matrix", {"q", "qd"}, {q, qd},
                  [&s](const Args& a) { coriolis_matrix(s.m, s.ws, a[0], a[1]); });
  add_vector_rows(rows, "coriolis_matrix(theta)", "coriolis_matrix", {"q", "qd", "theta"},
                  {q, qd, theta},
                  [&s](const Args& a) { coriolis_matrix(s.m, s.ws, a[0], a[1], a[2]); });
  add_vector_rows(rows, "coriolis_matrix_into(theta)", "coriolis_matrix_into", {"q", "qd", "theta"}, {q, qd, theta},
                  [&s](const Args& a) {
                    Eigen::MatrixXd C(s.n, s.n);
                    coriolis_matrix_into(s.m, s.ws, a[0], a[1], a[2], C);
                  });
  rows.push_back({"coriolis_matrix_into(theta)",
                  [&s] {
                    Eigen::MatrixXd C(s.n - 1, s.n);
                    coriolis_matrix_into(s.m, s.ws, s.q, s.qd, s.theta, C);
                  },
                  Expect::Dimension, "coriolis_matrix_into(): C is 6 x 7, expected 7 x 7"});

  add_vector_rows(rows, "coriolis_times_velocity", {"q", "qd"}, {q, qd},
                  [&s](const Args& a) { coriolis_times_velocity(s.m, s.ws, a[0], a[1]); });
  add_vector_rows(rows, "coriolis_times_velocity(theta)", "coriolis_times_velocity",
                  {"q", "qd", "theta"}, {q, qd, theta},
                  [&s](const Args& a) { coriolis_times_velocity(s.m, s.ws, a[0], a[1], a[2]); });
  add_vector_rows(
      rows, "coriolis_transpose_times_velocity", {"q", "qd"}, {q, qd},
      [&s](const Args& a) { coriolis_transpose_times_velocity(s.m, s.ws, a[0], a[1]); });
  add_vector_rows(
      rows, "coriolis_transpose_times_velocity(theta)", "coriolis_transpose_times_velocity",
      {"q", "qd", "theta"}, {q, qd, theta},
      [&s](const Args& a) { coriolis_transpose_times_velocity(s.m, s.ws, a[0], a[1], a[2]); });

  add_vector_rows(rows, "gravity_torques", {"q"}, {q},
                  [&s](const Args& a) { gravity_torques(s.m, s.ws, a[0]); });
  add_vector_rows(rows, "gravity_torques(theta)", "gravity_torques", {"q", "theta"}, {q, theta},
                  [&s](const Args& a) { gravity_torques(s.m, s.ws, a[0], a[1]); });
  add_vector_rows(rows, "gravity_torques_into(theta)", "gravity_torques_into", {"q", "theta"}, {q, theta}, [&s](const Args& a) {
    Eigen::VectorXd g(s.n);
    gravity_torques_into(s.m, s.ws, a[0], a[1], g);
  });
  rows.push_back({"gravity_torques_into(theta)",
                  [&s] {
                    Eigen::VectorXd g(s.n + 1);
                    gravity_torques_into(s.m, s.ws, s.q, s.theta, g);
                  },
                  Expect::Dimension, "gravity_torques_into(): g is 8 x 1, expected 7 x 1"});

  add_vector_rows(rows, "slotine_li_torques", {"q", "qd", "qd_r", "qdd_r"}, {q, qd, qd, qdd},
                  [&s](const Args& a) { slotine_li_torques(s.m, s.ws, a[0], a[1], a[2], a[3]); });
  add_vector_rows(
      rows, "slotine_li_torques(theta)", "slotine_li_torques",
      {"q", "qd", "qd_r", "qdd_r", "theta"}, {q, qd, qd, qdd, theta},
      [&s](const Args& a) { slotine_li_torques(s.m, s.ws, a[0], a[1], a[2], a[3], a[4]); });

  const Eigen::VectorXd tau = Eigen::VectorXd::Constant(n, 0.5);
  add_vector_rows(rows, "forward_dynamics", {"q", "qd", "tau"}, {q, qd, tau},
                  [&s](const Args& a) { forward_dynamics(s.m, s.ws, a[0], a[1], a[2]); });
  add_vector_rows(rows, "forward_dynamics(theta)", "forward_dynamics", {"q", "qd", "tau", "theta"},
                  {q, qd, tau, theta},
                  [&s](const Args& a) { forward_dynamics(s.m, s.ws, a[0], a[1], a[2], a[3]); });
  add_vector_rows(rows, "forward_dynamics_into(theta)", "forward_dynamics_into", {"q", "qd", "tau", "theta"}, {q, qd, tau, theta},
                  [&s](const Args& a) {
                    Eigen::VectorXd qdd_out(s.n);
                    forward_dynamics_into(s.m, s.ws, a[0], a[1], a[2], a[3], qdd_out);
                  });
  rows.push_back({"forward_dynamics_into(theta)",
                  [&s] {
                    Eigen::VectorXd qdd_out(s.n - 1);
                    forward_dynamics_into(s.m, s.ws, s.q, s.qd, s.qd, s.theta, qdd_out);
                  },
                  Expect::Dimension, "forward_dynamics_into(): qdd is 6 x 1, expected 7 x 1"});

  // The _into forms with the model's parameters, and the products' _into forms.
  add_vector_rows(rows, "inverse_dynamics_into", {"q", "qd", "qdd"}, {q, qd, qdd},
                  [&s](const Args& a) {
                    Eigen::VectorXd out(s.n);
                    inverse_dynamics_into(s.m, s.ws, a[0], a[1], a[2], out);
                  });
  add_vector_rows(rows, "mass_matrix_into", {"q"}, {q}, [&s](const Args& a) {
    Eigen::MatrixXd M(s.n, s.n);
    mass_matrix_into(s.m, s.ws, a[0], M);
  });
  add_vector_rows(rows, "coriolis_matrix_into", {"q", "qd"}, {q, qd}, [&s](const Args& a) {
    Eigen::MatrixXd C(s.n, s.n);
    coriolis_matrix_into(s.m, s.ws, a[0], a[1], C);
  });
  add_vector_rows(rows, "gravity_torques_into", {"q"}, {q}, [&s](const Args& a) {
    Eigen::VectorXd g(s.n);
    gravity_torques_into(s.m, s.ws, a[0], g);
  });
  add_vector_rows(rows, "forward_dynamics_into", {"q", "qd", "tau"}, {q, qd, tau},
                  [&s](const Args& a) {
                    Eigen::VectorXd out(s.n);
                    forward_dynamics_into(s.m, s.ws, a[0], a[1], a[2], out);
                  });
  add_vector_rows(rows, "coriolis_times_velocity_into", {"q", "qd"}, {q, qd}, [&s](const Args& a) {
    Eigen::VectorXd out(s.n);
    coriolis_times_velocity_into(s.m, s.ws, a[0], a[1], out);
  });
  add_vector_rows(rows, "coriolis_times_velocity_into(theta)", "coriolis_times_velocity_into",
                  {"q", "qd", "theta"}, {q, qd, theta}, [&s](const Args& a) {
                    Eigen::VectorXd out(s.n);
                    coriolis_times_velocity_into(s.m, s.ws, a[0], a[1], a[2], out);
                  });
  rows.push_back({"coriolis_times_velocity_into",
                  [&s] {
                    Eigen::VectorXd out(s.n - 1);
                    coriolis_times_velocity_into(s.m, s.ws, s.q, s.qd, out);
                  },
                  Expect::Dimension, "coriolis_times_velocity_into(): out is 6 x 1, expected 7 x 1"});
  add_vector_rows(rows, "coriolis_transpose_times_velocity_into", {"q", "qd"}, {q, qd},
                  [&s](const Args& a) {
                    Eigen::VectorXd out(s.n);
                    coriolis_transpose_times_velocity_into(s.m, s.ws, a[0], a[1], out);
                  });
  add_vector_rows(rows, "coriolis_transpose_times_velocity_into(theta)",
                  "coriolis_transpose_times_velocity_into", {"q", "qd", "theta"}, {q, qd, theta},
                  [&s](const Args& a) {
                    Eigen::VectorXd out(s.n);
                    coriolis_transpose_times_velocity_into(s.m, s.ws, a[0], a[1], a[2], out);
                  });
  rows.push_back({"coriolis_transpose_times_velocity_into(theta)",
                  [&s] {
                    Eigen::VectorXd out(s.n + 1);
                    coriolis_transpose_times_velocity_into(s.m, s.ws, s.q, s.qd, s.theta, out);
                  },
                  Expect::Dimension,
                  "coriolis_transpose_times_velocity_into(): out is 8 x 1, expected 7 x 1"});
  add_vector_rows(rows, "slotine_li_torques_into", {"q", "qd", "qd_r", "qdd_r"}, {q, qd, qd, qdd},
                  [&s](const Args& a) {
                    Eigen::VectorXd out(s.n);
                    slotine_li_torques_into(s.m, s.ws, a[0], a[1], a[2], a[3], out);
                  });
  add_vector_rows(rows, "slotine_li_torques_into(theta)", "slotine_li_torques_into",
                  {"q", "qd", "qd_r", "qdd_r", "theta"}, {q, qd, qd, qdd, theta},
                  [&s](const Args& a) {
                    Eigen::VectorXd out(s.n);
                    slotine_li_torques_into(s.m, s.ws, a[0], a[1], a[2], a[3], a[4], out);
                  });
  rows.push_back({"slotine_li_torques_into",
                  [&s] {
                    Eigen::VectorXd out(s.n - 1);
                    slotine_li_torques_into(s.m, s.ws, s.q, s.qd, s.qd, s.qdd, out);
                  },
                  Expect::Dimension, "slotine_li_torques_into(): tau is 6 x 1, expected 7 x 1"});

  add_vector_rows(rows, "kinetic_energy", {"q", "qd"}, {q, qd},
                  [&s](const Args& a) { kinetic_energy(s.m, s.ws, a[0], a[1]); });
  add_vector_rows(rows, "kinetic_energy(theta)", "kinetic_energy", {"q", "qd", "theta"},
                  {q, qd, theta},
                  [&s](const Args& a) { kinetic_energy(s.m, s.ws, a[0], a[1], a[2]); });
  add_vector_rows(rows, "potential_energy", {"q"}, {q},
                  [&s](const Args& a) { potential_energy(s.m, s.ws, a[0]); });
  add_vector_rows(rows, "potential_energy(theta)", "potential_energy", {"q", "theta"}, {q, theta},
                  [&s](const Args& a) { potential_energy(s.m, s.ws, a[0], a[1]); });
}

void add_kinematics_rows(std::vector<Row>& rows, Setup& s) {
  const Eigen::VectorXd &q = s.q, &qd = s.qd;
  const int frame = s.m.frame_index("lwr_link_7");
  add_vector_rows(rows, "forward_kinematics", {"q"}, {q},
                  [&s](const Args& a) { forward_kinematics(s.m, s.ws, a[0]); });
  add_vector_rows(rows, "frame_pose", {"q"}, {q},
                  [&s, frame](const Args& a) { frame_pose(s.m, s.ws, a[0], frame); });
  rows.push_back({"frame_pose", [&s] { frame_pose(s.m, s.ws, s.q, 99); }, Expect::InvalidArgument,
                  "frame_pose(): frame index 99 outside"});
  add_vector_rows(rows, "body_velocities", {"q", "qd"}, {q, qd},
                  [&s](const Args& a) { body_velocities(s.m, s.ws, a[0], a[1]); });
  add_vector_rows(rows, "frame_velocity", {"q", "qd"}, {q, qd}, [&s, frame](const Args& a) {
    frame_velocity(s.m, s.ws, a[0], a[1], frame, ReferenceFrame::LocalWorldAligned);
  });
  rows.push_back({"frame_velocity", [&s] { frame_velocity(s.m, s.ws, s.q, s.qd, -1); },
                  Expect::InvalidArgument, "frame_velocity(): frame index -1 outside"});

  add_vector_rows(rows, "frame_jacobian", {"q"}, {q},
                  [&s, frame](const Args& a) { frame_jacobian(s.m, s.ws, a[0], frame); });
  rows.push_back({"frame_jacobian", [&s] { frame_jacobian(s.m, s.ws, s.q, 99); },
                  Expect::InvalidArgument, "frame_jacobian(): frame index 99 outside"});
  add_vector_rows(rows, "frame_jacobian_into", {"q"}, {q}, [&s, frame](const Args& a) {
    Eigen::MatrixXd J(6, s.n);
    frame_jacobian_into(s.m, s.ws, a[0], frame, ReferenceFrame::Local, J);
  });
  rows.push_back({"frame_jacobian_into",
                  [&s, frame] {
                    Eigen::MatrixXd J(6, s.n - 1);
                    frame_jacobian_into(s.m, s.ws, s.q, frame, ReferenceFrame::Local, J);
                  },
                  Expect::Dimension, "frame_jacobian_into(): J is 6 x 6, expected 6 x 7"});
  rows.push_back({"frame_jacobian_into",
                  [&s] {
                    Eigen::MatrixXd J(6, s.n);
                    frame_jacobian_into(s.m, s.ws, s.q, 99, ReferenceFrame::Local, J);
                  },
                  Expect::InvalidArgument, "frame_jacobian_into(): frame index 99 outside"});
  add_vector_rows(
      rows, "frame_jacobian_time_derivative", {"q", "qd"}, {q, qd},
      [&s, frame](const Args& a) { frame_jacobian_time_derivative(s.m, s.ws, a[0], a[1], frame); });
  rows.push_back({"frame_jacobian_time_derivative",
                  [&s] { frame_jacobian_time_derivative(s.m, s.ws, s.q, s.qd, 99); },
                  Expect::InvalidArgument, "frame_jacobian_time_derivative(): frame index 99"});
  add_vector_rows(rows, "frame_jacobian_time_derivative_into", {"q", "qd"}, {q, qd},
                  [&s, frame](const Args& a) {
                    Eigen::MatrixXd Jdot(6, s.n);
                    frame_jacobian_time_derivative_into(s.m, s.ws, a[0], a[1], frame,
                                                        ReferenceFrame::Local, Jdot);
                  });
  rows.push_back({"frame_jacobian_time_derivative_into",
                  [&s, frame] {
                    Eigen::MatrixXd Jdot(5, s.n);
                    frame_jacobian_time_derivative_into(s.m, s.ws, s.q, s.qd, frame,
                                                        ReferenceFrame::Local, Jdot);
                  },
                  Expect::Dimension,
                  "frame_jacobian_time_derivative_into(): Jdot is 5 x 7, expected 6 x 7"});
  rows.push_back(
      {"frame_jacobian_time_derivative_into",
       [&s] {
         Eigen::MatrixXd Jdot(6, s.n);
         frame_jacobian_time_derivative_into(s.m, s.ws, s.q, s.qd, 99, ReferenceFrame::Local, Jdot);
       },
       Expect::InvalidArgument, "frame_jacobian_time_derivative_into(): frame index 99 outside"});
}

void add_regressor_rows(std::vector<Row>& rows, Setup& s) {
  const Eigen::VectorXd &q = s.q, &qd = s.qd, &qdd = s.qdd, &theta = s.theta_layout;
  const Eigen::VectorXd sv = Eigen::VectorXd::Constant(s.n, 0.3);
  add_vector_rows(
      rows, "inverse_dynamics_regressor", {"q", "qd", "qdd"}, {q, qd, qdd},
      [&s](const Args& a) { inverse_dynamics_regressor(s.m, s.ws, s.layout, a[0], a[1], a[2]); });
  rows.push_back({"inverse_dynamics_regressor",
                  [&s] { inverse_dynamics_regressor(s.m, s.ws, s.joint_layout, s.q, s.qd, s.qdd); },
                  Expect::Dimension,
                  "inverse_dynamics_regressor(): the workspace was sized for 70 regressor columns, "
                  "the layout has 98"});
  rows.push_back({"inverse_dynamics_regressor",
                  [&s] { inverse_dynamics_regressor(s.m, s.ws, s.other_layout, s.q, s.qd, s.qdd); },
                  Expect::Dimension,
                  "inverse_dynamics_regressor(): the parameter layout was made for another model"});
  add_vector_rows(rows, "inverse_dynamics_regressor_into", {"q", "qd", "qdd"}, {q, qd, qdd},
                  [&s](const Args& a) {
                    Eigen::MatrixXd Y(s.n, s.layout.size());
                    inverse_dynamics_regressor_into(s.m, s.ws, s.layout, a[0], a[1], a[2], Y);
                  });
  rows.push_back({"inverse_dynamics_regressor_into",
                  [&s] {
                    Eigen::MatrixXd Y(s.n, s.layout.size() - 1);
                    inverse_dynamics_regressor_into(s.m, s.ws, s.layout, s.q, s.qd, s.qdd, Y);
                  },
                  Expect::Dimension,
                  "inverse_dynamics_regressor_into(): Y is 7 x 69, expected 7 x 70"});
  add_vector_rows(
      rows, "slotine_li_regressor", {"q", "qd", "qd_r", "qdd_r"}, {q, qd, qd, qdd},
      [&s](const Args& a) { slotine_li_regressor(s.m, s.ws, s.layout, a[0], a[1], a[2], a[3]); });
  add_vector_rows(rows, "slotine_li_regressor_into", {"q", "qd", "qd_r", "qdd_r"}, {q, qd, qd, qdd},
                  [&s](const Args& a) {
                    Eigen::MatrixXd Y(s.n, s.layout.size());
                    slotine_li_regressor_into(s.m, s.ws, s.layout, a[0], a[1], a[2], a[3], Y);
                  });
  rows.push_back({"slotine_li_regressor_into",
                  [&s] {
                    Eigen::MatrixXd Y(s.n - 1, s.layout.size());
                    slotine_li_regressor_into(s.m, s.ws, s.layout, s.q, s.qd, s.qd, s.qdd, Y);
                  },
                  Expect::Dimension, "slotine_li_regressor_into(): Y is 6 x 70, expected 7 x 70"});
  add_vector_rows(rows, "inverse_dynamics_regressor_times", {"q", "qd", "qdd", "theta"},
                  {q, qd, qdd, theta}, [&s](const Args& a) {
                    inverse_dynamics_regressor_times(s.m, s.ws, s.layout, a[0], a[1], a[2], a[3]);
                  });
  add_vector_rows(rows, "slotine_li_regressor_times", {"q", "qd", "qd_r", "qdd_r", "theta"},
                  {q, qd, qd, qdd, theta}, [&s](const Args& a) {
                    slotine_li_regressor_times(s.m, s.ws, s.layout, a[0], a[1], a[2], a[3], a[4]);
                  });
  add_vector_rows(rows, "inverse_dynamics_regressor_transpose_times", {"q", "qd", "qdd", "s"},
                  {q, qd, qdd, sv}, [&s](const Args& a) {
                    inverse_dynamics_regressor_transpose_times(s.m, s.ws, s.layout, a[0], a[1],
                                                               a[2], a[3]);
                  });
  add_vector_rows(rows, "slotine_li_regressor_transpose_times", {"q", "qd", "qd_r", "qdd_r", "s"},
                  {q, qd, qd, qdd, sv}, [&s](const Args& a) {
                    slotine_li_regressor_transpose_times(s.m, s.ws, s.layout, a[0], a[1], a[2],
                                                         a[3], a[4]);
                  });
  add_vector_rows(rows, "slotine_li_regressor_times_and_transpose_times",
                  {"q", "qd", "qd_r", "qdd_r", "theta", "s"}, {q, qd, qd, qdd, theta, sv},
                  [&s](const Args& a) {
                    slotine_li_regressor_times_and_transpose_times(s.m, s.ws, s.layout, a[0], a[1],
                                                                   a[2], a[3], a[4], a[5]);
                  });
  const int nl = static_cast<int>(s.layout.size());
  add_vector_rows(rows, "inverse_dynamics_regressor_times_into", {"q", "qd", "qdd", "theta"},
                  {q, qd, qdd, theta}, [&s](const Args& a) {
                    Eigen::VectorXd tau(s.n);
                    inverse_dynamics_regressor_times_into(s.m, s.ws, s.layout, a[0], a[1], a[2],
                                                          a[3], tau);
                  });
  rows.push_back({"inverse_dynamics_regressor_times_into",
                  [&s, &theta] {
                    Eigen::VectorXd tau(s.n - 1);
                    inverse_dynamics_regressor_times_into(s.m, s.ws, s.layout, s.q, s.qd, s.qdd,
                                                          theta, tau);
                  },
                  Expect::Dimension,
                  "inverse_dynamics_regressor_times_into(): tau is 6 x 1, expected 7 x 1"});
  add_vector_rows(rows, "slotine_li_regressor_times_into", {"q", "qd", "qd_r", "qdd_r", "theta"},
                  {q, qd, qd, qdd, theta}, [&s](const Args& a) {
                    Eigen::VectorXd tau(s.n);
                    slotine_li_regressor_times_into(s.m, s.ws, s.layout, a[0], a[1], a[2], a[3],
                                                    a[4], tau);
                  });
  add_vector_rows(rows, "inverse_dynamics_regressor_transpose_times_into",
                  {"q", "qd", "qdd", "s"}, {q, qd, qdd, sv}, [&s, nl](const Args& a) {
                    Eigen::VectorXd ys(nl);
                    inverse_dynamics_regressor_transpose_times_into(s.m, s.ws, s.layout, a[0], a[1],
                                                                    a[2], a[3], ys);
                  });
  rows.push_back({"inverse_dynamics_regressor_transpose_times_into",
                  [&s, sv, nl] {
                    Eigen::VectorXd ys(nl + 1);
                    inverse_dynamics_regressor_transpose_times_into(s.m, s.ws, s.layout, s.q, s.qd,
                                                                    s.qdd, sv, ys);
                  },
                  Expect::Dimension,
                  "inverse_dynamics_regressor_transpose_times_into(): ys is 71 x 1, expected 70 x 1"});
  add_vector_rows(rows, "slotine_li_regressor_transpose_times_into",
                  {"q", "qd", "qd_r", "qdd_r", "s"}, {q, qd, qd, qdd, sv},
                  [&s, nl](const Args& a) {
                    Eigen::VectorXd ys(nl);
                    slotine_li_regressor_transpose_times_into(s.m, s.ws, s.layout, a[0], a[1], a[2],
                                                              a[3], a[4], ys);
                  });
  add_vector_rows(rows, "slotine_li_regressor_times_and_transpose_times_into",
                  {"q", "qd", "qd_r", "qdd_r", "theta", "s"}, {q, qd, qd, qdd, theta, sv},
                  [&s, nl](const Args& a) {
                    Eigen::VectorXd tau(s.n), ys(nl);
                    slotine_li_regressor_times_and_transpose_times_into(
                        s.m, s.ws, s.layout, a[0], a[1], a[2], a[3], a[4], a[5], tau, ys);
                  });
  rows.push_back({"slotine_li_regressor_times_and_transpose_times_into",
                  [&s, &theta, sv, nl] {
                    Eigen::VectorXd tau(s.n), ys(nl - 1);
                    slotine_li_regressor_times_and_transpose_times_into(
                        s.m, s.ws, s.layout, s.q, s.qd, s.qd, s.qdd, theta, sv, tau, ys);
                  },
                  Expect::Dimension,
                  "slotine_li_regressor_times_and_transpose_times_into(): ys is 69 x 1, expected 70 x 1"});
}

void add_derivative_rows(std::vector<Row>& rows, Setup& s) {
  const Eigen::VectorXd &q = s.q, &qd = s.qd, &qdd = s.qdd, &theta = s.theta;
  const Eigen::VectorXd theta_joint = s.joint_layout.parameters(s.m);
  add_vector_rows(rows, "inverse_dynamics_derivatives", {"q", "qd", "qdd"}, {q, qd, qdd},
                  [&s](const Args& a) {
                    Eigen::MatrixXd dq(s.n, s.n), dqd(s.n, s.n);
                    inverse_dynamics_derivatives(s.m, s.ws, a[0], a[1], a[2], dq, dqd);
                  });
  rows.push_back({"inverse_dynamics_derivatives",
                  [&s] {
                    Eigen::MatrixXd dq(s.n, s.n - 1), dqd(s.n, s.n);
                    inverse_dynamics_derivatives(s.m, s.ws, s.q, s.qd, s.qdd, dq, dqd);
                  },
                  Expect::Dimension,
                  "inverse_dynamics_derivatives(): dtau_dq is 7 x 6, expected 7 x 7"});
  rows.push_back({"inverse_dynamics_derivatives",
                  [&s] {
                    Eigen::MatrixXd dq(s.n, s.n), dqd(s.n - 1, s.n);
                    inverse_dynamics_derivatives(s.m, s.ws, s.q, s.qd, s.qdd, dq, dqd);
                  },
                  Expect::Dimension,
                  "inverse_dynamics_derivatives(): dtau_dqd is 6 x 7, expected 7 x 7"});
  rows.push_back({"inverse_dynamics_derivatives",
                  [&s] {
                    Workspace other(s.other);
                    Eigen::MatrixXd dq(s.n, s.n), dqd(s.n, s.n);
                    inverse_dynamics_derivatives(s.m, other, s.q, s.qd, s.qdd, dq, dqd);
                  },
                  Expect::Dimension,
                  "inverse_dynamics_derivatives(): the workspace was made for a model with nv = 2"});
  add_vector_rows(rows, "inverse_dynamics_derivatives(theta)", "inverse_dynamics_derivatives",
                  {"q", "qd", "qdd", "theta"}, {q, qd, qdd, theta}, [&s](const Args& a) {
                    Eigen::MatrixXd dq(s.n, s.n), dqd(s.n, s.n);
                    inverse_dynamics_derivatives(s.m, s.ws, a[0], a[1], a[2], a[3], dq, dqd);
                  });
  add_vector_rows(rows, "regressor_times_derivatives", {"q", "qd", "qdd", "theta"},
                  {q, qd, qdd, theta_joint}, [&s](const Args& a) {
                    Eigen::MatrixXd dq(s.n, s.n), dqd(s.n, s.n), dqdd(s.n, s.n);
                    regressor_times_derivatives(s.m, s.ws, s.joint_layout, a[0], a[1], a[2], a[3],
                                                dq, dqd, dqdd);
                  });
  rows.push_back({"regressor_times_derivatives",
                  [&s, theta_joint] {
                    Eigen::MatrixXd dq(s.n, s.n), dqd(s.n, s.n), dqdd(s.n + 1, s.n);
                    regressor_times_derivatives(s.m, s.ws, s.joint_layout, s.q, s.qd, s.qdd,
                                                theta_joint, dq, dqd, dqdd);
                  },
                  Expect::Dimension,
                  "regressor_times_derivatives(): dtau_dqdd is 8 x 7, expected 7 x 7"});
  rows.push_back({"regressor_times_derivatives",
                  [&s] {
                    Eigen::MatrixXd dq(s.n, s.n), dqd(s.n, s.n), dqdd(s.n, s.n);
                    regressor_times_derivatives(s.m, s.ws, s.other_layout, s.q, s.qd, s.qdd,
                                                s.theta_layout, dq, dqd, dqdd);
                  },
                  Expect::Dimension,
                  "regressor_times_derivatives(): the parameter layout was made for another model"});
}

void add_base_parameter_rows(std::vector<Row>& rows, Setup& s) {
  auto with_options = [&s](std::function<void(BaseParameterOptions&)> edit) {
    return [&s, edit] {
      BaseParameterOptions o;
      edit(o);
      compute_base_parameters(s.m, s.layout, o);
    };
  };
  rows.push_back({"compute_base_parameters", [&s] { compute_base_parameters(s.m, s.other_layout); },
                  Expect::Dimension,
                  "compute_base_parameters(): the parameter layout was made for another model"});
  rows.push_back({"compute_base_parameters",
                  with_options([](BaseParameterOptions& o) { o.samples = -1; }),
                  Expect::InvalidArgument, "compute_base_parameters(): options.samples is -1"});
  rows.push_back({"compute_base_parameters",
                  with_options([](BaseParameterOptions& o) { o.tolerance = kNaN; }),
                  Expect::InvalidArgument, "compute_base_parameters(): options.tolerance is nan"});
  rows.push_back({"compute_base_parameters",
                  with_options([](BaseParameterOptions& o) { o.coefficient_tolerance = kNaN; }),
                  Expect::InvalidArgument,
                  "compute_base_parameters(): options.coefficient_tolerance is nan"});

  add_vector_rows(rows, "BaseParameters::project", {"theta"}, {s.theta_layout},
                  [&s](const Args& a) { s.base.project(a[0]); });
  const Eigen::MatrixXd Y = inverse_dynamics_regressor(s.m, s.ws, s.layout, s.q, s.qd, s.qdd);
  const Eigen::MatrixXd Y_short = Y.leftCols(Y.cols() - 1), Y_nan = with_entry(Y, 1, 2, kNaN);
  rows.push_back({"BaseParameters::reduce", [&s, Y_short] { s.base.reduce(Y_short); },
                  Expect::Dimension, "BaseParameters::reduce(): Y is 7 x 69"});
  rows.push_back({"BaseParameters::reduce", [&s, Y_nan] { s.base.reduce(Y_nan); },
                  Expect::NonFinite, "BaseParameters::reduce(): Y(1, 2) is nan"});
  rows.push_back({"BaseParameters::reduce_into",
                  [&s, Y] {
                    Eigen::MatrixXd Yb(Y.rows(), s.base.size() - 1);
                    s.base.reduce_into(Y, Yb);
                  },
                  Expect::Dimension, "BaseParameters::reduce_into(): Y is 7 x 70 and Yb 7 x 42"});
  rows.push_back({"BaseParameters::reduce_into",
                  [&s, Y_nan] {
                    Eigen::MatrixXd Yb(Y_nan.rows(), s.base.size());
                    s.base.reduce_into(Y_nan, Yb);
                  },
                  Expect::NonFinite, "BaseParameters::reduce_into(): Y(1, 2) is nan"});
  add_vector_rows(rows, "BaseParameters::full_parameters", {"theta_b", "prior"},
                  {s.theta_b, s.theta_layout},
                  [&s](const Args& a) { s.base.full_parameters(a[0], a[1]); });
  rows.push_back({"BaseParameters::identifiable_alone", [&s] { s.base.identifiable_alone(70); },
                  Expect::InvalidArgument,
                  "BaseParameters::identifiable_alone(): parameter index 70 is outside [0, 70)"});
  rows.push_back({"BaseParameters::identifiable_alone", [&s] { s.base.identifiable_alone(-1); },
                  Expect::InvalidArgument,
                  "BaseParameters::identifiable_alone(): parameter index -1 is outside"});
}

void add_layout_rows(std::vector<Row>& rows, Setup& s) {
  auto with_options = [&s](std::function<void(JointParameterOptions&)> edit) {
    return [&s, edit] {
      JointParameterOptions o;
      o.coulomb = true;
      edit(o);
      ParameterLayout::with_joint_parameters(s.m, o);
    };
  };
  const std::string fn = "ParameterLayout::with_joint_parameters(): ";
  rows.push_back({"ParameterLayout::with_joint_parameters",
                  with_options([](JointParameterOptions& o) { o.coulomb_width = kNaN; }),
                  Expect::InvalidArgument, fn + "coulomb_width must be positive and finite"});
  rows.push_back({"ParameterLayout::with_joint_parameters",
                  with_options([](JointParameterOptions& o) { o.coulomb_widths.assign(6, 0.01); }),
                  Expect::Dimension, fn + "coulomb_widths has size 6, expected model.nv() = 7"});
  rows.push_back({"ParameterLayout::with_joint_parameters",
                  with_options([](JointParameterOptions& o) {
                    o.coulomb_widths.assign(7, 0.01);
                    o.coulomb_widths[2] = kNaN;
                  }),
                  Expect::InvalidArgument, fn + "coulomb_widths[2] (joint 'lwr_joint_3')"});
  rows.push_back({"ParameterLayout::column", [&s] { s.layout.column("lwr_link_9.m"); },
                  Expect::InvalidArgument,
                  "ParameterLayout::column(): no column named 'lwr_link_9.m'"});
  rows.push_back({"ParameterLayout::joint_column", [&s] { s.joint_layout.joint_column(7, "Fv"); },
                  Expect::InvalidArgument,
                  "ParameterLayout::joint_column(): joint index 7 outside [0, 7)"});
  rows.push_back({"ParameterLayout::joint_column", [&s] { s.joint_layout.joint_column(0, "Fx"); },
                  Expect::InvalidArgument,
                  "ParameterLayout::joint_column(): unknown parameter 'Fx'"});
  rows.push_back({"ParameterLayout::coulomb_width", [&s] { s.joint_layout.coulomb_width(-1); },
                  Expect::InvalidArgument,
                  "ParameterLayout::coulomb_width(): joint index -1 outside [0, 7)"});
  rows.push_back({"ParameterLayout::parameters", [&s] { s.layout.parameters(s.other); },
                  Expect::Dimension,
                  "ParameterLayout::parameters(): the layout was made for another model"});
}

void add_filter_rows(std::vector<Row>& rows, Setup& s) {
  rows.push_back({"FilteredRegressor", [&s] { FilteredRegressor(s.m, s.other_layout, 5.0, 1e-3); },
                  Expect::Dimension,
                  "FilteredRegressor: the parameter layout was made for another model"});
  rows.push_back({"FilteredRegressor", [&s] { FilteredRegressor(s.m, s.layout, kNaN, 1e-3); },
                  Expect::InvalidArgument, "FilteredRegressor: cutoff_hz (nan)"});
  rows.push_back({"FilteredRegressor", [&s] { FilteredRegressor(s.m, s.layout, 5.0, kNaN); },
                  Expect::InvalidArgument, "FilteredRegressor: cutoff_hz (5.000000) and dt (nan)"});
  rows.push_back({"FilteredRegressor(base)",
                  [&s] { FilteredRegressor(s.m, s.joint_layout, s.base, 5.0, 1e-3); },
                  Expect::Dimension,
                  "FilteredRegressor: the base parameters were computed for a layout with 70 "
                  "columns, this one has 98"});
  rows.push_back({"FilteredRegressor(base)",
                  [&s] { FilteredRegressor(s.m, s.layout, s.base, kNaN, 1e-3); },
                  Expect::InvalidArgument, "FilteredRegressor: cutoff_hz (nan)"});
  rows.push_back({"FilteredRegressor(base)",
                  [&s] { FilteredRegressor(s.m, s.layout, s.base, 5.0, kNaN); },
                  Expect::InvalidArgument, "and dt (nan)"});
  add_vector_rows(rows, "FilteredRegressor::update", {"q", "qd"}, {s.q, s.qd},
                  [&s](const Args& a) { s.filter.update(a[0], a[1]); });
  add_vector_rows(rows, "FilteredRegressor::filter_torque", {"tau"}, {s.qd},
                  [&s](const Args& a) { s.filter.filter_torque(a[0]); });
}

void add_identification_rows(std::vector<Row>& rows, Setup& s) {
  // Recorded data: each matrix one column short (q one row short: it sets the sample count),
  // and each with a NaN.
  using Field = Eigen::MatrixXd JointTrajectoryData::*;
  const std::pair<Field, const char*> fields[] = {{&JointTrajectoryData::q, "q"},
                                                  {&JointTrajectoryData::qd, "qd"},
                                                  {&JointTrajectoryData::qdd, "qdd"},
                                                  {&JointTrajectoryData::tau, "tau"}};
  for (const auto& [field, name] : fields) {
    JointTrajectoryData wrong = s.data, bad = s.data;
    const std::string arg = name;
    if (arg == "q")
      wrong.*field = (s.data.*field).topRows(s.n - 1);
    else
      wrong.*field = (s.data.*field).leftCols(19);
    (bad.*field)(2, 5) = kNaN;
    const std::string size = arg == "q" ? "6 x 20" : "7 x 19";
    for (const char* fn : {"stack_regressors", "stack_filtered_regressors"}) {
      const bool filtered = std::string(fn) == "stack_filtered_regressors";
      if (filtered && arg == "qdd") continue;  // not read
      auto stack = [&s, filtered](const JointTrajectoryData& d) {
        if (filtered)
          stack_filtered_regressors(s.m, s.layout, d, 5.0, 1e-3, 2);
        else
          stack_regressors(s.m, s.layout, d);
      };
      rows.push_back({fn, [stack, wrong] { stack(wrong); }, Expect::Dimension,
                      std::string(fn) + "(): data." + arg + " is " + size});
      rows.push_back({fn, [stack, bad] { stack(bad); }, Expect::NonFinite,
                      std::string(fn) + "(): data." + arg + "(2, 5) is nan"});
    }
  }
  rows.push_back({"stack_regressors",
                  [&s] { stack_regressors(s.m, s.joint_layout, s.data, &s.base); },
                  Expect::Dimension,
                  "stack_regressors(): the base parameters were computed for another layout"});
  auto filtered = [&s](double cutoff_hz, double dt, int skip) {
    return [&s, cutoff_hz, dt, skip] {
      stack_filtered_regressors(s.m, s.layout, s.data, cutoff_hz, dt, skip);
    };
  };
  rows.push_back({"stack_filtered_regressors", filtered(kNaN, 1e-3, 2), Expect::InvalidArgument,
                  "stack_filtered_regressors(): cutoff_hz is nan"});
  rows.push_back({"stack_filtered_regressors", filtered(5.0, kNaN, 2), Expect::InvalidArgument,
                  "stack_filtered_regressors(): dt is nan"});
  rows.push_back({"stack_filtered_regressors", filtered(5.0, 1e-3, 20), Expect::InvalidArgument,
                  "stack_filtered_regressors(): skip must be in [0, samples)"});

  // Regression problems.
  for (const char* fn : {"least_squares", "weighted_least_squares"}) {
    const bool weighted = std::string(fn) == "weighted_least_squares";
    auto solve = [weighted](const RegressionProblem& p) {
      if (weighted)
        weighted_least_squares(p);
      else
        least_squares(p);
    };
    RegressionProblem short_t = s.base_problem, nan_w = s.base_problem, nan_t = s.base_problem,
                      few_rows = s.base_problem;
    short_t.T.conservativeResize(short_t.T.size() - 1);
    nan_w.W(3, 4) = kNaN;
    nan_t.T[3] = kNaN;
    few_rows.W = few_rows.W.topRows(7).eval();
    few_rows.T = few_rows.T.head(7).eval();
    const std::string f = fn;
    rows.push_back({f, [solve, short_t] { solve(short_t); }, Expect::Dimension,
                    f + "(): problem.T has size 139, expected problem.W.rows() = 140"});
    rows.push_back(
        {f, [solve, nan_w] { solve(nan_w); }, Expect::NonFinite, f + "(): problem.W(3, 4) is nan"});
    rows.push_back(
        {f, [solve, nan_t] { solve(nan_t); }, Expect::NonFinite, f + "(): problem.T[3] is nan"});
    rows.push_back({f, [solve, few_rows] { solve(few_rows); }, Expect::InvalidArgument,
                    f + "(): W is 7 x 43 with 7 targets: need at least one column and more rows than columns"});
  }
  RegressionProblem no_nv = s.base_problem;
  no_nv.nv = 0;
  rows.push_back({"weighted_least_squares", [no_nv] { weighted_least_squares(no_nv); },
                  Expect::InvalidArgument,
                  "weighted_least_squares(): problem.nv must divide the number of rows"});

  // Physically consistent identification.
  auto identify =
      [&s](std::function<void(RegressionProblem&, PhysicalIdentificationOptions&)> edit) {
        return [&s, edit] {
          RegressionProblem p = s.problem;
          PhysicalIdentificationOptions o;
          edit(p, o);
          identify_physically_consistent(s.m, s.layout, p, o);
        };
      };
  using P = RegressionProblem;
  using O = PhysicalIdentificationOptions;
  const std::string id = "identify_physically_consistent(): ";
  const int p = s.layout.size();
  const Eigen::MatrixXd base_w = s.base_problem.W;
  const Eigen::VectorXd theta = s.theta_layout;
  auto add = [&rows](std::function<void()> call, Expect e, const std::string& fragment) {
    rows.push_back({"identify_physically_consistent", std::move(call), e, fragment});
  };
  add([&s] { identify_physically_consistent(s.m, s.other_layout, s.problem); }, Expect::Dimension,
      id + "the parameter layout was made for another model");
  add(identify([base_w](P& pr, O&) { pr.W = base_w; }), Expect::Dimension,
      id + "problem.W is 140 x 43, expected rows x layout.size() = 70");
  add(identify([](P& pr, O&) { pr.T.conservativeResize(139); }), Expect::Dimension,
      id + "problem.T has size 139, expected problem.W.rows() = 140");
  add(identify([](P& pr, O&) { pr.W(3, 4) = kNaN; }), Expect::NonFinite,
      id + "problem.W(3, 4) is nan");
  add(identify([](P& pr, O&) { pr.T[3] = kNaN; }), Expect::NonFinite, id + "problem.T[3] is nan");
  add(identify([](P&, O& o) { o.initial = Eigen::VectorXd::Ones(5); }), Expect::Dimension,
      id + "options.initial has size 5, expected layout.size() = 70");
  add(identify([theta](P&, O& o) {
        o.initial = theta;
        o.initial[2] = kNaN;
      }),
      Expect::NonFinite, id + "options.initial is not finite");
  add(identify([](P&, O& o) { o.prior = Eigen::VectorXd::Ones(5); }), Expect::Dimension,
      id + "options.prior has size 5, expected layout.size() = 70");
  add(identify([theta](P&, O& o) {
        o.prior = theta;
        o.prior[2] = kNaN;
      }),
      Expect::NonFinite, id + "options.prior is not finite");
  add(identify([](P&, O& o) { o.prior_weights = Eigen::VectorXd::Ones(5); }), Expect::Dimension,
      id + "options.prior_weights has size 5, expected layout.size() = 70");
  add(identify([p](P&, O& o) {
        o.prior_weights = Eigen::VectorXd::Ones(p);
        o.prior_weights[2] = kNaN;
      }),
      Expect::InvalidArgument, id + "options.prior_weights[2] (lwr_link_1.mcy) is nan");
  add(identify([](P&, O& o) { o.regularization = kNaN; }), Expect::InvalidArgument,
      id + "options.regularization is nan, expected non-negative and finite");
  add(identify([](P&, O& o) { o.epsilon = kNaN; }), Expect::InvalidArgument,
      id + "options.epsilon is nan");
  add(identify([](P&, O& o) { o.relative_gap = kNaN; }), Expect::InvalidArgument,
      id + "options.relative_gap is nan");
  add(identify([](P&, O& o) { o.max_newton_iterations = -1; }), Expect::InvalidArgument,
      id + "options.max_newton_iterations is -1");
  add(identify([p](P&, O& o) { o.fixed = {p}; }), Expect::InvalidArgument,
      id + "options.fixed holds index 70");

  // Excitation.
  auto evaluate = [&s](std::function<void(FourierTrajectory&, double&, Eigen::VectorXd&)> edit) {
    return [&s, edit] {
      FourierTrajectory tr = s.trajectory;
      double t = 0.3;
      Eigen::VectorXd q(s.n), qd(s.n), qdd(s.n);
      edit(tr, t, q);
      tr.evaluate(t, q, qd, qdd);
    };
  };
  using F = FourierTrajectory;
  using V = Eigen::VectorXd;
  const std::string ev = "FourierTrajectory::evaluate(): ";
  auto add_evaluate = [&rows](std::function<void()> call, Expect e, const std::string& fragment) {
    rows.push_back({"FourierTrajectory::evaluate", std::move(call), e, fragment});
  };
  add_evaluate(evaluate([](F&, double&, V& q) { q.resize(6); }), Expect::Dimension,
               ev + "q has size 6, expected q0.size() = 7");
  add_evaluate(
      [&s] {
        V q(s.n), qd(s.n - 1), qdd(s.n);
        s.trajectory.evaluate(0.3, q, qd, qdd);
      },
      Expect::Dimension, ev + "qd has size 6");
  add_evaluate(
      [&s] {
        V q(s.n), qd(s.n), qdd(s.n + 1);
        s.trajectory.evaluate(0.3, q, qd, qdd);
      },
      Expect::Dimension, ev + "qdd has size 8");
  add_evaluate(evaluate([](F& tr, double&, V&) { tr.a = tr.a.topRows(6).eval(); }),
               Expect::Dimension, ev + "a is 6 x 3 and b 7 x 3, expected both q0.size()");
  add_evaluate(evaluate([](F&, double& t, V&) { t = kNaN; }), Expect::NonFinite, ev + "t is nan");
  add_evaluate(evaluate([](F& tr, double&, V&) { tr.q0[2] = kNaN; }), Expect::NonFinite,
               ev + "q0[2] is nan");
  add_evaluate(evaluate([](F& tr, double&, V&) { tr.a(2, 1) = kNaN; }), Expect::NonFinite,
               ev + "a(2, 1) is nan");
  add_evaluate(evaluate([](F& tr, double&, V&) { tr.b(2, 1) = kNaN; }), Expect::NonFinite,
               ev + "b(2, 1) is nan");
  add_evaluate(evaluate([](F& tr, double&, V&) { tr.base_frequency_hz = kNaN; }),
               Expect::InvalidArgument, ev + "base_frequency_hz is nan, expected positive");

  auto condition = [&s](std::function<void(FourierTrajectory&, int&)> edit) {
    return [&s, edit] {
      FourierTrajectory tr = s.trajectory;
      int samples = 10;
      edit(tr, samples);
      excitation_condition_number(s.m, s.layout, s.base, tr, samples);
    };
  };
  const std::string cn = "excitation_condition_number(): ";
  auto add_condition = [&rows](std::function<void()> call, Expect e, const std::string& fragment) {
    rows.push_back({"excitation_condition_number", std::move(call), e, fragment});
  };
  add_condition(
      [&s] { excitation_condition_number(s.m, s.other_layout, s.base, s.trajectory, 10); },
      Expect::Dimension, cn + "the parameter layout was made for another model");
  add_condition(
      [&s] { excitation_condition_number(s.m, s.joint_layout, s.base, s.trajectory, 10); },
      Expect::Dimension, cn + "the base parameters were computed for a layout with 70");
  add_condition(condition([](F& tr, int&) { tr.q0.conservativeResize(6); }), Expect::Dimension,
                cn + "trajectory.q0 has size 6, expected model.nv() = 7");
  add_condition(condition([](F& tr, int&) { tr.b = tr.b.leftCols(2).eval(); }), Expect::Dimension,
                cn + "trajectory.a is 7 x 3 and trajectory.b 7 x 2");
  add_condition(condition([](F&, int& samples) { samples = 0; }), Expect::InvalidArgument,
                cn + "samples is 0, expected >= 1");
  add_condition(condition([](F& tr, int&) { tr.q0[2] = kNaN; }), Expect::NonFinite,
                cn + "trajectory.q0[2] is nan");
  add_condition(condition([](F& tr, int&) { tr.a(2, 1) = kNaN; }), Expect::NonFinite,
                cn + "trajectory.a(2, 1) is nan");
  add_condition(condition([](F& tr, int&) { tr.b(2, 1) = kNaN; }), Expect::NonFinite,
                cn + "trajectory.b(2, 1) is nan");
  add_condition(condition([](F& tr, int&) { tr.base_frequency_hz = kNaN; }),
                Expect::InvalidArgument, cn + "trajectory.base_frequency_hz is nan");

  auto optimize = [&s](std::function<void(ExcitationOptions&)> edit) {
    return [&s, edit] {
      ExcitationOptions o;
      edit(o);
      optimize_excitation(s.m, s.layout, s.base, o);
    };
  };
  const std::string ox = "optimize_excitation(): ";
  auto add_optimize = [&rows](std::function<void()> call, Expect e, const std::string& fragment) {
    rows.push_back({"optimize_excitation", std::move(call), e, fragment});
  };
  using E = ExcitationOptions;
  add_optimize([&s] { optimize_excitation(s.m, s.other_layout, s.base); }, Expect::Dimension,
               ox + "the parameter layout was made for another model");
  add_optimize([&s] { optimize_excitation(s.m, s.joint_layout, s.base); }, Expect::Dimension,
               ox + "the base parameters were computed for a layout with 70");
  add_optimize(optimize([](E& o) { o.harmonics = 0; }), Expect::InvalidArgument,
               ox + "options.harmonics is 0, expected >= 1");
  add_optimize(optimize([](E& o) { o.base_frequency_hz = kNaN; }), Expect::InvalidArgument,
               ox + "options.base_frequency_hz is nan");
  add_optimize(optimize([](E& o) { o.margin = kNaN; }), Expect::InvalidArgument,
               ox + "options.margin is nan, expected in [0, 1)");
  add_optimize(optimize([](E& o) { o.default_velocity_limit = kNaN; }), Expect::InvalidArgument,
               ox + "options.default_velocity_limit is nan");
  add_optimize(optimize([](E& o) { o.condition_samples = 0; }), Expect::InvalidArgument,
               ox + "options.condition_samples is 0");
  add_optimize(optimize([](E& o) { o.iterations = -1; }), Expect::InvalidArgument,
               ox + "options.iterations is -1");
}

/// compute() (five vectors and t) and learn() rows of a controller made by `make`.
void add_controller_call_rows(std::vector<Row>& rows, Setup& s, const std::string& who,
                              std::function<std::unique_ptr<control::Controller>()> make) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(s.n);
  const std::string compute = who + "::compute";
  add_vector_rows(rows, compute, {"q", "qd", "q_d", "qd_d", "qdd_d"}, {s.q, s.qd, s.q, zero, zero},
                  [make](const Args& a) { make()->compute(0.1, a[0], a[1], a[2], a[3], a[4]); });
  rows.push_back({compute, [make, &s] { make()->compute(kNaN, s.q, s.qd, s.q, s.qd, s.qd); },
                  Expect::NonFinite, compute + "(): t is nan"});
  const std::string learn = who + "::learn";
  auto computed = [make, &s] {
    auto c = make();
    c->compute(0.1, s.q, s.qd, s.q, s.qd, s.qdd);
    return c;
  };
  add_vector_rows(rows, learn, {"tau_measured"}, {s.qd},
                  [computed](const Args& a) { computed()->learn(a[0]); });
  rows.push_back({learn, [make, &s] { make()->learn(s.qd); }, Expect::InvalidArgument,
                  learn + "(): no compute() since the last learn() or reset()"});
}

void add_control_rows(std::vector<Row>& rows, Setup& s) {
  using namespace control;
  rows.push_back({"TrackingGains::uniform", [] { TrackingGains::uniform(-1, 1.0, 1.0); },
                  Expect::InvalidArgument, "TrackingGains::uniform(): nv is -1"});
  rows.push_back({"TrackingGains::uniform", [] { TrackingGains::uniform(7, kNaN, 1.0); },
                  Expect::InvalidArgument,
                  "TrackingGains::uniform(): lambda is nan, expected positive and finite"});
  rows.push_back({"TrackingGains::uniform", [] { TrackingGains::uniform(7, 1.0, kNaN); },
                  Expect::InvalidArgument,
                  "TrackingGains::uniform(): kd is nan, expected positive and finite"});

  // Gains (every controller checks them alike) and the layout of the model-based ones.
  using Make = std::function<void(const TrackingGains&, const ParameterLayout&)>;
  const std::pair<std::string, Make> makers[] = {
      {"FeedbackController",
       [&s](const TrackingGains& g, const ParameterLayout&) { FeedbackController c(s.m, g); }},
      {"ComputedTorqueController",
       [&s](const TrackingGains& g, const ParameterLayout& l) {
         ComputedTorqueController c(s.m, l, s.base, s.theta_b, g);
       }},
      {"DirectAdaptiveController",
       [&s](const TrackingGains& g, const ParameterLayout& l) {
         DirectAdaptiveController c(s.m, l, s.base, g);
       }},
      {"CompositeAdaptiveController",
       [&s](const TrackingGains& g, const ParameterLayout& l) {
         CompositeAdaptiveController c(s.m, l, s.base, g);
       }},
  };
  for (const auto& [who, make] : makers) {
    for (const char* which : {"lambda", "kd"}) {
      TrackingGains short_gains = s.gains, nan_gains = s.gains;
      Eigen::VectorXd& short_x =
          std::string(which) == "lambda" ? short_gains.lambda : short_gains.kd;
      Eigen::VectorXd& nan_x = std::string(which) == "lambda" ? nan_gains.lambda : nan_gains.kd;
      short_x.conservativeResize(s.n - 1);
      nan_x[2] = kNaN;
      rows.push_back({who, [make = make, short_gains, &s] { make(short_gains, s.layout); },
                      Expect::Dimension,
                      who + "(): gains." + which + " has size 6, expected model.nv() = 7"});
      rows.push_back({who, [make = make, nan_gains, &s] { make(nan_gains, s.layout); },
                      Expect::InvalidArgument,
                      who + "(): gains." + which + "[2] is nan, expected positive and finite"});
    }
    if (who == "FeedbackController") continue;
    rows.push_back({who, [make = make, &s] { make(s.gains, s.other_layout); }, Expect::Dimension,
                    who + "(): the parameter layout was made for another model"});
    rows.push_back({who, [make = make, &s] { make(s.gains, s.joint_layout); }, Expect::Dimension,
                    who + "(): the base parameters were computed for a layout with 70 columns, "
                          "this one has 98"});
  }
  add_vector_rows(rows, "ComputedTorqueController", {"theta_b"}, {s.theta_b}, [&s](const Args& a) {
    ComputedTorqueController c(s.m, s.layout, s.base, a[0], s.gains);
  });

  // Options of the adaptive controllers.
  const int b = s.base.size();
  auto direct = [&s](std::function<void(DirectAdaptiveOptions&)> edit) {
    return [&s, edit] {
      DirectAdaptiveOptions o;
      edit(o);
      DirectAdaptiveController c(s.m, s.layout, s.base, s.gains, o);
    };
  };
  auto composite = [&s](std::function<void(CompositeAdaptiveOptions&)> edit) {
    return [&s, edit] {
      CompositeAdaptiveOptions o;
      edit(o);
      CompositeAdaptiveController c(s.m, s.layout, s.base, s.gains, o);
    };
  };
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(b);
  Eigen::VectorXd nan_b = ones;
  nan_b[2] = kNaN;
  Eigen::VectorXd nan_n = Eigen::VectorXd::Ones(s.n);
  nan_n[2] = kNaN;
  // The options both adaptive controllers share: initial estimate and box.
  auto shared = [&rows, nan_b](const std::string& who, auto make, auto options_tag) {
    using Options = decltype(options_tag);
    const std::string w = who + "(): ";
    rows.push_back({who, make([](Options& o) { o.initial_estimate = Eigen::VectorXd::Ones(3); }),
                    Expect::Dimension,
                    w + "options.initial_estimate has size 3, expected base.size() = 43"});
    rows.push_back({who, make([nan_b](Options& o) { o.initial_estimate = nan_b; }),
                    Expect::NonFinite, w + "options.initial_estimate[2] is nan"});
    rows.push_back({who, make([](Options& o) { o.lower_bound = Eigen::VectorXd::Ones(3); }),
                    Expect::Dimension, w + "options.lower_bound has size 3"});
    rows.push_back({who, make([nan_b](Options& o) { o.lower_bound = nan_b; }),
                    Expect::InvalidArgument,
                    w + "the box of parameter 2 is [nan, inf] = [options.lower_bound[2], "
                        "options.upper_bound[2]]"});
    rows.push_back({who, make([](Options& o) { o.upper_bound = Eigen::VectorXd::Ones(3); }),
                    Expect::Dimension, w + "options.upper_bound has size 3"});
    rows.push_back({who, make([nan_b](Options& o) { o.upper_bound = nan_b; }),
                    Expect::InvalidArgument, w + "the box of parameter 2 is [-inf, nan]"});
  };
  shared("DirectAdaptiveController", direct, DirectAdaptiveOptions{});
  shared("CompositeAdaptiveController", composite, CompositeAdaptiveOptions{});

  const std::string da = "DirectAdaptiveController(): ";
  auto add_direct = [&rows](std::function<void()> call, Expect e, const std::string& fragment) {
    rows.push_back({"DirectAdaptiveController", std::move(call), e, fragment});
  };
  using DO = DirectAdaptiveOptions;
  add_direct(direct([](DO& o) { o.dt = kNaN; }), Expect::InvalidArgument,
             da + "options.dt is nan, expected positive and finite");
  add_direct(direct([](DO& o) { o.gamma = kNaN; }), Expect::InvalidArgument,
             da + "options.gamma is nan");
  add_direct(direct([](DO& o) { o.gamma_diagonal = Eigen::VectorXd::Ones(3); }), Expect::Dimension,
             da + "options.gamma_diagonal has size 3, expected base.size() = 43");
  add_direct(direct([nan_b](DO& o) { o.gamma_diagonal = nan_b; }), Expect::InvalidArgument,
             da + "options.gamma_diagonal[2] is nan");

  const std::string ca = "CompositeAdaptiveController(): ";
  auto add_composite = [&rows](std::function<void()> call, Expect e, const std::string& fragment) {
    rows.push_back({"CompositeAdaptiveController", std::move(call), e, fragment});
  };
  using CO = CompositeAdaptiveOptions;
  add_composite(composite([](CO& o) { o.dt = kNaN; }), Expect::InvalidArgument,
                ca + "options.dt is nan");
  add_composite(composite([](CO& o) { o.cutoff_hz = kNaN; }), Expect::InvalidArgument,
                ca + "options.cutoff_hz is nan");
  add_composite(composite([](CO& o) { o.p0 = kNaN; }), Expect::InvalidArgument,
                ca + "options.p0 is nan");
  add_composite(composite([](CO& o) { o.p0_diagonal = Eigen::VectorXd::Ones(3); }),
                Expect::Dimension,
                ca + "options.p0_diagonal has size 3, expected base.size() = 43");
  add_composite(composite([nan_b](CO& o) { o.p0_diagonal = nan_b; }), Expect::InvalidArgument,
                ca + "options.p0_diagonal[2] is nan");
  add_composite(composite([](CO& o) { o.r = kNaN; }), Expect::InvalidArgument,
                ca + "options.r is nan");
  add_composite(composite([](CO& o) { o.r_diagonal = Eigen::VectorXd::Ones(3); }),
                Expect::Dimension, ca + "options.r_diagonal has size 3, expected model.nv() = 7");
  add_composite(composite([nan_n](CO& o) { o.r_diagonal = nan_n; }), Expect::InvalidArgument,
                ca + "options.r_diagonal[2] is nan");
  add_composite(composite([](CO& o) { o.lambda0 = kNaN; }), Expect::InvalidArgument,
                ca + "options.lambda0 is nan");
  add_composite(composite([](CO& o) { o.k0 = kNaN; }), Expect::InvalidArgument,
                ca + "options.k0 is nan");

  // compute() and learn().
  add_controller_call_rows(rows, s, "FeedbackController", [&s] {
    return std::unique_ptr<Controller>(new FeedbackController(s.m, s.gains));
  });
  add_controller_call_rows(rows, s, "ComputedTorqueController", [&s] {
    return std::unique_ptr<Controller>(
        new ComputedTorqueController(s.m, s.layout, s.base, s.theta_b, s.gains));
  });
  add_controller_call_rows(rows, s, "DirectAdaptiveController", [&s] {
    return std::unique_ptr<Controller>(
        new DirectAdaptiveController(s.m, s.layout, s.base, s.gains));
  });
  add_controller_call_rows(rows, s, "CompositeAdaptiveController", [&s] {
    return std::unique_ptr<Controller>(
        new CompositeAdaptiveController(s.m, s.layout, s.base, s.gains));
  });

  // Products with the base regressor.
  rows.push_back({"BaseRegressorProducts",
                  [&s] { BaseRegressorProducts(s.m, s.other_layout, s.base); }, Expect::Dimension,
                  "BaseRegressorProducts(): the parameter layout was made for another model"});
  rows.push_back({"BaseRegressorProducts",
                  [&s] { BaseRegressorProducts(s.m, s.joint_layout, s.base); }, Expect::Dimension,
                  "BaseRegressorProducts(): the base parameters were computed for a layout with 70 "
                  "columns, this one has 98"});
  const Eigen::VectorXd sv = Eigen::VectorXd::Constant(s.n, 0.3);
  add_vector_rows(rows, "BaseRegressorProducts::times", {"q", "qd", "qd_r", "qdd_r", "theta_b"},
                  {s.q, s.qd, s.qd, s.qdd, s.theta_b},
                  [&s](const Args& a) { s.products.times(a[0], a[1], a[2], a[3], a[4]); });
  add_vector_rows(rows, "BaseRegressorProducts::transpose_times", {"q", "qd", "qd_r", "qdd_r", "s"},
                  {s.q, s.qd, s.qd, s.qdd, sv}, [&s](const Args& a) {
                    s.products.transpose_times(a[0], a[1], a[2], a[3], a[4]);
                  });
  add_vector_rows(rows, "BaseRegressorProducts::times_and_transpose_times",
                  {"q", "qd", "qd_r", "qdd_r", "theta_b", "s"},
                  {s.q, s.qd, s.qd, s.qdd, s.theta_b, sv}, [&s](const Args& a) {
                    s.products.times_and_transpose_times(a[0], a[1], a[2], a[3], a[4], a[5]);
                  });

  // Gain design: samples as columns.
  const Eigen::MatrixXd qs = s.data.q.leftCols(5), qds = s.data.qd.leftCols(5),
                        qdds = s.data.qdd.leftCols(5);
  const std::string fb = "inertia_scaled_feedback_gains(): ";
  auto feedback = [&s](Eigen::MatrixXd q, double bandwidth, double dt, double max_radius) {
    return [&s, q, bandwidth, dt, max_radius] {
      inertia_scaled_feedback_gains(s.m, q, bandwidth, dt, max_radius);
    };
  };
  auto add_feedback = [&rows](std::function<void()> call, Expect e, const std::string& fragment) {
    rows.push_back({"inertia_scaled_feedback_gains", std::move(call), e, fragment});
  };
  add_feedback(feedback(qs.topRows(6), 10.0, 1e-3, 0.5), Expect::Dimension,
               fb + "q has 6 rows, expected model.nq() = 7");
  add_feedback(feedback(qs.leftCols(0), 10.0, 1e-3, 0.5), Expect::InvalidArgument,
               fb + "no sample");
  add_feedback(feedback(with_entry(qs, 2, 1, kNaN), 10.0, 1e-3, 0.5), Expect::NonFinite,
               fb + "q(2, 1) is nan");
  add_feedback(feedback(qs, kNaN, 1e-3, 0.5), Expect::InvalidArgument,
               fb + "bandwidth is nan, expected positive and finite");
  add_feedback(feedback(qs, 10.0, kNaN, 0.5), Expect::InvalidArgument,
               fb + "dt is nan, expected positive and finite");
  add_feedback(feedback(qs, 10.0, 1e-3, kNaN), Expect::InvalidArgument,
               fb + "max_radius is nan, expected positive");

  const std::string ad = "mass_normalized_adaptation_gains(): ";
  auto adaptation = [&s](const ParameterLayout* layout, Eigen::MatrixXd q, Eigen::MatrixXd qd,
                         Eigen::MatrixXd qdd, double rate) {
    return [&s, layout, q, qd, qdd, rate] {
      mass_normalized_adaptation_gains(s.m, *layout, s.base, q, qd, qdd, rate);
    };
  };
  auto add_adaptation = [&rows](std::function<void()> call, Expect e, const std::string& fragment) {
    rows.push_back({"mass_normalized_adaptation_gains", std::move(call), e, fragment});
  };
  const ParameterLayout* l = &s.layout;
  add_adaptation(adaptation(l, qs.topRows(6), qds, qdds, 1.0), Expect::Dimension,
                 ad + "q has 6 rows, expected model.nq() = 7");
  add_adaptation(adaptation(l, qs, qds.leftCols(4), qdds, 1.0), Expect::Dimension,
                 ad + "qd and qdd must be model.nv() x 5 like q, got 7 x 4 and 7 x 5");
  add_adaptation(adaptation(l, qs, qds, qdds.topRows(6), 1.0), Expect::Dimension,
                 ad + "qd and qdd must be model.nv() x 5 like q, got 7 x 5 and 6 x 5");
  add_adaptation(adaptation(l, with_entry(qs, 2, 1, kNaN), qds, qdds, 1.0), Expect::NonFinite,
                 ad + "q(2, 1) is nan");
  add_adaptation(adaptation(l, qs, with_entry(qds, 2, 1, kNaN), qdds, 1.0), Expect::NonFinite,
                 ad + "qd(2, 1) is nan");
  add_adaptation(adaptation(l, qs, qds, with_entry(qdds, 2, 1, kNaN), 1.0), Expect::NonFinite,
                 ad + "qdd(2, 1) is nan");
  add_adaptation(adaptation(l, qs, qds, qdds, kNaN), Expect::InvalidArgument,
                 ad + "rate is nan, expected positive and finite");
  add_adaptation(adaptation(&s.other_layout, qs, qds, qdds, 1.0), Expect::Dimension,
                 ad + "the parameter layout was made for another model");
  add_adaptation(adaptation(&s.joint_layout, qs, qds, qdds, 1.0), Expect::Dimension,
                 ad + "the base parameters were computed for another layout");
}

void add_model_rows(std::vector<Row>& rows, Setup& s) {
  add_vector_rows(rows, "Model::with_parameters", {"theta"}, {s.theta},
                  [&s](const Args& a) { s.m.with_parameters(a[0]); });
  rows.push_back({"Model::body", [&s] { s.m.body(7); }, Expect::InvalidArgument,
                  "Model::body(): index 7 outside [0, 7)"});
  rows.push_back({"Model::frame", [&s] { s.m.frame(-1); }, Expect::InvalidArgument,
                  "Model::frame(): index -1 outside"});
  rows.push_back({"Model::body_index", [&s] { s.m.body_index("lwr_link_9"); },
                  Expect::InvalidArgument,
                  "Model::body_index(): no moving body named 'lwr_link_9' in model \"kuka_lwr4\""});
  rows.push_back(
      {"Model::joint_index", [&s] { s.m.joint_index("lwr_joint_9"); }, Expect::InvalidArgument,
       "Model::joint_index(): no moving joint named 'lwr_joint_9' in model \"kuka_lwr4\""});
  rows.push_back({"Model::frame_index", [&s] { s.m.frame_index("tool"); }, Expect::InvalidArgument,
                  "Model::frame_index(): no frame named 'tool' in model \"kuka_lwr4\""});
  rows.push_back({"Model::body_parameters", [&s] { s.m.body_parameters(7); },
                  Expect::InvalidArgument, "Model::body_parameters(): body 7 outside [0, 7)"});

  // The builder reports at build(), naming the element (ModelError's location, not a function).
  auto build = [](std::function<void(ModelBuilder&, JointSpec&)> edit) {
    return [edit] {
      ModelBuilder b("arm");
      b.add_link("base", 1.0, Eigen::Vector3d::Zero(), 0.01 * Eigen::Matrix3d::Identity());
      JointSpec j;
      j.name = "j1";
      j.parent = "base";
      j.child = "l1";
      edit(b, j);
      b.add_link("l1", 1.0, Eigen::Vector3d::Zero(), 0.01 * Eigen::Matrix3d::Identity());
      b.add_joint(j).build();
    };
  };
  auto add_build = [&rows](std::function<void()> call, Expect e, const std::string& fragment) {
    rows.push_back({"ModelBuilder::build", std::move(call), e, fragment});
  };
  add_build(build([](ModelBuilder&, JointSpec& j) { j.parent = "nope"; }), Expect::Model,
            "joint 'j1': parent link 'nope' not found");
  add_build(build([](ModelBuilder&, JointSpec& j) { j.axis.x() = kNaN; }), Expect::Model,
            "joint 'j1': axis (nan, 0, 1) is not finite");
  add_build(build([](ModelBuilder&, JointSpec& j) { j.limits.upper = kNaN; }), Expect::Model,
            "joint 'j1': limits contain NaN");
  add_build(build([](ModelBuilder&, JointSpec& j) { j.dynamics.damping = kNaN; }), Expect::Model,
            "joint 'j1': damping, friction and armature must be finite and non-negative");
  add_build(build([](ModelBuilder&, JointSpec& j) { j.dynamics.armature = -0.1; }), Expect::Model,
            "joint 'j1': damping, friction and armature must be finite and non-negative");
  add_build(build([](ModelBuilder& b, JointSpec&) {
              b.set_gravity({0, 0, kNaN});
            }),
            Expect::Model, "gravity is not finite");
  add_build(build([](ModelBuilder& b, JointSpec&) {
              b.add_link("l2", kNaN, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
            }),
            Expect::PhysicalConsistency, "link 'l2': inertial values are not finite");

  rows.push_back({"io::load_urdf", [] { io::load_urdf(model_path("no_such_robot.urdf")); },
                  Expect::Model, "no_such_robot.urdf: cannot open the file"});
  rows.push_back({"io::load_urdf_string", [] { io::load_urdf_string("<robot name=", "bad.urdf"); },
                  Expect::Model, "bad.urdf:1: malformed XML"});
  rows.push_back({"io::load_urdf_string",
                  [] {
                    io::load_urdf_string(
                        "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>"
                        "<joint name=\"j\" type=\"revolute\"><parent link=\"nope\"/>"
                        "<child link=\"b\"/><limit lower=\"0\" upper=\"1\" effort=\"1\" "
                        "velocity=\"1\"/></joint></robot>",
                        "unknown_parent.urdf");
                  },
                  Expect::Model, "unknown_parent.urdf: robot: urdfdom could not parse the model"});
}

/// The table: every row of every public function.
const std::vector<Row>& input_table() {
  static const std::vector<Row> rows = [] {
    Setup& s = setup();
    std::vector<Row> r;
    add_dynamics_rows(r, s);
    add_kinematics_rows(r, s);
    add_regressor_rows(r, s);
    add_derivative_rows(r, s);
    add_base_parameter_rows(r, s);
    add_layout_rows(r, s);
    add_filter_rows(r, s);
    add_identification_rows(r, s);
    add_control_rows(r, s);
    add_model_rows(r, s);
    return r;
  }();
  return rows;
}

TEST(ApiInputTable, EveryRowThrowsItsErrorTypeNamingFunctionAndArgument) {
  const auto& rows = input_table();
  for (const Row& row : rows) {
    SCOPED_TRACE(row.function + ": expecting " + name_of(row.expected) + " \"" + row.fragment +
                 "\"");
    try {
      row.call();
      ADD_FAILURE() << "no exception";
    } catch (const Error& e) {
      EXPECT_TRUE(typeid(e) == type_of(row.expected))
          << "threw " << typeid(e).name() << ": " << e.what();
      EXPECT_THAT(e.what(), HasSubstr(row.fragment));
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an ardl::Error: " << e.what();
    }
  }
  RecordProperty("rows", static_cast<int>(rows.size()));
}

TEST(ApiInputTable, EveryPublicFunctionHasRows) {
  std::set<std::string> in_table;
  for (const Row& row : input_table()) in_table.insert(row.function);
  const std::set<std::string> listed(public_functions().begin(), public_functions().end());
  EXPECT_EQ(listed.size(), public_functions().size()) << "a name is listed twice";
  for (const std::string& f : listed) EXPECT_TRUE(in_table.count(f)) << f << " has no row";
  for (const std::string& f : in_table) EXPECT_TRUE(listed.count(f)) << f << " is not listed";
}

}  // namespace
}  // namespace ardl::test
