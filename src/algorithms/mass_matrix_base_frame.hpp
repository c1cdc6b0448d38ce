// The two implementations of the mass matrix: the base-frame pass the entry points run and the
// reference (body-frame composites) the tests compare it with entry by entry. Internal.
#pragma once

#include <Eigen/Core>

#include "ardl/model/model.hpp"

namespace ardl::detail {

struct Scratch;

/// M(q; theta) with every quantity in base coordinates about the base origin
/// (src/algorithms/mass_matrix_base_frame.cpp); no argument checks. Writes every entry of M.
void mass_matrix_base_frame(const Model& model, Scratch& s, const double* q, const double* theta,
                            Eigen::Ref<Eigen::MatrixXd> M);

/// M(q; theta) by the composite rigid-body algorithm with composites in body coordinates
/// (src/algorithms/mass_matrix.cpp); no argument checks. Writes every entry of M.
void mass_matrix_reference(const Model& model, Scratch& s, const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& theta,
                           Eigen::Ref<Eigen::MatrixXd> M);

}  // namespace ardl::detail
