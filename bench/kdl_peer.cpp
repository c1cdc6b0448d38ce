// Compiled WITHOUT -march=native (see kdl_peer.hpp): this is the only file that sees KDL types.
#include "kdl_peer.hpp"

#include <stdexcept>
#include <string>

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>

namespace ardl::bench {

namespace {

KDL::Chain make_chain(const std::vector<KdlBodySpec>& bodies) {
  KDL::Chain chain;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const KdlBodySpec& b = bodies[i];
    const double* R = b.joint_rotation;
    // The joint frame in the parent frame (KDL::Rotation takes the matrix row by row).
    const KDL::Frame placement(KDL::Rotation(R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8]),
                               KDL::Vector(b.joint_translation[0], b.joint_translation[1],
                                           b.joint_translation[2]));
    // KDL wants the joint axis (and the point it passes through) in the parent frame.
    const KDL::Vector axis_parent =
        placement.M * KDL::Vector(b.axis[0], b.axis[1], b.axis[2]);
    if (b.type != 0 && b.type != 1)
      throw std::invalid_argument("KdlPeer: body " + std::to_string(i) + " has joint type " +
                                  std::to_string(b.type) + " (0 revolute, 1 prismatic)");
    const KDL::Joint joint("joint" + std::to_string(i), placement.p, axis_parent,
                           b.type == 0 ? KDL::Joint::RotAxis : KDL::Joint::TransAxis);
    // RigidBodyInertia(m, c, I_c): c from the segment (tip = body) frame origin to the COM, and
    // the rotational inertia about the COM, all in body axes.
    const double* I = b.inertia_com;  // xx, xy, xz, yy, yz, zz
    const KDL::RotationalInertia Ic(I[0], I[3], I[5], I[1], I[2], I[4]);  // xx yy zz xy xz yz
    const KDL::RigidBodyInertia inertia(b.mass, KDL::Vector(b.com[0], b.com[1], b.com[2]), Ic);
    // Segment(joint, f_tip): the tip (body) frame is the joint frame at q = 0, moved by the joint.
    chain.addSegment(KDL::Segment("body" + std::to_string(i), joint, placement, inertia));
  }
  return chain;
}

void check(int rc, const char* what) {
  if (rc < 0) throw std::runtime_error(std::string("KdlPeer: KDL ") + what + " returned " +
                                       std::to_string(rc));
}

}  // namespace

struct KdlPeer::Impl {
  Impl(const std::vector<KdlBodySpec>& bodies, const KDL::Vector& gravity)
      : chain(make_chain(bodies)),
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

KdlPeer::KdlPeer(const std::vector<KdlBodySpec>& bodies, const double gravity[3])
    : impl_(std::make_unique<Impl>(bodies, KDL::Vector(gravity[0], gravity[1], gravity[2]))) {}
KdlPeer::~KdlPeer() = default;
KdlPeer::KdlPeer(KdlPeer&&) noexcept = default;
KdlPeer& KdlPeer::operator=(KdlPeer&&) noexcept = default;

int KdlPeer::dof() const { return impl_->n; }

void KdlPeer::inverse_dynamics(const double* q, const double* qd, const double* qdd, double* tau) {
  Impl& d = *impl_;
  d.load(d.q, q);
  d.load(d.qd, qd);
  d.load(d.qdd, qdd);
  check(d.rne.CartToJnt(d.q, d.qd, d.qdd, d.f_ext, d.out), "ChainIdSolver_RNE::CartToJnt");
  d.store(d.out, tau);
}

void KdlPeer::mass_matrix(const double* q, double* M) {
  Impl& d = *impl_;
  d.load(d.q, q);
  check(d.dyn.JntToMass(d.q, d.H), "ChainDynParam::JntToMass");
  for (int j = 0; j < d.n; ++j)
    for (int i = 0; i < d.n; ++i) M[i + static_cast<std::size_t>(d.n) * j] = d.H(i, j);
}

void KdlPeer::coriolis(const double* q, const double* qd, double* c) {
  Impl& d = *impl_;
  d.load(d.q, q);
  d.load(d.qd, qd);
  check(d.dyn.JntToCoriolis(d.q, d.qd, d.out), "ChainDynParam::JntToCoriolis");
  d.store(d.out, c);
}

void KdlPeer::gravity(const double* q, double* g) {
  Impl& d = *impl_;
  d.load(d.q, q);
  check(d.dyn.JntToGravity(d.q, d.out), "ChainDynParam::JntToGravity");
  d.store(d.out, g);
}

void KdlPeer::load_states(int count, const double* q, const double* qd, const double* qdd) {
  Impl& d = *impl_;
  d.sq.assign(count, KDL::JntArray(d.n));
  d.sqd.assign(count, KDL::JntArray(d.n));
  d.sqdd.assign(count, KDL::JntArray(d.n));
  for (int k = 0; k < count; ++k) {
    const std::size_t off = static_cast<std::size_t>(k) * d.n;
    d.load(d.sq[k], q + off);
    d.load(d.sqd[k], qd + off);
    d.load(d.sqdd[k], qdd + off);
  }
}

int KdlPeer::num_states() const { return static_cast<int>(impl_->sq.size()); }

int KdlPeer::inverse_dynamics_state(int k) {
  Impl& d = *impl_;
  return d.rne.CartToJnt(d.sq[k], d.sqd[k], d.sqdd[k], d.f_ext, d.out);
}

int KdlPeer::mass_matrix_state(int k) { return impl_->dyn.JntToMass(impl_->sq[k], impl_->H); }

int KdlPeer::coriolis_state(int k) {
  Impl& d = *impl_;
  return d.dyn.JntToCoriolis(d.sq[k], d.sqd[k], d.out);
}

int KdlPeer::gravity_state(int k) { return impl_->dyn.JntToGravity(impl_->sq[k], impl_->out); }

const double* KdlPeer::result() const { return impl_->out.data.data(); }
const double* KdlPeer::mass_result() const { return impl_->H.data.data(); }

}  // namespace ardl::bench
