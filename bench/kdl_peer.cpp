// The ARDL side of the KDL peer: loads the KDL module (kdl_peer_module.cpp) and forwards to its C
// interface. No Eigen and no KDL here, so this file may be built with any flags.
#include "kdl_peer.hpp"

#include <stdexcept>
#include <string>

#include "isolated_module.hpp"
#include "kdl_peer_module_api.h"

#ifndef ARDL_KDL_PEER_MODULE_PATH
#error "ARDL_KDL_PEER_MODULE_PATH must name the built KDL peer module"
#endif

namespace ardl::bench {

namespace {

struct Api {
#define ARDL_KDL_DECLARE(ret, name, params) ret(*name) params = nullptr;
  ARDL_KDL_PEER_FUNCTIONS(ARDL_KDL_DECLARE)
#undef ARDL_KDL_DECLARE
};

/// The module's functions, loaded once per process.
const Api& api() {
  static const Api instance = [] {
    const IsolatedModule module("KdlPeer", "ARDL_KDL_PEER_MODULE", ARDL_KDL_PEER_MODULE_PATH);
    Api a;
#define ARDL_KDL_LOAD(ret, name, params) a.name = module.symbol<ret(*) params>(#name);
    ARDL_KDL_PEER_FUNCTIONS(ARDL_KDL_LOAD)
#undef ARDL_KDL_LOAD
    module.check_abi(a.ardl_kdl_peer_abi(), ARDL_KDL_PEER_ABI);
    return a;
  }();
  return instance;
}

void check(int rc, const char* what) {
  if (rc < 0)
    throw std::runtime_error(std::string("KdlPeer: KDL ") + what + " returned " + std::to_string(rc));
}

}  // namespace

struct KdlPeer::Impl {
  const Api* api = nullptr;
  ardl_kdl_peer* peer = nullptr;
  ~Impl() {
    if (peer) api->ardl_kdl_peer_destroy(peer);
  }
};

KdlPeer::KdlPeer(const std::vector<KdlBodySpec>& bodies, const double gravity[3])
    : impl_(std::make_unique<Impl>()) {
  impl_->api = &api();
  char error[512] = {0};
  impl_->peer = impl_->api->ardl_kdl_peer_create(bodies.data(), static_cast<int>(bodies.size()),
                                                 static_cast<int>(sizeof(KdlBodySpec)), gravity,
                                                 error, static_cast<int>(sizeof(error)));
  if (!impl_->peer) throw std::invalid_argument(std::string("KdlPeer: ") + error);
}
KdlPeer::~KdlPeer() = default;
KdlPeer::KdlPeer(KdlPeer&&) noexcept = default;
KdlPeer& KdlPeer::operator=(KdlPeer&&) noexcept = default;

int KdlPeer::dof() const { return impl_->api->ardl_kdl_peer_dof(impl_->peer); }

void KdlPeer::inverse_dynamics(const double* q, const double* qd, const double* qdd, double* tau) {
  check(impl_->api->ardl_kdl_peer_inverse_dynamics(impl_->peer, q, qd, qdd, tau),
        "ChainIdSolver_RNE::CartToJnt");
}

void KdlPeer::mass_matrix(const double* q, double* M) {
  check(impl_->api->ardl_kdl_peer_mass_matrix(impl_->peer, q, M), "ChainDynParam::JntToMass");
}

void KdlPeer::coriolis(const double* q, const double* qd, double* c) {
  check(impl_->api->ardl_kdl_peer_coriolis(impl_->peer, q, qd, c), "ChainDynParam::JntToCoriolis");
}

void KdlPeer::gravity(const double* q, double* g) {
  check(impl_->api->ardl_kdl_peer_gravity(impl_->peer, q, g), "ChainDynParam::JntToGravity");
}

void KdlPeer::load_states(int count, const double* q, const double* qd, const double* qdd) {
  impl_->api->ardl_kdl_peer_load_states(impl_->peer, count, q, qd, qdd);
}

int KdlPeer::num_states() const { return impl_->api->ardl_kdl_peer_num_states(impl_->peer); }

int KdlPeer::inverse_dynamics_state(int k) {
  return impl_->api->ardl_kdl_peer_inverse_dynamics_state(impl_->peer, k);
}
int KdlPeer::mass_matrix_state(int k) {
  return impl_->api->ardl_kdl_peer_mass_matrix_state(impl_->peer, k);
}
int KdlPeer::coriolis_state(int k) {
  return impl_->api->ardl_kdl_peer_coriolis_state(impl_->peer, k);
}
int KdlPeer::gravity_state(int k) {
  return impl_->api->ardl_kdl_peer_gravity_state(impl_->peer, k);
}

const double* KdlPeer::result() const { return impl_->api->ardl_kdl_peer_result(impl_->peer); }
const double* KdlPeer::mass_result() const {
  return impl_->api->ardl_kdl_peer_mass_result(impl_->peer);
}

}  // namespace ardl::bench
