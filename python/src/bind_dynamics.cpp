// Kinematics, Jacobians, M, C, g, inverse and forward dynamics, energies. Every function returns a
// new array (a copy of the workspace's result): later calls do not change it.
#include <optional>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "ardl/algorithms/dynamics.hpp"
#include "ardl/algorithms/dynamics_derivatives.hpp"
#include "ardl/regressors/regressor_derivatives.hpp"
#include "ardl/algorithms/jacobian.hpp"
#include "ardl/algorithms/kinematics.hpp"
#include "arrays.hpp"
#include "bindings.hpp"

namespace ardl::python {

namespace {

using Theta = std::optional<VectorArg>;

/// theta, or the model's own parameters when None (a view either way: no copy).
Eigen::Map<const Eigen::VectorXd> parameters_or_model(const Model& model, const Theta& theta, const char* fn) {
  if (theta) return vector_view(*theta, fn, "theta");
  return {model.parameters().data(), model.parameters().size()};
}

}  // namespace

void bind_dynamics(py::module_& m) {
  py::enum_<ReferenceFrame>(m, "ReferenceFrame")
      .value("Local", ReferenceFrame::Local, "the frame's own axes, about its origin")
      .value("LocalWorldAligned", ReferenceFrame::LocalWorldAligned, "base axes, about the frame origin");

  m.def(
      "inverse_dynamics",
      [](const Model& model, Workspace& ws, const VectorArg& q, const VectorArg& qd, const VectorArg& qdd,
         const Theta& theta) {
        const char* fn = "inverse_dynamics";
        return to_numpy(inverse_dynamics(model, ws, vector_view(q, fn, "q"), vector_view(qd, fn, "qd"),
                                                vector_view(qdd, fn, "qdd"), parameters_or_model(model, theta, fn)));
      },
      py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("qd"), py::arg("qdd"), py::arg("theta") = py::none(),
      "tau = M(q) qdd + C(q, qd) qd + g(q) (nv,), by RNEA, O(n); theta: parameters (default the model's).");
  m.def(
      "mass_matrix",
      [](const Model& model, Workspace& ws, const VectorArg& q, const Theta& theta) {
        return to_numpy(mass_matrix(model, ws, vector_view(q, "mass_matrix", "q"),
                                           parameters_or_model(model, theta, "mass_matrix")));
      },
      py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("theta") = py::none(),
      "M(q) (nv, nv), symmetric positive definite for physical parameters; CRBA, O(n d).");
  m.def(
      "coriolis_matrix",
      [](const Model& model, Workspace& ws, const VectorArg& q, const VectorArg& qd, const Theta& theta) {
        const char* fn = "coriolis_matrix";
        return to_numpy(coriolis_matrix(model, ws, vector_view(q, fn, "q"), vector_view(qd, fn, "qd"),
                                               parameters_or_model(model, theta, fn)));
      },
      py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("qd"), py::arg("theta") = py::none(),
      "The Christoffel C(q, qd) (nv, nv): C qd the velocity-product torques, Mdot = C + C^T.");
  m.def(
      "coriolis_times_velocity",
      [](const Model& model, Workspace& ws, const VectorArg& q, const VectorArg& qd, const Theta& theta) {
        const char* fn = "coriolis_times_velocity";
        return to_numpy(coriolis_times_velocity(model, ws, vector_view(q, fn, "q"), vector_view(qd, fn, "qd"),
                                                       parameters_or_model(model, theta, fn)));
      },
      py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("qd"), py::arg("theta") = py::none(),
      "C(q, qd) qd (nv,), O(n).");
  m.def(
      "coriolis_transpose_times_velocity",
      [](const Model& model, Workspace& ws, const VectorArg& q, const VectorArg& qd, const Theta& theta) {
        const char* fn = "coriolis_transpose_times_velocity";
        return to_numpy(coriolis_transpose_times_velocity(model, ws, vector_view(q, fn, "q"),
                                                                 vector_view(qd, fn, "qd"),
                                                                 parameters_or_model(model, theta, fn)));
      },
      py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("qd"), py::arg("theta") = py::none(),
      "C(q, qd)^T qd (nv,) = Mdot qd - C qd, O(n) (the filtered regressor's momentum term).");
  m.def(
      "slotine_li_torques",
      [](const Model& model, Workspace& ws, const VectorArg& q, const VectorArg& qd, const VectorArg& qd_r,
         const VectorArg& qdd_r, const Theta& theta) {
        const char* fn = "slotine_li_torques";
        return to_numpy(slotine_li_torques(model, ws, vector_view(q, fn, "q"), vector_view(qd, fn, "qd"),
                                                  vector_view(qd_r, fn, "qd_r"), vector_view(qdd_r, fn, "qdd_r"),
                                                  parameters_or_model(model, theta, fn)));
      },
      py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("qd"), py::arg("qd_r"), py::arg("qdd_r"),
      py::arg("theta") = py::none(),
      "M(q) qdd_r + C(q, qd) qd_r + g(q) (nv,), O(n): the Slotine-Li feed-forward (= inverse_dynamics "
      "for qd_r = qd).");
  m.def(
      "gravity_torques",
      [](const Model& model, Workspace& ws, const VectorArg& q, const Theta& theta) {
        return to_numpy(gravity_torques(model, ws, vector_view(q, "gravity_torques", "q"),
                                               parameters_or_model(model, theta, "gravity_torques")));
      },
      py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("theta") = py::none(), "g(q) (nv,), O(n).");
  m.def(
      "forward_dynamics",
      [](const Model& model, Workspace& ws, const VectorArg& q, const VectorArg& qd, const VectorArg& tau,
         const Theta& theta) {
        const char* fn = "forward_dynamics";
        return to_numpy(forward_dynamics(model, ws, vector_view(q, fn, "q"), vector_view(qd, fn, "qd"),
                                                vector_view(tau, fn, "tau"), parameters_or_model(model, theta, fn)));
      },
      py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("qd"), py::arg("tau"), py::arg("theta") = py::none(),
      "qdd = M^-1 (tau - C qd - g) (nv,), articulated-body algorithm, O(n). Raises "
      "PhysicalConsistencyError when M is singular to working precision.");
  m.def(
      "kinetic_energy",
      [](const Model& model, Workspace& ws, const VectorArg& q, const VectorArg& qd, const Theta& theta) {
        const char* fn = "kinetic_energy";
        return kinetic_energy(model, ws, vector_view(q, fn, "q"), vector_view(qd, fn, "qd"),
                              parameters_or_model(model, theta, fn));
      },
      py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("qd"), py::arg("theta") = py::none(),
      "0.5 qd^T M qd.");
  m.def(
      "potential_energy",
      [](const Model& model, Workspace& ws, const VectorArg& q, const Theta& theta) {
        return potential_energy(model, ws, vector_view(q, "potential_energy", "q"),
                                parameters_or_model(model, theta, "potential_energy"));
      },
      py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("theta") = py::none(),
      "Potential energy in the gravity field, with grad = g(q).");
  m.def(
      "frame_pose",
      [](const Model& model, Workspace& ws, const VectorArg& q, int frame) {
        const Pose p = frame_pose(model, ws, vector_view(q, "frame_pose", "q"), frame);
        return py::make_tuple(Eigen::Matrix3d(p.rotation), Eigen::Vector3d(p.translation));
      },
      py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("frame"),
      "(R (3, 3), p (3,)): the frame's orientation and position in the base frame.");
  m.def(
      "forward_kinematics",
      [](const Model& model, Workspace& ws, const VectorArg& q) {
        py::list poses;
        for (const Pose& p : forward_kinematics(model, ws, vector_view(q, "forward_kinematics", "q")))
          poses.append(py::make_tuple(Eigen::Matrix3d(p.rotation), Eigen::Vector3d(p.translation)));
        return poses;
      },
      py::arg("model"), py::arg("ws"), py::arg("q"),
      "[(R (3, 3), p (3,)) per body]: every body frame's pose in the base frame, O(n).");
  m.def(
      "body_velocities",
      [](const Model& model, Workspace& ws, const VectorArg& q, const VectorArg& qd) {
        const char* fn = "body_velocities";
        const std::vector<Motion>& v = body_velocities(model, ws, vector_view(q, fn, "q"), vector_view(qd, fn, "qd"));
        Eigen::MatrixXd out(static_cast<Eigen::Index>(v.size()), 6);
        for (std::size_t i = 0; i < v.size(); ++i)
          out.row(static_cast<Eigen::Index>(i)) << v[i].angular.transpose(), v[i].linear.transpose();
        return out;
      },
      py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("qd"),
      "(num_bodies, 6): each body's spatial velocity [angular; linear] in its own coordinates, O(n).");
  m.def(
      "frame_velocity",
      [](const Model& model, Workspace& ws, const VectorArg& q, const VectorArg& qd, int frame,
         ReferenceFrame reference) {
        const char* fn = "frame_velocity";
        const Motion v = frame_velocity(model, ws, vector_view(q, fn, "q"), vector_view(qd, fn, "qd"), frame, reference);
        Eigen::Matrix<double, 6, 1> out;
        out << v.angular, v.linear;
        return out;
      },
      py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("qd"), py::arg("frame"),
      py::arg("reference") = ReferenceFrame::Local,
      "(6,) [angular; linear]: the frame's spatial velocity (= frame_jacobian(...) @ qd).");
  m.def(
      "frame_jacobian",
      [](const Model& model, Workspace& ws, const VectorArg& q, int frame, ReferenceFrame reference) {
        return to_numpy(frame_jacobian(model, ws, vector_view(q, "frame_jacobian", "q"), frame, reference));
      },
      py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("frame"), py::arg("reference") = ReferenceFrame::Local,
      "J (6, nv), rows [angular; linear]: the frame's spatial velocity is J qd.");
  m.def(
      "frame_jacobian_time_derivative",
      [](const Model& model, Workspace& ws, const VectorArg& q, const VectorArg& qd, int frame,
         ReferenceFrame reference) {
        const char* fn = "frame_jacobian_time_derivative";
        return to_numpy(frame_jacobian_time_derivative(model, ws, vector_view(q, fn, "q"),
                                                              vector_view(qd, fn, "qd"), frame, reference));
      },
      py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("qd"), py::arg("frame"),
      py::arg("reference") = ReferenceFrame::Local,
      "dJ/dt along (q, qd) (6, nv): the frame's acceleration is J qdd + Jdot qd.");
  m.def(
      "inverse_dynamics_derivatives",
      [](const Model& model, Workspace& ws, const VectorArg& q, const VectorArg& qd, const VectorArg& qdd,
         const Theta& theta) {
        const char* fn = "inverse_dynamics_derivatives";
        Eigen::MatrixXd dq(model.nv(), model.nv()), dqd(model.nv(), model.nv());
        inverse_dynamics_derivatives(model, ws, vector_view(q, fn, "q"), vector_view(qd, fn, "qd"),
                                     vector_view(qdd, fn, "qdd"), parameters_or_model(model, theta, fn), dq, dqd);
        return py::make_tuple(dq, dqd);
      },
      py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("qd"), py::arg("qdd"), py::arg("theta") = py::none(),
      "(dtau/dq, dtau/dqd) of inverse dynamics, analytical (Carpentier & Mansard 2018), O(n d), both nv x nv "
      "(column k of dtau/dq along integrate(q, e_k h), the tangent direction); "
      "dtau/dqdd is M(q).");
  m.def(
      "regressor_times_derivatives",
      [](const Model& model, Workspace& ws, const ParameterLayout& layout, const VectorArg& q, const VectorArg& qd,
         const VectorArg& qdd, const VectorArg& theta) {
        const char* fn = "regressor_times_derivatives";
        Eigen::MatrixXd dq(model.nv(), model.nv()), dqd(model.nv(), model.nv()), dqdd(model.nv(), model.nv());
        regressor_times_derivatives(model, ws, layout, vector_view(q, fn, "q"), vector_view(qd, fn, "qd"),
                                    vector_view(qdd, fn, "qdd"), vector_view(theta, fn, "theta"), dq, dqd, dqdd);
        return py::make_tuple(dq, dqd, dqdd);
      },
      py::arg("model"), py::arg("ws"), py::arg("layout"), py::arg("q"), py::arg("qd"), py::arg("qdd"), py::arg("theta"),
      "(d/dq, d/dqd, d/dqdd) of Y(q, qd, qdd) theta for a layout's parameters (joint columns included).");

}

}  // namespace ardl::python
