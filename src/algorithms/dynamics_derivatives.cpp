// Analytical derivatives of the recursive Newton-Euler algorithm with respect to q and qd
// (Carpentier & Mansard 2018), in base coordinates (docs/algorithms.md §3.5).
//
// In base coordinates a change of q_k moves only the bodies of subtree(k), by the twist S_k:
// every vector attached to such a body changes by S_k x (S_k x* for forces), its inertia by
// S_k x* I - I S_k x, while the velocity v_p and acceleration a_p of k's parent p stay. With
// u_k = S_k x v_p and w_k = u_k x v_p - S_k x a_p (the same for all bodies of subtree(k)):
//   d v_i / d q_k = S_k x v_i - u_k,          d a_i / d q_k = S_k x a_i + w_k - u_k x v_i,
//   d v_i / d qd_k = S_k,                     d a_i / d qd_k = S_k x v_i - 2 u_k,
// and, with P_i = v_i x* I_i - I_i v_i x + (I_i v_i) bar x* (so that the change of
// f_i = I_i a_i + v_i x* I_i v_i under a change dv of v_i with I_i (dv x v_i) removed is P_i dv),
//   d f_i / d q_k = S_k x* f_i + I_i w_k - P_i u_k,   d f_i / d qd_k = P_i S_k - 2 I_i u_k.
// Summed over subtree(j) with the composites IC_j = sum I_i, PC_j = sum P_i, F_j = sum f_i, and
// tau_j = S_j . F_j (the change of S_j cancels the S_k x* F_j term when k is j or an ancestor):
//   k = j or an ancestor of j:  d tau_j / d q_k  = (IC_j S_j) . w_k - (PC_j^T S_j) . u_k,
//                               d tau_j / d qd_k = (PC_j^T S_j) . S_k - 2 (IC_j S_j) . u_k,
//                               M_jk             = (IC_j S_j) . S_k;
//   k a descendant of j:        d tau_j / d q_k  = S_j . (S_k x* F_k + IC_k w_k - PC_k u_k),
//                               d tau_j / d qd_k = S_j . (PC_k S_k - 2 IC_k u_k),
//                               M_jk             = S_j . (IC_k S_k).
// One forward pass (v, a, u, w, f, P), one backward pass (the composites and the four vectors
// per joint), then O(1) per pair of a joint and an ancestor. Bodies are numbered depth-first
// (Model), so subtree(k) is the index range [k, last_k], and v_index is the body index.
#include "ardl/algorithms/dynamics_derivatives.hpp"

#include <algorithm>
#include <cmath>

#include "common.hpp"

