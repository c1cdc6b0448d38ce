// The interface every joint-space tracking controller of ardl::control implements.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "ardl/model/model.hpp"

namespace ardl::control {

/// Sliding-variable tracking gains shared by every controller (docs/algorithms.md §5):
///   e = q - q_d,  qd_r = qd_d - Lambda e,  qdd_r = qdd_d - Lambda (qd - qd_d),  s = qd - qd_r,
///   feedback torque = -K_D s.
/// Lambda and K_D are diagonal (one positive entry per joint).
struct TrackingGains {
  Eigen::VectorXd lambda;  ///< 1/s, size nv, > 0
  Eigen::VectorXd kd;      ///< N m s / rad, size nv, > 0
  /// The same gain on every joint. @throws InvalidArgumentError (nv < 0, a gain not positive
  /// and finite).
  static TrackingGains uniform(int nv, double lambda, double kd);
};

/// A controller computes the joint torque for a measured state and a desired trajectory, and (if
/// it learns) takes a learning step from the torque measured at the joints.
///
/// Per control tick k, with (q_k, qd_k) measured at t_k:
///   tau_k = compute(t_k, q_k, qd_k, q_d, qd_d, qdd_d);     // apply tau_k over (t_k, t_k+1]
///   learn(tau_measured);                                   // the torque over (t_k-1, t_k]
/// learn() uses the state of the last compute(); its torque is the one that brought the robot to
/// that state (on the first tick, with no interval before it, pass the applied torque tau_k).
/// Every learn() needs a compute() before it (InvalidArgumentError otherwise), so that each state
/// enters the filters once. With learning switched off, learn() still runs the filters (so they
/// are warm when learning starts) but leaves the estimates unchanged.
///
/// Neither compute() nor learn() allocates after construction. Both check sizes, and finiteness of
/// every input: on a non-finite input they throw NonFiniteError and leave the controller's state
/// unchanged (a caller should stop the robot or hold the last safe torque, then reset()).
///
/// A controller owns a copy of the model (and of the layout and base parameters it uses).
class Controller {
 public:
  virtual ~Controller() = default;

  /// Short identifier ("feedback", "computed_torque", "direct_adaptive", "composite_adaptive").
  virtual std::string name() const = 0;
  /// Back to the state after construction (initial estimates, filters empty, outputs zero). The
  /// learning switch is a setting, not state: reset() leaves it as it is.
  virtual void reset() = 0;

  virtual const Eigen::VectorXd& compute(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& qd,
                                         const Eigen::Ref<const Eigen::VectorXd>& q_d,
                                         const Eigen::Ref<const Eigen::VectorXd>& qd_d,
                                         const Eigen::Ref<const Eigen::VectorXd>& qdd_d) = 0;
  /// Learning step. The controllers that do not learn only check the argument and the call order.
  virtual void learn(const Eigen::Ref<const Eigen::VectorXd>& tau_measured);

  /// Learning on/off (the frozen windows of an experiment). On after construction.
  void set_learning(bool on) { learning_ = on; }
  bool learning() const { return learning_; }

  /// The parts of the last compute(): torque = feedforward + feedback.
  const Eigen::VectorXd& torque() const { return torque_; }
  const Eigen::VectorXd& feedforward() const { return feedforward_; }
  const Eigen::VectorXd& feedback() const { return feedback_; }
  /// Sliding variable s and position error e = q - q_d of the last compute().
  const Eigen::VectorXd& sliding_variable() const { return s_; }
  const Eigen::VectorXd& position_error() const { return e_; }
  /// Reference velocity qd_r and acceleration qdd_r of the last compute().
  const Eigen::VectorXd& reference_velocity() const { return qd_r_; }
  const Eigen::VectorXd& reference_acceleration() const { return qdd_r_; }

  const TrackingGains& gains() const { return gains_; }
  const Model& model() const { return model_; }

  /// The parameter vector the controller uses (empty for feedback only) and its names: base
  /// parameters for the model-based controllers (BaseParameters::names()).
  virtual const Eigen::VectorXd& parameters() const { return no_parameters_; }
  virtual const std::vector<std::string>& parameter_names() const { return no_names_; }

 protected:
  /// Checks the gains (size nv, positive, finite: DimensionError / InvalidArgumentError naming
  /// `who`) and sizes every output to the model.
  Controller(const Model& model, const TrackingGains& gains, const char* who);

  /// Sizes and finiteness of compute()'s arguments; throws before anything is written.
  void check_compute_arguments(const char* function, double t,
                               const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& qd,
                               const Eigen::Ref<const Eigen::VectorXd>& q_d,
                               const Eigen::Ref<const Eigen::VectorXd>& qd_d,
                               const Eigen::Ref<const Eigen::VectorXd>& qdd_d) const;
  /// Size and finiteness of learn()'s torque and the call order (a compute() since the last
  /// learn()); throws before anything is written.
  void check_learn_argument(const char* function,
                            const Eigen::Ref<const Eigen::VectorXd>& tau_measured) const;
  /// Stores q, qd and computes e, qd_r, qdd_r, s and feedback = -K_D s (no checks).
  void track(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
             const Eigen::Ref<const Eigen::VectorXd>& q_d,
             const Eigen::Ref<const Eigen::VectorXd>& qd_d,
             const Eigen::Ref<const Eigen::VectorXd>& qdd_d);
  /// torque = feedforward + feedback, and marks the state as ready for one learn().
  void finish_compute();
  /// Marks the cached state as used by a learn().
  void finish_learn() { awaiting_learn_ = false; }
  /// Outputs and cached state back to zero, no state awaiting learn().
  void clear_tracking();

  Model model_;
  TrackingGains gains_;
  bool learning_ = true;
  Eigen::VectorXd torque_, feedforward_, feedback_, s_, e_;
  Eigen::VectorXd q_, qd_, qd_r_, qdd_r_;  ///< the state and reference of the last compute()

 private:
  bool awaiting_learn_ = false;
  Eigen::VectorXd no_parameters_;
  std::vector<std::string> no_names_;
};

}  // namespace ardl::control
