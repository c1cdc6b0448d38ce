// The reference implementation of the articulated-body algorithm (Featherstone 2008, §7.3) with
// Eigen spatial types and one 6 x 6 articulated inertia per body, which the tests compare the fast
// one (forward_dynamics.cpp) with entry by entry. It also decides, when the fast pass finds an
// articulated inertia too small to trust, whether M is singular (and throws). Internal.
#include "forward_dynamics_reference.hpp"

#include <cstdio>
#include <string>

#include "../core/format_number.hpp"
#include "../spatial/matrix6.hpp"
#include "ardl/core/errors.hpp"
#include "common.hpp"

namespace ardl::detail {

namespace {

/// The inertia about joint i before its children's joint motions were projected out of their
/// articulated inertias: D_i + sum over children c of (U_c . X_c S_i)^2 / D_c.
double inertia_before_projection(const Model& model, const Scratch& s, int i) {
  double before = s.D[i];
  for (const int c : model.bodies()[i].children) {
    const double along = dot(s.X[c].apply(s.S[i]), s.U[c]);
    before += along * along / s.D[c];
  }
  return before;
}

/// Throws PhysicalConsistencyError if the articulated inertia D_i about joint i is not above
/// kSingularRatio of the inertia before projection (M singular to working precision) or is
/// clearly negative (parameters no body can have).
[[gnu::noinline]] void check_not_singular(const char* fn, const Model& model, const Scratch& s,
                                          int i) {
  const double D = s.D[i], before = inertia_before_projection(model, s, i);
  if (D > kSingularRatio * before) return;
  const std::string head = std::string(fn) + "(): ", joint = model.bodies()[i].joint_name;
  if (D < 0.0 && -D > kSingularRatio * before)
    throw PhysicalConsistencyError(head + "the articulated inertia about joint '" + joint + "' is " +
                                   format_number(D) +
                                   ", negative (the inertial parameters are not physical)");
  if (before == 0.0)
    throw PhysicalConsistencyError(head + "M is singular: joint '" + joint +
                                   "' moves no mass (a massless subtree)");
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.2g", D / before);
  throw PhysicalConsistencyError(
      head + "M is singular to working precision along joint '" + joint +
      "': its articulated inertia is " + ratio + " of the inertia about it (" +
      format_number(before) +
      "); another joint moves the same bodies about the same line, or the bodies it carries "
      "have no inertia about it");
}

}  // namespace

void forward_dynamics_reference(const char* fn, const Model& model, Scratch& s, const VectorRef& q,
                                const VectorRef& qd, const VectorRef& tau, const VectorRef& theta,
                                Eigen::Ref<Eigen::VectorXd> qdd) {
  const auto& bodies = model.bodies();
  const int nb = model.num_bodies();
  // Pass 1: velocities, velocity-product accelerations c_i (in s.a), bias forces p_i (in s.f).
  compute_joint_sines(model, s.sines, q.data());
  for (int i = 0; i < nb; ++i) {
    const Body& b = bodies[i];
    const JointModel& J = model.joint_model(i);
    s.X[i] = joint_transform(J, s.sines, i, q.data());
    s.S[i] = J.motion_subspace();
    const Motion vJ = s.S[i] * qd[J.idx_v()];
    const int p = b.parent;
    s.v[i] = p >= 0 ? s.X[i].apply(s.v[p]) + vJ : vJ;
    s.a[i] = cross(s.v[i], vJ);
    const double* pi = theta.data() + 10 * i;
    s.IA[i] = spatial_inertia_matrix(theta.segment<10>(10 * i));
    s.f[i] = cross(s.v[i], inertia_times(pi, s.v[i]));
  }
  // Pass 2: articulated inertias and bias forces, leaves to root. D_i = S_i^T IA_i S_i is what
  // is left of the inertia about joint i once each child's own joint motion is projected out;
  // the ratio of D_i to the inertia before those projections measures how far M is from
  // singular along joint i (0 for a massless subtree or for two joints that move the same
  // bodies about one line). Below kSingularRatio rounding dominates D_i and the solution would
  // be noise: inertia_before_projection() decides, called only when D_i is small against
  // D_i + D_removed[i], an upper bound of that inertia that costs a few multiply-adds per body.
  for (int i = 0; i < nb; ++i) s.D_removed[i] = 0.0;
  for (int i = nb - 1; i >= 0; --i) {
    s.U[i] = times(s.IA[i], s.S[i]);
    s.D[i] = dot(s.S[i], s.U[i]);
    if (!(s.D[i] > kSingularRatio * (s.D[i] + s.D_removed[i])))
      check_not_singular(fn, model, s, i);
    s.u[i] = tau[model.joint_model(i).idx_v()] - dot(s.S[i], s.f[i]);
    const int p = bodies[i].parent;
    if (p < 0) continue;
    const double inverse_D = 1.0 / s.D[i];
    // Child i removes (U_i . X_i S_p)^2 / D_i from the inertia about joint p; with
    // |X_i S_p|_angular = |S_p,angular| and |X_i S_p|_linear <= |S_p,linear| + |r_i| |S_p,angular|,
    // (a + b)^2 <= 2 a^2 + 2 b^2 bounds it.
    const double Sa2 = s.S[p].angular.squaredNorm(), Sl2 = s.S[p].linear.squaredNorm();
    const double r2 = s.X[i].translation.squaredNorm();
    s.D_removed[p] += (2.0 * s.U[i].angular.squaredNorm() * Sa2 +
                       4.0 * s.U[i].linear.squaredNorm() * (Sl2 + r2 * Sa2)) * inverse_D;
    const Eigen::Matrix<double, 6, 1> U = s.U[i].vector();
    const Matrix6d Ia = s.IA[i] - (U * inverse_D) * U.transpose();
    const Force pa = s.f[i] + times(Ia, s.a[i]) + s.U[i] * (s.u[i] * inverse_D);
    add_symmetric_congruence(s.X[i], Ia, s.IA[p]);
    s.f[p] += s.X[i].apply_transpose(pa);
  }
  // Pass 3: accelerations, root to leaves.
  const Motion a0 = base_acceleration(model);
  for (int i = 0; i < nb; ++i) {
    const int p = bodies[i].parent;
    const Motion a = s.X[i].apply(p >= 0 ? s.a[p] : a0) + s.a[i];
    const double qddi = (s.u[i] - dot(a, s.U[i])) / s.D[i];
    qdd[model.joint_model(i).idx_v()] = qddi;
    s.a[i] = a + s.S[i] * qddi;
  }
}

}  // namespace ardl::detail
