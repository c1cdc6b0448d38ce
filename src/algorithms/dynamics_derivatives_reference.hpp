// The reference implementation of the inverse-dynamics derivatives (6 x 6 composites of P, Eigen
// spatial types), which the tests compare the fast one with entry by entry. Internal.
#pragma once

#include <Eigen/Core>

#include "ardl/model/model.hpp"
#include "../spatial/matrix6.hpp"

namespace ardl::detail {

struct Scratch;

/// P = v x* I - I v x + (I v) bar x* of one body with parameters pi (in the coordinates of v),
/// velocity v and momentum h = I v: the change of I a + v x* I v under a change dv of v, with
/// I (dv x v) removed, is P dv.
Matrix6d coriolis_body_matrix(const double* pi, const Motion& v, const Force& h);

/// d tau / d q and d tau / d qd (and M(q; theta) into *M when M is not null) by the equations of
/// src/algorithms/dynamics_derivatives.cpp with one 6 x 6 matrix per body; no argument checks.
void rnea_derivatives_reference(const Model& model, Scratch& s,
                                const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& qd,
                                const Eigen::Ref<const Eigen::VectorXd>& qdd, const double* theta,
                                Eigen::Ref<Eigen::MatrixXd> dq, Eigen::Ref<Eigen::MatrixXd> dqd,
                                Eigen::Ref<Eigen::MatrixXd>* M);

}  // namespace ardl::detail
