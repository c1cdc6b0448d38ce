// Articulated-body algorithm (Featherstone 2008, §7.3) in three passes. The first and the last
// (velocities and accelerations) compute X, v and a with the kernels inverse_dynamics() uses
// (kernels/joint_motion.hpp), so that the solution satisfies inverse dynamics to rounding. The middle one (articulated inertias,
// leaves to root) works on plain scalars: IA is symmetric (one triangle is computed), an
// axis-aligned joint's U = IA S is a column of IA and D = S^T IA S one of its entries,
// IA - U U^T / D has a zero row and column there, and the congruence X^T A X with the parent is
// taken in two steps, the rotation (for an axis-aligned joint without rotated placement, a 2-D
// rotation of index pairs about the axis) and the shift by the translation.
//
// When an articulated inertia D_i is small against the bound of what its children removed (see
// the reference), the reference implementation (forward_dynamics_reference.cpp) runs instead and
// decides whether M is singular, as it computes the same quantities.
//
// A floating root carrying single-coordinate subtrees (Model::floating_base_subtree()) runs the
// same passes on the subtree, hanging from the moving root, with the root's 6 x 6 articulated
// inertia solved by Cholesky; other models with multi-coordinate joints, or a root whose pivots
// are too small to trust, take the textbook pass (multi_dof_dynamics.cpp).
#include <Eigen/Cholesky>

#include "../workspace/workspace_results.hpp"
#include "ardl/algorithms/dynamics.hpp"
#include "../kernels/joint_motion.hpp"
#include "common.hpp"
#include "multi_dof_dynamics.hpp"
#include "forward_dynamics_reference.hpp"

