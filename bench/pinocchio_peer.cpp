// The ARDL side of the Pinocchio peer: loads the Pinocchio module (pinocchio_peer/
// pinocchio_peer_module.cpp) and forwards to its C interface. No Eigen and no Pinocchio here, so
// this file is built with the project's compiler and flags.
#include "pinocchio_peer.hpp"

#include <stdexcept>
#include <string>

#include "isolated_module.hpp"
#include "pinocchio_peer_module_api.h"

#ifndef ARDL_PINOCCHIO_PEER_MODULE_PATH
#error "ARDL_PINOCCHIO_PEER_MODULE_PATH must name the built Pinocchio peer module"
#endif

namespace ardl::bench {

namespace {

struct Api {
#define ARDL_PINOCCHIO_DECLARE(ret, name, params) ret(*name) params = nullptr;
  ARDL_PINOCCHIO_PEER_FUNCTIONS(ARDL_PINOCCHIO_DECLARE)
#undef ARDL_PINOCCHIO_DECLARE
};

/// The module's functions, loaded once per process.
const Api& api() {
  static const Api instance = [] {
    const IsolatedModule module("PinocchioPeer", "ARDL_PINOCCHIO_PEER_MODULE", ARDL_PINOCCHIO_PEER_MODULE_PATH);
    Api a;
#define ARDL_PINOCCHIO_LOAD(ret, name, params) a.name = module.symbol<ret(*) params>(#name);
    ARDL_PINOCCHIO_PEER_FUNCTIONS(ARDL_PINOCCHIO_LOAD)
#undef ARDL_PINOCCHIO_LOAD
    module.check_abi(a.ardl_pinocchio_peer_abi(), ARDL_PINOCCHIO_PEER_ABI);
    return a;
  }();
  return instance;
}

const double* check(const double* result, const char* what) {
  if (!result)
    throw std::runtime_error(std::string("PinocchioPeer: pinocchio::") + what + " threw");
  return result;
}

}  // namespace

struct PinocchioPeer::Impl {
  const Api* api = nullptr;
  ardl_pinocchio_peer* peer = nullptr;
  ~Impl() {
    if (peer) api->ardl_pinocchio_peer_destroy(peer);
  }
};

PinocchioPeer::PinocchioPeer(const std::string& urdf_path, const double gravity[3])
    : impl_(std::make_unique<Impl>()) {
  impl_->api = &api();
  char error[512] = {0};
  impl_->peer = impl_->api->ardl_pinocchio_peer_create(urdf_path.c_str(), gravity, error,
                                                       static_cast<int>(sizeof(error)));
  if (!impl_->peer) throw std::runtime_error(std::string("PinocchioPeer: ") + error);
}
PinocchioPeer::~PinocchioPeer() = default;
PinocchioPeer::PinocchioPeer(PinocchioPeer&&) noexcept = default;
PinocchioPeer& PinocchioPeer::operator=(PinocchioPeer&&) noexcept = default;

std::string PinocchioPeer::version() { return api().ardl_pinocchio_peer_version(); }
std::string PinocchioPeer::compiler() { return api().ardl_pinocchio_peer_compiler(); }

int PinocchioPeer::nq() const { return impl_->api->ardl_pinocchio_peer_nq(impl_->peer); }
int PinocchioPeer::nv() const { return impl_->api->ardl_pinocchio_peer_nv(impl_->peer); }
int PinocchioPeer::num_bodies() const {
  return impl_->api->ardl_pinocchio_peer_num_bodies(impl_->peer);
}

std::vector<std::string> PinocchioPeer::joint_names() const {
  std::vector<std::string> names;
  for (int i = 0; i < num_bodies(); ++i)
    names.emplace_back(impl_->api->ardl_pinocchio_peer_joint_name(impl_->peer, i));
  return names;
}

std::vector<double> PinocchioPeer::parameters() const {
  std::vector<double> theta(static_cast<std::size_t>(10) * num_bodies());
  impl_->api->ardl_pinocchio_peer_parameters(impl_->peer, theta.data());
  return theta;
}

void PinocchioPeer::load_states(int count, const double* q, const double* qd, const double* qdd,
                                const double* tau) {
  impl_->api->ardl_pinocchio_peer_load_states(impl_->peer, count, q, qd, qdd, tau);
}

int PinocchioPeer::num_states() const {
  return impl_->api->ardl_pinocchio_peer_num_states(impl_->peer);
}

const double* PinocchioPeer::rnea(int k) {
  return check(impl_->api->ardl_pinocchio_peer_rnea(impl_->peer, k), "rnea");
}
const double* PinocchioPeer::crba(int k, Convention c) {
  return check(impl_->api->ardl_pinocchio_peer_crba(impl_->peer, k, c == Convention::World),
               "crba");
}
const double* PinocchioPeer::coriolis_matrix(int k) {
  return check(impl_->api->ardl_pinocchio_peer_coriolis_matrix(impl_->peer, k),
               "computeCoriolisMatrix");
}
const double* PinocchioPeer::gravity(int k) {
  return check(impl_->api->ardl_pinocchio_peer_gravity(impl_->peer, k),
               "computeGeneralizedGravity");
}
const double* PinocchioPeer::aba(int k, Convention c) {
  return check(impl_->api->ardl_pinocchio_peer_aba(impl_->peer, k, c == Convention::World), "aba");
}
const double* PinocchioPeer::regressor(int k) {
  return check(impl_->api->ardl_pinocchio_peer_regressor(impl_->peer, k),
               "computeJointTorqueRegressor");
}

const double* PinocchioPeer::rnea_derivatives(int k) {
  return check(impl_->api->ardl_pinocchio_peer_rnea_derivatives(impl_->peer, k),
               "computeRNEADerivatives");
}
const double* PinocchioPeer::rnea_derivatives_dv() {
  return impl_->api->ardl_pinocchio_peer_rnea_derivatives_dv(impl_->peer);
}

}  // namespace ardl::bench
