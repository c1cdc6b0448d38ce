// The Gaussian-mixture residual learner of a semi-parametric model, kept consistent with the
// parametric estimate by the affine component transform (docs/algorithms.md §9.3).
#pragma once

#include <functional>
#include <string>

#include "ardl/learning/incremental_gaussian_mixture.hpp"
#include "ardl/learning/residual_model.hpp"

namespace ardl::learning {

/// h = Y(x) dtheta (size outputs) and G = dh/dx at x (outputs x inputs) for the parameter step
/// dtheta (size parameters): supplied by the robot (from RNEA derivatives) or, in tests, by a
/// synthetic model.
using ParametricCorrection =
    std::function<void(const VectorRef& x, const VectorRef& dtheta, Eigen::Ref<Eigen::VectorXd> h,
                       Eigen::Ref<Eigen::MatrixXd> G)>;

/// Settings of SemiParametricGaussianMixture beyond the mixture's own.
struct SemiParametricGaussianMixtureOptions {
  /// Transform the components when theta moves (true, the default); false skips the transform,
  /// so past targets keep the theta they were computed with.
  bool consistency = true;
};

/// An IncrementalGaussianMixture over z = [x; tau - Y theta]: per learn(x, tau, Y, theta,
/// dtheta), when dtheta != 0 (and consistency is on) every component j is mapped by
/// y -> y - h(mu_x,j) - G_j (x - mu_x,j), with h and G_j from the ParametricCorrection at the
/// component's input mean, and then the mixture learns z = [x; tau - Y theta]. The map is exact
/// where Y(x) dtheta is affine in x (linear in qdd, quadratic in qd: only the q-dependence is
/// linearised). predict() is the mixture's regression. No running data statistics are kept
/// (C_ini comes from the fixed range), so there is nothing else to transform.
///
/// Cost per step: predict O(K (n D + n^3)), learn O(K D^2), transform O(K n D^2) plus K calls of
/// the correction (K components, n outputs, D = inputs + outputs). No allocation in predict()
/// and learn() (beyond what the correction does).
class SemiParametricGaussianMixture : public ResidualModel {
 public:
  /// The mixture with `options`, for `parameters` parametric parameters, corrected by
  /// `correction`.
  /// @throws as IncrementalGaussianMixture(options); InvalidArgumentError for parameters < 0 or
  ///         an empty correction while consistency is on.
  SemiParametricGaussianMixture(const IncrementalGaussianMixtureOptions& options, int parameters,
                                ParametricCorrection correction,
                                const SemiParametricGaussianMixtureOptions& semi_parametric = {});

  /// "gaussian_mixture".
  std::string name() const override { return "gaussian_mixture"; }
  /// Size of x.
  int inputs() const override { return mixture_.inputs(); }
  /// Size of the output.
  int outputs() const override { return mixture_.outputs(); }
  /// Size of theta.
  int parameters() const override { return parameters_; }

  /// The mixture's regression at x (size inputs()) into y (size outputs()). No allocation.
  /// @throws DimensionError for wrong sizes, NonFiniteError for NaN or infinity.
  void predict(const VectorRef& x, Eigen::Ref<Eigen::VectorXd> y) override;

  /// The transform by dtheta (skipped when dtheta = 0 or consistency is off), then the mixture's
  /// learning step on [x; tau - Y theta]. No allocation beyond the correction's.
  /// @throws DimensionError for wrong sizes (x: inputs(), tau: outputs(), Y: outputs() x
  ///         parameters(), theta and dtheta: parameters()), NonFiniteError for NaN or infinity
  ///         (also in the correction's h or G).
  void learn(const VectorRef& x, const VectorRef& tau, const MatrixRef& Y, const VectorRef& theta,
             const VectorRef& dtheta) override;

  /// The empty mixture.
  void reset() override { mixture_.reset(); }

  /// The mixture's bytes and this model's scratch.
  std::size_t memory_bytes() const override;

  /// The mixture (read-only).
  const IncrementalGaussianMixture& mixture() const { return mixture_; }
  /// The mixture, e.g. for a warm start with IncrementalGaussianMixture::insert().
  IncrementalGaussianMixture& mixture() { return mixture_; }
  /// The options beyond the mixture's.
  const SemiParametricGaussianMixtureOptions& semi_parametric_options() const { return semi_; }

 private:
  IncrementalGaussianMixture mixture_;
  int parameters_;
  ParametricCorrection correction_;
  SemiParametricGaussianMixtureOptions semi_;
  Eigen::VectorXd z_, h_;
  Eigen::MatrixXd G_;
};

}  // namespace ardl::learning
