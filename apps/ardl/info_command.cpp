#include "info_command.hpp"

#include <ardl/ardl.hpp>
#include <ardl/sim/mjcf.hpp>

#include <iomanip>
#include <iostream>
#include <sstream>

#include "format.hpp"

namespace ardl::app {

namespace {

Eigen::VectorXd parse_vector(const std::string& text, int n, const char* what) {
  Eigen::VectorXd x(n);
  std::stringstream s(text);
  std::string item;
  int i = 0;
  while (std::getline(s, item, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || i >= n)
      throw InvalidArgumentError(std::string(what) + " needs " + std::to_string(n) +
                                 " comma-separated numbers, got \"" + text + "\"");
    x[i++] = v;
  }
  if (i != n)
    throw InvalidArgumentError(std::string(what) + " needs " + std::to_string(n) +
                               " comma-separated numbers, got " + std::to_string(i));
  return x;
}

void print_matrix(const std::string& title, const Eigen::MatrixXd& A) {
  std::cout << title << "\n";
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    std::cout << " ";
    for (Eigen::Index j = 0; j < A.cols(); ++j) std::cout << column(A(i, j));
    std::cout << "\n";
  }
}

const char* unit_of(const std::string& parameter) {
  const std::string kind = parameter.substr(parameter.rfind('.') + 1);
  if (kind == "m") return "kg";
  if (kind.rfind("mc", 0) == 0) return "kg m";
  return "kg m^2";
}

}  // namespace

int run_info(const InfoOptions& o) {
  ModelCheckOptions check;
  check.strict = o.strict;
  check.mimic_joints = o.mimic_independent ? MimicJoints::Independent : MimicJoints::Reject;
  if (o.floating_base) check.root_joint = JointType::Floating;
  const bool mjcf = o.model.size() > 4 && o.model.compare(o.model.size() - 4, 4, ".xml") == 0;
  const Model model = mjcf ? sim::load_mjcf(o.model, check) : io::load_urdf(o.model, check);
  Workspace ws(model);
  const int n = model.nv();
  std::cout << "ARDL " << ARDL_VERSION_STRING << "\nmodel \"" << model.name() << "\" from " << o.model
            << "\n  nq = " << model.nq() << ", nv = " << n << ", moving bodies = " << model.num_bodies()
            << ", frames = " << model.frames().size() << ", base = " << model.base_name()
            << "\n  moving mass = " << sig(model.total_mass(), 7) << " kg"
            << (model.base_mass() > 0.0
                    ? ", mass welded to the fixed base = " + sig(model.base_mass(), 7) +
                          " kg (not part of the dynamics)"
                    : std::string())
            << ", gravity = ("
            << sig(model.gravity().x()) << ", " << sig(model.gravity().y()) << ", "
            << sig(model.gravity().z()) << ") m/s^2\n";
  std::cout << "\ndiagnostics (docs/loading_models.md): "
            << (model.diagnostics().empty() ? "none" : std::to_string(model.diagnostics().size())) << "\n";
  for (const ModelDiagnostic& d : model.diagnostics())
    std::cout << "  [" << to_string(d.kind) << "] " << d.to_string() << "\n";
  if (n == 0) {
    std::cout << "\nno moving joint: a 0-DOF model\n";
    return 0;
  }

  std::cout << "\n  #  body              joint            type        parent              mass [kg]  axis\n";
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& b = model.body(i);
    std::cout << "  " << std::setw(2) << std::left << i << " " << std::setw(17) << b.name << " "
              << std::setw(16) << b.joint_name << " " << std::setw(11) << to_string(b.joint_type) << " "
              << std::setw(18) << (b.parent < 0 ? model.base_name() : model.body(b.parent).name)
              << std::right << column(model.body_parameters(i)[0], 11, 6) << "  "
              << (is_single_dof(b.joint_type) ? "(" + sig(b.axis.x()) + ", " + sig(b.axis.y()) + ", " +
                                                    sig(b.axis.z()) + ")"
                                              : std::string("-"))
              << "\n";
  }
  std::cout << "\ninertial parameters theta (" << model.num_parameters()
            << " = 10 per body, about each body origin, in body axes):\n";
  const auto names = model.parameter_names();
  for (int k = 0; k < model.num_parameters(); ++k)
    std::cout << "  " << std::left << std::setw(20) << names[k] << std::right
              << column(model.parameters()[k], 14, 6) << " " << std::left << std::setw(7)
              << unit_of(names[k]) << std::right << ((k % 2) ? "\n" : "");
  std::cout << "\n";

  // The sample state: each velocity coordinate moved by 0.1 ... 0.7 from the neutral
  // configuration (for single-coordinate joints, q itself; quaternions stay unit).
  Eigen::VectorXd q = integrate(model, neutral_configuration(model), Eigen::VectorXd::LinSpaced(n, 0.1, 0.7), 1.0),
                  qd = Eigen::VectorXd::Constant(n, 0.5), qdd = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  if (!o.q.empty()) q = parse_vector(o.q, model.nq(), "--q");
  if (!o.qd.empty()) qd = parse_vector(o.qd, n, "--qd");
  if (!o.qdd.empty()) qdd = parse_vector(o.qdd, n, "--qdd");
  print_matrix("state:\n q [rad, m]", q.transpose());
  print_matrix(" qd [rad/s, m/s]", qd.transpose());
  print_matrix(" qdd [rad/s^2, m/s^2]", qdd.transpose());
  const Eigen::MatrixXd M = mass_matrix(model, ws, q);
  const Eigen::VectorXd g = gravity_torques(model, ws, q);
  const Eigen::VectorXd tau = inverse_dynamics(model, ws, q, qd, qdd);
  print_matrix("\nM(q) [kg m^2, kg m, kg]", M);
  const Eigen::MatrixXd C = coriolis_matrix(model, ws, q, qd);
  print_matrix("\nC(q, qd) [kg m^2/s, ...]", C);
  const Eigen::VectorXd Cqd = C * qd;
  print_matrix("\ng(q)^T [N m, N]", g.transpose());
  print_matrix("\ntau = M qdd + C qd + g (RNEA)^T [N m, N]", tau.transpose());
  const Pose flange = frame_pose(model, ws, q, static_cast<int>(model.frames().size()) - 1);
  std::cout << "\ncheck |M qdd + C qd + g - tau|_max = " << sig((M * qdd + Cqd + g - tau).cwiseAbs().maxCoeff(), 3)
            << " N m\nlast frame \"" << model.frames().back().name << "\" at (" << sig(flange.translation.x())
            << ", " << sig(flange.translation.y()) << ", " << sig(flange.translation.z()) << ") m\n";
  return 0;
}

}  // namespace ardl::app
