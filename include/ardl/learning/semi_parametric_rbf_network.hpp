// The RBF network as the residual learner of a semi-parametric model, with the exact
// consistency transform of [ARDL] eqs. 11-14 (docs/algorithms.md §8).
#pragma once

#include <cstddef>
#include <string>

#include <Eigen/Core>

#include "ardl/learning/rbf_network.hpp"
#include "ardl/learning/residual_model.hpp"

namespace ardl::learning {

/// An RbfNetwork learning f = tau - Y theta, with the sensitivity D = dW/dtheta
/// (outputs x k x parameters) that keeps W consistent with theta. One learn() is, with
/// Theta = Theta(x):
/// @code{.unparsed}
///   W += D x_3 dtheta                 (consistency, eq. 12; W[a,b] += sum_j D[a,b,j] dtheta[j])
///   f  = tau - Y theta;  e = f - W Theta
///   g  = RLS gain of RbfNetwork (u = P Theta, sigma = rho + Theta^T u, g = u / sigma; P update)
///   W += e g^T
///   E  = -Y - D x_2 Theta             (E[a,j] = -Y[a,j] - sum_b D[a,b,j] Theta[b])
///   D += E (outer) g                  (D[a,b,j] += E[a,j] g[b]; eq. 14, discrete)
/// @endcode
/// RLS is linear in its targets and its gain depends on the activations only, so W(theta) =
/// W(theta_0) + D (theta - theta_0) exactly: after the transform W is the network that learning
/// the whole history with the targets tau_s - Y_s theta (the current theta) gives. Eq. 13 (an
/// element-wise inverse of Theta) is not used.
///
/// The dense step reads the stored P (k(k+1)/2 doubles) and D (n k p doubles) once each and
/// writes them once per update_batch steps: the rank-one terms of P and D are held back and
/// folded in during the pass that reads them (exact up to rounding). Both contractions of D
/// (with dtheta and with Theta) share one pass. With activation_threshold > 0 the gain, the W
/// update and the D update are restricted to the active basis functions (RbfNetwork), the
/// transform and E still use all of D, so the transform stays exact for that learner.
///
/// predict() and learn() do not allocate.
class SemiParametricRbfNetwork : public ResidualModel {
 public:
  /// The network of `options` with D = 0, for a parametric part of `parameters` entries;
  /// `consistency` false leaves out the transform W += D dtheta in learn() (to show its effect).
  /// @throws as RbfNetwork; InvalidArgumentError for parameters < 1.
  SemiParametricRbfNetwork(const RbfNetworkOptions& options, int parameters, bool consistency = true);

  /// "rbf_network".
  std::string name() const override { return "rbf_network"; }
  /// Size of the input x.
  int inputs() const override { return network_.inputs(); }
  /// Size of the output.
  int outputs() const override { return network_.outputs(); }
  /// Size of theta.
  int parameters() const override { return parameters_; }

  /// y = W Theta(x). No allocation.
  /// @throws DimensionError for wrong sizes, NonFiniteError for a non-finite x.
  void predict(const VectorRef& x, Eigen::Ref<Eigen::VectorXd> y) override;
  /// The step above (x size inputs(), tau size outputs(), Y outputs() x parameters(), theta and
  /// dtheta size parameters()). No allocation.
  /// @throws DimensionError for wrong sizes, NonFiniteError for NaN or infinity.
  void learn(const VectorRef& x, const VectorRef& tau, const MatrixRef& Y, const VectorRef& theta,
             const VectorRef& dtheta) override;
  /// The transform alone: W += D x_3 dtheta (size parameters()), whatever consistency().
  /// No allocation.
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or infinity.
  void apply_parameter_change(const VectorRef& dtheta);

  /// W = 0, P = p0 1, D = 0. No allocation.
  void reset() override;
  /// Bytes of the network (RbfNetwork::memory_bytes()), D, its pending terms and the scratch.
  std::size_t memory_bytes() const override;

  /// Whether learn() applies the transform.
  bool consistency() const { return consistency_; }
  /// The weights W (outputs() x k).
  const Eigen::MatrixXd& weights() const { return network_.weights(); }
  /// D[output] = dW[output, :]/dtheta (k x parameters()), with the pending terms folded in
  /// (allocates: for inspection).
  /// @throws InvalidArgumentError for an output outside [0, outputs()).
  Eigen::MatrixXd sensitivity(int output) const;
  /// The network (its gain, activations, width).
  const RbfNetwork& network() const { return network_; }

 private:
  RbfNetwork network_;
  int parameters_;
  bool consistency_;
  int k_, n_;
  Eigen::MatrixXd D_;          // p x (n k): block a (columns a k .. a k + k - 1) is D[a]^T
  Eigen::MatrixXd pending_g_;  // k x update_batch
  Eigen::MatrixXd pending_e_;  // p x (n update_batch): block a holds E[a, :]^T of each term
  int pending_ = 0;
  // Scratch of a step.
  Eigen::MatrixXd M_;          // p x n: D x_2 Theta
  Eigen::VectorXd f_, row_, g_dot_theta_, e_dot_dtheta_;

  void check_step(const VectorRef& x, const VectorRef& tau, const MatrixRef& Y, const VectorRef& theta,
                  const VectorRef& dtheta) const;
  // One pass over D: W += D dtheta (when `transform`), M = D x_2 theta (when `contract`),
  // folding the pending terms in first when the batch is full.
  void pass_over_d(const VectorRef& dtheta, bool transform, bool contract);
};

}  // namespace ardl::learning
