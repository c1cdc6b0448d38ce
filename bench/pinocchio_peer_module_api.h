/* The C interface between pinocchio_peer.cpp (the loader, built with the project's compiler and
 * linked into the benchmarks) and pinocchio_peer/pinocchio_peer_module.cpp (the Pinocchio side,
 * a module built by Clang and loaded with dlopen). Plain C types only.
 *
 * Matrices are column-major, except Pinocchio's row-major dtau_dq and dtau_dv. The evaluation functions return a pointer to Pinocchio's own result
 * (valid until the next call on the same peer), or NULL if Pinocchio threw. */
#ifndef ARDL_BENCH_PINOCCHIO_PEER_MODULE_API_H
#define ARDL_BENCH_PINOCCHIO_PEER_MODULE_API_H

#define ARDL_PINOCCHIO_PEER_ABI 2
#define ARDL_PINOCCHIO_API __attribute__((visibility("default")))

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ardl_pinocchio_peer ardl_pinocchio_peer;

/* X(return type, name, parameter list): every function the module exports.
 *   version             PINOCCHIO_VERSION of the headers the module was built with
 *   compiler            the compiler and the ISA flags the module was built with
 *   create              pinocchio::urdf::buildModel(urdf_path) (root link fixed to the world),
 *                       gravity set; NULL and a message in error on failure
 *   nq, nv, num_bodies  model.nq, model.nv, model.njoints - 1
 *   joint_name          model.names[i + 1]
 *   parameters          model.inertias[i + 1].toDynamicParameters(), 10 per body
 *   load_states         count states, state k at offset k * nv (tau may be NULL)
 *   rnea                rnea(q, v, a): data.tau (nv)
 *   crba                crba(q, LOCAL or WORLD): data.M (nv x nv, upper triangle only)
 *   coriolis_matrix     computeCoriolisMatrix(q, v): data.C (nv x nv)
 *   gravity             computeGeneralizedGravity(q): data.g (nv)
 *   aba                 aba(q, v, tau, LOCAL or WORLD): data.ddq (nv)
 *   regressor           computeJointTorqueRegressor(q, v, a): nv x 10 num_bodies
 *   rnea_derivatives    computeRNEADerivatives(q, v, a): data.dtau_dq (nv x nv, row-major)
 *   rnea_derivatives_dv data.dtau_dv (nv x nv, row-major) of the last rnea_derivatives call */
#define ARDL_PINOCCHIO_PEER_FUNCTIONS(X)                                                        \
  X(int, ardl_pinocchio_peer_abi, (void))                                                        \
  X(const char*, ardl_pinocchio_peer_version, (void))                                            \
  X(const char*, ardl_pinocchio_peer_compiler, (void))                                           \
  X(ardl_pinocchio_peer*, ardl_pinocchio_peer_create,                                           \
    (const char* urdf_path, const double* gravity, char* error, int error_size))               \
  X(void, ardl_pinocchio_peer_destroy, (ardl_pinocchio_peer*))                                  \
  X(int, ardl_pinocchio_peer_nq, (const ardl_pinocchio_peer*))                                  \
  X(int, ardl_pinocchio_peer_nv, (const ardl_pinocchio_peer*))                                  \
  X(int, ardl_pinocchio_peer_num_bodies, (const ardl_pinocchio_peer*))                          \
  X(const char*, ardl_pinocchio_peer_joint_name, (const ardl_pinocchio_peer*, int i))           \
  X(void, ardl_pinocchio_peer_parameters, (const ardl_pinocchio_peer*, double* theta))          \
  X(void, ardl_pinocchio_peer_load_states,                                                      \
    (ardl_pinocchio_peer*, int count, const double* q, const double* qd, const double* qdd,     \
     const double* tau))                                                                        \
  X(int, ardl_pinocchio_peer_num_states, (const ardl_pinocchio_peer*))                          \
  X(const double*, ardl_pinocchio_peer_rnea, (ardl_pinocchio_peer*, int k))                     \
  X(const double*, ardl_pinocchio_peer_crba, (ardl_pinocchio_peer*, int k, int world))          \
  X(const double*, ardl_pinocchio_peer_coriolis_matrix, (ardl_pinocchio_peer*, int k))          \
  X(const double*, ardl_pinocchio_peer_gravity, (ardl_pinocchio_peer*, int k))                  \
  X(const double*, ardl_pinocchio_peer_aba, (ardl_pinocchio_peer*, int k, int world))           \
  X(const double*, ardl_pinocchio_peer_regressor, (ardl_pinocchio_peer*, int k))                \
  X(const double*, ardl_pinocchio_peer_rnea_derivatives, (ardl_pinocchio_peer*, int k))         \
  X(const double*, ardl_pinocchio_peer_rnea_derivatives_dv, (ardl_pinocchio_peer*))

#ifdef __cplusplus
}
#endif

#endif
