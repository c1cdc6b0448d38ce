#include "phase_statistics.hpp"

#include <cmath>

namespace ardl::sim::detail {

void PhaseStatistics::begin(const char* name, double start, int nv) {
  s_ = PhaseSummary{};
  s_.name = name;
  s_.start = start;
  for (Eigen::VectorXd* v : {&s_.rms_position_error, &s_.max_position_error, &s_.rms_velocity_error,
                             &s_.max_velocity_error, &s_.rms_feedback, &s_.rms_feedforward})
    v->setZero(nv);
  active_ = true;
}

void PhaseStatistics::add(const Eigen::VectorXd& e, const Eigen::VectorXd& ed, const Eigen::VectorXd& fb,
                          const Eigen::VectorXd& ff) {
  ++s_.rows;
  s_.rms_position_error += e.cwiseAbs2();
  s_.rms_velocity_error += ed.cwiseAbs2();
  s_.rms_feedback += fb.cwiseAbs2();
  s_.rms_feedforward += ff.cwiseAbs2();
  s_.max_position_error = s_.max_position_error.cwiseMax(e.cwiseAbs());
  s_.max_velocity_error = s_.max_velocity_error.cwiseMax(ed.cwiseAbs());
}

PhaseSummary PhaseStatistics::finish(double end, bool completed, double parameter_error) {
  active_ = false;
  s_.end = end;
  s_.completed = completed;
  s_.parameter_error = parameter_error;
  const double rows = std::max(s_.rows, 1);
  const double cells = rows * static_cast<double>(std::max<Eigen::Index>(s_.rms_feedback.size(), 1));
  s_.rms_position_error_all = std::sqrt(s_.rms_position_error.sum() / cells);
  s_.rms_velocity_error_all = std::sqrt(s_.rms_velocity_error.sum() / cells);
  s_.rms_feedback_all = std::sqrt(s_.rms_feedback.sum() / cells);
  s_.rms_feedforward_all = std::sqrt(s_.rms_feedforward.sum() / cells);
  for (Eigen::VectorXd* v : {&s_.rms_position_error, &s_.rms_velocity_error, &s_.rms_feedback, &s_.rms_feedforward})
    *v = (*v / rows).cwiseSqrt();
  s_.max_position_error_all = s_.max_position_error.size() ? s_.max_position_error.maxCoeff() : 0.0;
  s_.max_velocity_error_all = s_.max_velocity_error.size() ? s_.max_velocity_error.maxCoeff() : 0.0;
  return s_;
}

}  // namespace ardl::sim::detail
