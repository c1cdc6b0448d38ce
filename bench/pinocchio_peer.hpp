// Pinocchio (3.7, installed outside the project) as a peer for the benchmarks.
//
// Pinocchio is built as its users build it for speed: its algorithms are header-only template
// code, compiled here by Clang with -O3 -march=native and Eigen's default settings. That code
// lives in a module, libardl_pinocchio_peer_module.so (pinocchio_peer/pinocchio_peer_module.cpp,
// a separate CMake project built by Clang: see pinocchio_peer.cmake), which this class loads
// with dlopen(RTLD_LOCAL | RTLD_DEEPBIND) and calls through a C interface
// (pinocchio_peer_module_api.h), for the same reason as the KDL peer (kdl_peer.hpp): the module's
// Eigen instantiations (other alignment and allocator settings than libardl.so's) must not bind
// to the ones libardl.so exports, nor the other way round. The environment variable
// ARDL_PINOCCHIO_PEER_MODULE overrides the module's built-in path. The cost is two calls (this
// class, then the module) per evaluation, the same as for KDL.
//
// The interface carries plain doubles only: no Eigen and no Pinocchio type appears here.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace ardl::bench {

/// A pinocchio::Model read from a URDF file by Pinocchio's own parser (root link fixed to the
/// world), its pinocchio::Data and preloaded states. Vectors have nv() entries; matrices are
/// column-major. Not thread-safe (one Data per peer).
class PinocchioPeer {
 public:
  enum class Convention { Local, World };  ///< pinocchio::Convention for crba and aba

  /// gravity: the gravity acceleration in base coordinates, e.g. {0, 0, -9.81}.
  /// @throws std::runtime_error if the module cannot be loaded or Pinocchio refuses the file.
  PinocchioPeer(const std::string& urdf_path, const double gravity[3]);
  ~PinocchioPeer();
  PinocchioPeer(PinocchioPeer&&) noexcept;
  PinocchioPeer& operator=(PinocchioPeer&&) noexcept;
  PinocchioPeer(const PinocchioPeer&) = delete;
  PinocchioPeer& operator=(const PinocchioPeer&) = delete;

  /// PINOCCHIO_VERSION of the headers the module was compiled with, e.g. "3.7.0".
  static std::string version();
  /// The compiler that built the module and its ISA flags, e.g. "clang 14.0.6, -O3 -march=native".
  static std::string compiler();

  int nq() const;
  int nv() const;
  int num_bodies() const;  ///< model.njoints - 1 (the universe excluded)
  std::vector<std::string> joint_names() const;
  /// model.inertias[i].toDynamicParameters() for every body: [m, mc, Ixx, Ixy, Iyy, Ixz, Iyz, Izz]
  /// about the body (joint) frame origin, 10 per body.
  std::vector<double> parameters() const;

  /// q, qd, qdd, tau: count * nv() doubles each, state k at offset k * nv(); tau may be null.
  void load_states(int count, const double* q, const double* qd, const double* qdd,
                   const double* tau);
  int num_states() const;

  // Evaluate state k; each returns Pinocchio's result, valid until the next call.
  // Each throws std::runtime_error if Pinocchio threw.
  const double* rnea(int k);                  ///< tau = rnea(q, qd, qdd), nv
  const double* crba(int k, Convention c);    ///< M(q), nv x nv, upper triangle only
  const double* coriolis_matrix(int k);       ///< computeCoriolisMatrix(q, qd), nv x nv
  const double* gravity(int k);               ///< computeGeneralizedGravity(q), nv
  const double* aba(int k, Convention c);     ///< qdd = aba(q, qd, tau), nv
  const double* regressor(int k);             ///< computeJointTorqueRegressor, nv x 10 nb
  /// computeRNEADerivatives(q, qd, qdd): d tau / d q (nv x nv, row-major: Pinocchio's
  /// RowMatrixXs); d tau / d qd of the same call in rnea_derivatives_dv().
  const double* rnea_derivatives(int k);
  const double* rnea_derivatives_dv();  ///< d tau / d qd of the last rnea_derivatives call (row-major)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ardl::bench
