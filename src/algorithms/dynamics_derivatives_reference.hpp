// The reference implementation of the inverse-dynamics derivatives (6 x 6 composites of P, Eigen
// spatial types), which the tests compare the fast one with entry by entry. Internal.
#pragma once

#include <Eigen/Core>

#include "ardl/model/model.hpp"

namespace ardl::detail {

struct Scratch;

/// d tau / d q and d tau / d qd (and M(q; theta) into *M when M is not null) by the equations of
/// src/algorithms/dynamics_derivatives.cpp with one 6 x 6 matrix per body; no argument checks.
void rnea_derivatives_reference(const Model& model, Scratch& s,
                                const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& qd,
                                const Eigen::Ref<const Eigen::VectorXd>& qdd, const double* theta,
                                Eigen::Ref<Eigen::MatrixXd> dq, Eigen::Ref<Eigen::MatrixXd> dqd,
                                Eigen::Ref<Eigen::MatrixXd>* M);

}  // namespace ardl::detail
