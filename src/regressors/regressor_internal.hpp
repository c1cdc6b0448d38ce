// Regressor entry points for the library's own buffers (src/regressors/regressors.cpp), whose
// structural zeros were written once and need not be rewritten (write_zeros = false).
#pragma once

#include <Eigen/Core>

#include "../workspace/scratch.hpp"
#include "ardl/algorithms/dynamics.hpp"
#include "ardl/core/workspace.hpp"
#include "ardl/regressors/parameter_layout.hpp"

namespace ardl::detail {

/// Y(q, qd, qdd) with the argument checks of inverse_dynamics_regressor.
void standard_regressor(const Model& model, Workspace& ws, const ParameterLayout& layout,
                        const VectorRef& q, const VectorRef& qd, const VectorRef& qdd,
                        Eigen::Ref<Eigen::MatrixXd> Y, bool write_zeros);

/// A chain of at most 8 joints, one per body (body i's ancestors are the joints 0..i): the
/// regressors' fixed-size kernels, which can also write a subset of the columns.
inline bool is_short_chain(const Model& model) {
  return model.nv() <= 8 && model.num_bodies() == model.nv() && model.is_chain();
}

/// Inertial columns of Y1 (Y1 theta = M qd) and Y3 (Y3 theta = C^T qd) at (q, qd), no checks.
/// With `columns` (is_short_chain models only), inertial column c is written to column
/// columns[c] (size 10 num_bodies), or not at all where that is -1.
void momentum_regressors(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd,
                         Eigen::Ref<Eigen::MatrixXd> Y1, Eigen::Ref<Eigen::MatrixXd> Y3,
                         bool write_zeros, const int* columns = nullptr);

/// The same and the inertial columns of Yg (Yg theta = g(q), the standard regressor at qd = qdd
/// = 0) from the same pass over the tree, no checks.
void momentum_and_gravity_regressors(const Model& model, Scratch& s, const VectorRef& q,
                                     const VectorRef& qd, Eigen::Ref<Eigen::MatrixXd> Y1,
                                     Eigen::Ref<Eigen::MatrixXd> Yg, Eigen::Ref<Eigen::MatrixXd> Y3,
                                     bool write_zeros, const int* columns = nullptr);

/// The Slotine-Li products of regressors.hpp without their argument checks, for callers that
/// checked the same arguments already (BaseRegressorProducts, the _into forms): Y theta into tau
/// (size nv), Y^T s into ys (size layout.size()). ws must be made for model and layout.
void slotine_li_times_unchecked(const Model& model, Workspace& ws, const ParameterLayout& layout,
                                const VectorRef& q, const VectorRef& qd, const VectorRef& qd_r,
                                const VectorRef& qdd_r, const VectorRef& theta,
                                Eigen::Ref<Eigen::VectorXd> tau);
void slotine_li_transpose_times_unchecked(const Model& model, Workspace& ws, const ParameterLayout& layout,
                                          const VectorRef& q, const VectorRef& qd, const VectorRef& qd_r,
                                          const VectorRef& qdd_r, const VectorRef& s,
                                          Eigen::Ref<Eigen::VectorXd> ys);
void slotine_li_times_and_transpose_times_unchecked(const Model& model, Workspace& ws,
                                                    const ParameterLayout& layout, const VectorRef& q,
                                                    const VectorRef& qd, const VectorRef& qd_r,
                                                    const VectorRef& qdd_r, const VectorRef& theta,
                                                    const VectorRef& s, Eigen::Ref<Eigen::VectorXd> tau,
                                                    Eigen::Ref<Eigen::VectorXd> ys);

}  // namespace ardl::detail
