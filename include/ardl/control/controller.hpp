// The interface every joint-space tracking controller of ardl::control implements.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "ardl/model/model.hpp"

/// Joint-space tracking controllers: feedback, computed torque, direct and composite adaptive
/// control (Slotine & Li) with the sliding variable of TrackingGains, and gain design.
namespace ardl::control {

/// Sliding-variable tracking gains shared by every controller (docs/algorithms.md §5):
/// @code{.unparsed}
///   e = q - q_d,  qd_r = qd_d - Lambda e,  qdd_r = qdd_d - Lambda (qd - qd_d),  s = qd - qd_r,
///   feedback torque = -K_D s.
/// @endcode
/// Lambda and K_D are diagonal (one positive entry per velocity coordinate). On spherical and
/// floating joints e is the group error difference(q_d, q) and qd_r, qdd_r carry the desired
/// motion into the body's frame (docs/adaptive_control.md, "Floating and spherical joints");
/// equal gains on such a joint's coordinates make its error decay exponentially on s = 0.
struct TrackingGains {
  Eigen::VectorXd lambda;  ///< 1/s, size nv, > 0
  Eigen::VectorXd kd;      ///< N m s / rad, size nv, > 0
  /// The same gain on every joint (both vectors of size nv). @throws InvalidArgumentError
  /// (nv < 0, a gain not positive and finite).
  static TrackingGains uniform(int nv, double lambda, double kd);
};

/// A controller computes the joint torque for a measured state and a desired trajectory, and (if
/// it learns) takes a learning step from the torque measured at the joints.
///
/// Per control tick k, with (q_k, qd_k) measured at t_k:
/// @code{.unparsed}
///   tau_k = compute(t_k, q_k, qd_k, q_d, qd_d, qdd_d);     // apply tau_k over (t_k, t_k+1]
///   learn(tau_measured);                                   // the torque over (t_k-1, t_k]
/// @endcode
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

  /// The torque for the measured state (q, qd) at time t and the desired q_d, qd_d, qdd_d:
  /// torque() = feedforward() + feedback() with feedback = -K_D s (TrackingGains); each
  /// controller defines its feed-forward. Stores the state and reference for learn().
  /// Shapes: q, q_d: model.nq(); qd, qd_d, qdd_d: model.nv(); returns torque() (size nv).
  /// O(n) for the controllers of this library, no allocation.
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or infinity in t or any
  ///         vector, InvalidArgumentError for a quaternion in q or q_d whose norm is off 1 by
  ///         more than kQuaternionNormTolerance (nothing is written then).
  virtual const Eigen::VectorXd& compute(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& qd,
                                         const Eigen::Ref<const Eigen::VectorXd>& q_d,
                                         const Eigen::Ref<const Eigen::VectorXd>& qd_d,
                                         const Eigen::Ref<const Eigen::VectorXd>& qdd_d) = 0;
  /// Learning step from the joint torque measured over the interval that ended at the state of
  /// the last compute() (size nv). The controllers that do not learn only check the argument and
  /// the call order. No allocation.
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or infinity,
  ///         InvalidArgumentError if there was no compute() since the last learn() or reset().
  virtual void learn(const Eigen::Ref<const Eigen::VectorXd>& tau_measured);

  /// Learning on/off (the frozen windows of an experiment). On after construction.
  void set_learning(bool on) { learning_ = on; }
  /// Whether learn() changes the estimates (see set_learning()).
  bool learning() const { return learning_; }

  ///@{
  /// The parts of the last compute() (each size nv; zero after construction and reset()):
  /// torque = feedforward + feedback.
  const Eigen::VectorXd& torque() const { return torque_; }
  const Eigen::VectorXd& feedforward() const { return feedforward_; }
  const Eigen::VectorXd& feedback() const { return feedback_; }
  ///@}
  ///@{
  /// Sliding variable s and position error e = q - q_d (difference(q_d, q) on spherical and
  /// floating joints) of the last compute() (size nv).
  const Eigen::VectorXd& sliding_variable() const { return s_; }
  const Eigen::VectorXd& position_error() const { return e_; }
  ///@}
  ///@{
  /// Reference velocity qd_r and acceleration qdd_r of the last compute() (size nv).
  const Eigen::VectorXd& reference_velocity() const { return qd_r_; }
  const Eigen::VectorXd& reference_acceleration() const { return qdd_r_; }
  ///@}

