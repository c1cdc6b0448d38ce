// Filtered regressor for composite adaptation and identification without joint accelerations
// (Slotine & Li 1989; docs/algorithms.md §4).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "ardl/algorithms/workspace.hpp"
#include "ardl/model/model.hpp"
#include "ardl/regressors/base_parameters.hpp"
#include "ardl/regressors/parameter_layout.hpp"

namespace ardl {

/// How the filters start (docs/algorithms.md §4.3).
enum class FilterStart {
  /// W_0 = 0 and tau_f,0 = 0: W_k theta = F_k[tau~] holds exactly from the first step.
  Exact,
  /// ARDL's choice: the regressor filter starts at beta Y1_0 - Y2_0 and tau_f,0 = tau_0. It leaves
  /// a transient a^k (M qdd + Mdot qd)(0) in W_k theta - tau_f,k: none if the robot starts at rest.
  AtRest,
};

/// Holds the state of a first-order low-pass filter F_k[u] = a F_{k-1}[u] + (1 - a) u_k with
/// pole a = exp(-2 pi f_c dt) (f_c the cut-off frequency in Hz), applied both to the torque and,
/// through tau = d/dt(Y1 theta) + Y2 theta (Y1 theta = M qd, Y2 theta = g - C^T qd + friction), to
/// the regressor:
///
///   W_k = beta Y1_k - F_k[beta Y1 - Y2],   beta = (1 - a) / (a dt),
///
/// so that W_k theta = F_k[tau~] exactly, tau~_k = (Y1_k - Y1_{k-1}) theta / dt + Y2_k theta the
/// backward-difference torque of the interval (k-1, k]: W_k theta equals the filtered torque up to
/// O(dt). No joint acceleration is needed. The first update initialises the filter as `start`
/// says.
///
/// Per step: call update(q_k, qd_k), then filter_torque(tau) with the torque applied over
/// (k-1, k]. Both allocate nothing.
class FilteredRegressor {
 public:
  FilteredRegressor(const Model& model, const ParameterLayout& layout, double cutoff_hz, double dt,
                    FilterStart start = FilterStart::Exact);
  /// Filters in base coordinates (docs/algorithms.md §4.3): W_k is nv x base.size() and
  /// W_k theta_b = W_k^full theta for theta_b = base.project(theta); the filter state is nv x b.
  FilteredRegressor(const Model& model, const ParameterLayout& layout, const BaseParameters& base,
                    double cutoff_hz, double dt, FilterStart start = FilterStart::Exact);

  void reset();
  /// W_k (nv x layout.size(), or nv x base.size() in base coordinates).
  const Eigen::MatrixXd& update(const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& qd);
  /// tau_f,k.
  const Eigen::VectorXd& filter_torque(const Eigen::Ref<const Eigen::VectorXd>& tau);

  const Eigen::MatrixXd& regressor() const { return W_; }
  const Eigen::VectorXd& filtered_torque() const { return tau_f_; }
  double cutoff_hz() const { return cutoff_hz_; }
  double pole() const { return a_; }
  double beta() const { return beta_; }
  double dt() const { return dt_; }
  const ParameterLayout& layout() const { return layout_; }

 private:
  Model model_;
  ParameterLayout layout_;
  Workspace ws_;
  double cutoff_hz_, dt_, a_, beta_;
  FilterStart start_;
  bool reduced_ = false;
  BaseParameters base_;
  bool started_ = false, torque_started_ = false;
  Eigen::MatrixXd Y1_, Y2_, Y3_, state_, W_;
  Eigen::MatrixXd W_full_;  // W over every column of the layout, when gathering (see set_columns)
  Eigen::VectorXd tau_f_, zero_;
  std::vector<int> source_, row_begin_, row_end_;  // per output column (see set_columns)
  bool flat_ = false;
  bool gather_ = false;
  void set_columns(const std::vector<int>& source);
};

}  // namespace ardl
