// Every public function checks sizes (always) and non-finite inputs (by default) and says what
// was wrong.
#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

using ::testing::HasSubstr;

template <class F>
std::string message_of(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no exception";
}

class BadInput : public ::testing::Test {
 protected:
  Model m = io::load_urdf(model_path("kuka_lwr4.urdf"));
  Workspace ws{m};
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7), v6 = Eigen::VectorXd::Zero(6);
};

TEST_F(BadInput, WrongSizesRaiseDimensionErrorNamingFunctionArgumentAndSizes) {
  EXPECT_THROW(inverse_dynamics(m, ws, q, v6, q), DimensionError);
  EXPECT_EQ(message_of([&] { inverse_dynamics(m, ws, q, v6, q); }),
            "ardl::DimensionError: inverse_dynamics(): qd has size 6, expected model.nv() = 7 "
            "(model \"kuka_lwr4\")");
  EXPECT_THAT(message_of([&] { mass_matrix(m, ws, v6); }), HasSubstr("mass_matrix(): q has size 6"));
  EXPECT_THAT(message_of([&] { coriolis_matrix(m, ws, q, v6); }), HasSubstr("coriolis_matrix(): qd"));
  EXPECT_THAT(message_of([&] { gravity_torques(m, ws, v6); }), HasSubstr("gravity_torques(): q"));
  EXPECT_THAT(message_of([&] { forward_dynamics(m, ws, q, q, v6); }), HasSubstr("tau has size 6"));
  EXPECT_THAT(message_of([&] { inverse_dynamics(m, ws, q, q, q, v6); }),
              HasSubstr("theta has size 6, expected 10 * model.num_bodies() = 70"));
  EXPECT_THAT(message_of([&] { slotine_li_torques(m, ws, q, q, v6, q); }), HasSubstr("qd_r"));
  EXPECT_THAT(message_of([&] { coriolis_transpose_times_velocity(m, ws, q, v6); }), HasSubstr("qd"));
  EXPECT_THAT(message_of([&] { kinetic_energy(m, ws, q, v6); }), HasSubstr("kinetic_energy()"));
  EXPECT_THAT(message_of([&] { potential_energy(m, ws, v6); }), HasSubstr("potential_energy()"));
  EXPECT_THAT(message_of([&] { forward_kinematics(m, ws, v6); }), HasSubstr("forward_kinematics()"));
  EXPECT_THAT(message_of([&] { frame_jacobian(m, ws, v6, 0); }), HasSubstr("frame_jacobian()"));
  EXPECT_THAT(message_of([&] { frame_jacobian_time_derivative(m, ws, q, v6, 0); }),
              HasSubstr("frame_jacobian_time_derivative(): qd"));
  EXPECT_THAT(message_of([&] { body_velocities(m, ws, q, v6); }), HasSubstr("body_velocities()"));
  Eigen::VectorXd out(6);
  EXPECT_THAT(message_of([&] { inverse_dynamics_into(m, ws, q, q, q, m.parameters(), out); }),
              HasSubstr("tau is 6 x 1, expected 7 x 1"));
  Eigen::MatrixXd J(6, 6);
  EXPECT_THAT(message_of([&] { frame_jacobian_into(m, ws, q, 0, ReferenceFrame::Local, J); }),
              HasSubstr("J is 6 x 6, expected 6 x 7"));
}

TEST_F(BadInput, WorkspaceOfAnotherModelIsRejected) {
  const Model panda3 = io::load_urdf(chain_path(3));
  Workspace other(panda3);
  EXPECT_THAT(message_of([&] { inverse_dynamics(m, other, q, q, q); }),
              HasSubstr("the workspace was made for a model with nv = 21"));
}

