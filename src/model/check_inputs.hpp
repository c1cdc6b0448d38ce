// Argument checks shared by the public entry points (sizes always; finiteness on request).
#pragma once

#include <cmath>
#include <string>

#include <Eigen/Core>

#include "ardl/core/errors.hpp"
#include "ardl/model/model.hpp"

namespace ardl::detail {

[[noreturn]] void throw_size(const char* function, const char* argument, Eigen::Index actual,
                             Eigen::Index expected, const char* expected_name, const Model& model);

[[noreturn]] void throw_non_finite(const char* function, const char* argument, Eigen::Index index,
                                   double value, const Model& model);

/// The same without a model (for objects that do not keep one: BaseParameters, problems, ...).
[[noreturn]] void throw_non_finite(const char* function, const char* argument, Eigen::Index index,
                                   double value);
[[noreturn]] void throw_non_finite(const char* function, const char* argument, Eigen::Index row,
                                   Eigen::Index col, double value);
/// InvalidArgumentError "function(): argument is value, expected <expected>".
[[noreturn]] void throw_invalid_value(const char* function, const char* argument, double value,
                                      const char* expected);

inline void check_size(const char* function, const char* argument, Eigen::Index actual,
                       Eigen::Index expected, const char* expected_name, const Model& model) {
  if (actual != expected) throw_size(function, argument, actual, expected, expected_name, model);
}

template <class Derived>
void check_finite(const char* function, const char* argument,
                  const Eigen::DenseBase<Derived>& x, const Model& model) {
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double value = x.derived().data()[i];
    if (!std::isfinite(value)) throw_non_finite(function, argument, i, value, model);
  }
}

/// Finiteness of a vector ("argument[i]") or matrix ("argument(i, j)") without a model.
template <class Derived>
void check_finite(const char* function, const char* argument, const Eigen::DenseBase<Derived>& x) {
  for (Eigen::Index j = 0; j < x.cols(); ++j)
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      const double value = x.coeff(i, j);
      if (std::isfinite(value)) continue;
      if (Derived::IsVectorAtCompileTime) throw_non_finite(function, argument, i + j, value);
      throw_non_finite(function, argument, i, j, value);
    }
}

[[noreturn]] void throw_non_unit_quaternion(const char* function, const char* argument,
                                            const Model& model, int body, double norm);

/// Every Spherical and Floating joint's quaternion in q (size nq, finite) has | |q_i| - 1 | <=
/// kQuaternionNormTolerance; InvalidArgumentError naming the joint otherwise. Free for models
/// without such joints.
inline void check_quaternions(const char* function, const char* argument, const double* q,
                              const Model& model) {
  if (!model.has_multi_dof_joints()) return;
  for (int i = 0; i < model.num_bodies(); ++i) {
    const JointModel& J = model.joint_model(i);
    if (J.single_dof()) continue;
    const double* c = q + J.idx_q() + (J.type() == JointType::Floating ? 3 : 0);
    const double norm = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
    if (!(std::abs(norm - 1.0) <= kQuaternionNormTolerance))
      throw_non_unit_quaternion(function, argument, model, i, norm);
  }
}

/// ModelError for a model with Spherical or Floating joints in a function that supports only
/// single-coordinate joints (docs/conventions.md, "Floating base", lists the ones that do).
/// `what` replaces the default "supports revolute, continuous and prismatic joints only".
[[noreturn]] void throw_multi_dof_unsupported(
    const char* function, const Model& model,
    const char* what = "supports revolute, continuous and prismatic joints only");

/// The suffix of velocity coordinate c of joint J in names: "" for a single-coordinate joint;
/// "_x", "_y", "_z" for a spherical joint's body-frame angular velocity; "_wx" ... "_vz" for a
/// floating joint's body twist (angular, then linear).
const char* coordinate_suffix(const JointModel& J, int c);

/// The body whose joint has velocity coordinate v (0 <= v < model.nv()), for messages.
int body_of_coordinate(const Model& model, int v);

/// value > 0 and finite; InvalidArgumentError otherwise.
inline void check_positive_finite(const char* function, const char* argument, double value) {
  if (!(value > 0.0 && std::isfinite(value)))
    throw_invalid_value(function, argument, value, "positive and finite");
}

/// value >= 0 and finite; InvalidArgumentError otherwise.
inline void check_non_negative_finite(const char* function, const char* argument, double value) {
  if (!(value >= 0.0 && std::isfinite(value)))
    throw_invalid_value(function, argument, value, "non-negative and finite");
}

}  // namespace ardl::detail