namespace ardl {

namespace detail {

namespace {

/// Index of entry (i, j) of a symmetric 6 x 6 matrix in its lower triangle by rows.
constexpr int L(int i, int j) { return i >= j ? i * (i + 1) / 2 + j : j * (j + 1) / 2 + i; }

/// y += X^T f (body coordinates to parent coordinates) for a force f.
template <int kKind>
__attribute__((always_inline)) inline void add_force_to_parent(const ArticulatedBody& B,
                                                               const double* f, double* y) {
  using J = JointKind<kKind>;
  double n[3] = {f[0], f[1], f[2]}, l[3] = {f[3], f[4], f[5]};
  if (J::kRevolute && !B.rotates) {
    const double c = B.cos_q, s = B.sin_q;
    const double n1 = c * n[J::k1] - s * n[J::k2], n2 = c * n[J::k2] + s * n[J::k1];
    const double l1 = c * l[J::k1] - s * l[J::k2], l2 = c * l[J::k2] + s * l[J::k1];
    n[J::k1] = n1, n[J::k2] = n2, l[J::k1] = l1, l[J::k2] = l2;
  }
  if (J::kOther || B.rotates) {
    const double* E = B.E;
    const double n2[3] = {E[0] * n[0] + E[3] * n[1] + E[6] * n[2],
                          E[1] * n[0] + E[4] * n[1] + E[7] * n[2],
                          E[2] * n[0] + E[5] * n[1] + E[8] * n[2]};
    const double l2[3] = {E[0] * l[0] + E[3] * l[1] + E[6] * l[2],
                          E[1] * l[0] + E[4] * l[1] + E[7] * l[2],
                          E[2] * l[0] + E[5] * l[1] + E[8] * l[2]};
    for (int e = 0; e < 3; ++e) n[e] = n2[e], l[e] = l2[e];
  }
  const double* r = B.r;
  y[0] += n[0] + (r[1] * l[2] - r[2] * l[1]);
  y[1] += n[1] + (r[2] * l[0] - r[0] * l[2]);
  y[2] += n[2] + (r[0] * l[1] - r[1] * l[0]);
  y[3] += l[0], y[4] += l[1], y[5] += l[2];
}

/// P += X^T M X for the symmetric M (both triangles filled; M is overwritten), P its lower triangle.
template <int kKind>
__attribute__((always_inline)) inline void add_congruence_to_parent(const ArticulatedBody& B,
                                                                    double (&M)[6][6], double* P) {
  using J = JointKind<kKind>;
  if (J::kRevolute && !B.rotates) {
    // Q M Q^T with Q = diag(R, R), R the rotation by q about e_k: rows, then columns.
    const double c = B.cos_q, s = B.sin_q;
#pragma GCC unroll 6
    for (int n = 0; n < 6; ++n)
#pragma GCC unroll 2
      for (int o = 0; o < 6; o += 3) {
        const double a = M[o + J::k1][n], b = M[o + J::k2][n];
        M[o + J::k1][n] = c * a - s * b;
        M[o + J::k2][n] = s * a + c * b;
      }
#pragma GCC unroll 6
    for (int m = 0; m < 6; ++m)
#pragma GCC unroll 2
      for (int o = 0; o < 6; o += 3) {
        const double a = M[m][o + J::k1], b = M[m][o + J::k2];
        M[m][o + J::k1] = c * a - s * b;
        M[m][o + J::k2] = s * a + c * b;
      }
#pragma GCC unroll 6
    for (int i = 0; i < 6; ++i)
#pragma GCC unroll 6
      for (int j = 0; j < i; ++j) M[j][i] = M[i][j];
  }
  if (J::kOther || B.rotates) {
    // E^T B E for the blocks (0, 0), (1, 0), (1, 1).
    const double* E = B.E;
#pragma GCC unroll 3
    for (int blk = 0; blk < 3; ++blk) {
      const int ro = blk == 0 ? 0 : 3, co = blk == 2 ? 3 : 0;
      double T[3][3], R[3][3];
#pragma GCC unroll 3
      for (int a = 0; a < 3; ++a)
#pragma GCC unroll 3
        for (int j = 0; j < 3; ++j)
          T[a][j] = M[ro + a][co] * E[j] + M[ro + a][co + 1] * E[3 + j] + M[ro + a][co + 2] * E[6 + j];
#pragma GCC unroll 3
      for (int i = 0; i < 3; ++i)
#pragma GCC unroll 3
        for (int j = 0; j < 3; ++j) R[i][j] = E[i] * T[0][j] + E[3 + i] * T[1][j] + E[6 + i] * T[2][j];
#pragma GCC unroll 3
      for (int i = 0; i < 3; ++i)
#pragma GCC unroll 3
        for (int j = 0; j < 3; ++j)
          if (blk == 1 || j <= i) M[ro + i][co + j] = R[i][j], M[co + j][ro + i] = R[i][j];
    }
  }
  // The shift by r: A21' = A21 - A22 [r]x, A11' = A11 + [r]x A21 - A21'^T [r]x, A22' = A22.
  const double* r = B.r;
  double A21[3][3];  // (linear row i, angular column j) after the shift
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) {
    const double* row = M[3 + i] + 3;  // A22 row i; (row x r)_j
    A21[i][0] = M[3 + i][0] - (row[1] * r[2] - row[2] * r[1]);
    A21[i][1] = M[3 + i][1] - (row[2] * r[0] - row[0] * r[2]);
    A21[i][2] = M[3 + i][2] - (row[0] * r[1] - row[1] * r[0]);
  }
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i)
#pragma GCC unroll 3
    for (int j = 0; j <= i; ++j) {
      // ([r]x A21)_ij = (r x A21[:, j])_i, (A21'^T [r]x)_ij = (A21'[:, i] x r)_j.
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double rA = r[i1] * M[3 + i2][j] - r[i2] * M[3 + i1][j];
      const double Ar = A21[j1][i] * r[j2] - A21[j2][i] * r[j1];
      P[L(i, j)] += M[i][j] + rA - Ar;
    }
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) {
#pragma GCC unroll 3
    for (int j = 0; j < 3; ++j) P[L(3 + i, j)] += A21[i][j];
#pragma GCC unroll 3
    for (int j = 0; j <= i; ++j) P[L(3 + i, 3 + j)] += M[3 + i][3 + j];
  }
}

