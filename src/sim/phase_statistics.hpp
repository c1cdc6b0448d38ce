// Accumulates the figures of a PhaseSummary row by row (internal).
#pragma once

#include <Eigen/Core>

#include "ardl/sim/summary.hpp"

namespace ardl::sim::detail {

class PhaseStatistics {
 public:
  /// Starts a phase: sizes the sums (the only allocation of a phase).
  void begin(const char* name, double start, int nv);
  bool active() const { return active_; }
  /// One logged row: position and velocity errors, feedback and feed-forward torques.
  void add(const Eigen::VectorXd& e, const Eigen::VectorXd& ed, const Eigen::VectorXd& fb,
           const Eigen::VectorXd& ff);
  /// The summary of the phase (RMS from the sums; zeros for a phase without rows).
  PhaseSummary finish(double end, bool completed, double parameter_error);

 private:
  bool active_ = false;
  PhaseSummary s_;  // rms_* hold sums of squares until finish()
};

}  // namespace ardl::sim::detail
