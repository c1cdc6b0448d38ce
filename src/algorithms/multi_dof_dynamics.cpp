// The recursive Newton-Euler, composite-rigid-body and articulated-body algorithms over joints
// with any number of coordinates (Featherstone 2008, §5.3, §6.2, §7.3): each joint contributes
// its motion subspace S_i (6 x nv_i, constant in body coordinates, so c_J = 0) and its
// coordinates at idx_v. Written with Eigen spatial types, for the models the fast passes (one
// coordinate per body) do not take.
#include "multi_dof_dynamics.hpp"

#include <cmath>
#include <string>

#include "ardl/core/errors.hpp"
#include "common.hpp"
#include "forward_dynamics_reference.hpp"

namespace ardl::detail {

namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Segment = Eigen::Map<const Eigen::VectorXd>;
using Block = MultiDofBody::Block;

/// The joint's nv_i entries of a velocity-sized array.
Segment segment(const JointModel& J, const double* x) { return Segment(x + J.idx_v(), J.nv()); }

/// X_i and S_i of every body into s.X and s.multi_dof[i].S.
void joint_transforms(const Model& model, Scratch& s, const double* q) {
  for (int i = 0; i < model.num_bodies(); ++i) {
    const JointModel& J = model.joint_model(i);
    s.X[i] = J.transform(q);
    s.multi_dof[i].S = J.subspace();
  }
}

/// Throws PhysicalConsistencyError unless D = S^T IA S (nv_i x nv_i) is positive definite with
/// every pivot of its Cholesky factor above kSingularRatio of the subtree's rigid-body inertia
/// along that coordinate (which bounds the articulated inertia from above), and returns D^-1.
/// Written out (at most 6 x 6): Eigen's triangular solves allocate their blocking space.
Block checked_inverse(const char* fn, const Model& model, int i, const Block& D,
                      const Block& rigid) {
  const Eigen::Index n = D.rows();
  const std::string& joint = model.bodies()[i].joint_name;
  Block L = Block::Zero(n, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    if (rigid(k, k) == 0.0)
      throw PhysicalConsistencyError(std::string(fn) + "(): M is singular: joint '" + joint +
                                     "' moves no mass (a massless subtree)");
    double pivot = D(k, k);
    for (Eigen::Index c = 0; c < k; ++c) pivot -= L(k, c) * L(k, c);
    if (!(pivot > kSingularRatio * rigid(k, k)))
      throw PhysicalConsistencyError(
          std::string(fn) + "(): M is singular to working precision along joint '" + joint +
          "' (coordinate " + std::to_string(k) + " of " + std::to_string(n) +
          "), or the inertial parameters are not physical");
    L(k, k) = std::sqrt(pivot);
    for (Eigen::Index r = k + 1; r < n; ++r) {
      double x = D(r, k);
      for (Eigen::Index c = 0; c < k; ++c) x -= L(r, c) * L(k, c);
      L(r, k) = x / L(k, k);
    }
  }
  // D^-1 = L^-T L^-1, column by column: forward then back substitution on e_j.
  Block inverse(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    double y[6];
    for (Eigen::Index r = 0; r < n; ++r) {
      double x = r == j ? 1.0 : 0.0;
      for (Eigen::Index c = 0; c < r; ++c) x -= L(r, c) * y[c];
      y[r] = x / L(r, r);
    }
    for (Eigen::Index r = n - 1; r >= 0; --r) {
      double x = y[r];
      for (Eigen::Index c = r + 1; c < n; ++c) x -= L(c, r) * inverse(c, j);
      inverse(r, j) = x / L(r, r);
    }
  }
  return inverse;
}

}  // namespace

void multi_dof_inverse_dynamics(const Model& model, Scratch& s, const double* q, const double* qd,
                                const double* qdd, const double* theta, bool with_gravity,
                                double* tau) {
  const int nb = model.num_bodies();
  const Motion a0 = with_gravity ? base_acceleration(model) : Motion{};
  joint_transforms(model, s, q);
  for (int i = 0; i < nb; ++i) {
    const JointModel& J = model.joint_model(i);
    const int p = model.parents()[i];
    const Motion vJ = qd ? J.velocity(qd) : Motion{};
    s.v[i] = p >= 0 ? s.X[i].apply(s.v[p]) + vJ : vJ;
    s.a[i] = s.X[i].apply(p >= 0 ? s.a[p] : a0) + cross(s.v[i], vJ);
    if (qdd) s.a[i] += Motion::from_vector(s.multi_dof[i].S * segment(J, qdd));
    const double* pi = theta + 10 * i;
    s.f[i] = inertia_times(pi, s.a[i]) + cross(s.v[i], inertia_times(pi, s.v[i]));
  }
  multi_dof_backward_pass(model, s, tau);
}

void multi_dof_backward_pass(const Model& model, Scratch& s, double* tau) {
  for (int i = model.num_bodies() - 1; i >= 0; --i) {
    const JointModel& J = model.joint_model(i);
    Eigen::Map<Eigen::VectorXd>(tau + J.idx_v(), J.nv()).noalias() =
        s.multi_dof[i].S.transpose() * s.f[i].vector();
    const int p = model.parents()[i];
    if (p >= 0) s.f[p] += s.X[i].apply_transpose(s.f[i]);
  }
}

