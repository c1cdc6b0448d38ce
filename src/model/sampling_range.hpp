// The joint ranges that random states and excitation trajectories are drawn from.
#pragma once

#include <algorithm>
#include <cmath>

#include "ardl/model/model.hpp"

namespace ardl::detail {

struct SamplingRange {
  double lower, upper;  ///< position window
  double velocity;      ///< |qd| bound
};

/// The joint's limits, made safe to sample: lower = upper (an exporter's placeholder) reads as
/// no limits; the window is at most 2 pi wide for rotation (angles repeat) and 2 m for
/// translation, as close to 0 as the limits allow (limits of +-1e6 m made the mass columns of a
/// regressor 1e12 and let a scale-relative rank rule drop real columns); the velocity bound is
/// the limit, at most 10 (2 where none is given).
inline SamplingRange sampling_range(const Body& b) {
  const JointLimits& L = b.limits;
  double lo = L.lower, hi = L.upper;
  if (lo == hi) lo = -INFINITY, hi = INFINITY;
  const double width = std::min(hi - lo, is_rotational(b.joint_type) ? 2.0 * M_PI : 2.0);
  const double center = std::clamp(0.0, lo + 0.5 * width, hi - 0.5 * width);
  const double velocity = std::isfinite(L.velocity) && L.velocity > 0 ? std::min(L.velocity, 10.0) : 2.0;
  return {center - 0.5 * width, center + 0.5 * width, velocity};
}

}  // namespace ardl::detail
