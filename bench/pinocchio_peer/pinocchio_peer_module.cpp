// The Pinocchio side of the Pinocchio peer: a loadable module (libardl_pinocchio_peer_module.so)
// with a C interface, the only code that sees Pinocchio types. See ../pinocchio_peer.hpp for
// why it is isolated and CMakeLists.txt here for how it is built (Clang, -O3 -march=native,
// Eigen's default settings, Pinocchio's algorithms compiled from its headers into this module).
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/regressor.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include "pinocchio_peer_module_api.h"

#ifndef ARDL_PINOCCHIO_PEER_FLAGS
#define ARDL_PINOCCHIO_PEER_FLAGS "unknown flags"
#endif
#define ARDL_PINOCCHIO_STR2(x) #x
#define ARDL_PINOCCHIO_STR(x) ARDL_PINOCCHIO_STR2(x)

struct ardl_pinocchio_peer {
  explicit ardl_pinocchio_peer(const std::string& path, const double* gravity) {
    pinocchio::urdf::buildModel(path, model);
    model.gravity.linear(Eigen::Vector3d(gravity[0], gravity[1], gravity[2]));
    data = pinocchio::Data(model);
  }
  pinocchio::Model model;
  pinocchio::Data data;
  std::vector<Eigen::VectorXd> q, v, a, tau;  // preloaded states

  Eigen::VectorXd load(const double* x) const {
    return x ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(x, model.nv))
             : Eigen::VectorXd(Eigen::VectorXd::Zero(model.nv));
  }
};

namespace {

pinocchio::Convention convention(int world) {
  return world ? pinocchio::Convention::WORLD : pinocchio::Convention::LOCAL;
}

// Pinocchio reports wrong sizes by throwing; nothing may cross the C interface, so each call
// returns NULL instead. The try block costs nothing on the path that does not throw.
template <class F>
const double* guarded(F f) noexcept {
  try {
    return f();
  } catch (...) {
    return nullptr;
  }
}

}  // namespace