TEST_F(BadInput, NonFiniteInputsRaiseNonFiniteErrorNamingTheEntry) {
  Eigen::VectorXd bad = q;
  bad[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(inverse_dynamics(m, ws, bad, q, q), NonFiniteError);
  EXPECT_EQ(message_of([&] { inverse_dynamics(m, ws, bad, q, q); }),
            "ardl::NonFiniteError: inverse_dynamics(): q[3] is nan (model \"kuka_lwr4\")");
  bad[3] = std::numeric_limits<double>::infinity();
  EXPECT_THAT(message_of([&] { forward_dynamics(m, ws, q, q, bad); }), HasSubstr("tau[3] is inf"));
  Eigen::VectorXd theta = m.parameters();
  theta[12] = std::nan("");
  EXPECT_THAT(message_of([&] { mass_matrix(m, ws, q, theta); }), HasSubstr("theta[12] is nan"));
  EXPECT_THROW(m.with_parameters(theta), NonFiniteError);
}

TEST_F(BadInput, FiniteCheckCanBeSwitchedOffPerWorkspace) {
  Eigen::VectorXd bad = q;
  bad[0] = std::numeric_limits<double>::quiet_NaN();
  ws.set_check_finite(false);
  EXPECT_NO_THROW(inverse_dynamics(m, ws, bad, q, q));
  EXPECT_TRUE(ws.tau().hasNaN());
  // Sizes are still checked.
  EXPECT_THROW(inverse_dynamics(m, ws, v6, q, q), DimensionError);
}

TEST_F(BadInput, UnknownNamesAndIndicesRaiseInvalidArgumentError) {
  EXPECT_THAT(message_of([&] { m.joint_index("lwr_joint_9"); }),
              HasSubstr("no moving joint named 'lwr_joint_9' in model \"kuka_lwr4\"; valid names: "
                        "lwr_joint_1, lwr_joint_2"));
  EXPECT_THROW(m.body_index("nope"), InvalidArgumentError);
  EXPECT_THROW(m.frame_index("nope"), InvalidArgumentError);
  EXPECT_FALSE(m.find_joint("nope").has_value());
  EXPECT_EQ(m.find_joint("lwr_joint_3").value(), 2);
  EXPECT_THROW(frame_pose(m, ws, q, 99), InvalidArgumentError);
  EXPECT_THROW(frame_jacobian(m, ws, q, -1), InvalidArgumentError);
  EXPECT_THROW(m.body(7), InvalidArgumentError);
}

TEST_F(BadInput, NonPhysicalParametersInForwardDynamicsRaisePhysicalConsistencyError) {
  const Eigen::VectorXd theta = -m.parameters();
  EXPECT_THROW(forward_dynamics(m, ws, q, q, q, theta), PhysicalConsistencyError);
}

TEST_F(BadInput, EdgeSizesAreRefusedRatherThanComputedIntoInfOrNaN) {
  // As many rows as columns: no residual left to estimate the noise (and so sigma) from.
  RegressionProblem square;
  square.W = Eigen::MatrixXd::Identity(3, 3);
  square.T = Eigen::VectorXd::Ones(3);
  square.nv = 3;
  EXPECT_THAT(message_of([&] { least_squares(square); }), HasSubstr("more rows than columns"));
  RegressionProblem none;
  none.W.resize(4, 0);
  none.T = Eigen::VectorXd::Zero(4);
  none.nv = 1;
  EXPECT_THAT(message_of([&] { least_squares(none); }), HasSubstr("at least one column"));
  // A cut-off so far above the sampling rate that the filter's pole underflows to 0.
  const ParameterLayout layout = ParameterLayout::inertial(m);
  EXPECT_THAT(message_of([&] { FilteredRegressor(m, layout, 1e4, 1.0); }), HasSubstr("underflows"));
  EXPECT_NO_THROW(FilteredRegressor(m, layout, 5.0, 1e-3));
}

TEST_F(BadInput, RecordedDataErrorsAreTheSameForBothStackingFunctions) {
  const ParameterLayout layout = ParameterLayout::inertial(m);
  JointTrajectoryData d;
  d.q = d.qd = d.qdd = d.tau = Eigen::MatrixXd::Constant(7, 20, 0.1);
  d.qd(3, 11) = std::nan("");
  for (auto stack : {+[](const Model& m, const ParameterLayout& l, const JointTrajectoryData& d) {
                       stack_regressors(m, l, d);
                     },
                     +[](const Model& m, const ParameterLayout& l, const JointTrajectoryData& d) {
                       stack_filtered_regressors(m, l, d, 5.0, 1e-3, 0);
                     }}) {
    EXPECT_THAT([&] { stack(m, layout, d); },
                ::testing::ThrowsMessage<NonFiniteError>(HasSubstr("data.qd(3, 11) is nan (joint 3, sample 11)")));
    JointTrajectoryData rows;  // samples as rows
    rows.q = rows.qd = rows.qdd = rows.tau = Eigen::MatrixXd::Constant(20, 7, 0.1);
    EXPECT_THAT([&] { stack(m, layout, rows); },
                ::testing::ThrowsMessage<DimensionError>(HasSubstr("data.q is 20 x 7, expected model.nv() x samples = 7 x 20")));
    EXPECT_THAT([&] { stack(m, layout, rows); },
                ::testing::ThrowsMessage<DimensionError>(HasSubstr("looks transposed")));
  }
}

}  // namespace
}  // namespace ardl::test