namespace ardl {

namespace detail {
namespace {

/// The 6 x 6 matrix of the spatial inertia with parameters pi (Motion -> Force).
Matrix6d inertia_matrix(const double* pi) {
  Matrix6d I;
  const Eigen::Matrix3d H = skew(Eigen::Vector3d(pi[1], pi[2], pi[3]));
  I.topLeftCorner<3, 3>() << pi[4], pi[5], pi[7], pi[5], pi[6], pi[8], pi[7], pi[8], pi[9];
  I.topRightCorner<3, 3>() = H;
  I.bottomLeftCorner<3, 3>() = -H;
  I.bottomRightCorner<3, 3>() = pi[0] * Eigen::Matrix3d::Identity();
  return I;
}

/// P = v x* I - I v x + (I v) bar x* for v = [w; vl], h = I v = [n; fl]. Since v x = -(v x*)^T
/// and I is symmetric, P = A + A^T + h bar x* with A = (v x*) I, and
/// h bar x* = [-n x, -fl x; -fl x, 0].
Matrix6d coriolis_body_matrix(const double* pi, const Motion& v, const Force& h) {
  Matrix6d crf = Matrix6d::Zero();
  const Eigen::Matrix3d Sw = skew(v.angular);
  crf.topLeftCorner<3, 3>() = Sw;
  crf.topRightCorner<3, 3>() = skew(v.linear);
  crf.bottomRightCorner<3, 3>() = Sw;
  Matrix6d A;
  A.noalias() = crf * inertia_matrix(pi);
  Matrix6d P = A + A.transpose();
  const Eigen::Matrix3d Fl = skew(h.linear);
  P.topLeftCorner<3, 3>() -= skew(h.angular);
  P.topRightCorner<3, 3>() -= Fl;
  P.bottomLeftCorner<3, 3>() -= Fl;
  return P;
}

using Vector6d = Eigen::Matrix<double, 6, 1>;

inline Vector6d as_vector(const Motion& m) { return m.vector(); }
inline Vector6d as_vector(const Force& f) { return f.vector(); }
inline Motion motion_row(const Eigen::Matrix<double, Eigen::Dynamic, 6>& A, int i) {
  return {A.row(i).head<3>().transpose(), A.row(i).tail<3>().transpose()};
}
template <class V>
inline void set_row(Eigen::Matrix<double, Eigen::Dynamic, 6>& A, int i, const V& x) {
  A.row(i) << x.angular.transpose(), x.linear.transpose();
}

/// The passes and the entries. M (when not null) receives M(q; theta).
void rnea_derivatives(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& qdd, const double* theta, Eigen::Ref<Eigen::MatrixXd> dq,
                      Eigen::Ref<Eigen::MatrixXd> dqd, Eigen::Ref<Eigen::MatrixXd>* M) {
  const auto& bodies = model.bodies();
  const int nb = model.num_bodies();
  DerivativeScratch& d = s.derivatives;
  const Motion a0 = base_acceleration(model);
  double* IC = s.composite.data();

  // Forward pass: kinematics, body forces and P_i in base coordinates.
  for (int i = 0; i < nb; ++i) {
    const Body& b = bodies[i];
    const int p = b.parent;
    s.X[i] = joint_transform(b, q[b.q_index]);
    s.Xw[i] = p >= 0 ? s.X[i] * s.Xw[p] : s.X[i];
    const Motion S = s.Xw[i].apply_inverse(motion_subspace(b));
    const Motion vp = p >= 0 ? d.v[p] : Motion{};
    const Motion& ap = p >= 0 ? d.a[p] : a0;
    const double qdi = qd[b.v_index];
    d.v[i] = vp + S * qdi;
    d.a[i] = ap + S * qdd[b.v_index] + cross(d.v[i], S) * qdi;
    const Motion u = cross(S, vp);
    const Motion w = cross(u, vp) - cross(S, ap);
    set_row(d.S, i, S);
    set_row(d.U, i, u);
    set_row(d.W, i, w);
    double* pw = IC + 10 * i;
    inertia_to_parent(s.Xw[i], theta + 10 * i, pw);
    const Force h = inertia_times(pw, d.v[i]);
    s.f[i] = inertia_times(pw, d.a[i]) + cross(d.v[i], h);
    d.P[i] = coriolis_body_matrix(pw, d.v[i], h);
    d.last[i] = i;
  }

  // Backward pass: composites, and per joint IC S, PC^T S and the two descendant vectors.
  for (int j = nb - 1; j >= 0; --j) {
    const double* ic = IC + 10 * j;
    const Matrix6d& PC = d.P[j];
    const Motion S = motion_row(d.S, j), u = motion_row(d.U, j), w = motion_row(d.W, j);
    const Vector6d Sv = S.vector(), uv = u.vector();
    set_row(d.R1, j, inertia_times(ic, S));
    d.R2.row(j) = (PC.transpose() * Sv).transpose();
    const Force Dk = cross(S, s.f[j]) + inertia_times(ic, w) - Force::from_vector(PC * uv);
    set_row(d.D, j, Dk);
    const Force Ek = Force::from_vector(PC * Sv) - inertia_times(ic, u) * 2.0;
    set_row(d.E, j, Ek);
    const int p = bodies[j].parent;
    if (p >= 0) {
      for (int c = 0; c < 10; ++c) IC[10 * p + c] += ic[c];
      d.P[p] += PC;
      s.f[p] += s.f[j];
      d.last[p] = std::max(d.last[p], d.last[j]);
    }
  }

  // Entries, column by column: rows of subtree(k), then the ancestors of k.
  dq.setZero();
  dqd.setZero();
  if (M) M->setZero();
  const double* R1[6];
  const double* R2[6];
  const double* Sc[6];
  for (int c = 0; c < 6; ++c) {
    R1[c] = d.R1.col(c).data();
    R2[c] = d.R2.col(c).data();
    Sc[c] = d.S.col(c).data();
  }
  bool prefix_chain = true;  // the ancestors of k are exactly 0 .. k-1
  for (int k = 0; k < nb; ++k) {
    prefix_chain = prefix_chain && bodies[k].parent == k - 1;
    double w[6], u[6], u2[6], sk[6], Dk[6], Ek[6], R1k[6];
    for (int c = 0; c < 6; ++c) {
      w[c] = d.W(k, c);
      u[c] = d.U(k, c);
      u2[c] = 2.0 * u[c];
      sk[c] = d.S(k, c);
      Dk[c] = d.D(k, c);
      Ek[c] = d.E(k, c);
      R1k[c] = d.R1(k, c);
    }
    double* cq = dq.col(k).data();
    double* cqd = dqd.col(k).data();
    double* cm = M ? M->col(k).data() : nullptr;
    const int last = d.last[k];
    for (int j = k; j <= last; ++j) {
      double a = 0, b = 0;
      for (int c = 0; c < 6; ++c) {
        a += R1[c][j] * w[c] - R2[c][j] * u[c];
        b += R2[c][j] * sk[c] - R1[c][j] * u2[c];
      }
      cq[j] = a;
      cqd[j] = b;
    }
    if (cm) {
      for (int j = k; j <= last; ++j) {
        double m = 0;
        for (int c = 0; c < 6; ++c) m += R1[c][j] * sk[c];
        cm[j] = m;
      }
    }
    if (prefix_chain) {
      for (int j = 0; j < k; ++j) {
        double a = 0, b = 0;
        for (int c = 0; c < 6; ++c) {
          a += Sc[c][j] * Dk[c];
          b += Sc[c][j] * Ek[c];
        }
        cq[j] = a;
        cqd[j] = b;
      }
      if (cm) {
        for (int j = 0; j < k; ++j) {
          double m = 0;
          for (int c = 0; c < 6; ++c) m += Sc[c][j] * R1k[c];
          cm[j] = m;
        }
      }
    } else {
      for (int j = bodies[k].parent; j >= 0; j = bodies[j].parent) {
        double a = 0, b = 0, m = 0;
        for (int c = 0; c < 6; ++c) {
          a += Sc[c][j] * Dk[c];
          b += Sc[c][j] * Ek[c];
          m += Sc[c][j] * R1k[c];
        }
        cq[j] = a;
        cqd[j] = b;
        if (cm) cm[j] = m;
      }
    }
  }
}

/// The argument checks both entry points share (theta is checked by the caller).
void check_state_and_outputs(const char* fn, const Model& model, Workspace& ws, const VectorRef& q,
                             const VectorRef& qd, const VectorRef& qdd,
                             const Eigen::Ref<Eigen::MatrixXd>& dq,
                             const Eigen::Ref<Eigen::MatrixXd>& dqd) {
  check_workspace(fn, model, ws);
  check_q(fn, q, model, ws);
  check_v(fn, "qd", qd, model, ws);
  check_v(fn, "qdd", qdd, model, ws);
  check_output(fn, "dtau_dq", dq.rows(), dq.cols(), model.nv(), model.nv(), model);
  check_output(fn, "dtau_dqd", dqd.rows(), dqd.cols(), model.nv(), model.nv(), model);
}

}  // namespace
}  // namespace detail

void inverse_dynamics_derivatives(const Model& model, Workspace& ws, const VectorRef& q,
                                  const VectorRef& qd, const VectorRef& qdd, const VectorRef& theta,
                                  Eigen::Ref<Eigen::MatrixXd> dtau_dq,
                                  Eigen::Ref<Eigen::MatrixXd> dtau_dqd) {
  const char* fn = "inverse_dynamics_derivatives";
  detail::check_state_and_outputs(fn, model, ws, q, qd, qdd, dtau_dq, dtau_dqd);
  detail::check_theta(fn, theta, model, ws);
  detail::rnea_derivatives(model, ws.scratch(), q, qd, qdd, theta.data(), dtau_dq, dtau_dqd, nullptr);
}

void inverse_dynamics_derivatives(const Model& model, Workspace& ws, const VectorRef& q,
                                  const VectorRef& qd, const VectorRef& qdd,
                                  Eigen::Ref<Eigen::MatrixXd> dtau_dq,
                                  Eigen::Ref<Eigen::MatrixXd> dtau_dqd) {
  inverse_dynamics_derivatives(model, ws, q, qd, qdd, model.parameters(), dtau_dq, dtau_dqd);
}

void regressor_times_derivatives(const Model& model, Workspace& ws, const ParameterLayout& layout,
                                 const VectorRef& q, const VectorRef& qd, const VectorRef& qdd,
                                 const VectorRef& theta, Eigen::Ref<Eigen::MatrixXd> dtau_dq,
                                 Eigen::Ref<Eigen::MatrixXd> dtau_dqd,
                                 Eigen::Ref<Eigen::MatrixXd> dtau_dqdd) {
  const char* fn = "regressor_times_derivatives";
  detail::check_workspace(fn, model, ws);
  if (!layout.fits(model))
    throw DimensionError(std::string(fn) + "(): the parameter layout was made for another model "
                         "than \"" + model.name() + "\"");
  detail::check_state_and_outputs(fn, model, ws, q, qd, qdd, dtau_dq, dtau_dqd);
  detail::check_output(fn, "dtau_dqdd", dtau_dqdd.rows(), dtau_dqdd.cols(), model.nv(), model.nv(),
                       model);
  detail::check_arg(fn, "theta", theta, layout.size(), "layout.size()", model, ws);
  detail::rnea_derivatives(model, ws.scratch(), q, qd, qdd, theta.data(), dtau_dq, dtau_dqd,
                           &dtau_dqdd);
  if (layout.per_joint() == 0) return;
  for (int j = 0; j < model.nv(); ++j) {
    const int v = model.body(j).v_index;
    if (int c = layout.joint_column(j, "Fv"); c >= 0) dtau_dqd(v, v) += theta[c];
    if (int c = layout.joint_column(j, "Fc"); c >= 0) {
      const double width = layout.coulomb_width(j), t = std::tanh(qd[v] / width);
      dtau_dqd(v, v) += theta[c] * (1.0 - t * t) / width;
    }
    if (int c = layout.joint_column(j, "Ia"); c >= 0) dtau_dqdd(v, v) += theta[c];
  }
}

}  // namespace ardl
