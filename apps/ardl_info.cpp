// ardl-info: loads a URDF and prints the model (bodies, joints, masses, inertial parameters) and
// its dynamics M, C, g and tau at a sample state.
//
//   ardl-info [model.urdf] [--q q1,q2,...] [--qd ...] [--qdd ...]
#include <ardl/ardl.hpp>

#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace {

Eigen::VectorXd parse_vector(const std::string& text, int n, const char* what) {
  Eigen::VectorXd x(n);
  std::stringstream s(text);
  std::string item;
  int i = 0;
  while (std::getline(s, item, ',')) {
    if (i >= n) break;
    x[i++] = std::stod(item);
  }
  if (i != n) throw ardl::DimensionError(std::string("ardl-info: ") + what + " needs " + std::to_string(n) + " comma-separated values");
  return x;
}

void print_matrix(const char* name, const Eigen::MatrixXd& A) {
  std::cout << name << " =\n" << std::setprecision(5) << std::fixed;
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    std::cout << "  ";
    for (Eigen::Index j = 0; j < A.cols(); ++j) std::cout << std::setw(11) << A(i, j);
    std::cout << "\n";
  }
  std::cout.unsetf(std::ios::fixed);
}

}  // namespace

int main(int argc, char** argv) try {
  std::string path = ARDL_DEFAULT_MODEL;
  std::string q_text, qd_text, qdd_text;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << "usage: ardl-info [model.urdf] [--q v1,v2,...] [--qd ...] [--qdd ...]\n";
      return 0;
    }
    if ((a == "--q" || a == "--qd" || a == "--qdd") && i + 1 < argc) {
      (a == "--q" ? q_text : a == "--qd" ? qd_text : qdd_text) = argv[++i];
    } else {
      path = a;
    }
  }
  const ardl::Model model = ardl::io::load_urdf(path);
  ardl::Workspace ws(model);
  const int n = model.nv();

  std::cout << "ARDL " << ARDL_VERSION_STRING << "\nmodel \"" << model.name() << "\" from " << path
            << "\n  nq = " << model.nq() << ", nv = " << n << ", moving bodies = " << model.num_bodies()
            << ", frames = " << model.frames().size() << ", base = " << model.base_name()
            << "\n  moving mass = " << model.total_mass() << " kg, gravity = "
            << model.gravity().transpose() << " m/s^2\n\n";
  std::cout << "  #  body              joint            type        parent             mass [kg]   axis\n";
  for (int i = 0; i < model.num_bodies(); ++i) {
    const ardl::Body& b = model.body(i);
    std::cout << "  " << std::setw(2) << std::left << i << " " << std::setw(17) << b.name << " "
              << std::setw(16) << b.joint_name << " " << std::setw(11) << ardl::to_string(b.joint_type)
              << " " << std::setw(18) << (b.parent < 0 ? model.base_name() : model.body(b.parent).name)
              << std::right << std::setw(9) << std::setprecision(5) << model.body_parameters(i)[0]
              << "   (" << b.axis.x() << ", " << b.axis.y() << ", " << b.axis.z() << ")\n";
  }
  std::cout << "\ninertial parameters theta (" << model.num_parameters()
            << " = 10 per body, about each body origin, body axes):\n";
  const auto names = model.parameter_names();
  for (int k = 0; k < model.num_parameters(); ++k)
    std::cout << "  " << std::left << std::setw(22) << names[k] << std::right << std::setw(14)
              << std::setprecision(6) << model.parameters()[k] << ((k % 2) ? "\n" : "");
  std::cout << "\n";

  Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(n, 0.1, 0.7), qd = Eigen::VectorXd::Constant(n, 0.5),
                  qdd = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  if (!q_text.empty()) q = parse_vector(q_text, n, "--q");
  if (!qd_text.empty()) qd = parse_vector(qd_text, n, "--qd");
  if (!qdd_text.empty()) qdd = parse_vector(qdd_text, n, "--qdd");
  std::cout << "state:\n  q   = " << q.transpose() << "\n  qd  = " << qd.transpose()
            << "\n  qdd = " << qdd.transpose() << "\n\n";
  const Eigen::MatrixXd M = ardl::mass_matrix(model, ws, q);
  const Eigen::MatrixXd C = ardl::coriolis_matrix(model, ws, q, qd);
  const Eigen::VectorXd g = ardl::gravity_torques(model, ws, q);
  const Eigen::VectorXd tau = ardl::inverse_dynamics(model, ws, q, qd, qdd);
  print_matrix("M(q)", M);
  print_matrix("C(q, qd)", C);
  print_matrix("g(q)^T", g.transpose());
  print_matrix("tau = M qdd + C qd + g (RNEA)^T", tau.transpose());
  const ardl::Pose flange = ardl::frame_pose(model, ws, q, static_cast<int>(model.frames().size()) - 1);
  std::cout << "\ncheck |M qdd + C qd + g - tau|_max = " << std::scientific
            << (M * qdd + C * qd + g - tau).cwiseAbs().maxCoeff()
            << "\nlast frame \"" << model.frames().back().name << "\" at " << std::fixed
            << flange.translation.transpose() << " m\n";
  return 0;
} catch (const ardl::Error& e) {
  std::cerr << e.what() << "\n";
  return 1;
}
