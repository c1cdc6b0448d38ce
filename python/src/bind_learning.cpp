// The learners of ardl::learning (RBF network, incremental Gaussian mixture) and the
// semi-parametric controller that puts one beside composite adaptation.
#include <memory>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "ardl/control/regressor_correction.hpp"
#include "ardl/control/semi_parametric_controller.hpp"
#include "ardl/learning/incremental_gaussian_mixture.hpp"
#include "ardl/learning/rbf_network.hpp"
#include "ardl/learning/semi_parametric_gaussian_mixture.hpp"
#include "ardl/learning/semi_parametric_rbf_network.hpp"
#include "arrays.hpp"
#include "bindings.hpp"

namespace ardl::python {

using namespace ardl::learning;
using ardl::control::SemiParametricController;
using ardl::control::SemiParametricOptions;

namespace {

/// The mixture of a semi-parametric Gaussian mixture built on the robot's regressor correction.
std::unique_ptr<SemiParametricGaussianMixture> robot_mixture(const IncrementalGaussianMixtureOptions& options,
                                                             const Model& model, const ParameterLayout& layout,
                                                             const BaseParameters& base, bool consistency) {
  SemiParametricGaussianMixtureOptions s;
  s.consistency = consistency;
  return std::make_unique<SemiParametricGaussianMixture>(options, base.size(),
                                                         control::regressor_correction(model, layout, base), s);
}

}  // namespace

void bind_learning(py::module_& m) {
  py::class_<RbfNetworkOptions>(m, "RbfNetworkOptions",
                                "Settings of RbfNetwork: the box of the centres, the outputs, basis_count, "
                                "width_scale, p0, forgetting, activation_threshold, update_batch.")
      .def(py::init<>())
      .def_readwrite("input_lower", &RbfNetworkOptions::input_lower)
      .def_readwrite("input_upper", &RbfNetworkOptions::input_upper)
      .def_readwrite("outputs", &RbfNetworkOptions::outputs)
      .def_readwrite("basis_count", &RbfNetworkOptions::basis_count)
      .def_readwrite("width_scale", &RbfNetworkOptions::width_scale)
      .def_readwrite("p0", &RbfNetworkOptions::p0)
      .def_readwrite("forgetting", &RbfNetworkOptions::forgetting)
      .def_readwrite("activation_threshold", &RbfNetworkOptions::activation_threshold)
      .def_readwrite("update_batch", &RbfNetworkOptions::update_batch);
  py::class_<RbfNetwork>(m, "RbfNetwork",
                         "y ~ W Theta(x): Gaussian basis functions on a Sobol' sequence over a box, learned by "
                         "recursive least squares with one gain shared by the outputs.")
      .def(py::init<const RbfNetworkOptions&>(), py::arg("options"))
      .def_property_readonly("inputs", &RbfNetwork::inputs)
      .def_property_readonly("outputs", &RbfNetwork::outputs)
      .def_property_readonly("basis_count", &RbfNetwork::basis_count)
      .def_property_readonly("centres", &RbfNetwork::centres, "the centres (inputs, k) in input units")
      .def(
          "predict",
          [](RbfNetwork& r, const VectorArg& x) {
            Eigen::VectorXd y(r.outputs());
            r.predict(vector_view(x, "RbfNetwork.predict", "x"), y);
            return y;
          },
          py::arg("x"))
      .def(
          "learn",
          [](RbfNetwork& r, const VectorArg& x, const VectorArg& y) {
            r.learn(vector_view(x, "RbfNetwork.learn", "x"), vector_view(y, "RbfNetwork.learn", "y"));
          },
          py::arg("x"), py::arg("y"), "one recursive least-squares step on the sample (x, y)")
      .def_property_readonly("weights", [](const RbfNetwork& r) { return Eigen::MatrixXd(r.weights()); })
      .def("reset", &RbfNetwork::reset)
      .def_property_readonly("memory_bytes", &RbfNetwork::memory_bytes);

  py::enum_<CapacityPolicy>(m, "CapacityPolicy")
      .value("ReplaceWeakest", CapacityPolicy::ReplaceWeakest)
      .value("UpdateExisting", CapacityPolicy::UpdateExisting);
  py::class_<IncrementalGaussianMixtureOptions>(m, "IncrementalGaussianMixtureOptions",
                                                "Settings of IncrementalGaussianMixture over z = [x; y].")
      .def(py::init<>())
      .def_readwrite("inputs", &IncrementalGaussianMixtureOptions::inputs)
      .def_readwrite("outputs", &IncrementalGaussianMixtureOptions::outputs)
      .def_readwrite("range", &IncrementalGaussianMixtureOptions::range)
      .def_readwrite("delta", &IncrementalGaussianMixtureOptions::delta)
      .def_readwrite("novelty", &IncrementalGaussianMixtureOptions::novelty)
      .def_readwrite("max_components", &IncrementalGaussianMixtureOptions::max_components)
      .def_readwrite("min_age", &IncrementalGaussianMixtureOptions::min_age)
      .def_readwrite("min_support", &IncrementalGaussianMixtureOptions::min_support)
      .def_readwrite("max_support", &IncrementalGaussianMixtureOptions::max_support)
      .def_readwrite("capacity_policy", &IncrementalGaussianMixtureOptions::capacity_policy);
  py::class_<IncrementalGaussianMixture>(m, "IncrementalGaussianMixture",
                                         "FIGMN: an incremental Gaussian mixture over z = [x; y] in precision "
                                         "form, predicting y from x by Gaussian mixture regression.")
      .def(py::init<const IncrementalGaussianMixtureOptions&>(), py::arg("options"))
      .def_property_readonly("inputs", &IncrementalGaussianMixture::inputs)
      .def_property_readonly("outputs", &IncrementalGaussianMixture::outputs)
      .def_property_readonly("components", &IncrementalGaussianMixture::components)
      .def(
          "learn", [](IncrementalGaussianMixture& g, const VectorArg& z) { g.learn(vector_view(z, "learn", "z")); },
          py::arg("z"), "one learning step on z = [x; y]")
      .def(
          "predict",
          [](IncrementalGaussianMixture& g, const VectorArg& x) {
            Eigen::VectorXd y(g.outputs());
            g.predict(vector_view(x, "IncrementalGaussianMixture.predict", "x"), y);
            return y;
          },
          py::arg("x"), "E[y | x] by Gaussian mixture regression")
      .def("mean", [](const IncrementalGaussianMixture& g, int j) { return Eigen::VectorXd(g.mean(j)); }, py::arg("j"))
      .def("prior", &IncrementalGaussianMixture::prior, py::arg("j"))
      .def("reset", &IncrementalGaussianMixture::reset)
      .def_property_readonly("memory_bytes", &IncrementalGaussianMixture::memory_bytes);

  py::class_<ResidualModel>(m, "ResidualModel",
                            "The residual learner of a semi-parametric controller (read-only view).")
      .def_property_readonly("name", &ResidualModel::name)
      .def_property_readonly("inputs", &ResidualModel::inputs)
      .def_property_readonly("outputs", &ResidualModel::outputs)
      .def_property_readonly("memory_bytes", &ResidualModel::memory_bytes)
      .def(
          "predict",
          [](ResidualModel& r, const VectorArg& x) {
            Eigen::VectorXd y(r.outputs());
            r.predict(vector_view(x, "ResidualModel.predict", "x"), y);
            return y;
          },
          py::arg("x"), "the residual torque at x = [q; qd; qdd]");

  py::enum_<control::ResidualInput>(m, "ResidualInput")
      .value("Measured", control::ResidualInput::Measured)
      .value("Desired", control::ResidualInput::Desired);
  py::class_<SemiParametricOptions>(m, "SemiParametricOptions")
      .def(py::init<>())
      .def_readwrite("composite", &SemiParametricOptions::composite)
      .def_readwrite("control_input", &SemiParametricOptions::control_input);
  py::class_<SemiParametricController, control::Controller>(
      m, "SemiParametricController",
      "Composite adaptation plus a residual model (RBF network or Gaussian mixture) learning tau - Y_b theta, "
      "kept consistent with theta; build with with_rbf_network() or with_gaussian_mixture().")
      .def_static(
          "with_rbf_network",
          [](const Model& model, const ParameterLayout& layout, const BaseParameters& base,
             const control::TrackingGains& gains, const RbfNetworkOptions& rbf, const SemiParametricOptions& options,
             bool consistency) {
            return std::make_unique<SemiParametricController>(
                model, layout, base, gains, std::make_unique<SemiParametricRbfNetwork>(rbf, base.size(), consistency),
                options);
          },
          py::arg("model"), py::arg("layout"), py::arg("base"), py::arg("gains"), py::arg("rbf"),
          py::arg("options") = SemiParametricOptions{}, py::arg("consistency") = true)
      .def_static(
          "with_gaussian_mixture",
          [](const Model& model, const ParameterLayout& layout, const BaseParameters& base,
             const control::TrackingGains& gains, const IncrementalGaussianMixtureOptions& mixture,
             const SemiParametricOptions& options, bool consistency) {
            return std::make_unique<SemiParametricController>(
                model, layout, base, gains, robot_mixture(mixture, model, layout, base, consistency), options);
          },
          py::arg("model"), py::arg("layout"), py::arg("base"), py::arg("gains"), py::arg("mixture"),
          py::arg("options") = SemiParametricOptions{}, py::arg("consistency") = true)
      .def_property_readonly("residual_model", &SemiParametricController::residual_model,
                             py::return_value_policy::reference_internal)
      .def_property_readonly("residual_prediction",
                             [](const SemiParametricController& c) { return Eigen::VectorXd(c.residual_prediction()); },
                             "the residual torque of the last compute()");
}

}  // namespace ardl::python
