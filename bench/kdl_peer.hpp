// KDL (Orocos KDL 1.5, as packaged by Debian) as a peer for benchmarks and as a test oracle.
//
// The interface carries plain doubles only: no Eigen and no KDL type appears here, and KDL runs
// isolated from ARDL in the same process:
//  * Debian's liborocos-kdl is built for baseline x86-64 with Eigen's default settings (16-byte
//    aligned members, plain malloc). Code built with -march=native (AVX-512) that touches KDL
//    objects disagrees with it on their layout and alignment and crashes.
//  * ARDL pins other Eigen allocator settings (EIGEN_MALLOC_ALREADY_ALIGNED=0: Eigen's own
//    over-allocating allocator). Inline Eigen functions (aligned_malloc, resize, ...) have the
//    same mangled names on both sides, and both libardl.so and liborocos-kdl.so export them as
//    weak symbols, so in one global symbol scope one side's allocation meets the other side's
//    free: heap corruption.
// So the KDL code lives in a module, libardl_kdl_peer_module.so (kdl_peer_module.cpp: built
// without -march=native and without ARDL's definitions, hidden visibility, -Bsymbolic), which
// this class loads with dlopen(RTLD_LOCAL | RTLD_DEEPBIND) and calls through a C interface
// (kdl_peer_module_api.h). The environment variable ARDL_KDL_PEER_MODULE overrides the
// module's built-in path. The cost is one indirect call per evaluation.
#pragma once

#include <memory>
#include <vector>

namespace ardl::bench {

/// One moving body of a serial chain and the joint that connects it to its parent (body i-1, or
/// the fixed base for body 0).
struct KdlBodySpec {
  int type = 0;  ///< 0: revolute, 1: prismatic
  /// Orientation of the joint frame in the parent body frame (columns = joint axes in parent
  /// coordinates), row-major. The body frame is the joint frame moved by q.
  double joint_rotation[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  /// Origin of the joint frame in parent body coordinates.
  double joint_translation[3] = {0, 0, 0};
  /// Unit joint axis in the joint (= body) frame.
  double axis[3] = {0, 0, 1};
  double mass = 0.0;
  double com[3] = {0, 0, 0};  ///< centre of mass in body coordinates
  /// Rotational inertia about the COM in body axes (tensor entries): xx, xy, xz, yy, yz, zz.
  double inertia_com[6] = {0, 0, 0, 0, 0, 0};
};

/// A KDL::Chain (one segment per body) with ChainIdSolver_RNE and ChainDynParam.
/// Vectors have dof() entries in chain order; matrices are dof() x dof(), column-major.
/// Not thread-safe (the KDL solvers hold state); use one peer per thread.
class KdlPeer {
 public:
  /// gravity: the gravity acceleration in base coordinates, e.g. {0, 0, -9.81}.
  KdlPeer(const std::vector<KdlBodySpec>& bodies, const double gravity[3]);
  ~KdlPeer();
  KdlPeer(KdlPeer&&) noexcept;
  KdlPeer& operator=(KdlPeer&&) noexcept;
  KdlPeer(const KdlPeer&) = delete;
  KdlPeer& operator=(const KdlPeer&) = delete;

  int dof() const;

  // One-shot evaluation: the inputs are copied into KDL arrays and the result is copied out.
  // Each throws std::runtime_error if the KDL solver reports an error.
  /// tau = M qdd + C qd + g (ChainIdSolver_RNE::CartToJnt, no external wrenches).
  void inverse_dynamics(const double* q, const double* qd, const double* qdd, double* tau);
  /// M(q) (ChainDynParam::JntToMass), column-major.
  void mass_matrix(const double* q, double* M);
  /// C(q, qd) qd (ChainDynParam::JntToCoriolis).
  void coriolis(const double* q, const double* qd, double* c);
  /// g(q) (ChainDynParam::JntToGravity).
  void gravity(const double* q, double* g);

  // Benchmark path, without the copies: states are stored once as KDL arrays, each *_state(k)
  // call evaluates state k and leaves the result in an internal buffer (result(), or
  // mass_result() for the mass matrix). They return KDL's error code (0 on success).
  /// q, qd, qdd: count * dof() doubles each, state k at offset k * dof().
  void load_states(int count, const double* q, const double* qd, const double* qdd);
  int num_states() const;
  int inverse_dynamics_state(int k);
  int mass_matrix_state(int k);
  int coriolis_state(int k);
  int gravity_state(int k);
  const double* result() const;       ///< dof() doubles
  const double* mass_result() const;  ///< dof() x dof(), column-major

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ardl::bench