  /// The gains Lambda and K_D, as checked at construction.
  const TrackingGains& gains() const { return gains_; }
  /// The controller's own copy of the model.
  const Model& model() const { return model_; }

  ///@{
  /// The parameter vector the controller uses (empty for feedback only) and its names: base
  /// parameters for the model-based controllers (BaseParameters::names()).
  virtual const Eigen::VectorXd& parameters() const { return no_parameters_; }
  virtual const std::vector<std::string>& parameter_names() const { return no_names_; }
  ///@}

 protected:
  /// Checks the gains (size nv, positive, finite: DimensionError / InvalidArgumentError naming
  /// `who`), copies the model and sizes every output to the model (zeros). Learning is on.
  Controller(const Model& model, const TrackingGains& gains, const char* who);

  /// Sizes and finiteness of compute()'s arguments (DimensionError, NonFiniteError naming
  /// `function`); throws before anything is written.
  void check_compute_arguments(const char* function, double t,
                               const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& qd,
                               const Eigen::Ref<const Eigen::VectorXd>& q_d,
                               const Eigen::Ref<const Eigen::VectorXd>& qd_d,
                               const Eigen::Ref<const Eigen::VectorXd>& qdd_d) const;
  /// Size and finiteness of learn()'s torque and the call order (a compute() since the last
  /// learn()): DimensionError, NonFiniteError, InvalidArgumentError naming `function`; throws
  /// before anything is written.
  void check_learn_argument(const char* function,
                            const Eigen::Ref<const Eigen::VectorXd>& tau_measured) const;
  /// Stores q, qd and computes e, qd_r, qdd_r, s and feedback = -K_D s (no checks beyond
  /// check_compute_arguments(), which also checks the quaternions of q and q_d).
  void track(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
             const Eigen::Ref<const Eigen::VectorXd>& q_d,
             const Eigen::Ref<const Eigen::VectorXd>& qd_d,
             const Eigen::Ref<const Eigen::VectorXd>& qdd_d);
  /// track()'s e, qd_r and qdd_r joint by joint, with the group errors of spherical and floating
  /// joints (docs/adaptive_control.md, "Floating and spherical joints").
  void track_on_joints(const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                       const Eigen::Ref<const Eigen::VectorXd>& q_d,
                       const Eigen::Ref<const Eigen::VectorXd>& qd_d,
                       const Eigen::Ref<const Eigen::VectorXd>& qdd_d);
  /// torque = feedforward + feedback, and marks the state as ready for one learn().
  void finish_compute();
  /// Marks the cached state as used by a learn().
  void finish_learn() { awaiting_learn_ = false; }
  /// Outputs and cached state back to zero, no state awaiting learn().
  void clear_tracking();

  Model model_;          ///< the controller's copy of the model
  TrackingGains gains_;  ///< Lambda and K_D (checked)
  bool learning_ = true;  ///< the learning switch of set_learning()
  ///@{
  /// The outputs of the last compute() (size nv): torque, feed-forward, feedback, sliding
  /// variable s and position error e (returned by torque(), ..., position_error()).
  Eigen::VectorXd torque_, feedforward_, feedback_, s_, e_;
  ///@}
  ///@{
  /// The state and reference of the last compute(): q_ (size nq), qd_, qd_r_, qdd_r_ (size nv).
  Eigen::VectorXd q_, qd_, qd_r_, qdd_r_;
  ///@}

 private:
  bool awaiting_learn_ = false;
  Eigen::VectorXd no_parameters_;
  std::vector<std::string> no_names_;
};

}  // namespace ardl::control
