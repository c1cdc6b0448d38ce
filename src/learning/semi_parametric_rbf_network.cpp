#include "ardl/learning/semi_parametric_rbf_network.hpp"

#include <algorithm>
#include <string>

#include "ardl/core/errors.hpp"

namespace ardl::learning {
namespace {

std::string size_text(Eigen::Index n) { return std::to_string(static_cast<long long>(n)); }

void check_vector(const char* function, const char* name, const VectorRef& v, Eigen::Index size) {
  if (v.size() != size) {
    throw DimensionError(std::string("SemiParametricRbfNetwork::") + function + ": " + name +
                         " must have size " + size_text(size) + ", got " + size_text(v.size()));
  }
  if (!v.allFinite()) {
    throw NonFiniteError(std::string("SemiParametricRbfNetwork::") + function + ": " + name + " is not finite");
  }
}

// Columns of D visited together: one block of D[a]^T (p x 128 doubles) stays in L1/L2 while it is
// updated and contracted twice.
constexpr int kBlock = 128;

}  // namespace

SemiParametricRbfNetwork::SemiParametricRbfNetwork(const RbfNetworkOptions& options, int parameters,
                                                   bool consistency)
    : network_(options), parameters_(parameters), consistency_(consistency) {
  if (parameters < 1) {
    throw InvalidArgumentError("SemiParametricRbfNetwork: parameters must be >= 1, got " +
                               std::to_string(parameters));
  }
  k_ = network_.basis_count();
  n_ = network_.outputs();
  const int m = options.update_batch;
  D_.resize(parameters, static_cast<Eigen::Index>(n_) * k_);
  pending_g_.resize(k_, m);
  pending_e_.resize(parameters, static_cast<Eigen::Index>(n_) * m);
  M_.resize(parameters, n_);
  f_.resize(n_);
  row_.resize(k_);
  g_dot_theta_.resize(m);
  e_dot_dtheta_.resize(m);
  reset();
}

void SemiParametricRbfNetwork::reset() {
  network_.reset();
  D_.setZero();
  pending_g_.setZero();
  pending_e_.setZero();
  pending_ = 0;
}

std::size_t SemiParametricRbfNetwork::memory_bytes() const {
  return network_.memory_bytes() +
         sizeof(double) * static_cast<std::size_t>(D_.size() + pending_g_.size() + pending_e_.size() +
                                                   M_.size() + f_.size() + row_.size() + g_dot_theta_.size() +
                                                   e_dot_dtheta_.size()) +
         sizeof(*this) - sizeof(RbfNetwork);
}

Eigen::MatrixXd SemiParametricRbfNetwork::sensitivity(int output) const {
  if (output < 0 || output >= n_) {
    throw InvalidArgumentError("SemiParametricRbfNetwork::sensitivity: output must be in [0, " +
                               std::to_string(n_) + "), got " + std::to_string(output));
  }
  const int m = network_.options().update_batch;
  Eigen::MatrixXd d = D_.middleCols(static_cast<Eigen::Index>(output) * k_, k_).transpose();
  d.noalias() += pending_g_.leftCols(pending_) *
                 pending_e_.middleCols(static_cast<Eigen::Index>(output) * m, pending_).transpose();
  return d;
}

void SemiParametricRbfNetwork::predict(const VectorRef& x, Eigen::Ref<Eigen::VectorXd> y) {
  network_.predict(x, y);
}

void SemiParametricRbfNetwork::pass_over_d(const VectorRef& dtheta, bool transform, bool contract) {
  const int m = network_.options().update_batch;
  const Eigen::VectorXd& theta = network_.theta_;
  Eigen::MatrixXd& W = network_.W_;
  const bool fold = pending_ == m;
  if (contract) M_.setZero();
  for (int a = 0; a < n_; ++a) {
    const Eigen::Index base = static_cast<Eigen::Index>(a) * k_;
    const auto E_a = pending_e_.middleCols(static_cast<Eigen::Index>(a) * m, m);
    for (int b0 = 0; b0 < k_; b0 += kBlock) {
      const int nb = std::min(kBlock, k_ - b0);
      auto block = D_.middleCols(base + b0, nb);
      if (fold) block.noalias() += E_a * pending_g_.middleRows(b0, nb).transpose();
      if (transform) W.row(a).segment(b0, nb).noalias() += dtheta.transpose() * block;
      if (contract) M_.col(a).noalias() += block * theta.segment(b0, nb);
    }
  }
  if (fold) {
    pending_ = 0;
  } else if (pending_ > 0) {
    // The held-back terms: D[a] += g_s E_s[a, :] for each pending s.
    const auto G = pending_g_.leftCols(pending_);
    if (contract) g_dot_theta_.head(pending_).noalias() = G.transpose() * theta;
    for (int a = 0; a < n_; ++a) {
      const auto E_a = pending_e_.middleCols(static_cast<Eigen::Index>(a) * m, pending_);
      if (transform) {
        e_dot_dtheta_.head(pending_).noalias() = E_a.transpose() * dtheta;
        row_.noalias() = G * e_dot_dtheta_.head(pending_);
        W.row(a) += row_.transpose();
      }
      if (contract) M_.col(a).noalias() += E_a * g_dot_theta_.head(pending_);
    }
  }
}

void SemiParametricRbfNetwork::apply_parameter_change(const VectorRef& dtheta) {
  check_vector("apply_parameter_change", "dtheta", dtheta, parameters_);
  pass_over_d(dtheta, true, false);
}

void SemiParametricRbfNetwork::check_step(const VectorRef& x, const VectorRef& tau, const MatrixRef& Y,
                                          const VectorRef& theta, const VectorRef& dtheta) const {
  check_vector("learn", "x", x, network_.inputs());
  check_vector("learn", "tau", tau, n_);
  check_vector("learn", "theta", theta, parameters_);
  check_vector("learn", "dtheta", dtheta, parameters_);
  if (Y.rows() != n_ || Y.cols() != parameters_) {
    throw DimensionError("SemiParametricRbfNetwork::learn: Y must be " + std::to_string(n_) + " x " +
                         std::to_string(parameters_) + ", got " + size_text(Y.rows()) + " x " +
                         size_text(Y.cols()));
  }
  if (!Y.allFinite()) throw NonFiniteError("SemiParametricRbfNetwork::learn: Y is not finite");
}

void SemiParametricRbfNetwork::learn(const VectorRef& x, const VectorRef& tau, const MatrixRef& Y,
                                     const VectorRef& theta, const VectorRef& dtheta) {
  check_step(x, tau, Y, theta, dtheta);
  RbfNetwork& net = network_;
  net.compute_activations(x, net.theta_);
  // One pass over D: the transform and the contraction M = D x_2 Theta (D is not changed by the
  // transform, so the contraction can share the pass).
  pass_over_d(dtheta, consistency_, true);
  f_.noalias() = tau - Y * theta;
  net.e_.noalias() = f_ - net.W_ * net.theta_;
  net.gain_step();
  const bool sparse = net.options_.activation_threshold > 0.0;
  const Eigen::VectorXd& g = net.g_;
  // E = -Y - M^T, kept transposed in M_ (p x n).
  M_ = -(Y.transpose() + M_);
  if (sparse) {
    for (int i = 0; i < net.active_count_; ++i) {
      const int b = net.active_[static_cast<std::size_t>(i)];
      net.W_.col(b) += g[b] * net.e_;
      for (int a = 0; a < n_; ++a) D_.col(static_cast<Eigen::Index>(a) * k_ + b) += g[b] * M_.col(a);
    }
  } else {
    net.W_.noalias() += net.e_ * g.transpose();
    const int m = net.options_.update_batch;
    pending_g_.col(pending_) = g;
    for (int a = 0; a < n_; ++a) pending_e_.col(static_cast<Eigen::Index>(a) * m + pending_) = M_.col(a);
    ++pending_;
  }
  ++net.samples_;
}

}  // namespace ardl::learning
