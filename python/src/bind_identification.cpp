// Identification: stacked (or filtered) regressors of recorded data, least squares with standard
// deviations, physically consistent full parameters, the filtered regressor itself, and
// excitation trajectories. ardl::FourierTrajectory (excitation) is ExcitationTrajectory here: the
// flat Python module has ardl::sim::FourierTrajectory (the experiment's reference) under that name.
#include <optional>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "ardl/identification/excitation.hpp"
#include "ardl/identification/least_squares.hpp"
#include "ardl/identification/physical_identification.hpp"
#include "ardl/regressors/filtered_regressor.hpp"
#include "arrays.hpp"
#include "bindings.hpp"

namespace ardl::python {

namespace {

/// Samples as columns (nv, N); tau and qdd may be empty where the function does not read them.
JointTrajectoryData trajectory(const MatrixArg& q, const MatrixArg& qd, const std::optional<MatrixArg>& qdd,
                               const MatrixArg& tau, const char* fn) {
  JointTrajectoryData d;
  d.q = matrix_view(q, fn, "q");
  d.qd = matrix_view(qd, fn, "qd");
  if (qdd) d.qdd = matrix_view(*qdd, fn, "qdd");
  d.tau = matrix_view(tau, fn, "tau");
  return d;
}

}  // namespace

void bind_identification(py::module_& m) {
  py::class_<RegressionProblem>(m, "RegressionProblem", "W theta = T, sample k in rows [k nv, (k + 1) nv).")
      .def(py::init<>())
      .def_readwrite("W", &RegressionProblem::W)
      .def_readwrite("T", &RegressionProblem::T)
      .def_readwrite("nv", &RegressionProblem::nv)
      .def_readwrite("row_correlation", &RegressionProblem::row_correlation);
  py::class_<LeastSquaresResult>(m, "LeastSquaresResult")
      .def_readonly("estimate", &LeastSquaresResult::estimate)
      .def_readonly("standard_deviation", &LeastSquaresResult::standard_deviation)
      .def_readonly("joint_noise", &LeastSquaresResult::joint_noise)
      .def_readonly("condition_number", &LeastSquaresResult::condition_number)
      .def_readonly("residual_rms", &LeastSquaresResult::residual_rms);
  m.def(
      "stack_regressors",
      [](const Model& model, const ParameterLayout& layout, const MatrixArg& q, const MatrixArg& qd,
         const MatrixArg& qdd, const MatrixArg& tau, const BaseParameters* base) {
        return stack_regressors(model, layout, trajectory(q, qd, qdd, tau, "stack_regressors"), base);
      },
      py::arg("model"), py::arg("layout"), py::arg("q"), py::arg("qd"), py::arg("qdd"), py::arg("tau"),
      py::arg("base") = nullptr,
      "The standard regressors of recorded samples (each array (nv, N), one column per sample), reduced to "
      "base parameters when base is given.");
  m.def(
      "stack_filtered_regressors",
      [](const Model& model, const ParameterLayout& layout, const MatrixArg& q, const MatrixArg& qd,
         const MatrixArg& tau, double cutoff_hz, double dt, int skip, const BaseParameters* base) {
        return stack_filtered_regressors(model, layout, trajectory(q, qd, std::nullopt, tau, "stack_filtered_regressors"),
                                         cutoff_hz, dt, skip, base);
      },
      py::arg("model"), py::arg("layout"), py::arg("q"), py::arg("qd"), py::arg("tau"), py::arg("cutoff_hz"),
      py::arg("dt"), py::arg("skip") = 0, py::arg("base") = nullptr,
      "Filtered regressors and torques of consecutive samples every dt (no qdd needed), the first `skip` "
      "samples left out (the filters' start).");
  m.def("least_squares", &least_squares, py::arg("problem"),
        "Estimate, standard deviations (accounting for problem.row_correlation), noise per joint.");
  m.def("weighted_least_squares", &weighted_least_squares, py::arg("problem"),
        "Least squares with the rows of each joint weighted by 1 / its noise (Gautier).");

  py::class_<PhysicalIdentificationOptions>(m, "PhysicalIdentificationOptions")
      .def(py::init<>())
      .def_readwrite("initial", &PhysicalIdentificationOptions::initial)
      .def_readwrite("prior", &PhysicalIdentificationOptions::prior)
      .def_readwrite("regularization", &PhysicalIdentificationOptions::regularization)
      .def_readwrite("prior_weights", &PhysicalIdentificationOptions::prior_weights)
      .def_readwrite("fixed", &PhysicalIdentificationOptions::fixed)
      .def_readwrite("epsilon", &PhysicalIdentificationOptions::epsilon)
      .def_readwrite("relative_gap", &PhysicalIdentificationOptions::relative_gap)
      .def_readwrite("max_newton_iterations", &PhysicalIdentificationOptions::max_newton_iterations);
  py::class_<PhysicalIdentificationResult>(m, "PhysicalIdentificationResult")
      .def_readonly("theta", &PhysicalIdentificationResult::theta)
      .def_readonly("residual_rms", &PhysicalIdentificationResult::residual_rms)
      .def_readonly("min_pseudo_inertia_eigenvalue", &PhysicalIdentificationResult::min_pseudo_inertia_eigenvalue)
      .def_readonly("newton_iterations", &PhysicalIdentificationResult::newton_iterations)
      .def_readonly("converged", &PhysicalIdentificationResult::converged);
  m.def("identify_physically_consistent", &identify_physically_consistent, py::arg("model"), py::arg("layout"),
        py::arg("problem"), py::arg("options") = PhysicalIdentificationOptions{},
        "Full parameters (layout order) minimising the residual with every pseudo-inertia positive "
        "definite and Fv, Fc, Ia >= 0; problem.W must be the full (not reduced) regressor.");

  py::enum_<FilterStart>(m, "FilterStart").value("Exact", FilterStart::Exact).value("AtRest", FilterStart::AtRest);
  py::class_<FilteredRegressor>(m, "FilteredRegressor",
                                "W_k with W_k theta = F_k[tau~] (the filtered torque up to O(dt)): per step "
                                "update(q, qd), then filter_torque(tau).")
      .def(py::init<const Model&, const ParameterLayout&, double, double, FilterStart>(), py::arg("model"),
           py::arg("layout"), py::arg("cutoff_hz"), py::arg("dt"), py::arg("start") = FilterStart::Exact)
      .def(py::init<const Model&, const ParameterLayout&, const BaseParameters&, double, double, FilterStart>(),
           py::arg("model"), py::arg("layout"), py::arg("base"), py::arg("cutoff_hz"), py::arg("dt"),
           py::arg("start") = FilterStart::Exact)
      .def("reset", &FilteredRegressor::reset)
      .def(
          "update",
          [](FilteredRegressor& f, const VectorArg& q, const VectorArg& qd) {
            return Eigen::MatrixXd(f.update(vector_view(q, "FilteredRegressor.update", "q"),
                                            vector_view(qd, "FilteredRegressor.update", "qd")));
          },
          py::arg("q"), py::arg("qd"), "W_k (nv, layout.size or base.size): a new array")
      .def(
          "filter_torque",
          [](FilteredRegressor& f, const VectorArg& tau) {
            return Eigen::VectorXd(f.filter_torque(vector_view(tau, "FilteredRegressor.filter_torque", "tau")));
          },
          py::arg("tau"), "tau_f,k (nv,)")
      .def_property_readonly("pole", &FilteredRegressor::pole)
      .def_property_readonly("cutoff_hz", &FilteredRegressor::cutoff_hz);

  py::class_<FourierTrajectory>(m, "ExcitationTrajectory",
                                "C++ ardl::FourierTrajectory: q_i(t) = q0_i + sum_k a_ik sin(2 pi k f t) / (2 pi k f) "
                                "- b_ik cos(2 pi k f t) / (2 pi k f) (Swevers et al. 1997), a finite Fourier series "
                                "per joint.")
      .def(py::init<>())
      .def_readwrite("base_frequency_hz", &FourierTrajectory::base_frequency_hz)
      .def_readwrite("q0", &FourierTrajectory::q0, "(nv,): the centre of each joint's motion")
      .def_readwrite("a", &FourierTrajectory::a, "(nv, harmonics)")
      .def_readwrite("b", &FourierTrajectory::b, "(nv, harmonics)")
      .def_property_readonly("harmonics", &FourierTrajectory::harmonics)
      .def_property_readonly("period", &FourierTrajectory::period, "1 / base_frequency_hz [s]")
      .def(
          "evaluate",
          [](const FourierTrajectory& tr, double t) {
            const Eigen::Index n = tr.q0.size();
            Eigen::VectorXd q(n), qd(n), qdd(n);
            tr.evaluate(t, q, qd, qdd);
            return py::make_tuple(q, qd, qdd);
          },
          py::arg("t"), "(q, qd, qdd) at time t, each (nv,)");
  py::class_<ExcitationOptions>(m, "ExcitationOptions")
      .def(py::init<>())
      .def_readwrite("base_frequency_hz", &ExcitationOptions::base_frequency_hz)
      .def_readwrite("harmonics", &ExcitationOptions::harmonics)
      .def_readwrite("margin", &ExcitationOptions::margin)
      .def_readwrite("default_velocity_limit", &ExcitationOptions::default_velocity_limit)
      .def_readwrite("condition_samples", &ExcitationOptions::condition_samples)
      .def_readwrite("iterations", &ExcitationOptions::iterations)
      .def_readwrite("seed", &ExcitationOptions::seed);
  m.def("excitation_condition_number", &excitation_condition_number, py::arg("model"), py::arg("layout"),
        py::arg("base"), py::arg("trajectory"), py::arg("samples"),
        "cond(W_b) of the base regressor stacked at `samples` states over one period of the trajectory.");
  m.def("optimize_excitation", &optimize_excitation, py::arg("model"), py::arg("layout"), py::arg("base"),
        py::arg("options") = ExcitationOptions{},
        "An ExcitationTrajectory within the position and velocity limits with a small cond(W_b) "
        "(seeded random search).");
}

}  // namespace ardl::python
