// The tracking experiment of the ARDL paper (§4.1): feedback only, learning, learned model frozen.
#pragma once

#include <functional>
#include <string>

#include <Eigen/Core>

#include "ardl/control/controller.hpp"
#include "ardl/sim/simulation.hpp"
#include "ardl/sim/summary.hpp"
#include "ardl/sim/trajectory.hpp"

namespace ardl::sim {

/// Phases: feedback only [0, feedback_end), learning [feedback_end, learning_end), frozen
/// [learning_end, end). Times are rounded to whole control ticks; they must be finite with
/// 0 <= feedback_end <= learning_end <= end and end > 0.
struct ExperimentOptions {
  double feedback_end = 16.0;  ///< s
  double learning_end = 96.0;  ///< s
  double end = 112.0;          ///< s
  /// Rows per second in the CSV; must divide the control rate.
  double log_rate_hz = 100.0;
  /// The run stops when |q - q_d| of any joint exceeds this (rad or m); positive.
  double divergence_threshold = 3.0;
  /// Folder of the CSVs (created if missing); empty: nothing is written, only the summary.
  std::string output_dir;
  /// File stem: `<output_dir>/<run_name>.csv`, `<run_name>_parameters.csv`,
  /// `<run_name>_summary.json`. Empty: controller.name().
  std::string run_name;
};

/// Runs one controller through the experiment on `sim`, which is reset to the trajectory's
/// start (q_d(0), qd_d(0)); the controller is reset too. Per control tick k at t_k:
/// @code{.unparsed}
///   measure (q_k, qd_k) (with the simulation's noise), evaluate the reference,
///   tau = controller.compute(t_k, q_k, qd_k, q_d, qd_d, qdd_d),
///   controller.learn(the measured torque of the last period; at k = 0 the torque applied now),
///   apply: controller.feedback() in the feedback-only window, controller.torque() after,
///   sim.step(applied).
/// @endcode
/// Learning is off (set_learning(false)) except in the learning window.
///
/// CSV (one row every control_rate / log_rate ticks, numbers as the shortest text that reads back
/// exactly), columns:
/// @code{.unparsed}
///   t, phase (feedback | learning | frozen), then in groups, in this order: q_j (j < nq), qd_j
///   (j < nv), q_d_j (j < nq), then qd_d_j, e_j, ed_j, tau_ff_j, tau_fb_j, tau_j (j < nv), in
///   ARDL's coordinate order (nq = nv without spherical and floating joints), then theta_0..
///   (controller.parameters() after the tick's learning step).
///   e = q - q_d (difference(q_d, q) on spherical and floating joints: the rotation, and the
///   motion in the desired body frame, that takes q_d to q), ed = qd - qd_d (on spherical and
///   floating joints the difference of the body velocities, each in its own body's frame),
///   tau_ff and tau_fb the feed-forward and feedback parts of the applied torque (tau_ff = 0 in
///   the feedback-only window), tau the torque the simulation applied (tau_ff + tau_fb, clipped
///   when the simulation clips). q and qd are the measured values.
/// @endcode
/// RunSummary::joints names the velocity coordinates (velocity_coordinate_names()), and the
/// phase figures are per velocity coordinate.
/// `<run_name>_parameters.csv`: index,name,true_value (true_value empty when theta_true is
/// null).
/// The CSV is flushed every second of logged time and when the run ends.
///
/// The run stops early, with status "diverged at t = ... s: reason", when MuJoCo meets a NaN
/// (NonFiniteError from step), the controller throws an ardl::Error or returns a non-finite
/// torque, or |q - q_d| exceeds divergence_threshold; the tick that diverges is not logged and
/// the summary covers the phases entered so far (the last one with completed = false).
///
/// Runs end x control rate ticks (one compute(), learn() and Simulation::step() each);
/// allocates (the summary, the CSV files' buffers).
///
/// @param sim the simulation (its model and options decide nv and the control rate)
/// @param controller any Controller of the same robot; reset and run in place
/// @param reference the desired trajectory q_d(t) (size() = sim.nv(), configuration_size() =
///        sim.nq())
/// @param options phase times, logging and output files
/// @param theta_true the true parameters in the controller's parameterisation (nullptr:
///        unknown) for PhaseSummary::parameter_error.
/// @param progress called with the fraction of the run done, about 200 times per run.
/// @throws InvalidArgumentError (phase times, log rate, divergence_threshold not positive; a
///         quaternion of the reference's q_d off the unit sphere), NonFiniteError (a NaN or
///         infinite q_d from the reference),
///         DimensionError (sizes of the trajectory, the controller's outputs or theta_true; a
///         DimensionError from the controller is passed on), Error (a file cannot be written);
///         std::filesystem::filesystem_error if output_dir cannot be created.
RunSummary run_experiment(Simulation& sim, control::Controller& controller, const Trajectory& reference,
                          const ExperimentOptions& options, const Eigen::VectorXd* theta_true = nullptr,
                          const std::function<void(double)>& progress = {});

}  // namespace ardl::sim