/// Pass 1 for one body: its transform X (s.X) and S (s.S), velocity (s.v), velocity-product
/// acceleration c, bias force and rigid-body inertia. X and v come from the kernels that
/// inverse_dynamics() computes them with (kernels/joint_motion.hpp), to the last bit, so that the
/// solution satisfies it to rounding (with other roundings of X, v or a, a 203-joint chain's
/// torque residual |ID(FD(tau)) - tau| grows by two orders of magnitude).
/// The rigid-body inertia [Ibar, [h]x; [h]x^T, m 1] of the parameters pi, lower triangle.
inline void rigid_inertia(const double* pi, double* A) {
  const double m = pi[0], h[3] = {pi[1], pi[2], pi[3]};
  A[L(0, 0)] = pi[4], A[L(1, 0)] = pi[5], A[L(1, 1)] = pi[6];
  A[L(2, 0)] = pi[7], A[L(2, 1)] = pi[8], A[L(2, 2)] = pi[9];
  A[L(3, 0)] = 0.0, A[L(3, 1)] = h[2], A[L(3, 2)] = -h[1];
  A[L(4, 0)] = -h[2], A[L(4, 1)] = 0.0, A[L(4, 2)] = h[0];
  A[L(5, 0)] = h[1], A[L(5, 1)] = -h[0], A[L(5, 2)] = 0.0;
  A[L(3, 3)] = m, A[L(4, 3)] = 0.0, A[L(4, 4)] = m, A[L(5, 3)] = 0.0, A[L(5, 4)] = 0.0, A[L(5, 5)] = m;
}

/// `base_v`: the velocity of the base the model's roots hang from (zero for a fixed base).
template <int kKind>
__attribute__((always_inline)) inline void forward_body(const JointModel& J, int parent,
                                                        ArticulatedBody& B, Scratch& s, int i,
                                                        const double* q, double qd,
                                                        const double* pi, const double* base_v) {
  set_joint_transform(J, kKind, s.sines, i, q, s.X[i]);
  s.S[i] = J.motion_subspace();
  const JointFrame F = joint_frame(J, kKind, s.X[i]);
  double vp[6], v[6];
  if (parent >= 0) {
    to_array6(s.v[parent], vp);
  } else {
    for (int e = 0; e < 6; ++e) vp[e] = base_v[e];
  }
  velocity_step<kKind>(J, F, vp, qd, v);
  from_array6(v, s.v[i]);
  velocity_product<kKind>(J, v, qd, B.c);
  const Force p = cross(s.v[i], inertia_times(pi, s.v[i]));
  for (int e = 0; e < 3; ++e) B.pA[e] = p.angular[e], B.pA[3 + e] = p.linear[e];
  rigid_inertia(pi, B.IA);
  B.D_removed = 0.0;
}

/// Squared norms of the angular and linear parts of a body's S.
inline void subspace_norms(const ArticulatedBody& B, double& Sa2, double& Sl2) {
  if (B.kind < 3) {
    Sa2 = 1.0, Sl2 = 0.0;
  } else if (B.kind < kGeneral) {
    Sa2 = 0.0, Sl2 = 1.0;
  } else {
    Sa2 = B.S[0] * B.S[0] + B.S[1] * B.S[1] + B.S[2] * B.S[2];
    Sl2 = B.S[3] * B.S[3] + B.S[4] * B.S[4] + B.S[5] * B.S[5];
  }
}

/// Pass 2 for one body: D, u and, with a parent, the articulated inertia and bias force it passes
/// on. False where D is too small to trust (the reference decides).
template <int kKind>
__attribute__((always_inline)) inline bool backward_body(ArticulatedBody& B, ArticulatedBody* P,
                                                         double tau) {
  using J = JointKind<kKind>;
  const double* A = B.IA;
  double U[6];  // IA S
  double D, u;
  if constexpr (J::kAligned) {
    for (int e = 0; e < 6; ++e) U[e] = B.sign * A[L(e, J::kJ)];
    D = A[L(J::kJ, J::kJ)];
    u = tau - B.sign * B.pA[J::kJ];
  } else {
    const double* S = B.S;
    for (int e = 0; e < 6; ++e) {
      U[e] = 0.0;
      for (int o = 0; o < 6; ++o) U[e] += A[L(e, o)] * S[o];
    }
    D = 0.0, u = tau;
    for (int e = 0; e < 6; ++e) D += S[e] * U[e], u -= S[e] * B.pA[e];
  }
  B.D = D, B.u = u;
  if (!(D > kSingularRatio * (D + B.D_removed))) return false;
  if (P == nullptr) return true;
  const double inverse_D = 1.0 / D;
  double Sa2, Sl2;
  subspace_norms(*P, Sa2, Sl2);
  const double r2 = B.r[0] * B.r[0] + B.r[1] * B.r[1] + B.r[2] * B.r[2];
  const double Ua2 = U[0] * U[0] + U[1] * U[1] + U[2] * U[2];
  const double Ul2 = U[3] * U[3] + U[4] * U[4] + U[5] * U[5];
  P->D_removed += (2.0 * Ua2 * Sa2 + 4.0 * Ul2 * (Sl2 + r2 * Sa2)) * inverse_D;
  // Ia = IA - U U^T / D (zero row and column kJ for an axis-aligned joint).
  double M[6][6];
  double Ud[6];
  for (int e = 0; e < 6; ++e) Ud[e] = U[e] * inverse_D;
#pragma GCC unroll 6
  for (int i = 0; i < 6; ++i)
#pragma GCC unroll 6
    for (int j = 0; j <= i; ++j) {
      const double x = J::kAligned && (i == J::kJ || j == J::kJ) ? 0.0 : A[L(i, j)] - Ud[i] * U[j];
      M[i][j] = x, M[j][i] = x;
    }
  // pa = pA + Ia c + U u / D.
  double pa[6];
  const double* c = B.c;
  const double uD = u * inverse_D;
#pragma GCC unroll 6
  for (int i = 0; i < 6; ++i) {
    double x = B.pA[i] + U[i] * uD;
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
      // c is zero at kJ and at 3 + k (revolute) or in its angular part (prismatic).
      const bool zero = J::kAligned && (j == J::kJ || j == 3 + J::k || (!J::kRevolute && j < 3));
      if (!zero && !(J::kAligned && i == J::kJ)) x += M[i][j] * c[j];
    }
    pa[i] = x;
  }
  add_congruence_to_parent<kKind>(B, M, P->IA);
  add_force_to_parent<kKind>(B, pa, P->pA);
  return true;
}

