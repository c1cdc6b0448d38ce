// ardl::sim: the MuJoCo simulation and the reference trajectory (built when ardl::sim is).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "ardl/sim/mjcf.hpp"
#include "ardl/sim/mujoco_parity.hpp"
#include "ardl/sim/simulation.hpp"
#include "ardl/sim/trajectory.hpp"
#include "arrays.hpp"
#include "bindings.hpp"

namespace ardl::python {

using namespace ardl::sim;

void bind_sim(py::module_& m) {
  py::class_<SimulationOptions>(m, "SimulationOptions")
      .def(py::init<>())
      .def_readwrite("control_rate_hz", &SimulationOptions::control_rate_hz)
      .def_readwrite("timestep", &SimulationOptions::timestep, "MuJoCo's timestep in s; 0 keeps the file's")
      .def_readwrite("joint_damping", &SimulationOptions::joint_damping)
      .def_readwrite("joint_friction", &SimulationOptions::joint_friction)
      .def_readwrite("contacts", &SimulationOptions::contacts)
      .def_readwrite("clip_torque", &SimulationOptions::clip_torque)
      .def_readwrite("q_noise_std", &SimulationOptions::q_noise_std)
      .def_readwrite("qd_noise_std", &SimulationOptions::qd_noise_std)
      .def_readwrite("tau_noise_std", &SimulationOptions::tau_noise_std)
      .def_readwrite("seed", &SimulationOptions::seed);

  py::class_<Simulation>(m, "Simulation",
                         "A MuJoCo model driven by joint torques at the control rate, joints matched to "
                         "the ARDL model by name. A NaN state or a MuJoCo error raises an ardl.Error.")
      .def(py::init<const Model&, const std::string&, const SimulationOptions&>(), py::arg("model"),
           py::arg("mujoco_file"), py::arg("options") = SimulationOptions{})
      .def(
          "reset",
          [](Simulation& s, const VectorArg& q0, const VectorArg& qd0) {
            s.reset(vector_view(q0, "Simulation.reset", "q0"), vector_view(qd0, "Simulation.reset", "qd0"));
          },
          py::arg("q0"), py::arg("qd0"))
      .def(
          "step", [](Simulation& s, const VectorArg& tau) { s.step(vector_view(tau, "Simulation.step", "tau")); },
          py::arg("tau"), "applies tau for one control period")
      .def_property_readonly("time", &Simulation::time)
      .def_property_readonly("period", &Simulation::period)
      .def_property_readonly("detects_contacts", &Simulation::detects_contacts,
                             "whether MuJoCo's collision detection runs (some pair of geoms can collide)")
      .def_property_readonly("q", [](const Simulation& s) { return Eigen::VectorXd(s.q()); }, "measured q")
      .def_property_readonly("qd", [](const Simulation& s) { return Eigen::VectorXd(s.qd()); }, "measured qd")
      .def_property_readonly("tau", [](const Simulation& s) { return Eigen::VectorXd(s.tau()); },
                             "measured joint torque of the last period")
      .def_property_readonly("applied_torque", [](const Simulation& s) { return Eigen::VectorXd(s.applied_torque()); })
      .def_property_readonly("warnings", &Simulation::warnings);

  py::class_<FourierTrajectoryOptions>(m, "FourierTrajectoryOptions")
      .def(py::init<>())
      .def_readwrite("period", &FourierTrajectoryOptions::period)
      .def_readwrite("harmonics", &FourierTrajectoryOptions::harmonics)
      .def_readwrite("position_margin", &FourierTrajectoryOptions::position_margin)
      .def_readwrite("velocity_margin", &FourierTrajectoryOptions::velocity_margin)
      .def_readwrite("max_amplitude", &FourierTrajectoryOptions::max_amplitude)
      .def_readwrite("seed", &FourierTrajectoryOptions::seed)
      .def_readwrite("center", &FourierTrajectoryOptions::center);
  py::class_<FourierTrajectory>(m, "FourierTrajectory",
                                "A smooth periodic reference within the joint limits (Fourier series).")
      .def(py::init<const Model&, const FourierTrajectoryOptions&>(), py::arg("model"),
           py::arg("options") = FourierTrajectoryOptions{})
      .def(
          "evaluate",
          [](const FourierTrajectory& f, double t) {
            Eigen::VectorXd q(f.configuration_size()), qd(f.size()), qdd(f.size());
            f.evaluate(t, q, qd, qdd);
            return py::make_tuple(q, qd, qdd);
          },
          py::arg("t"), "(q_d, qd_d, qdd_d) at time t: q_d of size nq, qd_d the velocity (nv; the "
                        "body velocity on spherical and floating joints) and qdd_d its rate");

  py::class_<MujocoParity>(m, "MujocoParity")
      .def_readonly("samples", &MujocoParity::samples)
      .def_readonly("mass_matrix_error", &MujocoParity::mass_matrix_error)
      .def_readonly("bias_error", &MujocoParity::bias_error)
      .def_readonly("armature", &MujocoParity::armature);
  m.def("compare_with_mujoco", &compare_with_mujoco, py::arg("model"), py::arg("mujoco_file"),
        py::arg("samples") = 20, py::arg("seed") = 1,
        "M and bias forces against MuJoCo's at random states (relative differences).");
  m.def(
      "load_mjcf",
      [](const std::string& path, bool strict) {
        ModelCheckOptions o;
        o.strict = strict;
        return load_mjcf(path, o);
      },
      py::arg("path"), py::kw_only(), py::arg("strict") = false,
      "Loads an MJCF file through MuJoCo's compiler (hinge, slide, ball and free joints; bodies, "
      "inertias, limits, damping, friction loss, armature and sites as MuJoCo compiled them). "
      "Raises ModelError naming what ARDL cannot represent (tendons, equality constraints).");
}

}  // namespace ardl::python
