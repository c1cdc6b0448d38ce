// Parameter layouts, the regressors and their O(n) products, base parameters. Every function
// returns a new array.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "ardl/regressors/base_parameters.hpp"
#include "ardl/regressors/parameter_layout.hpp"
#include "ardl/regressors/regressors.hpp"
#include "arrays.hpp"
#include "bindings.hpp"

namespace ardl::python {

void bind_regressors(py::module_& m) {
  py::class_<ParameterLayout>(m, "ParameterLayout",
                              "The columns of a regressor: 10 inertial parameters per body, then the "
                              "chosen per-joint parameters (Fv, Fc, Fo, Ia), each with a name.")
      .def_static("inertial", &ParameterLayout::inertial, py::arg("model"))
      .def_static(
          "with_joint_parameters",
          [](const Model& model, bool viscous, bool coulomb, bool offset, bool armature, double coulomb_width,
             const std::vector<double>& coulomb_widths) {
            JointParameterOptions o;
            o.viscous = viscous;
            o.coulomb = coulomb;
            o.offset = offset;
            o.armature = armature;
            o.coulomb_width = coulomb_width;
            o.coulomb_widths = coulomb_widths;
            return ParameterLayout::with_joint_parameters(model, o);
          },
          py::arg("model"), py::kw_only(), py::arg("viscous") = false, py::arg("coulomb") = false,
          py::arg("offset") = false, py::arg("armature") = false, py::arg("coulomb_width") = 0.01,
          py::arg("coulomb_widths") = std::vector<double>{},
          "Inertial columns plus, per velocity coordinate (three on a spherical joint, six on a floating "
          "one), viscous Fv qd, Coulomb Fc tanh(qd / width), offset Fo, armature Ia qdd.")
      .def_property_readonly("size", &ParameterLayout::size)
      .def_property_readonly("num_inertial", &ParameterLayout::num_inertial)
      .def_property_readonly("names", &ParameterLayout::names)
      .def("parameters", &ParameterLayout::parameters, py::arg("model"),
           "the model's parameters in this layout (per-joint ones from the file's damping and friction)")
      .def("column", &ParameterLayout::column, py::arg("name"))
      .def("joint_column", py::overload_cast<int, const char*>(&ParameterLayout::joint_column, py::const_), py::arg("joint"), py::arg("which"),
           "column of 'Fv', 'Fc', 'Fo' or 'Ia' of velocity coordinate `joint`, -1 if not in the layout")
      .def("__len__", &ParameterLayout::size);

  m.def(
      "inverse_dynamics_regressor",
      [](const Model& model, Workspace& ws, const ParameterLayout& layout, const VectorArg& q, const VectorArg& qd,
         const VectorArg& qdd) {
        const char* fn = "inverse_dynamics_regressor";
        return to_numpy(inverse_dynamics_regressor(model, ws, layout, vector_view(q, fn, "q"),
                                                          vector_view(qd, fn, "qd"), vector_view(qdd, fn, "qdd")));
      },
      py::arg("model"), py::arg("ws"), py::arg("layout"), py::arg("q"), py::arg("qd"), py::arg("qdd"),
      "Y (nv, layout.size) with Y @ layout.parameters(model) = inverse_dynamics(...) + joint torques. "
      "ws must be Workspace(model, layout).");
  m.def(
      "slotine_li_regressor",
      [](const Model& model, Workspace& ws, const ParameterLayout& layout, const VectorArg& q, const VectorArg& qd,
         const VectorArg& qd_r, const VectorArg& qdd_r) {
        const char* fn = "slotine_li_regressor";
        return to_numpy(slotine_li_regressor(model, ws, layout, vector_view(q, fn, "q"),
                                                    vector_view(qd, fn, "qd"), vector_view(qd_r, fn, "qd_r"),
                                                    vector_view(qdd_r, fn, "qdd_r")));
      },
      py::arg("model"), py::arg("ws"), py::arg("layout"), py::arg("q"), py::arg("qd"), py::arg("qd_r"),
      py::arg("qdd_r"), "Y_SL (nv, layout.size) with Y_SL theta = M qdd_r + C(q, qd) qd_r + g + joint terms.");
  m.def(
      "inverse_dynamics_regressor_times",
      [](const Model& model, Workspace& ws, const ParameterLayout& layout, const VectorArg& q, const VectorArg& qd,
         const VectorArg& qdd, const VectorArg& theta) {
        const char* fn = "inverse_dynamics_regressor_times";
        return to_numpy(inverse_dynamics_regressor_times(model, ws, layout, vector_view(q, fn, "q"),
                                                                vector_view(qd, fn, "qd"), vector_view(qdd, fn, "qdd"),
                                                                vector_view(theta, fn, "theta")));
      },
      py::arg("model"), py::arg("ws"), py::arg("layout"), py::arg("q"), py::arg("qd"), py::arg("qdd"),
      py::arg("theta"), "Y theta (nv,) without forming Y, O(n).");
  m.def(
      "inverse_dynamics_regressor_transpose_times",
      [](const Model& model, Workspace& ws, const ParameterLayout& layout, const VectorArg& q, const VectorArg& qd,
         const VectorArg& qdd, const VectorArg& s) {
        const char* fn = "inverse_dynamics_regressor_transpose_times";
        return to_numpy(inverse_dynamics_regressor_transpose_times(
            model, ws, layout, vector_view(q, fn, "q"), vector_view(qd, fn, "qd"), vector_view(qdd, fn, "qdd"),
            vector_view(s, fn, "s")));
      },
      py::arg("model"), py::arg("ws"), py::arg("layout"), py::arg("q"), py::arg("qd"), py::arg("qdd"), py::arg("s"),
      "Y^T s (layout.size,) without forming Y, O(n).");
  m.def(
      "slotine_li_regressor_times_and_transpose_times",
      [](const Model& model, Workspace& ws, const ParameterLayout& layout, const VectorArg& q, const VectorArg& qd,
         const VectorArg& qd_r, const VectorArg& qdd_r, const VectorArg& theta, const VectorArg& s) {
        const char* fn = "slotine_li_regressor_times_and_transpose_times";
        slotine_li_regressor_times_and_transpose_times(
            model, ws, layout, vector_view(q, fn, "q"), vector_view(qd, fn, "qd"), vector_view(qd_r, fn, "qd_r"),
            vector_view(qdd_r, fn, "qdd_r"), vector_view(theta, fn, "theta"), vector_view(s, fn, "s"));
        return py::make_tuple(Eigen::VectorXd(ws.tau()), Eigen::VectorXd(ws.regressor_product()));
      },
      py::arg("model"), py::arg("ws"), py::arg("layout"), py::arg("q"), py::arg("qd"), py::arg("qd_r"),
      py::arg("qdd_r"), py::arg("theta"), py::arg("s"),
      "(Y_SL theta (nv,), Y_SL^T s (layout.size,)) from one forward pass, O(n): an adaptive controller's step.");
  m.def(
      "slotine_li_regressor_times",
      [](const Model& model, Workspace& ws, const ParameterLayout& layout, const VectorArg& q, const VectorArg& qd,
         const VectorArg& qd_r, const VectorArg& qdd_r, const VectorArg& theta) {
        const char* fn = "slotine_li_regressor_times";
        return to_numpy(slotine_li_regressor_times(
            model, ws, layout, vector_view(q, fn, "q"), vector_view(qd, fn, "qd"), vector_view(qd_r, fn, "qd_r"),
            vector_view(qdd_r, fn, "qdd_r"), vector_view(theta, fn, "theta")));
      },
      py::arg("model"), py::arg("ws"), py::arg("layout"), py::arg("q"), py::arg("qd"), py::arg("qd_r"),
      py::arg("qdd_r"), py::arg("theta"), "Y_SL theta (nv,) without forming Y_SL, O(n).");
  m.def(
      "slotine_li_regressor_transpose_times",
      [](const Model& model, Workspace& ws, const ParameterLayout& layout, const VectorArg& q, const VectorArg& qd,
         const VectorArg& qd_r, const VectorArg& qdd_r, const VectorArg& s) {
        const char* fn = "slotine_li_regressor_transpose_times";
        return to_numpy(slotine_li_regressor_transpose_times(
            model, ws, layout, vector_view(q, fn, "q"), vector_view(qd, fn, "qd"), vector_view(qd_r, fn, "qd_r"),
            vector_view(qdd_r, fn, "qdd_r"), vector_view(s, fn, "s")));
      },
      py::arg("model"), py::arg("ws"), py::arg("layout"), py::arg("q"), py::arg("qd"), py::arg("qd_r"),
      py::arg("qdd_r"), py::arg("s"), "Y_SL^T s (layout.size,) without forming Y_SL, O(n).");

  py::class_<BaseParameters>(m, "BaseParameters",
                             "The identifiable combinations theta_b = K theta: Y theta = reduce(Y) @ "
                             "project(theta) for every regressor of the layout.")
      .def_property_readonly("size", &BaseParameters::size, "b, the rank")
      .def_property_readonly("full_size", &BaseParameters::full_size, "p, the layout's size")
      .def_property_readonly("names", &BaseParameters::names,
                             "the kept column's name with the columns regrouped into it")
      .def_property_readonly("independent_columns", &BaseParameters::independent_columns,
                             "the layout columns kept as base parameters, in base-parameter order")
      .def_property_readonly("dependent_columns", &BaseParameters::dependent_columns,
                             "the layout columns regrouped into the kept ones")
      .def_property_readonly("dependency_matrix",
                             [](const BaseParameters& b) { return Eigen::MatrixXd(b.dependency_matrix()); },
                             "beta (b, p - b): Y E_d = Y E_b beta (the dependent columns from the kept ones)")
      .def_property_readonly("relative_pivots",
                             [](const BaseParameters& b) { return Eigen::VectorXd(b.relative_pivots()); },
                             "|R_kk| / |R_11| of the column-scaled pivoted QR (pivoting order): the rank decision")
      .def_property_readonly("threshold", &BaseParameters::threshold, "the relative pivot below which a column "
                             "counts as dependent")
      .def_property_readonly("regrouping_matrix",
                             [](const BaseParameters& b) { return Eigen::MatrixXd(b.regrouping_matrix()); },
                             "K (b, p)")
      .def(
          "project",
          [](const BaseParameters& b, const VectorArg& theta) {
            return b.project(vector_view(theta, "BaseParameters::project", "theta"));
          },
          py::arg("theta"), "theta_b = K theta (b,)")
      .def(
          "reduce",
          [](const BaseParameters& b, const MatrixArg& Y) {
            return b.reduce(matrix_view(Y, "BaseParameters::reduce", "Y"));
          },
          py::arg("Y"), "Y_b = Y E_b (rows, b): the kept columns")
      .def(
          "full_parameters",
          [](const BaseParameters& b, const VectorArg& theta_b, const VectorArg& prior) {
            const char* fn = "BaseParameters::full_parameters";
            return b.full_parameters(vector_view(theta_b, fn, "theta_b"), vector_view(prior, fn, "prior"));
          },
          py::arg("theta_b"), py::arg("prior"), "full parameters with K theta = theta_b, closest to prior")
      .def("identifiable_alone", py::overload_cast<int>(&BaseParameters::identifiable_alone, py::const_),
           py::arg("k"), "is layout parameter k a base parameter by itself?")
      .def("identifiable_alone", py::overload_cast<>(&BaseParameters::identifiable_alone, py::const_),
           "the layout parameters identifiable alone");
  m.def(
      "compute_base_parameters",
      [](const Model& model, const ParameterLayout& layout, int samples, unsigned seed) {
        BaseParameterOptions o;
        o.samples = samples;
        o.seed = seed;
        return compute_base_parameters(model, layout, o);
      },
      py::arg("model"), py::arg("layout"), py::kw_only(), py::arg("samples") = 0, py::arg("seed") = 1,
      "Base parameters by column-pivoted QR of the regressor stacked at random states.");
}

}  // namespace ardl::python