/// Pass 3 for one body: a = X a_parent + v x S qd, qdd = (u - U . a) / D, a += S qdd (into s.a),
/// by the kernels inverse_dynamics() computes a with (c is computed again there, as the kernel
/// computes it).
template <int kKind>
__attribute__((always_inline)) inline double acceleration_body(const JointModel& J,
                                                               const ArticulatedBody& B, Scratch& s,
                                                               int i, const double* a_parent,
                                                               double qd) {
  using K = JointKind<kKind>;
  const JointFrame F = joint_frame(J, kKind, s.X[i]);
  double v[6], a[6];
  to_array6(s.v[i], v);
  bias_acceleration_step<kKind>(J, F, a_parent, v, qd, a);
  const double* A = B.IA;
  double U[6];  // IA S
  if constexpr (K::kAligned) {
    for (int e = 0; e < 6; ++e) U[e] = B.sign * A[L(e, K::kJ)];
  } else {
    for (int e = 0; e < 6; ++e) {
      U[e] = 0.0;
      for (int o = 0; o < 6; ++o) U[e] += A[L(e, o)] * B.S[o];
    }
  }
  const double Ua =
      (U[0] * a[0] + U[1] * a[1] + U[2] * a[2]) + (U[3] * a[3] + U[4] * a[4] + U[5] * a[5]);
  const double qdd = (B.u - Ua) / B.D;
  add_joint_acceleration<kKind>(J, qdd, a);
  from_array6(a, s.a[i]);
  return qdd;
}

