// Internal helpers shared by the algorithms: argument checks and the joint transforms.
#pragma once

#include <cmath>
#include <string>

#include "../spatial/body_inertia.hpp"
#include "../workspace/scratch.hpp"
#include "../model/check_inputs.hpp"
#include "ardl/core/workspace.hpp"
#include "ardl/model/model.hpp"

namespace ardl::detail {

/// The workspace must have been made for a model of this shape (every joint kind).
void check_workspace_any_joints(const char* function, const Model& model, const Workspace& ws);

/// Size check (always) and finiteness check (when the workspace asks for it) of one argument.
inline void check_arg(const char* function, const char* argument,
                      const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Index expected,
                      const char* expected_name, const Model& model, const Workspace& ws) {
  check_size(function, argument, x.size(), expected, expected_name, model);
  if (ws.check_finite()) check_finite(function, argument, x, model);
}

inline void check_q(const char* f, const Eigen::Ref<const Eigen::VectorXd>& q, const Model& m,
                    const Workspace& ws) {
  check_arg(f, "q", q, m.nq(), "model.nq()", m, ws);
  check_quaternions(f, "q", q.data(), m);
}
inline void check_v(const char* f, const char* name, const Eigen::Ref<const Eigen::VectorXd>& x,
                    const Model& m, const Workspace& ws) {
  check_arg(f, name, x, m.nv(), "model.nv()", m, ws);
}
inline void check_theta(const char* f, const Eigen::Ref<const Eigen::VectorXd>& theta,
                        const Model& m, const Workspace& ws) {
  check_size(f, "theta", theta.size(), m.num_parameters(), "10 * model.num_bodies()", m);
  // The model's own parameters were checked when it was built.
  if (ws.check_finite() && theta.data() != m.parameters().data()) check_finite(f, "theta", theta, m);
}
void check_output(const char* function, const char* argument, Eigen::Index rows, Eigen::Index cols,
                  Eigen::Index expected_rows, Eigen::Index expected_cols, const Model& model);
int check_frame(const char* function, const Model& model, int frame);

/// Fills scratch.X (X_i(q) = X_J(q) X_T) and scratch.S (the motion subspaces of the
/// single-coordinate joints; zero for the others, whose S is JointModel::subspace()) for all
/// bodies.
inline void update_joint_transforms(const Model& model, Scratch& s,
                                    const Eigen::Ref<const Eigen::VectorXd>& q) {
  const auto& joints = model.joint_models();
  if (model.has_multi_dof_joints()) {
    for (int i = 0; i < model.num_bodies(); ++i) {
      s.X[i] = joints[i].transform(q.data());
      s.S[i] = joints[i].single_dof() ? joints[i].motion_subspace() : Motion{};
    }
    return;
  }
  compute_joint_sines(model, s.sines, q.data());
  for (int i = 0; i < model.num_bodies(); ++i) {
    s.X[i] = joint_transform(joints[i], s.sines, i, q.data());
    s.S[i] = joints[i].motion_subspace();
  }
}

/// Forward pass with a reference velocity: s.X, s.S, s.v (from qd), s.w (from qd_r; = v when
/// qd_r is null) and s.a = X a_parent + S qdd + v x S qd_r (from the base acceleration standing
/// in for gravity). The velocity-product term uses the actual velocity v (docs/algorithms.md §11).
/// Used by the Slotine-Li torques and by both regressors.
void reference_forward_pass(const Model& model, Scratch& s, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& qd, const double* qd_r,
                            const double* qdd);

/// Base-coordinate transforms and joint axes from s.X, s.S: s.Xw, s.Sw (rows [angular, linear]),
/// and with velocity_axes s.Sdw = v_j x S_j in base coordinates (needs s.v).
void base_frame_axes(const Model& model, Scratch& s, bool velocity_axes);

/// Row layout of a force in base coordinates, for the axis_dot kernels.
inline void to_array(const Force& f, double* out) {
  out[0] = f.angular.x();
  out[1] = f.angular.y();
  out[2] = f.angular.z();
  out[3] = f.linear.x();
  out[4] = f.linear.y();
  out[5] = f.linear.z();
}

/// Acceleration of the base in base coordinates that stands in for gravity: a_0 = -a_g.
inline Motion base_acceleration(const Model& model) {
  return {Eigen::Vector3d::Zero(), -model.gravity()};
}

}  // namespace ardl::detail
