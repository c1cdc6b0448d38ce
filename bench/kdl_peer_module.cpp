// The KDL side of the KDL peer: a loadable module (libardl_kdl_peer_module.so) with a C
// interface, the only code that sees KDL types. See kdl_peer.hpp for why it is isolated.
//
// Build: WITHOUT -march=native and WITHOUT ARDL's Eigen definitions (Eigen's defaults, as Debian
// built liborocos-kdl), hidden visibility and -Bsymbolic, so that its Eigen instantiations bind
// to themselves. kdl_peer.cpp loads it with dlopen(RTLD_LOCAL | RTLD_DEEPBIND), so that neither
// this module nor liborocos-kdl binds to the Eigen symbols that libardl.so exports.
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>

#include "kdl_peer.hpp"
#include "kdl_peer_module_api.h"

namespace {

using ardl::bench::KdlBodySpec;

KDL::Chain make_chain(const KdlBodySpec* bodies, int count) {
  KDL::Chain chain;
  for (int i = 0; i < count; ++i) {
    const KdlBodySpec& b = bodies[i];
    const double* R = b.joint_rotation;
    // The joint frame in the parent frame (KDL::Rotation takes the matrix row by row).
    const KDL::Frame placement(KDL::Rotation(R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8]),
                               KDL::Vector(b.joint_translation[0], b.joint_translation[1],
                                           b.joint_translation[2]));
    if (b.type != 0 && b.type != 1)
      throw std::invalid_argument("body " + std::to_string(i) + " has joint type " +
                                  std::to_string(b.type) + " (0 revolute, 1 prismatic)");
    // KDL wants the joint axis, and the point it passes through, in the parent frame.
    const KDL::Vector axis_parent = placement.M * KDL::Vector(b.axis[0], b.axis[1], b.axis[2]);
    const KDL::Joint joint("joint" + std::to_string(i), placement.p, axis_parent,
                           b.type == 0 ? KDL::Joint::RotAxis : KDL::Joint::TransAxis);
    // RigidBodyInertia(m, c, I_c): c from the segment (tip = body) frame origin to the COM and
    // the rotational inertia about the COM (rigidbodyinertia.hpp), all in body axes.
    const double* I = b.inertia_com;                                      // xx xy xz yy yz zz
    const KDL::RotationalInertia Ic(I[0], I[3], I[5], I[1], I[2], I[4]);  // xx yy zz xy xz yz
    const KDL::RigidBodyInertia inertia(b.mass, KDL::Vector(b.com[0], b.com[1], b.com[2]), Ic);
    // Segment(joint, f_tip): the tip (body) frame is the joint frame at q = 0, moved by the joint.
    chain.addSegment(KDL::Segment("body" + std::to_string(i), joint, placement, inertia));
  }
  return chain;
}

}  // namespace

struct ardl_kdl_peer {
  ardl_kdl_peer(const KdlBodySpec* bodies, int count, const KDL::Vector& gravity)
      : chain(make_chain(bodies, count)),
        n(static_cast<int>(chain.getNrOfJoints())),
        rne(chain, gravity),
        dyn(chain, gravity),
        f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero()),
        q(n), qd(n), qdd(n), out(n), H(n) {}

  KDL::Chain chain;  // the solvers keep references into it: declared first, never moved
  int n;
  KDL::ChainIdSolver_RNE rne;
  KDL::ChainDynParam dyn;
  KDL::Wrenches f_ext;
  KDL::JntArray q, qd, qdd, out;  // one-shot inputs and the vector result
  KDL::JntSpaceInertiaMatrix H;
  std::vector<KDL::JntArray> sq, sqd, sqdd;  // preloaded states

  void load(KDL::JntArray& a, const double* x) const {
    for (int i = 0; i < n; ++i) a(i) = x[i];
  }
  void store(const KDL::JntArray& a, double* x) const {
    for (int i = 0; i < n; ++i) x[i] = a(i);
  }
};

