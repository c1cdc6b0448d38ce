// Model, loading from URDF, building in code (ModelBuilder), the inertial-parameter converters,
// Workspace.
#include <limits>
#include <optional>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "ardl/core/errors.hpp"
#include "ardl/core/workspace.hpp"
#include "ardl/io/urdf.hpp"
#include "ardl/model/configuration.hpp"
#include "ardl/model/inertial_parameters.hpp"
#include "ardl/model/model_builder.hpp"
#include "ardl/spatial/pose_exp.hpp"
#include "ardl/spatial/rotation.hpp"
#include "ardl/regressors/parameter_layout.hpp"
#include "arrays.hpp"
#include "bindings.hpp"

namespace ardl::python {

namespace {

/// The loading options of load_urdf and load_urdf_string.
ModelCheckOptions load_options(bool strict, const std::string& mimic_joints,
                               const std::string& root_joint) {
  ModelCheckOptions o;
  o.strict = strict;
  if (mimic_joints == "independent")
    o.mimic_joints = MimicJoints::Independent;
  else if (mimic_joints != "reject")
    throw InvalidArgumentError("load_urdf(): mimic_joints is '" + mimic_joints +
                               "', expected 'reject' or 'independent'");
  if (root_joint == "floating")
    o.root_joint = JointType::Floating;
  else if (root_joint == "spherical")
    o.root_joint = JointType::Spherical;
  else if (root_joint != "fixed")
    throw InvalidArgumentError("load_urdf(): root_joint is '" + root_joint +
                               "', expected 'fixed', 'floating' or 'spherical'");
  return o;
}

}  // namespace

void bind_model(py::module_& m) {
  py::class_<Model>(m, "Model",
                    "An immutable kinematic tree with its inertial parameters (10 per moving body, "
                    "about each body origin in body axes: m, mcx, mcy, mcz, Ixx, Ixy, Iyy, Ixz, Iyz, Izz).")
      .def_property_readonly("name", &Model::name)
      .def_property_readonly("nq", &Model::nq, "number of position coordinates")
      .def_property_readonly("nv", &Model::nv, "number of velocity coordinates")
      .def_property_readonly("has_multi_dof_joints", &Model::has_multi_dof_joints,
                             "True when a joint is spherical or floating (nq != nv)")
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
      .def("joint_index", &Model::joint_index, py::arg("joint_name"),
           "the body index of the joint's child; also its velocity index where every joint has one "
           "coordinate (spherical and floating joints have 3 and 6)")
      .def("frame_index", &Model::frame_index, py::arg("frame_name"))
      .def("body_parameters", &Model::body_parameters, py::arg("body"), "the 10 parameters of one body")
      .def("lower_position_limits", &Model::lower_position_limits)
      .def_property_readonly("base_mass", &Model::base_mass,
                             "nominal mass of the root link and the links welded to it (kg): the "
                             "fixed base's, not part of the dynamics")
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
        return "<ardl.Model '" + model.name() + "': nq " + std::to_string(model.nq()) + ", nv " +
               std::to_string(model.nv()) + ">";
      });

  m.def(
      "load_urdf",
      [](const std::string& path, bool strict, const std::string& mimic_joints,
         const std::string& root_joint) {
        return io::load_urdf(path, load_options(strict, mimic_joints, root_joint));
      },
      py::arg("path"), py::kw_only(), py::arg("strict") = false, py::arg("mimic_joints") = "reject",
      py::arg("root_joint") = "fixed",
      "Loads a URDF file (fixed joints merged). strict=True refuses physically impossible inertias; "
      "mimic_joints='independent' loads mimic joints as independent coordinates (diagnostic "
      "'mimic joint') instead of refusing them; root_joint='floating' (or 'spherical') puts the "
      "root link on such a joint from a base link 'world'. Raises ModelError (with file and line) "
      "or PhysicalConsistencyError.");
  m.def(
      "load_urdf_string",
      [](const std::string& xml, const std::string& source_name, bool strict,
         const std::string& mimic_joints, const std::string& root_joint) {
        return io::load_urdf_string(xml, source_name, load_options(strict, mimic_joints, root_joint));
      },
      py::arg("xml"), py::arg("source_name") = "<string>", py::kw_only(), py::arg("strict") = false,
      py::arg("mimic_joints") = "reject", py::arg("root_joint") = "fixed",
      "Loads URDF text; source_name stands in for the file name in messages.");

  // Configuration-space operations (docs/conventions.md, "Configurations").
  m.def("neutral_configuration", [](const Model& model) { return to_numpy(neutral_configuration(model)); },
        py::arg("model"), "q with every joint at its zero (nq,)");
  m.def("velocity_coordinate_names", &velocity_coordinate_names, py::arg("model"),
        "a name per velocity coordinate (nv): the joint's, with _x/_y/_z on a spherical joint and "
        "_wx ... _vz on a floating one");
  m.def(
      "integrate",
      [](const Model& model, const VectorArg& q, const VectorArg& v, double dt) {
        return to_numpy(integrate(model, vector_view(q, "integrate", "q"), vector_view(v, "integrate", "v"), dt));
      },
      py::arg("model"), py::arg("q"), py::arg("v"), py::arg("dt") = 1.0,
      "q (+) v dt: the configuration reached from q (nq,) moving with velocity v (nv,) for dt s");
  m.def(
      "difference",
      [](const Model& model, const VectorArg& q0, const VectorArg& q1) {
        return to_numpy(difference(model, vector_view(q0, "difference", "q0"), vector_view(q1, "difference", "q1")));
      },
      py::arg("model"), py::arg("q0"), py::arg("q1"),
      "q1 (-) q0 (nv,): integrate(q0, v, 1) = q1; continuous joints the short way round, in [-pi, pi)");
  m.def(
      "integrate_jacobians",
      [](const Model& model, const VectorArg& q, const VectorArg& v, double dt) {
        Eigen::MatrixXd J_q(model.nv(), model.nv()), J_v(model.nv(), model.nv());
        integrate_jacobians(model, vector_view(q, "integrate_jacobians", "q"),
                            vector_view(v, "integrate_jacobians", "v"), dt, J_q, J_v);
        return py::make_tuple(J_q, J_v);
      },
      py::arg("model"), py::arg("q"), py::arg("v"), py::arg("dt") = 1.0,
      "(J_q, J_v), nv x nv: the tangent-space Jacobians of integrate(q, v, dt)");
  m.def(
      "difference_jacobians",
      [](const Model& model, const VectorArg& q0, const VectorArg& q1) {
        Eigen::MatrixXd J_q0(model.nv(), model.nv()), J_q1(model.nv(), model.nv());
        difference_jacobians(model, vector_view(q0, "difference_jacobians", "q0"),
                             vector_view(q1, "difference_jacobians", "q1"), J_q0, J_q1);
        return py::make_tuple(J_q0, J_q1);
      },
      py::arg("model"), py::arg("q0"), py::arg("q1"),
      "(J_q0, J_q1), nv x nv: the tangent-space Jacobians of difference(q0, q1)");
  m.def(
      "random_configuration",
      [](const Model& model, std::uint64_t seed) {
        std::mt19937_64 rng(seed);
        return to_numpy(random_configuration(model, rng));
      },
      py::arg("model"), py::arg("seed") = 0,
      "q (nq,) uniform in each joint's sampling window (its limits; one turn for a continuous joint)");
  m.def(
      "normalize",
      [](const Model& model, const VectorArg& q) { return to_numpy(normalize(model, vector_view(q, "normalize", "q"))); },
      py::arg("model"), py::arg("q"), "q with continuous joints' angles wrapped into [-pi, pi)");

  // Rotations (docs/conventions.md, "Rotations").
  auto rotation_vector = [](const VectorArg& w, const char* fn) -> Eigen::Vector3d {
    return sized_vector(w, 3, fn, "w");
  };
  m.def(
      "rotation_exp", [=](const VectorArg& w) { return Eigen::Matrix3d(rotation_exp(rotation_vector(w, "rotation_exp"))); },
      py::arg("w"), "exp([w]x): the rotation matrix (3, 3) of the rotation vector w (3,)");
  m.def(
      "rotation_log",
      [](const MatrixArg& R) {
        return Eigen::Vector3d(rotation_log(Eigen::Matrix3d(sized_matrix(R, 3, 3, "rotation_log", "R"))));
      },
      py::arg("R"), "log(R): the rotation vector (3,) with |w| <= pi of the rotation matrix R (3, 3)");
  m.def(
      "rotation_right_jacobian",
      [=](const VectorArg& w) {
        return Eigen::Matrix3d(rotation_right_jacobian(rotation_vector(w, "rotation_right_jacobian")));
      },
      py::arg("w"), "J_r(w) (3, 3): exp(w + dw) = exp(w) exp(J_r dw) to first order");
  m.def(
      "rotation_right_jacobian_inverse",
      [=](const VectorArg& w) {
        return Eigen::Matrix3d(rotation_right_jacobian_inverse(rotation_vector(w, "rotation_right_jacobian_inverse")));
      },
      py::arg("w"), "J_r(w)^-1 (3, 3), |w| < 2 pi");
  // Twists xi (6,) = (angular, linear) and poses as homogeneous matrices (4, 4).
  auto twist = [](const VectorArg& xi, const char* fn) {
    const auto v = sized_vector(xi, 6, fn, "xi");
    return Motion{v.head<3>(), v.tail<3>()};
  };
  m.def(
      "pose_exp",
      [=](const VectorArg& xi) { return Eigen::Matrix4d(pose_exp(twist(xi, "pose_exp")).homogeneous()); },
      py::arg("xi"), "exp(xi): the pose (4, 4) reached moving with the body-frame twist xi (6,) = (w, v) for unit time");
  m.def(
      "pose_log",
      [](const MatrixArg& T) {
        const auto view = sized_matrix(T, 4, 4, "pose_log", "T");
        Pose pose;
        pose.rotation = view.topLeftCorner<3, 3>();
        pose.translation = view.topRightCorner<3, 1>();
        const Motion xi = pose_log(pose);
        Eigen::Matrix<double, 6, 1> out;
        out << xi.angular, xi.linear;
        return out;
      },
      py::arg("T"), "log(T): the twist (6,) = (w, v), |w| <= pi, of the pose T (4, 4; its last row is not read)");
  m.def(
      "pose_right_jacobian",
      [=](const VectorArg& xi) {
        return Eigen::Matrix<double, 6, 6>(pose_right_jacobian(twist(xi, "pose_right_jacobian")));
      },
      py::arg("xi"), "J_r(xi) (6, 6): exp(xi + dxi) = exp(xi) exp(J_r dxi) to first order");
  m.def(
      "pose_right_jacobian_inverse",
      [=](const VectorArg& xi) {
        return Eigen::Matrix<double, 6, 6>(pose_right_jacobian_inverse(twist(xi, "pose_right_jacobian_inverse")));
      },
      py::arg("xi"), "J_r(xi)^-1 (6, 6), |w| < 2 pi");

  py::class_<Workspace>(m, "Workspace",
                        "Scratch memory of the algorithms for one model (and one parameter layout for "
                        "the regressors). One per thread; the model may be shared.")
      .def(py::init<const Model&>(), py::arg("model"))
      .def(py::init<const Model&, const ParameterLayout&>(), py::arg("model"), py::arg("layout"))
      .def_property("check_finite", &Workspace::check_finite, &Workspace::set_check_finite,
                    "check inputs for NaN and infinity (default True)");

  py::enum_<JointType>(m, "JointType")
      .value("Revolute", JointType::Revolute)
      .value("Continuous", JointType::Continuous, "revolute without position limits")
      .value("Prismatic", JointType::Prismatic)
      .value("Fixed", JointType::Fixed, "merges the child link into its parent's body")
      .value("Spherical", JointType::Spherical, "unit quaternion (x, y, z, w); body angular velocity")
      .value("Floating", JointType::Floating,
             "position and unit quaternion (x, y, z, w); body twist [angular; linear]");
  py::class_<ModelBuilder>(m, "ModelBuilder",
                           "Builds a Model in code, validated like a URDF file (the loader uses it).")
      .def(py::init<std::string, std::string>(), py::arg("model_name") = "model", py::arg("source_file") = "")
      .def(
          "add_link",
          [](ModelBuilder& b, const std::string& name, double mass, const VectorArg& com,
             const MatrixArg& inertia_com) -> ModelBuilder& {
            const char* fn = "ModelBuilder::add_link";
            return b.add_link(name, mass, sized_vector(com, 3, fn, "com"), sized_matrix(inertia_com, 3, 3, fn, "inertia_com"));
          },
          py::arg("name"), py::arg("mass"), py::arg("com"), py::arg("inertia_com"), py::return_value_policy::reference,
          "A link with mass [kg], centre of mass (3,) [m] and inertia about it (3, 3) [kg m^2], in link axes.")
      .def(
          "add_massless_link",
          [](ModelBuilder& b, const std::string& name) -> ModelBuilder& {
            LinkSpec link;
            link.name = name;
            return b.add_link(link);
          },
          py::arg("name"), py::return_value_policy::reference, "A link without inertia (a URDF link without <inertial>).")
      .def(
          "add_joint",
          [](ModelBuilder& b, const std::string& name, JointType type, const std::string& parent,
             const std::string& child, const std::optional<MatrixArg>& origin_rotation,
             const std::optional<VectorArg>& origin_translation, const std::optional<VectorArg>& axis, double lower, double upper, double velocity, double effort, double damping,
             double friction) -> ModelBuilder& {
            const char* fn = "ModelBuilder::add_joint";
            JointSpec j;
            j.name = name;
            j.type = type;
            j.parent = parent;
            j.child = child;
            if (origin_rotation) j.origin.rotation = sized_matrix(*origin_rotation, 3, 3, fn, "origin_rotation");
            if (origin_translation) j.origin.translation = sized_vector(*origin_translation, 3, fn, "origin_translation");
            if (axis) j.axis = sized_vector(*axis, 3, fn, "axis");
            j.limits = {lower, upper, velocity, effort};
            j.dynamics = {damping, friction};
            return b.add_joint(j);
          },
          py::arg("name"), py::arg("type"), py::arg("parent"), py::arg("child"), py::kw_only(),
          py::arg("origin_rotation") = py::none(), py::arg("origin_translation") = py::none(),
          py::arg("axis") = py::none(), py::arg("lower") = -std::numeric_limits<double>::infinity(),
          py::arg("upper") = std::numeric_limits<double>::infinity(),
          py::arg("velocity") = std::numeric_limits<double>::infinity(),
          py::arg("effort") = std::numeric_limits<double>::infinity(), py::arg("damping") = 0.0,
          py::arg("friction") = 0.0, py::return_value_policy::reference,
          "A joint from parent to child; origin: the joint frame in the parent link frame (default identity); "
          "axis (3,) in the joint frame (default z); limits in rad, rad/s, N m (m, m/s, N).")
      .def(
          "set_gravity",
          [](ModelBuilder& b, const VectorArg& g) -> ModelBuilder& {
            return b.set_gravity(sized_vector(g, 3, "ModelBuilder::set_gravity", "gravity"));
          },
          py::arg("gravity"), py::return_value_policy::reference, "(3,) in the base frame, m/s^2 (default (0, 0, -9.81))")
      .def(
          "build",
          [](const ModelBuilder& b, bool strict) {
            ModelCheckOptions o;
            o.strict = strict;
            return b.build(o);
          },
          py::kw_only(), py::arg("strict") = false,
          "The Model; raises ModelError (PhysicalConsistencyError with strict) naming what is wrong.");

  // The 10 inertial parameters of a body [m, mcx, mcy, mcz, Ixx, Ixy, Iyy, Ixz, Iyz, Izz] (about
  // the body origin, docs/conventions.md) and their converters.
  m.def("inertial_parameter_suffixes", &inertial_parameter_suffixes, "the 10 names: m, mcx, ..., Izz");
  m.def(
      "parameters_from_inertia",
      [](double mass, const VectorArg& com, const MatrixArg& inertia_com, const std::optional<MatrixArg>& rotation) {
        const char* fn = "parameters_from_inertia";
        const Eigen::Matrix3d R = rotation ? Eigen::Matrix3d(sized_matrix(*rotation, 3, 3, fn, "rotation"))
                                           : Eigen::Matrix3d::Identity();
        return Eigen::VectorXd(parameters_from_inertia(
            {mass, sized_vector(com, 3, fn, "com"), sized_matrix(inertia_com, 3, 3, fn, "inertia_com")}, R));
      },
      py::arg("mass"), py::arg("com"), py::arg("inertia_com"), py::arg("rotation") = py::none(),
      "(10,) from mass, centre of mass (3,) and inertia about it (3, 3) given in axes rotated by `rotation` "
      "from the body's (URDF <inertial><origin rpy>; default identity).");
  m.def(
      "inertia_from_parameters",
      [](const VectorArg& pi) {
        const RigidBodyInertia b = inertia_from_parameters(sized_vector(pi, 10, "inertia_from_parameters", "pi"));
        return py::make_tuple(b.mass, Eigen::Vector3d(b.com), Eigen::Matrix3d(b.inertia_com));
      },
      py::arg("pi"), "(mass, com (3,), inertia about the com (3, 3)) from the 10 parameters; mass must not be 0.");
  m.def(
      "pseudo_inertia",
      [](const VectorArg& pi) { return Eigen::Matrix4d(pseudo_inertia(sized_vector(pi, 10, "pseudo_inertia", "pi"))); },
      py::arg("pi"), "J (4, 4) = [Sigma, h; h^T, m]: pi is physically consistent iff J is positive definite.");
  m.def(
      "from_pseudo_inertia",
      [](const MatrixArg& J) {
        return Eigen::VectorXd(from_pseudo_inertia(sized_matrix(J, 4, 4, "from_pseudo_inertia", "J")));
      },
      py::arg("J"), "The 10 parameters (10,) of a pseudo-inertia (4, 4).");
  m.def(
      "is_physically_consistent",
      [](const VectorArg& pi, double tolerance) {
        return is_physically_consistent(sized_vector(pi, 10, "is_physically_consistent", "pi"), tolerance);
      },
      py::arg("pi"), py::arg("tolerance") = 1e-12,
      "m > 0 and the pseudo-inertia positive (semi-)definite up to the relative tolerance.");
  m.def(
      "to_urdf_order", [](const VectorArg& pi) { return Eigen::VectorXd(to_urdf_order(sized_vector(pi, 10, "to_urdf_order", "pi"))); },
      py::arg("pi"), "[m, mcx, mcy, mcz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz] (RBDyn/URDF order) from ARDL's (10,)");
  m.def(
      "from_urdf_order",
      [](const VectorArg& u) { return Eigen::VectorXd(from_urdf_order(sized_vector(u, 10, "from_urdf_order", "urdf"))); },
      py::arg("urdf"), "ARDL's order (10,) from [m, mcx, mcy, mcz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]");
}

}  // namespace ardl::python
