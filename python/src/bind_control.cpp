// The controllers of ardl::control, their gains and options. compute() returns a new array with
// the torque; the other outputs of the last step are properties (new arrays too).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "ardl/control/composite_adaptive_controller.hpp"
#include "ardl/control/computed_torque_controller.hpp"
#include "ardl/control/direct_adaptive_controller.hpp"
#include "ardl/control/feedback_controller.hpp"
#include "ardl/control/gain_design.hpp"
#include "arrays.hpp"
#include "bindings.hpp"

namespace ardl::python {

using namespace ardl::control;

void bind_control(py::module_& m) {
  py::class_<TrackingGains>(m, "TrackingGains",
                            "Lambda (lambda_, 1/s) and K_D (kd) per joint: qd_r = qd_d - Lambda e, "
                            "s = qd - qd_r, feedback torque -K_D s. ('lambda' is a Python keyword.)")
      .def(py::init<>())
      .def(py::init([](const Eigen::VectorXd& lambda, const Eigen::VectorXd& kd) { return TrackingGains{lambda, kd}; }),
           py::arg("lambda_"), py::arg("kd"))
      .def_readwrite("lambda_", &TrackingGains::lambda)
      .def_readwrite("kd", &TrackingGains::kd)
      .def_static("uniform", &TrackingGains::uniform, py::arg("nv"), py::arg("lambda_"), py::arg("kd"));

  py::class_<DirectAdaptiveOptions>(m, "DirectAdaptiveOptions")
      .def(py::init<>())
      .def_readwrite("dt", &DirectAdaptiveOptions::dt)
      .def_readwrite("gamma", &DirectAdaptiveOptions::gamma)
      .def_readwrite("gamma_diagonal", &DirectAdaptiveOptions::gamma_diagonal)
      .def_readwrite("initial_estimate", &DirectAdaptiveOptions::initial_estimate)
      .def_readwrite("lower_bound", &DirectAdaptiveOptions::lower_bound)
      .def_readwrite("upper_bound", &DirectAdaptiveOptions::upper_bound);
  py::enum_<CompositeLaw>(m, "CompositeLaw")
      .value("SlotineLi", CompositeLaw::SlotineLi)
      .value("ArdlListing1", CompositeLaw::ArdlListing1);
  py::class_<CompositeAdaptiveOptions>(m, "CompositeAdaptiveOptions")
      .def(py::init<>())
      .def_readwrite("dt", &CompositeAdaptiveOptions::dt)
      .def_readwrite("cutoff_hz", &CompositeAdaptiveOptions::cutoff_hz)
      .def_readwrite("p0", &CompositeAdaptiveOptions::p0)
      .def_readwrite("p0_diagonal", &CompositeAdaptiveOptions::p0_diagonal)
      .def_readwrite("r", &CompositeAdaptiveOptions::r)
      .def_readwrite("r_diagonal", &CompositeAdaptiveOptions::r_diagonal)
      .def_readwrite("lambda0", &CompositeAdaptiveOptions::lambda0)
      .def_readwrite("k0", &CompositeAdaptiveOptions::k0)
      .def_readwrite("initial_estimate", &CompositeAdaptiveOptions::initial_estimate)
      .def_readwrite("lower_bound", &CompositeAdaptiveOptions::lower_bound)
      .def_readwrite("upper_bound", &CompositeAdaptiveOptions::upper_bound)
      .def_readwrite("law", &CompositeAdaptiveOptions::law);

  py::class_<Controller>(m, "Controller",
                         "Per tick: tau = compute(t, q, qd, q_d, qd_d, qdd_d), apply it, then "
                         "learn(tau_measured). Non-finite inputs raise NonFiniteError and change nothing.")
      .def_property_readonly("name", &Controller::name)
      .def("reset", &Controller::reset)
      .def(
          "compute",
          [](Controller& c, double t, const VectorArg& q, const VectorArg& qd, const VectorArg& q_d,
             const VectorArg& qd_d, const VectorArg& qdd_d) {
            const char* fn = "Controller.compute";
            return Eigen::VectorXd(c.compute(t, vector_view(q, fn, "q"), vector_view(qd, fn, "qd"),
                                             vector_view(q_d, fn, "q_d"), vector_view(qd_d, fn, "qd_d"),
                                             vector_view(qdd_d, fn, "qdd_d")));
          },
          py::arg("t"), py::arg("q"), py::arg("qd"), py::arg("q_d"), py::arg("qd_d"), py::arg("qdd_d"),
          "the joint torque (nv,) for the measured state and the desired trajectory")
      .def(
          "learn",
          [](Controller& c, const VectorArg& tau) { c.learn(vector_view(tau, "Controller.learn", "tau_measured")); },
          py::arg("tau_measured"), "one learning step with the torque measured over the last interval")
      .def_property("learning", &Controller::learning, &Controller::set_learning)
      .def_property_readonly("feedforward", [](const Controller& c) { return Eigen::VectorXd(c.feedforward()); })
      .def_property_readonly("feedback", [](const Controller& c) { return Eigen::VectorXd(c.feedback()); })
      .def_property_readonly("position_error", [](const Controller& c) { return Eigen::VectorXd(c.position_error()); })
      .def_property_readonly("sliding_variable",
                             [](const Controller& c) { return Eigen::VectorXd(c.sliding_variable()); })
      .def_property_readonly("parameters", [](const Controller& c) { return Eigen::VectorXd(c.parameters()); },
                             "the base parameters the controller uses (empty for feedback only)")
      .def_property_readonly("parameter_names", &Controller::parameter_names);

  py::class_<FeedbackController, Controller>(m, "FeedbackController")
      .def(py::init<const Model&, const TrackingGains&>(), py::arg("model"), py::arg("gains"));
  py::class_<ComputedTorqueController, Controller>(m, "ComputedTorqueController")
      .def(py::init([](const Model& model, const ParameterLayout& layout, const BaseParameters& base,
                       const VectorArg& theta_b, const TrackingGains& gains) {
             return new ComputedTorqueController(model, layout, base,
                                                 vector_view(theta_b, "ComputedTorqueController", "theta_b"), gains);
           }),
           py::arg("model"), py::arg("layout"), py::arg("base"), py::arg("theta_b"), py::arg("gains"));
  py::class_<DirectAdaptiveController, Controller>(m, "DirectAdaptiveController")
      .def(py::init<const Model&, const ParameterLayout&, const BaseParameters&, const TrackingGains&,
                    const DirectAdaptiveOptions&>(),
           py::arg("model"), py::arg("layout"), py::arg("base"), py::arg("gains"),
           py::arg("options") = DirectAdaptiveOptions{});
  py::class_<CompositeAdaptiveController, Controller>(m, "CompositeAdaptiveController")
      .def(py::init<const Model&, const ParameterLayout&, const BaseParameters&, const TrackingGains&,
                    const CompositeAdaptiveOptions&>(),
           py::arg("model"), py::arg("layout"), py::arg("base"), py::arg("gains"),
           py::arg("options") = CompositeAdaptiveOptions{})
      .def_property_readonly("gain", [](const CompositeAdaptiveController& c) { return Eigen::MatrixXd(c.gain()); },
                             "P (b, b)")
      .def_property_readonly("gain_norm", &CompositeAdaptiveController::gain_norm)
      .def_property_readonly("prediction_error",
                             [](const CompositeAdaptiveController& c) { return Eigen::VectorXd(c.prediction_error()); });

  m.def(
      "inertia_scaled_feedback_gains",
      [](const Model& model, const MatrixArg& q, double bandwidth, double dt, double max_radius) {
        return inertia_scaled_feedback_gains(model, matrix_view(q, "inertia_scaled_feedback_gains", "q"), bandwidth,
                                             dt, max_radius);
      },
      py::arg("model"), py::arg("q"), py::arg("bandwidth"), py::arg("dt"), py::arg("max_radius") = 0.5,
      "K_D = bandwidth diag(M) over the sampled configurations q (nv, samples), scaled so the sampled "
      "loop stays stable at the period dt.");
  m.def(
      "mass_normalized_adaptation_gains",
      [](const Model& model, const ParameterLayout& layout, const BaseParameters& base, const MatrixArg& q,
         const MatrixArg& qd, const MatrixArg& qdd, double rate) {
        const char* fn = "mass_normalized_adaptation_gains";
        return mass_normalized_adaptation_gains(model, layout, base, matrix_view(q, fn, "q"), matrix_view(qd, fn, "qd"),
                                                matrix_view(qdd, fn, "qdd"), rate);
      },
      py::arg("model"), py::arg("layout"), py::arg("base"), py::arg("q"), py::arg("qd"), py::arg("qdd"),
      py::arg("rate"), "Gamma (or P0) diagonal = rate / E[sum_i Y_ik^2 / M_ii] over the samples (nv, samples).");
}

}  // namespace ardl::python