extern "C" {

ARDL_KDL_API int ardl_kdl_peer_abi(void) { return ARDL_KDL_PEER_ABI; }

ARDL_KDL_API ardl_kdl_peer* ardl_kdl_peer_create(const void* specs, int count, int spec_size,
                                                 const double* gravity, char* error,
                                                 int error_size) {
  try {
    if (spec_size != static_cast<int>(sizeof(KdlBodySpec)))
      throw std::invalid_argument("KdlBodySpec size mismatch between the caller and the module");
    return new ardl_kdl_peer(static_cast<const KdlBodySpec*>(specs), count,
                             KDL::Vector(gravity[0], gravity[1], gravity[2]));
  } catch (const std::exception& e) {
    if (error && error_size > 0) {
      std::strncpy(error, e.what(), static_cast<std::size_t>(error_size) - 1);
      error[error_size - 1] = '\0';
    }
    return nullptr;
  }
}

ARDL_KDL_API void ardl_kdl_peer_destroy(ardl_kdl_peer* p) { delete p; }

ARDL_KDL_API int ardl_kdl_peer_dof(const ardl_kdl_peer* p) { return p->n; }

ARDL_KDL_API int ardl_kdl_peer_inverse_dynamics(ardl_kdl_peer* p, const double* q, const double* qd,
                                                const double* qdd, double* tau) {
  p->load(p->q, q);
  p->load(p->qd, qd);
  p->load(p->qdd, qdd);
  const int rc = p->rne.CartToJnt(p->q, p->qd, p->qdd, p->f_ext, p->out);
  p->store(p->out, tau);
  return rc;
}

ARDL_KDL_API int ardl_kdl_peer_mass_matrix(ardl_kdl_peer* p, const double* q, double* M) {
  p->load(p->q, q);
  const int rc = p->dyn.JntToMass(p->q, p->H);
  for (int j = 0; j < p->n; ++j)
    for (int i = 0; i < p->n; ++i) M[i + static_cast<std::size_t>(p->n) * j] = p->H(i, j);
  return rc;
}

ARDL_KDL_API int ardl_kdl_peer_coriolis(ardl_kdl_peer* p, const double* q, const double* qd,
                                        double* c) {
  p->load(p->q, q);
  p->load(p->qd, qd);
  const int rc = p->dyn.JntToCoriolis(p->q, p->qd, p->out);
  p->store(p->out, c);
  return rc;
}

ARDL_KDL_API int ardl_kdl_peer_gravity(ardl_kdl_peer* p, const double* q, double* g) {
  p->load(p->q, q);
  const int rc = p->dyn.JntToGravity(p->q, p->out);
  p->store(p->out, g);
  return rc;
}

ARDL_KDL_API void ardl_kdl_peer_load_states(ardl_kdl_peer* p, int count, const double* q,
                                            const double* qd, const double* qdd) {
  p->sq.assign(count, KDL::JntArray(p->n));
  p->sqd.assign(count, KDL::JntArray(p->n));
  p->sqdd.assign(count, KDL::JntArray(p->n));
  for (int k = 0; k < count; ++k) {
    const std::size_t off = static_cast<std::size_t>(k) * p->n;
    p->load(p->sq[k], q + off);
    p->load(p->sqd[k], qd + off);
    p->load(p->sqdd[k], qdd + off);
  }
}

ARDL_KDL_API int ardl_kdl_peer_num_states(const ardl_kdl_peer* p) {
  return static_cast<int>(p->sq.size());
}

ARDL_KDL_API int ardl_kdl_peer_inverse_dynamics_state(ardl_kdl_peer* p, int k) {
  return p->rne.CartToJnt(p->sq[k], p->sqd[k], p->sqdd[k], p->f_ext, p->out);
}

ARDL_KDL_API int ardl_kdl_peer_mass_matrix_state(ardl_kdl_peer* p, int k) {
  return p->dyn.JntToMass(p->sq[k], p->H);
}

ARDL_KDL_API int ardl_kdl_peer_coriolis_state(ardl_kdl_peer* p, int k) {
  return p->dyn.JntToCoriolis(p->sq[k], p->sqd[k], p->out);
}

ARDL_KDL_API int ardl_kdl_peer_gravity_state(ardl_kdl_peer* p, int k) {
  return p->dyn.JntToGravity(p->sq[k], p->out);
}

ARDL_KDL_API const double* ardl_kdl_peer_result(const ardl_kdl_peer* p) {
  return p->out.data.data();
}

ARDL_KDL_API const double* ardl_kdl_peer_mass_result(const ardl_kdl_peer* p) {
  return p->H.data.data();
}

}  // extern "C"
