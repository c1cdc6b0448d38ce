// MuJoCo (Debian's libmujoco 2.2.2) as an independent oracle for M(q) and C(q, qd) qd + g(q), and
// for the inertial parameters MuJoCo compiled. Simulation is ardl::sim's (src/sim).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ardl/model/model.hpp"

struct mjModel_;
struct mjData_;

namespace ardl::test {

class MujocoOracle {
 public:
  /// Loads an MJCF or URDF file, or MJCF text when `is_text` is true. Throws std::runtime_error.
  MujocoOracle(const std::string& file_or_text, bool is_text = false);
  ~MujocoOracle();

  int nv() const;

  /// ARDL's inertial parameters rebuilt from MuJoCo's compiled body inertias (MuJoCo
  /// re-diagonalises inertias on load, changing them by up to ~1e-6 relative), expressed in the
  /// bodies of `model` (links merged by ARDL are summed into their host body).
  Eigen::VectorXd parameters_for(const Model& model) const;

  /// M and qfrc_bias at (q, qd) given in ARDL's joint order (mapped by joint name).
  void evaluate(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                Eigen::MatrixXd& M, Eigen::VectorXd& bias);

 private:
  std::vector<int> dof_of(const Model& model) const;
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
};

}  // namespace ardl::test
