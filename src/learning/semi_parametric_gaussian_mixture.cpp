#include "ardl/learning/semi_parametric_gaussian_mixture.hpp"

#include <utility>

#include "learning_checks.hpp"

namespace ardl::learning {

namespace {
constexpr const char* kWho = "SemiParametricGaussianMixture";
}  // namespace

SemiParametricGaussianMixture::SemiParametricGaussianMixture(
    const IncrementalGaussianMixtureOptions& options, int parameters, ParametricCorrection correction,
    const SemiParametricGaussianMixtureOptions& semi_parametric)
    : mixture_(options), parameters_(parameters), correction_(std::move(correction)),
      semi_(semi_parametric) {
  if (parameters < 0)
    detail::throw_invalid(kWho, "parameters is " + std::to_string(parameters) + ", expected non-negative");
  if (semi_.consistency && !correction_)
    detail::throw_invalid(kWho, "correction is empty while options.consistency is on");
  z_ = Eigen::VectorXd::Zero(mixture_.dimension());
  h_ = Eigen::VectorXd::Zero(mixture_.outputs());
  G_ = Eigen::MatrixXd::Zero(mixture_.outputs(), mixture_.inputs());
}

void SemiParametricGaussianMixture::predict(const VectorRef& x, Eigen::Ref<Eigen::VectorXd> y) {
  mixture_.predict(x, y);
}

void SemiParametricGaussianMixture::learn(const VectorRef& x, const VectorRef& tau, const MatrixRef& Y,
                                          const VectorRef& theta, const VectorRef& dtheta) {
  constexpr const char* who = "SemiParametricGaussianMixture::learn";
  const int nx = mixture_.inputs(), ny = mixture_.outputs();
  detail::check_size(who, "x", x, nx);
  detail::check_size(who, "tau", tau, ny);
  detail::check_size(who, "Y", Y, ny, parameters_);
  detail::check_size(who, "theta", theta, parameters_);
  detail::check_size(who, "dtheta", dtheta, parameters_);
  detail::check_finite(who, "x", x);
  detail::check_finite(who, "tau", tau);
  detail::check_finite(who, "Y", Y);
  detail::check_finite(who, "theta", theta);
  detail::check_finite(who, "dtheta", dtheta);
  if (semi_.consistency && !(dtheta.array() == 0.0).all()) {
    for (int j = 0; j < mixture_.components(); ++j) {
      correction_(mixture_.mean(j).head(nx), dtheta, h_, G_);
      mixture_.transform(j, h_, G_);
    }
  }
  z_.head(nx) = x;
  z_.tail(ny) = tau;
  z_.tail(ny).noalias() -= Y * theta;
  mixture_.learn(z_);
}

std::size_t SemiParametricGaussianMixture::memory_bytes() const {
  return mixture_.memory_bytes() + sizeof(*this) - sizeof(mixture_) +
         (z_.size() + h_.size() + G_.size()) * sizeof(double);
}

}  // namespace ardl::learning
