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
  // The filter divides by its pole: one that underflows would make W infinite.
  if (!(a_ > 1e-300))
    throw InvalidArgumentError("FilteredRegressor: cutoff_hz * dt = " + std::to_string(cutoff_hz * dt) +
                               " is too large (the pole exp(-2 pi cutoff_hz dt) underflows); the "
                               "cut-off belongs well below the sampling rate 1 / dt");
  beta_ = (1.0 - a_) / (a_ * dt);
  const int p = layout.size();
  tau_f_ = Eigen::VectorXd::Zero(model.nv());
  std::vector<int> all(p);
  for (int c = 0; c < p; ++c) all[c] = c;
  set_columns(all);
}

/// Output column j is column source_[j] of the layout's regressors. Three ways to run the filter:
/// - compact (short chains, detail::is_short_chain): Y1, Y2, Y3 hold the output columns only,
///   assembled straight into their places, and the filter runs over them as one contiguous run
///   into W;
/// - flat (other trees, and chains up to 16 joints): Y1, Y2, Y3 hold every column of the layout,
///   the filter runs over all of them as one run, and a subset of the columns is gathered from
///   it afterwards (short columns one by one cost more than the columns nobody reads);
/// - by column (longer chains): the columns of body i have non-zero rows 0..i only and those of
///   joint j row j only, [row_begin_[j], row_end_[j]), and only these rows are filtered.
void FilteredRegressor::set_columns(const std::vector<int>& source) {
  const int n = model_.nv(), ni = layout_.num_inertial(), p = layout_.size();
  const int k = static_cast<int>(source.size());
  compact_ = detail::is_short_chain(model_);
  const bool chain = model_.is_chain() && n > 16;
  flat_ = !compact_ && !chain;
  source_ = source;
  // Where each column of the layout lives in Y1, Y2, Y3: its own place, or (compact) the output
  // column that reads it (-1: none).
  std::vector<int> place(p);
  for (int c = 0; c < p; ++c) place[c] = compact_ ? -1 : c;
  if (compact_)
    for (int j = 0; j < k; ++j) place[source[j]] = j;
  inertial_place_.assign(place.begin(), place.begin() + ni);
  const int width = compact_ ? k : p;
  Y1_ = Y2_ = Y3_ = Eigen::MatrixXd::Zero(n, width);
  joint_place_.assign(4 * static_cast<std::size_t>(n), -1);
  static constexpr JointParameter kKinds[] = {JointParameter::Viscous, JointParameter::Coulomb,
                                              JointParameter::Offset, JointParameter::Armature};
  std::vector<int> joint_of(p, -1);
  for (int j = 0; j < n && layout_.per_joint() > 0; ++j)
    for (int kind = 0; kind < 4; ++kind)
      if (int c = layout_.joint_column(j, kKinds[kind]); c >= 0) {
        joint_of[c] = j;
        joint_place_[4 * j + kind] = place[c];
      }
  for (int j = 0; j < n; ++j)  // the offset columns are 1 for good
    if (int c = joint_place_[4 * j + 2]; c >= 0) Y2_(j, c) = 1.0;
  row_begin_.assign(source.size(), 0);
  row_end_.assign(source.size(), n);
  for (std::size_t j = 0; j < source.size() && chain; ++j) {
    const int c = source[j];
    if (c < ni) {  // body c / 10: its joint's rows and those above it
      const JointModel& J = model_.joint_model(c / 10);
      row_end_[j] = J.idx_v() + J.nv();
    } else {
      row_begin_[j] = joint_of[c];
      row_end_[j] = joint_of[c] + 1;
    }
  }
  bool reordered = false;
  for (int j = 0; j < k; ++j) reordered = reordered || source[j] != j;
  gather_ = flat_ && (reordered || k != p);
  state_ = Eigen::MatrixXd::Zero(n, gather_ ? p : k);
  W_ = Eigen::MatrixXd::Zero(n, k);
  if (gather_)
    W_full_ = Eigen::MatrixXd::Zero(n, p);
  else
    W_full_.resize(0, 0);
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
  set_columns(base.independent_columns());  // Y E_b: the kept columns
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
  // Y2 = Y(q, 0, 0) - Y3 + friction columns on qd (the offset columns are 1 since
  // construction); Y1 carries the armature column qd. Y1, Y2 and Y3 are ours and zero since
  // construction outside the regressor structure, which every step below keeps: only the
  // structural entries are written.
  detail::momentum_and_gravity_regressors(model_, ws_.scratch(), q, qd, Y1_, Y2_, Y3_, false,
                                          compact_ ? inertial_place_.data() : nullptr);
  if (layout_.per_joint() > 0) {
    for (int j = 0; j < model_.nv(); ++j) {
      const int* place = joint_place_.data() + 4 * j;  // Fv, Fc, Fo, Ia
      if (place[0] >= 0) Y2_(j, place[0]) = qd[j];
      if (place[1] >= 0) Y2_(j, place[1]) = std::tanh(qd[j] / layout_.coulomb_width(j));
      if (place[3] >= 0) Y1_(j, place[3]) = qd[j];
    }
  }
  // One pass over the structural entries of the (kept) columns: state = a state + (1 - a)
  // (beta Y1 - Y2 + Y3) (the start: beta Y1, or beta Y1 - Y2 + Y3 at rest) and W = beta Y1 -
  // state. Y3's joint columns are zero; the other entries of state and W stay zero.
  const double start_y2 = start_ == FilterStart::AtRest ? 1.0 : 0.0;
  const bool flat = flat_ || compact_;
  const std::size_t columns = source_.empty() ? 0 : flat ? 1 : source_.size();
  for (std::size_t j = 0; j < columns; ++j) {
    const int c = flat ? 0 : source_[j];
    // Five distinct matrices: no aliasing, which lets the short columns vectorise unguarded.
    const double* __restrict y1 = Y1_.col(c).data();
    const double* __restrict y2 = Y2_.col(c).data();
    const double* __restrict y3 = Y3_.col(c).data();
    double* __restrict st = state_.col(static_cast<Eigen::Index>(j)).data();
    double* __restrict w = (gather_ ? W_full_ : W_).col(static_cast<Eigen::Index>(j)).data();
    const int begin = flat ? 0 : row_begin_[j];
    const int end = flat ? static_cast<int>(state_.size()) : row_end_[j];
    if (started_) {
      for (int r = begin; r < end; ++r) {
        const double by1 = beta_ * y1[r];
        st[r] = a_ * st[r] + (1.0 - a_) * (by1 - (y2[r] - y3[r]));
        w[r] = by1 - st[r];
      }
    } else {
      for (int r = begin; r < end; ++r) {
        const double by1 = beta_ * y1[r];
        st[r] = by1 - start_y2 * (y2[r] - y3[r]);
        w[r] = by1 - st[r];
      }
    }
  }
  if (gather_)
    for (std::size_t j = 0; j < source_.size(); ++j) W_.col(static_cast<Eigen::Index>(j)) = W_full_.col(source_[j]);
  started_ = true;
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
