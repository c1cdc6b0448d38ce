#include "ardl/regressors/filtered_regressor.hpp"

#include <cmath>

#include "../algorithms/common.hpp"
#include "ardl/regressors/regressors.hpp"
#include "regressor_internal.hpp"

namespace ardl {

FilteredRegressor::FilteredRegressor(const Model& model, const ParameterLayout& layout,
                                     double cutoff_hz, double dt, FilterStart start)
    : model_(model), layout_(layout), ws_(model, layout), cutoff_hz_(cutoff_hz), dt_(dt),
      start_(start) {
  if (!layout.fits(model))
    throw DimensionError("FilteredRegressor: the parameter layout was made for another model than \"" +
                         model.name() + "\"");
  if (!(dt > 0.0 && std::isfinite(dt)) || !(cutoff_hz > 0.0 && std::isfinite(cutoff_hz)))
    throw InvalidArgumentError("FilteredRegressor: cutoff_hz (" + std::to_string(cutoff_hz) +
                               ") and dt (" + std::to_string(dt) + ") must be positive and finite");
  a_ = std::exp(-2.0 * M_PI * cutoff_hz * dt);
  beta_ = (1.0 - a_) / (a_ * dt);
  const int n = model.nv(), p = layout.size();
  Y1_ = Y2_ = Y3_ = state_ = W_ = Eigen::MatrixXd::Zero(n, p);
  tau_f_ = zero_ = Eigen::VectorXd::Zero(n);
}

FilteredRegressor::FilteredRegressor(const Model& model, const ParameterLayout& layout,
                                     const BaseParameters& base, double cutoff_hz, double dt,
                                     FilterStart start)
    : FilteredRegressor(model, layout, cutoff_hz, dt, start) {
  if (base.full_size() != layout.size())
    throw DimensionError("FilteredRegressor: the base parameters were computed for a layout with " +
                         std::to_string(base.full_size()) + " columns, this one has " +
                         std::to_string(layout.size()));
  reduced_ = true;
  base_ = base;
  const int n = model.nv(), b = base.size();
  Y1b_ = Y2b_ = state_ = W_ = Eigen::MatrixXd::Zero(n, b);
}

void FilteredRegressor::reset() {
  started_ = torque_started_ = false;
  W_.setZero();
  tau_f_.setZero();
}

const Eigen::MatrixXd& FilteredRegressor::update(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                 const Eigen::Ref<const Eigen::VectorXd>& qd) {
  const char* fn = "FilteredRegressor::update";
  detail::check_q(fn, q, model_, ws_);
  detail::check_v(fn, "qd", qd, model_, ws_);
  // Y2 = Y(q, 0, 0) - Y3 + friction columns on qd; Y1 carries the armature column qd. Y1, Y2
  // and Y3 are ours and zero since construction outside the regressor structure, which every
  // step below keeps: only the structural entries are written.
  detail::standard_regressor(model_, ws_, layout_, q, zero_, zero_, Y2_, false);
  detail::momentum_regressors(model_, ws_.scratch(), q, qd, Y1_, Y3_, false);
  const int ni = layout_.num_inertial();
  Y2_.leftCols(ni) -= Y3_.leftCols(ni);
  if (layout_.per_joint() > 0) {
    const double width = layout_.options().coulomb_width;
    for (int j = 0; j < model_.nv(); ++j) {
      if (int c = layout_.joint_column(j, "Fv"); c >= 0) Y2_(j, c) = qd[j];
      if (int c = layout_.joint_column(j, "Fc"); c >= 0) Y2_(j, c) = std::tanh(qd[j] / width);
      if (int c = layout_.joint_column(j, "Ia"); c >= 0) Y1_(j, c) = qd[j];
    }
  }
  if (reduced_) {
    base_.reduce_into(Y1_, Y1b_);
    base_.reduce_into(Y2_, Y2b_);
  }
  const Eigen::MatrixXd& Y1 = reduced_ ? Y1b_ : Y1_;
  const Eigen::MatrixXd& Y2 = reduced_ ? Y2b_ : Y2_;
  if (!started_) {
    state_ = beta_ * Y1;
    if (start_ == FilterStart::AtRest) state_ -= Y2;
    started_ = true;
  } else {
    state_ = a_ * state_ + (1.0 - a_) * (beta_ * Y1 - Y2);
  }
  W_ = beta_ * Y1 - state_;
  return W_;
}

const Eigen::VectorXd& FilteredRegressor::filter_torque(const Eigen::Ref<const Eigen::VectorXd>& tau) {
  detail::check_v("FilteredRegressor::filter_torque", "tau", tau, model_, ws_);
  if (!torque_started_) {
    if (start_ == FilterStart::AtRest)
      tau_f_ = tau;
    else
      tau_f_.setZero();
    torque_started_ = true;
  } else {
    tau_f_ = a_ * tau_f_ + (1.0 - a_) * tau;
  }
  return tau_f_;
}

}  // namespace ardl
