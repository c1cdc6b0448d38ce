// Model, loading from URDF, Workspace.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "ardl/algorithms/workspace.hpp"
#include "ardl/io/urdf.hpp"
#include "ardl/regressors/parameter_layout.hpp"
#include "arrays.hpp"
#include "bindings.hpp"

namespace ardl::python {

void bind_model(py::module_& m) {
  py::class_<Model>(m, "Model",
                    "An immutable kinematic tree with its inertial parameters (10 per moving body, "
                    "about each body origin in body axes: m, mcx, mcy, mcz, Ixx, Ixy, Iyy, Ixz, Iyz, Izz).")
      .def_property_readonly("name", &Model::name)
      .def_property_readonly("nq", &Model::nq, "number of position coordinates")
      .def_property_readonly("nv", &Model::nv, "number of velocity coordinates (joints)")
      .def_property_readonly("num_bodies", &Model::num_bodies, "moving bodies")
      .def_property_readonly("num_parameters", &Model::num_parameters, "10 * num_bodies")
      .def_property_readonly("base_name", &Model::base_name)
      .def_property_readonly("parameters", [](const Model& model) { return Eigen::VectorXd(model.parameters()); },
                             "theta (num_parameters,): a new array")
      .def_property_readonly("gravity", [](const Model& model) { return Eigen::Vector3d(model.gravity()); })
      .def("joint_names", &Model::joint_names)
      .def("parameter_names", &Model::parameter_names, "'link.m', 'link.mcx', ... in parameter order")
      .def("frame_names",
           [](const Model& model) {
             std::vector<std::string> names;
             for (const Frame& f : model.frames()) names.push_back(f.name);
             return names;
           })
      .def("body_index", &Model::body_index, py::arg("link_name"))
      .def("joint_index", &Model::joint_index, py::arg("joint_name"), "= body index = velocity index")
      .def("frame_index", &Model::frame_index, py::arg("frame_name"))
      .def("body_parameters", &Model::body_parameters, py::arg("body"), "the 10 parameters of one body")
      .def("lower_position_limits", &Model::lower_position_limits)
      .def("upper_position_limits", &Model::upper_position_limits)
      .def("velocity_limits", &Model::velocity_limits)
      .def("effort_limits", &Model::effort_limits)
      .def_property_readonly(
          "diagnostics",
          [](const Model& model) {
            std::vector<std::string> lines;
            for (const ModelDiagnostic& d : model.diagnostics())
              lines.push_back(std::string("[") + to_string(d.kind) + "] " + d.to_string());
            return lines;
          },
          "what loading remarked (docs/loading_models.md), one line each")
      .def(
          "with_parameters",
          [](const Model& model, const VectorArg& theta) {
            return model.with_parameters(vector_view(theta, "Model.with_parameters", "theta"));
          },
          py::arg("theta"), "the same tree with other inertial parameters (checked as a file's)")
      .def("__repr__", [](const Model& model) {
        return "<ardl.Model '" + model.name() + "': " + std::to_string(model.nv()) + " joints>";
      });

  m.def(
      "load_urdf",
      [](const std::string& path, bool strict) {
        ModelCheckOptions o;
        o.strict = strict;
        return io::load_urdf(path, o);
      },
      py::arg("path"), py::kw_only(), py::arg("strict") = false,
      "Loads a URDF file (fixed joints merged). strict=True refuses physically impossible inertias. "
      "Raises ModelError (with file and line) or PhysicalConsistencyError.");
  m.def(
      "load_urdf_string",
      [](const std::string& xml, const std::string& source_name, bool strict) {
        ModelCheckOptions o;
        o.strict = strict;
        return io::load_urdf_string(xml, source_name, o);
      },
      py::arg("xml"), py::arg("source_name") = "<string>", py::kw_only(), py::arg("strict") = false,
      "Loads URDF text; source_name stands in for the file name in messages.");

  py::class_<Workspace>(m, "Workspace",
                        "Scratch memory of the algorithms for one model (and one parameter layout for "
                        "the regressors). One per thread; the model may be shared.")
      .def(py::init<const Model&>(), py::arg("model"))
      .def(py::init<const Model&, const ParameterLayout&>(), py::arg("model"), py::arg("layout"))
      .def_property("check_finite", &Workspace::check_finite, &Workspace::set_check_finite,
                    "check inputs for NaN and infinity (default True)");
}

}  // namespace ardl::python