/// Passes 1 and 2 on a model whose roots hang from a base moving with `base_v`; what the roots
/// pass on is added to `base` (nullptr: a fixed base). False where an articulated inertia is
/// too small to trust.
/// Inlined into both callers: the fixed base's zero base_v then folds away as before.
__attribute__((always_inline)) inline bool articulated_inertias(
    const Model& model, Scratch& s, const double* q, const double* qd, const double* tau,
    const double* theta, const double* base_v, ArticulatedBody* base) {
  const auto& bodies = model.bodies();
  const int nb = model.num_bodies();
  ArticulatedBody* body = s.articulated.body.data();
  // Pass 1: transforms, velocities, c, bias forces, rigid-body inertias.
  compute_joint_sines(model, s.sines, q);
  for (int i = 0; i < nb; ++i) {
    const JointModel& J = model.joint_model(i);
    ArticulatedBody& B = body[i];
    const bool prismatic = !J.rotational();
    const int k = static_cast<int>(J.alignment());
    B.parent = bodies[i].parent;
    B.v_index = J.idx_v();
    B.kind = joint_kind(J);
    B.sign = J.axis_sign();
#define ARDL_ABA_FORWARD(K) \
  forward_body<K>(J, B.parent, B, s, i, q, qd[J.idx_v()], theta + 10 * i, base_v)
    ARDL_JOINT_KIND_DISPATCH(B.kind, ARDL_ABA_FORWARD)
#undef ARDL_ABA_FORWARD
    const Transform& X = s.X[i];
    for (int e = 0; e < 3; ++e) B.r[e] = X.translation[e];
    // A rotated placement or a general axis: E = the whole rotation of X. Otherwise E is the
    // joint's own rotation, R^T with R the rotation by sign q about e_k (or 1, prismatic).
    B.rotates = B.kind == kGeneral || J.placement_rotates();
    if (B.rotates) {
      for (int e = 0; e < 9; ++e) B.E[e] = X.rotation(e / 3, e % 3);
    } else if (!prismatic) {
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      B.cos_q = X.rotation(k1, k1);
      B.sin_q = X.rotation(k1, k2);  // sign sin q
    }
    if (B.kind == kGeneral)
      for (int e = 0; e < 3; ++e) B.S[e] = s.S[i].angular[e], B.S[3 + e] = s.S[i].linear[e];
  }
  // Pass 2: articulated inertias and bias forces, leaves to root.
  for (int i = nb - 1; i >= 0; --i) {
    ArticulatedBody& B = body[i];
    ArticulatedBody* parent = B.parent >= 0 ? &body[B.parent] : base;
    const double t = tau[B.v_index];
    bool ok = true;
#define ARDL_ABA_BACKWARD(K) ok = backward_body<K>(B, parent, t)
    ARDL_JOINT_KIND_DISPATCH(B.kind, ARDL_ABA_BACKWARD)
#undef ARDL_ABA_BACKWARD
    if (!ok) return false;
  }
  return true;
}

/// Pass 3: accelerations, root to leaves, the roots' parent accelerating with `a0`.
__attribute__((always_inline)) inline void articulated_accelerations(const Model& model, Scratch& s,
                                                                     const double* qd,
                                                                     const double* a0, double* qdd) {
  const int nb = model.num_bodies();
  const ArticulatedBody* body = s.articulated.body.data();
  for (int i = 0; i < nb; ++i) {
    const ArticulatedBody& B = body[i];
    const JointModel& J = model.joint_model(i);
    double a_parent[6];
    if (B.parent >= 0) {
      to_array6(s.a[B.parent], a_parent);
    } else {
      for (int e = 0; e < 6; ++e) a_parent[e] = a0[e];
    }
    double qddi = 0.0;
#define ARDL_ABA_ACCELERATION(K) qddi = acceleration_body<K>(J, B, s, i, a_parent, qd[B.v_index])
    ARDL_JOINT_KIND_DISPATCH(B.kind, ARDL_ABA_ACCELERATION)
#undef ARDL_ABA_ACCELERATION
    qdd[B.v_index] = qddi;
  }
}

