// Filtered regressor for composite adaptation and identification without joint accelerations
// (Slotine & Li 1989; docs/algorithms.md §4).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "ardl/core/workspace.hpp"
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
/// @code{.unparsed}
///   W_k = beta Y1_k - F_k[beta Y1 - Y2],   beta = (1 - a) / (a dt),
/// @endcode
///
/// so that W_k theta = F_k[tau~] exactly, tau~_k = (Y1_k - Y1_{k-1}) theta / dt + Y2_k theta the
/// backward-difference torque of the interval (k-1, k]: W_k theta equals the filtered torque up to
/// O(dt). No joint acceleration is needed. The first update initialises the filter as `start`
/// says.
///
/// Per step: call update(q_k, qd_k), then filter_torque(tau) with the torque applied over
/// (k-1, k]. Both allocate nothing.
///
/// Owns copies of the model, the layout (and the base parameters) and a workspace; holds state
/// between calls, so it belongs to one thread at a time. Inputs are always checked for size and
/// finiteness.
class FilteredRegressor {
 public:
  /// Filters over every column of `layout`: W_k is nv x layout.size(). Allocates the filter
  /// state once (O(nv p)).
  /// @param model the robot (copied)
  /// @param layout the regressor's columns (copied); must fit the model
  /// @param cutoff_hz cut-off frequency f_c in Hz, positive and finite
  /// @param dt sample time in s, positive and finite
  /// @param start how the first update() and filter_torque() initialise the filters
  /// @throws DimensionError if the layout was made for another model, InvalidArgumentError if
  ///         cutoff_hz or dt is not positive and finite.
  FilteredRegressor(const Model& model, const ParameterLayout& layout, double cutoff_hz, double dt,
                    FilterStart start = FilterStart::Exact);
  /// Filters in base coordinates (docs/algorithms.md §4.3): W_k is nv x base.size() and
  /// W_k theta_b = W_k^full theta for theta_b = base.project(theta); the filter state is nv x b.
  /// @throws as the constructor above, and DimensionError if `base` was computed for a layout
  ///         of another size.
  FilteredRegressor(const Model& model, const ParameterLayout& layout, const BaseParameters& base,
                    double cutoff_hz, double dt, FilterStart start = FilterStart::Exact);

  /// Forgets the past: regressor() and filtered_torque() back to zero, and the next update()
  /// and filter_torque() start the filters again as `start` says. No allocation.
  void reset();
  /// Takes the state (q_k, qd_k) of step k and returns W_k (nv x layout.size(), or
  /// nv x base.size() in base coordinates), also kept as regressor(). No joint acceleration is
  /// needed. O(n d) for the regressors plus one pass over the structural entries of the kept
  /// columns (O(nv p) on trees and on chains up to 16 joints), no allocation.
  /// Shapes: q: model.nq(); qd: model.nv().
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or infinity in q or qd.
  const Eigen::MatrixXd& update(const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& qd);
  /// Filters the torque applied over (k-1, k] (size nv) and returns tau_f,k (size nv), also kept
  /// as filtered_torque(). O(nv), no allocation.
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or infinity in tau.
  const Eigen::VectorXd& filter_torque(const Eigen::Ref<const Eigen::VectorXd>& tau);

  /// W_k of the last update() (zero before the first one and after reset()).
  const Eigen::MatrixXd& regressor() const { return W_; }
  /// tau_f,k of the last filter_torque() (zero before the first one and after reset()).
  const Eigen::VectorXd& filtered_torque() const { return tau_f_; }
  /// The cut-off frequency f_c in Hz.
  double cutoff_hz() const { return cutoff_hz_; }
  /// The pole a = exp(-2 pi f_c dt) of both filters.
  double pole() const { return a_; }
  /// beta = (1 - a) / (a dt), in 1/s.
  double beta() const { return beta_; }
  /// The sample time in s.
  double dt() const { return dt_; }
  /// The layout of the full regressor (the filter's own copy).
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
  Eigen::VectorXd tau_f_;
  std::vector<int> source_, row_begin_, row_end_;  // per output column (see set_columns)
  std::vector<int> inertial_place_, joint_place_;  // columns in Y1, Y2, Y3 (see set_columns)
  bool compact_ = false;
  bool flat_ = false;
  bool gather_ = false;
  void set_columns(const std::vector<int>& source);
};

}  // namespace ardl
