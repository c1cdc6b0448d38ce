// The two implementations of the Coriolis matrix: the base-frame pass the entry points run and
// the reference (body-frame composites) the tests compare it with entry by entry. Internal.
#pragma once

#include <Eigen/Core>

#include "ardl/model/model.hpp"

namespace ardl::detail {

struct Scratch;

/// C(q, qd; theta) (Christoffel-consistent, docs/algorithms.md §3.4) with every quantity in base
/// coordinates about the base origin (src/algorithms/coriolis_base_frame.cpp); no argument
/// checks. Writes every entry of C.
void coriolis_matrix_base_frame(const Model& model, Scratch& s, const double* q, const double* qd,
                                const double* theta, Eigen::Ref<Eigen::MatrixXd> C);

/// The same with body-frame composites moved to each parent by its transform
/// (src/algorithms/coriolis.cpp).
void coriolis_matrix_reference(const Model& model, Scratch& s, const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& qd,
                               const Eigen::Ref<const Eigen::VectorXd>& theta,
                               Eigen::Ref<Eigen::MatrixXd> C);

}  // namespace ardl::detail
