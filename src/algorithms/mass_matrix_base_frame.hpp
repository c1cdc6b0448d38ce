// The two implementations of the mass matrix: the base-frame pass the entry points run and the
// reference (body-frame composites) the tests compare it with entry by entry; and the base-frame
// stage the mass matrix and the Coriolis matrix share. Internal.
#pragma once

#include <Eigen/Core>

#include "ardl/model/model.hpp"

namespace ardl::detail {

struct Scratch;

/// The base-frame stage the mass matrix and the Coriolis matrix share, into s.crba: sin and cos
/// of every joint angle, each body's pose (R, p) and joint axis S_i in base coordinates, and each
/// body's own inertia about the base origin (MassMatrixScratch::composite, before the sums).
void base_frame_stage(const Model& model, Scratch& s, const double* q, const double* theta);

/// Each of the `rows` rows of a structure of arrays (row e of body i at rows_data[e * stride + i])
/// replaced by its sum over the body's subtree.
void subtree_sums(const Model& model, double* rows_data, Eigen::Index stride, int rows);

/// Rows of an inertia about the base origin in MassMatrixScratch::composite: m, c = m (com),
/// Ibar (xx, xy, yy, xz, yz, zz).
constexpr int kInertiaMass = 0, kInertiaFirstMoment = 1, kInertiaRotational = 4;

/// M(q; theta) with every quantity in base coordinates about the base origin
/// (src/algorithms/mass_matrix_base_frame.cpp); no argument checks. Writes every entry of M.
void mass_matrix_base_frame(const Model& model, Scratch& s, const double* q, const double* theta,
                            Eigen::Ref<Eigen::MatrixXd> M);

/// M(q; theta) of a model with Model::floating_base_subtree(): the subtree's M from
/// mass_matrix_base_frame() on it (its base is the root body), the root's rows from that pass's
/// stage: M(root, j) = F_j (in root coordinates, S_root = 1) and M(root, root) = the composite
/// inertia of the whole robot. Writes every entry of M.
void floating_base_mass_matrix(const Model& model, Scratch& s, const double* q, const double* theta,
                               Eigen::Ref<Eigen::MatrixXd> M);
/// M(q; theta) by the composite rigid-body algorithm with composites in body coordinates
/// (src/algorithms/mass_matrix.cpp); no argument checks. Writes every entry of M.
void mass_matrix_reference(const Model& model, Scratch& s, const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& theta,
                           Eigen::Ref<Eigen::MatrixXd> M);

}  // namespace ardl::detail
