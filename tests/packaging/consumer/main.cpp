// Built without -march=native against the installed library: Eigen objects cross the library
// boundary in both directions (allocated here, resized and freed there, and the reverse).
#include <ardl/ardl.hpp>
#include <iostream>

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const ardl::Model model = ardl::io::load_urdf(argv[1]);
  ardl::Workspace ws(model);
  Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(model.nq(), -0.5, 0.5);
  Eigen::VectorXd qd = Eigen::VectorXd::Constant(model.nv(), 0.3);
  const Eigen::VectorXd tau = ardl::inverse_dynamics(model, ws, q, qd, qd);
  const Eigen::MatrixXd M = ardl::mass_matrix(model, ws, q);
  const Eigen::VectorXd g = ardl::gravity_torques(model, ws, q);
  const Eigen::MatrixXd C = ardl::coriolis_matrix(model, ws, q, qd);
  const double residual = (M * qd + C * qd + g - tau).cwiseAbs().maxCoeff();
  ardl::Workspace copy = ws;  // copies and frees across the boundary
  copy = ardl::Workspace(model);
  std::cout << "ardl " << ARDL_VERSION_STRING << ": " << model.name() << " nv=" << model.nv()
            << " residual=" << residual << "\n";
  return residual < 1e-9 ? 0 : 1;
}
