// Figures of merit of tracking experiments, and their JSON form.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace ardl::sim {

/// Statistics of one phase of a run, computed from the rows logged in that phase (so that they
/// can be recomputed from the CSV): per velocity coordinate (size nv) and over all of them
/// ("all": RMS over every coordinate and row, max over every coordinate and row).
struct PhaseSummary {
  std::string name;      ///< "feedback", "learning" or "frozen"
  double start = 0.0;    ///< s
  double end = 0.0;      ///< s: the phase's end, or the time the run stopped inside it
  bool completed = false;  ///< false if the run stopped inside this phase
  int rows = 0;          ///< logged rows the figures come from
  ///@{
  /// RMS and maximum of |e| per velocity coordinate (size nv; e as in run_experiment's CSV),
  /// rad or m.
  Eigen::VectorXd rms_position_error, max_position_error;
  ///@}
  ///@{
  /// RMS and maximum of |qd - qd_d| per velocity coordinate (size nv).
  Eigen::VectorXd rms_velocity_error, max_velocity_error;
  ///@}
  ///@{
  /// RMS of the feedback and feed-forward parts of the applied torque per velocity coordinate
  /// (size nv).
  Eigen::VectorXd rms_feedback, rms_feedforward;
  ///@}
  ///@{
  /// RMS and maximum of |q - q_d| over every joint and row.
  double rms_position_error_all = 0.0, max_position_error_all = 0.0;
  ///@}
  ///@{
  /// RMS and maximum of |qd - qd_d| over every joint and row.
  double rms_velocity_error_all = 0.0, max_velocity_error_all = 0.0;
  ///@}
  ///@{
  /// RMS of the feedback and feed-forward torques over every joint and row.
  double rms_feedback_all = 0.0, rms_feedforward_all = 0.0;
  ///@}
  /// ||theta_hat - theta_true|| / ||theta_true|| at the phase's end (NaN: unknown).
  double parameter_error = std::numeric_limits<double>::quiet_NaN();
};

/// Wall-clock seconds of a run.
struct RunTiming {
  double simulation = 0.0;  ///< in Simulation::step (MuJoCo)
  double controller = 0.0;  ///< in compute() and learn()
  double logging = 0.0;     ///< writing the CSV
  double total = 0.0;       ///< the whole loop
  double real_time_factor = 0.0;  ///< simulated time / total
};

/// The result of run_experiment(): what ran, how it ended, per-phase figures and timing.
struct RunSummary {
  std::string name;        ///< run name (file stem of its CSVs)
  std::string controller;  ///< Controller::name()
  /// "completed", or "diverged at t = ... s: reason".
  std::string status;
  bool completed = false;  ///< true when the run reached its end
  double simulated_time = 0.0;  ///< s reached
  ///@{
  /// The control rate of the simulation and the rate of the CSV rows, in Hz.
  double control_rate_hz = 0.0, log_rate_hz = 0.0;
  ///@}
  /// Names of the velocity coordinates (velocity_coordinate_names(): the joint names when every
  /// joint has one coordinate), in ARDL's order: the CSV's j indices of the nv-sized groups.
  std::vector<std::string> joints;
  ///@{
  /// The CSV log and the parameter names file; empty when nothing was written.
  std::string csv_path, parameters_path;
  ///@}
  std::vector<PhaseSummary> phases;       ///< the phases the run entered, in order
  RunTiming timing;                       ///< wall-clock seconds spent
};

/// Writes {"runs": [...]} for the given runs: numbers as the shortest text that reads back
/// exactly, null for NaN or infinity. @throws Error if the file cannot be written.
void write_summary_json(const std::string& path, const std::vector<RunSummary>& runs);

}  // namespace ardl::sim
