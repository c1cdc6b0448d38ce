/* The C interface between kdl_peer.cpp (the loader, linked into ARDL-side programs) and
 * kdl_peer_module.cpp (the KDL side, a module loaded with dlopen). Plain C types only. */
#ifndef ARDL_BENCH_KDL_PEER_MODULE_API_H
#define ARDL_BENCH_KDL_PEER_MODULE_API_H

#define ARDL_KDL_PEER_ABI 1
#define ARDL_KDL_API __attribute__((visibility("default")))

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ardl_kdl_peer ardl_kdl_peer;

/* X(return type, name, parameter list): every function the module exports. */
#define ARDL_KDL_PEER_FUNCTIONS(X)                                                              \
  X(int, ardl_kdl_peer_abi, (void))                                                              \
  X(ardl_kdl_peer*, ardl_kdl_peer_create,                                                       \
    (const void* specs, int count, int spec_size, const double* gravity, char* error,          \
     int error_size))                                                                           \
  X(void, ardl_kdl_peer_destroy, (ardl_kdl_peer*))                                              \
  X(int, ardl_kdl_peer_dof, (const ardl_kdl_peer*))                                             \
  X(int, ardl_kdl_peer_inverse_dynamics,                                                        \
    (ardl_kdl_peer*, const double* q, const double* qd, const double* qdd, double* tau))        \
  X(int, ardl_kdl_peer_mass_matrix, (ardl_kdl_peer*, const double* q, double* M))              \
  X(int, ardl_kdl_peer_coriolis, (ardl_kdl_peer*, const double* q, const double* qd, double* c)) \
  X(int, ardl_kdl_peer_gravity, (ardl_kdl_peer*, const double* q, double* g))                  \
  X(void, ardl_kdl_peer_load_states,                                                            \
    (ardl_kdl_peer*, int count, const double* q, const double* qd, const double* qdd))          \
  X(int, ardl_kdl_peer_num_states, (const ardl_kdl_peer*))                                      \
  X(int, ardl_kdl_peer_inverse_dynamics_state, (ardl_kdl_peer*, int k))                         \
  X(int, ardl_kdl_peer_mass_matrix_state, (ardl_kdl_peer*, int k))                              \
  X(int, ardl_kdl_peer_coriolis_state, (ardl_kdl_peer*, int k))                                 \
  X(int, ardl_kdl_peer_gravity_state, (ardl_kdl_peer*, int k))                                  \
  X(const double*, ardl_kdl_peer_result, (const ardl_kdl_peer*))                                \
  X(const double*, ardl_kdl_peer_mass_result, (const ardl_kdl_peer*))

#ifdef __cplusplus
}
#endif

#endif