extern "C" {

ARDL_PINOCCHIO_API int ardl_pinocchio_peer_abi(void) { return ARDL_PINOCCHIO_PEER_ABI; }

ARDL_PINOCCHIO_API const char* ardl_pinocchio_peer_version(void) { return PINOCCHIO_VERSION; }

ARDL_PINOCCHIO_API const char* ardl_pinocchio_peer_compiler(void) {
#if defined(__clang__)
  return "clang " ARDL_PINOCCHIO_STR(__clang_major__) "." ARDL_PINOCCHIO_STR(
      __clang_minor__) "." ARDL_PINOCCHIO_STR(__clang_patchlevel__) ", " ARDL_PINOCCHIO_PEER_FLAGS;
#elif defined(__GNUC__)
  return "gcc " ARDL_PINOCCHIO_STR(__GNUC__) "." ARDL_PINOCCHIO_STR(
      __GNUC_MINOR__) ", " ARDL_PINOCCHIO_PEER_FLAGS;
#else
  return "unknown compiler, " ARDL_PINOCCHIO_PEER_FLAGS;
#endif
}

ARDL_PINOCCHIO_API ardl_pinocchio_peer* ardl_pinocchio_peer_create(const char* urdf_path,
                                                                   const double* gravity,
                                                                   char* error, int error_size) {
  try {
    auto* p = new ardl_pinocchio_peer(urdf_path, gravity);
    if (p->model.nq != p->model.nv) {
      const std::string msg = std::string(urdf_path) + ": nq = " + std::to_string(p->model.nq) +
                              " != nv = " + std::to_string(p->model.nv) +
                              " (continuous or multi-DOF joints are not supported by the peer)";
      delete p;
      throw std::invalid_argument(msg);
    }
    return p;
  } catch (const std::exception& e) {
    if (error && error_size > 0) {
      std::strncpy(error, e.what(), static_cast<std::size_t>(error_size) - 1);
      error[error_size - 1] = '\0';
    }
    return nullptr;
  }
}

ARDL_PINOCCHIO_API void ardl_pinocchio_peer_destroy(ardl_pinocchio_peer* p) { delete p; }

ARDL_PINOCCHIO_API int ardl_pinocchio_peer_nq(const ardl_pinocchio_peer* p) { return p->model.nq; }
ARDL_PINOCCHIO_API int ardl_pinocchio_peer_nv(const ardl_pinocchio_peer* p) { return p->model.nv; }
ARDL_PINOCCHIO_API int ardl_pinocchio_peer_num_bodies(const ardl_pinocchio_peer* p) {
  return p->model.njoints - 1;
}

ARDL_PINOCCHIO_API const char* ardl_pinocchio_peer_joint_name(const ardl_pinocchio_peer* p, int i) {
  return p->model.names[static_cast<std::size_t>(i) + 1].c_str();
}

ARDL_PINOCCHIO_API void ardl_pinocchio_peer_parameters(const ardl_pinocchio_peer* p,
                                                       double* theta) {
  for (int i = 1; i < p->model.njoints; ++i) {
    const Eigen::Matrix<double, 10, 1> pi = p->model.inertias[i].toDynamicParameters();
    for (int j = 0; j < 10; ++j) theta[10 * (i - 1) + j] = pi[j];
  }
}

ARDL_PINOCCHIO_API void ardl_pinocchio_peer_load_states(ardl_pinocchio_peer* p, int count,
                                                        const double* q, const double* qd,
                                                        const double* qdd, const double* tau) {
  p->q.clear(), p->v.clear(), p->a.clear(), p->tau.clear();
  for (int k = 0; k < count; ++k) {
    const std::size_t off = static_cast<std::size_t>(k) * p->model.nv;
    p->q.push_back(p->load(q + off));
    p->v.push_back(p->load(qd + off));
    p->a.push_back(p->load(qdd + off));
    p->tau.push_back(p->load(tau ? tau + off : nullptr));
  }
}

ARDL_PINOCCHIO_API int ardl_pinocchio_peer_num_states(const ardl_pinocchio_peer* p) {
  return static_cast<int>(p->q.size());
}

ARDL_PINOCCHIO_API const double* ardl_pinocchio_peer_rnea(ardl_pinocchio_peer* p, int k) {
  return guarded(
      [&] { return pinocchio::rnea(p->model, p->data, p->q[k], p->v[k], p->a[k]).data(); });
}

ARDL_PINOCCHIO_API const double* ardl_pinocchio_peer_crba(ardl_pinocchio_peer* p, int k,
                                                          int world) {
  return guarded(
      [&] { return pinocchio::crba(p->model, p->data, p->q[k], convention(world)).data(); });
}

ARDL_PINOCCHIO_API const double* ardl_pinocchio_peer_coriolis_matrix(ardl_pinocchio_peer* p,
                                                                     int k) {
  return guarded(
      [&] { return pinocchio::computeCoriolisMatrix(p->model, p->data, p->q[k], p->v[k]).data(); });
}

ARDL_PINOCCHIO_API const double* ardl_pinocchio_peer_gravity(ardl_pinocchio_peer* p, int k) {
  return guarded(
      [&] { return pinocchio::computeGeneralizedGravity(p->model, p->data, p->q[k]).data(); });
}

ARDL_PINOCCHIO_API const double* ardl_pinocchio_peer_aba(ardl_pinocchio_peer* p, int k,
                                                         int world) {
  return guarded([&] {
    return pinocchio::aba(p->model, p->data, p->q[k], p->v[k], p->tau[k], convention(world)).data();
  });
}

ARDL_PINOCCHIO_API const double* ardl_pinocchio_peer_regressor(ardl_pinocchio_peer* p, int k) {
  return guarded([&] {
    return pinocchio::computeJointTorqueRegressor(p->model, p->data, p->q[k], p->v[k], p->a[k])
        .data();
  });
}

ARDL_PINOCCHIO_API const double* ardl_pinocchio_peer_rnea_derivatives(ardl_pinocchio_peer* p,
                                                                      int k) {
  return guarded([&] {
    pinocchio::computeRNEADerivatives(p->model, p->data, p->q[k], p->v[k], p->a[k]);
    return p->data.dtau_dq.data();
  });
}

ARDL_PINOCCHIO_API const double* ardl_pinocchio_peer_rnea_derivatives_dv(ardl_pinocchio_peer* p) {
  return p->data.dtau_dv.data();
}

}  // extern "C"
