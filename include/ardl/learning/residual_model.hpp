// The non-parametric half of a semi-parametric model tau ~ Y_b(x) theta + f(x): a learner of the
// residual f that stays consistent with the parametric estimate theta (docs/algorithms.md §8-9).
#pragma once

#include <cstddef>
#include <string>

#include <Eigen/Core>

namespace ardl::learning {

/// A read-only view of a double column vector (binds vectors, segments and columns without a copy).
using VectorRef = Eigen::Ref<const Eigen::VectorXd>;
/// A read-only view of a double matrix (binds matrices and blocks without a copy).
using MatrixRef = Eigen::Ref<const Eigen::MatrixXd>;

/// The residual learner of a semi-parametric model: it learns f(x) = tau - Y_b(x) theta online
/// and, when the parametric estimate theta moves by dtheta, corrects itself so that it stays the
/// model it would be had every past target been computed with the current theta (the consistency
/// transform: exact for the RBF network, first order for the Gaussian mixture).
///
/// The input is x = [q; qd; qdd] (inputs() = 3 nv), the output a joint torque (outputs() = nv).
/// predict() and learn() do not allocate.
class ResidualModel {
 public:
  virtual ~ResidualModel() = default;

  /// A short name for logs and tables ("rbf_network", "gaussian_mixture").
  virtual std::string name() const = 0;
  /// Size of the input x.
  virtual int inputs() const = 0;
  /// Size of the output (the torque residual).
  virtual int outputs() const = 0;
  /// Size of theta (the parametric part's base parameters).
  virtual int parameters() const = 0;

  /// The residual predicted at x (size inputs()), written into y (size outputs()).
  /// @throws DimensionError for wrong sizes.
  virtual void predict(const VectorRef& x, Eigen::Ref<Eigen::VectorXd> y) = 0;

  /// One learning step: the parametric estimate has just moved from theta - dtheta to theta
  /// (consistency transform first), then the sample (x, tau) is learned with the target
  /// tau - Y theta, where Y (outputs() x parameters()) is the base regressor at x.
  /// @throws DimensionError for wrong sizes.
  virtual void learn(const VectorRef& x, const VectorRef& tau, const MatrixRef& Y,
                     const VectorRef& theta, const VectorRef& dtheta) = 0;

  /// Back to the untrained model.
  virtual void reset() = 0;

  /// Bytes of the model's state and scratch (what grows with its size settings).
  virtual std::size_t memory_bytes() const = 0;
};

}  // namespace ardl::learning
