#include "rnea_passes.hpp"
#include "multi_dof_dynamics.hpp"

#include "../kernels/inertia_products.hpp"
#include "../kernels/joint_motion.hpp"

namespace ardl::detail {

namespace {

/// The motions a body passes to its children: velocity v, reference velocity w, reference
/// acceleration alpha and virtual velocity u.
struct SlotineLiMotion {
  double v[6], w[6], a[6], u[6];
};

/// Forward step of a body (see slotine_li_pass): x from the parent's motion xp; the body force
/// into f when pi is given, the ten transpose-product entries into r when with_u.
template <int kKind>
__attribute__((always_inline)) inline void slotine_li_body(const JointModel& J, const JointFrame& F,
                                                           double qd, double qd_r, double qdd_r,
                                                           double si, const double* pi, bool with_u,
                                                           const SlotineLiMotion& xp,
                                                           SlotineLiMotion& x, double* f, double* r) {
  velocity_step<kKind>(J, F, xp.v, qd, x.v);
  velocity_step<kKind>(J, F, xp.w, qd_r, x.w);
  bias_acceleration_step<kKind>(J, F, xp.a, x.v, qd_r, x.a);
  add_joint_acceleration<kKind>(J, qdd_r, x.a);
  // t = alpha - v x w / 2: I t is the force's part that is linear in the inertia's action.
  double vw[6], t[6];
  motion_cross(x.v, x.w, vw);
  for (int e = 0; e < 6; ++e) t[e] = x.a[e] - 0.5 * vw[e];
  if (pi != nullptr) {
    double Iw[6], Iv[6], vIw[6], wIv[6];
    inertia_times(pi, t, f);
    inertia_times(pi, x.w, Iw);
    inertia_times(pi, x.v, Iv);
    force_cross(x.v, Iw, vIw);
    force_cross(x.w, Iv, wIv);
    for (int e = 0; e < 6; ++e) f[e] += 0.5 * (vIw[e] + wIv[e]);
  }
  if (with_u) {
    // u . f = u . I t - ((v x u) . I w + (w x u) . I v) / 2, by u . (v x* g) = -(v x u) . g.
    velocity_step<kKind>(J, F, xp.u, si, x.u);
    double vu[6], wu[6];
    motion_cross(x.v, x.u, vu);
    motion_cross(x.w, x.u, wu);
    for (int e = 0; e < 10; ++e) r[e] = 0.0;
    add_inertia_transpose(t, x.u, 1.0, r);
    add_inertia_transpose(x.w, vu, -0.5, r);
    add_inertia_transpose(x.v, wu, -0.5, r);
  }
}

}  // namespace

void slotine_li_pass(const Model& model, Scratch& s, const double* q, const double* qd,
                     const double* qd_r, const double* qdd_r, const double* theta,
                     double* tau, const double* sv, double* ys) {
  if (model.has_multi_dof_joints())
    return multi_dof_slotine_li(model, s, q, qd, qd_r, qdd_r, theta, tau, sv, ys);
  const int nb = model.num_bodies();
  const auto& parents = model.parents();
  const bool chain = model.is_chain();
  const bool with_u = sv != nullptr;
  compute_joint_sines(model, s.sines, q);
  // The base: at rest, accelerating by -a_g in place of gravity.
  SlotineLiMotion base{};
  for (int e = 0; e < 3; ++e) base.a[3 + e] = -model.gravity()[e];
  SlotineLiMotion x = base;  // the last body's motion
  for (int i = 0; i < nb; ++i) {
    const JointModel& J = model.joint_model(i);
    const int kind = joint_kind(J);
    const int p = parents[i];
    SlotineLiMotion xp;
    if (p == i - 1) {
      xp = x;
    } else if (p < 0) {
      xp = base;
    } else {
      to_array6(s.v[p], xp.v), to_array6(s.w[p], xp.w), to_array6(s.a[p], xp.a);
      if (with_u) to_array6(s.Sd[p], xp.u);
    }
    set_joint_transform(J, kind, s.sines, i, q, s.X[i]);
    const JointFrame F = joint_frame(J, kind, s.X[i]);
    const int v = J.idx_v();
    const double* pi = theta != nullptr ? theta + 10 * i : nullptr;
    const double si = with_u ? sv[v] : 0.0;
    double f[6];
    double* r = with_u ? ys + 10 * i : nullptr;
#define ARDL_SLOTINE_LI_FORWARD(K) \
  slotine_li_body<K>(J, F, qd[v], qd_r[v], qdd_r[v], si, pi, with_u, xp, x, f, r)
    ARDL_JOINT_KIND_DISPATCH(kind, ARDL_SLOTINE_LI_FORWARD)
#undef ARDL_SLOTINE_LI_FORWARD
    if (pi != nullptr) from_array6(f, s.f[i]);
    if (!chain) {
      from_array6(x.v, s.v[i]), from_array6(x.w, s.w[i]), from_array6(x.a, s.a[i]);
      if (with_u) from_array6(x.u, s.Sd[i]);
    }
  }
  if (theta != nullptr) rnea_backward_pass(model, s, tau);
}

void rnea_backward_pass(const Model& model, Scratch& s, double* tau, double* base_force) {
  const auto& parents = model.parents();
  // The force of a body numbered right after its parent is carried to it in registers.
  double carry[6] = {};
  bool carried = false;
  for (int i = model.num_bodies() - 1; i >= 0; --i) {
    const JointModel& J = model.joint_model(i);
    const int kind = joint_kind(J);
    const int p = parents[i];
    double f[6];
    to_array6(s.f[i], f);
    if (carried)
      for (int e = 0; e < 6; ++e) f[e] += carry[e];
    const JointFrame F = joint_frame(J, kind, s.X[i]);
    double t = 0.0, y[6];
#define ARDL_RNEA_BACKWARD(K) \
  t = joint_torque<K>(J, f);  \
  if (p >= 0 || base_force) transform_force_transpose<K>(F, f, y)
    ARDL_JOINT_KIND_DISPATCH(kind, ARDL_RNEA_BACKWARD)
#undef ARDL_RNEA_BACKWARD
    tau[J.idx_v()] = t;
    if (p < 0 && base_force)
      for (int e = 0; e < 6; ++e) base_force[e] += y[e];
    carried = p >= 0 && p == i - 1;
    if (carried) {
      for (int e = 0; e < 6; ++e) carry[e] = y[e];
    } else if (p >= 0) {
      Force& fp = s.f[p];
      for (int e = 0; e < 3; ++e) fp.angular[e] += y[e], fp.linear[e] += y[3 + e];
    }
  }
}

}  // namespace ardl::detail