/// The fast pass; false (qdd unfinished) where an articulated inertia is too small to trust.
bool articulated_body_fast(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd,
                           const VectorRef& tau, const VectorRef& theta,
                           Eigen::Ref<Eigen::VectorXd> qdd) {
  const double at_rest[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  if (!articulated_inertias(model, s, q.data(), qd.data(), tau.data(), theta.data(), at_rest, nullptr))
    return false;
  double a0[6];
  to_array6(base_acceleration(model), a0);
  articulated_accelerations(model, s, qd.data(), a0, qdd.data());
  return true;
}

/// A floating root carrying single-coordinate subtrees (Model::floating_base_subtree()): the
/// passes above on the subtree, its roots hanging from the root body moving with v_0 = qd[0..5];
/// the root's articulated inertia IA_0 (its own plus what the subtree passes on) and bias p_0
/// give a_0 = IA_0^-1 (tau_0 - p_0) (S = 1, c = 0, and the world's acceleration -g enters
/// through qdd_0 = a_0 - X_0 a_world); then the subtree's accelerations from a_0. False where an
/// articulated inertia is too small to trust (the textbook pass decides).
bool floating_base_articulated_body(const Model& model, Scratch& s, const VectorRef& q,
                                    const VectorRef& qd, const VectorRef& tau,
                                    const VectorRef& theta, Eigen::Ref<Eigen::VectorXd> qdd) {
  const Model& sub = *model.floating_base_subtree();
  ArticulatedBody root;
  root.kind = 0;  // S's norms for the subtree's bound on what it removes from IA_0
  root.D_removed = 0.0;
  rigid_inertia(theta.data(), root.IA);
  const Motion v0 = Motion::from_vector(qd.head<6>());
  const Force p0 = cross(v0, inertia_times(theta.data(), v0));
  for (int e = 0; e < 3; ++e) root.pA[e] = p0.angular[e], root.pA[3 + e] = p0.linear[e];
  double base_v[6];
  to_array6(v0, base_v);
  if (!articulated_inertias(sub, s, q.data() + 7, qd.data() + 6, tau.data() + 6, theta.data() + 10,
                            base_v, &root))
    return false;
  Eigen::Matrix<double, 6, 6> IA;
  Eigen::Matrix<double, 6, 1> u;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j <= i; ++j) IA(i, j) = IA(j, i) = root.IA[L(i, j)];
    u[i] = tau[i] - root.pA[i];
  }
  const Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(IA);
  if (llt.info() != Eigen::Success) return false;
  for (int k = 0; k < 6; ++k) {  // pivots against the diagonal they come from
    const double pivot = llt.matrixLLT()(k, k);
    if (!(pivot * pivot > kSingularRatio * IA(k, k))) return false;
  }
  const Eigen::Matrix<double, 6, 1> a0 = llt.solve(u);
  const Motion world_a = model.joint_model(0).transform(q.data()).apply(base_acceleration(model));
  const Eigen::Matrix<double, 6, 1> qdd0 = a0 - world_a.vector();
  for (int e = 0; e < 6; ++e) qdd[e] = qdd0[e];
  articulated_accelerations(sub, s, qd.data() + 6, a0.data(), qdd.data() + 6);
  return true;
}

#undef ARDL_ABA_DISPATCH

}  // namespace

}  // namespace detail

namespace {

/// forward_dynamics_into() with the checks naming `fn`.
void checked_forward_dynamics(const char* fn, const Model& model, Workspace& ws, const VectorRef& q,
                              const VectorRef& qd, const VectorRef& tau, const VectorRef& theta,
                              Eigen::Ref<Eigen::VectorXd> qdd) {
  detail::check_workspace_any_joints(fn, model, ws);
  detail::check_q(fn, q, model, ws);
  detail::check_v(fn, "qd", qd, model, ws);
  detail::check_v(fn, "tau", tau, model, ws);
  detail::check_theta(fn, theta, model, ws);
  detail::check_output(fn, "qdd", qdd.size(), 1, model.nv(), 1, model);
  auto& s = ws.scratch();
  if (model.floating_base_subtree() && detail::floating_base_articulated_body(model, s, q, qd, tau, theta, qdd))
    return;
  if (model.has_multi_dof_joints())
    return detail::multi_dof_forward_dynamics(fn, model, s, q.data(), qd.data(), tau.data(),
                                              theta.data(), qdd.data());
  if (!detail::articulated_body_fast(model, s, q, qd, tau, theta, qdd))
    detail::forward_dynamics_reference(fn, model, s, q, qd, tau, theta, qdd);
}

}  // namespace

void forward_dynamics_into(const Model& model, Workspace& ws, const VectorRef& q,
                           const VectorRef& qd, const VectorRef& tau, const VectorRef& theta,
                           Eigen::Ref<Eigen::VectorXd> qdd) {
  checked_forward_dynamics("forward_dynamics_into", model, ws, q, qd, tau, theta, qdd);
}

const Eigen::VectorXd& forward_dynamics(const Model& model, Workspace& ws, const VectorRef& q,
                                        const VectorRef& qd, const VectorRef& tau,
                                        const VectorRef& theta) {
  checked_forward_dynamics("forward_dynamics", model, ws, q, qd, tau, theta, detail::results(ws).qdd);
  return ws.qdd();
}

const Eigen::VectorXd& forward_dynamics(const Model& model, Workspace& ws, const VectorRef& q,
                                        const VectorRef& qd, const VectorRef& tau) {
  return forward_dynamics(model, ws, q, qd, tau, model.parameters());
}

void forward_dynamics_into(const Model& model, Workspace& ws, const VectorRef& q,
                           const VectorRef& qd, const VectorRef& tau,
                           Eigen::Ref<Eigen::VectorXd> qdd) {
  checked_forward_dynamics("forward_dynamics_into", model, ws, q, qd, tau, model.parameters(), qdd);
}

}  // namespace ardl