void multi_dof_mass_matrix(const Model& model, Scratch& s, const double* q, const double* theta,
                           Eigen::Ref<Eigen::MatrixXd> M) {
  const int nb = model.num_bodies();
  joint_transforms(model, s, q);
  for (int i = 0; i < nb; ++i) s.IA[i] = spatial_inertia_matrix(Segment(theta + 10 * i, 10));
  // Leaves to root: IC_i is complete when body i is reached; its joint's columns of M are
  // S_j^T (X^T ... IC_i S_i) along the path to the root.
  for (int i = nb - 1; i >= 0; --i) {
    const JointModel& Ji = model.joint_model(i);
    MultiDofBody& bi = s.multi_dof[i];
    bi.F.noalias() = s.IA[i] * bi.S;
    M.block(Ji.idx_v(), Ji.idx_v(), Ji.nv(), Ji.nv()).noalias() = bi.S.transpose() * bi.F;
    for (int j = i; model.parents()[j] >= 0;) {
      forces_to_parent(s.X[j], bi.F);
      j = model.parents()[j];
      const JointModel& Jj = model.joint_model(j);
      auto Mji = M.block(Jj.idx_v(), Ji.idx_v(), Jj.nv(), Ji.nv());
      Mji.noalias() = s.multi_dof[j].S.transpose() * bi.F;
      M.block(Ji.idx_v(), Jj.idx_v(), Ji.nv(), Jj.nv()) = Mji.transpose();
    }
    const int p = model.parents()[i];
    if (p >= 0) add_symmetric_congruence(s.X[i], s.IA[i], s.IA[p]);
  }
  // Blocks of joints on different branches are zero.
  for (int i = 0; i < nb; ++i)
    for (int j = 0; j < i; ++j) {
      if (i < model.subtree_ends()[j]) continue;  // j is an ancestor of i
      const JointModel &Ji = model.joint_model(i), &Jj = model.joint_model(j);
      M.block(Ji.idx_v(), Jj.idx_v(), Ji.nv(), Jj.nv()).setZero();
      M.block(Jj.idx_v(), Ji.idx_v(), Jj.nv(), Ji.nv()).setZero();
    }
}

void multi_dof_forward_dynamics(const char* fn, const Model& model, Scratch& s, const double* q,
                                const double* qd, const double* tau, const double* theta,
                                double* qdd) {
  const int nb = model.num_bodies();
  joint_transforms(model, s, q);
  // Pass 1: velocities, velocity-product accelerations c_i (in s.a), bias forces p_i (in s.f).
  for (int i = 0; i < nb; ++i) {
    const JointModel& J = model.joint_model(i);
    const int p = model.parents()[i];
    const Motion vJ = J.velocity(qd);
    s.v[i] = p >= 0 ? s.X[i].apply(s.v[p]) + vJ : vJ;
    s.a[i] = cross(s.v[i], vJ);
    const double* pi = theta + 10 * i;
    s.IA[i] = spatial_inertia_matrix(Segment(pi, 10));
    s.multi_dof[i].composite = s.IA[i];
    s.f[i] = cross(s.v[i], inertia_times(pi, s.v[i]));
  }
  // Pass 2: articulated inertias and bias forces, leaves to root.
  for (int i = nb - 1; i >= 0; --i) {
    const JointModel& J = model.joint_model(i);
    MultiDofBody& b = s.multi_dof[i];
    b.F.noalias() = s.IA[i] * b.S;  // U_i
    // Every temporary is written out with its fixed maximum size: Eigen's nested products of
    // dynamic-size factors allocate.
    Block D(J.nv(), J.nv()), rigid(J.nv(), J.nv());
    D.noalias() = b.S.transpose() * b.F;
    JointSubspace CS(6, J.nv());
    CS.noalias() = b.composite * b.S;
    rigid.noalias() = b.S.transpose() * CS;
    b.D_inverse = checked_inverse(fn, model, i, D, rigid);
    b.u = segment(J, tau);
    b.u.noalias() -= b.S.transpose() * s.f[i].vector();
    const int p = model.parents()[i];
    if (p < 0) continue;
    JointSubspace UD(6, J.nv());  // U_i D_i^-1
    UD.noalias() = b.F * b.D_inverse;
    Matrix6d Ia = s.IA[i];
    Ia.noalias() -= UD * b.F.transpose();
    Vector6d pa = s.f[i].vector();
    pa.noalias() += Ia * s.a[i].vector();
    pa.noalias() += UD * b.u;
    add_symmetric_congruence(s.X[i], Ia, s.IA[p]);
    add_symmetric_congruence(s.X[i], b.composite, s.multi_dof[p].composite);
    s.f[p] += s.X[i].apply_transpose(Force::from_vector(pa));
  }
  // Pass 3: accelerations, root to leaves.
  const Motion a0 = base_acceleration(model);
  for (int i = 0; i < nb; ++i) {
    const JointModel& J = model.joint_model(i);
    const MultiDofBody& b = s.multi_dof[i];
    const int p = model.parents()[i];
    const Motion a = s.X[i].apply(p >= 0 ? s.a[p] : a0) + s.a[i];
    auto qddi = Eigen::Map<Eigen::VectorXd>(qdd + J.idx_v(), J.nv());
    MultiDofBody::Coordinates r = b.u;
    r.noalias() -= b.F.transpose() * a.vector();
    qddi.noalias() = b.D_inverse * r;
    s.a[i] = a + Motion::from_vector(b.S * qddi);
  }
}

}  // namespace ardl::detail
