#include "ardl/control/regressor_correction.hpp"

#include <memory>

#include "ardl/regressors/regressor_derivatives.hpp"
#include "ardl/core/errors.hpp"
#include "ardl/core/workspace.hpp"
#include "../model/check_inputs.hpp"

namespace ardl::control {

namespace {

/// What one RegressorCorrection owns: the robot, its workspace and the scratch of a call.
struct CorrectionState {
  Model model;
  ParameterLayout layout;
  std::vector<int> kept;
  Workspace ws;
  Eigen::VectorXd theta;  // E_b dtheta: zero outside the kept columns

  CorrectionState(const Model& m, const ParameterLayout& l, const BaseParameters& base)
      : model(m), layout(l), kept(base.independent_columns()), ws(m, l),
        theta(Eigen::VectorXd::Zero(l.size())) {}

  void operator()(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& dtheta,
                  Eigen::Ref<Eigen::VectorXd> h, Eigen::Ref<Eigen::MatrixXd> G) {
    const int nq = model.nq(), nv = model.nv();
    for (std::size_t i = 0; i < kept.size(); ++i) theta[kept[i]] = dtheta[static_cast<Eigen::Index>(i)];
    const auto q = x.head(nq), qd = x.segment(nq, nv), qdd = x.tail(nv);
    regressor_times_derivatives(model, ws, layout, q, qd, qdd, theta, h, G.leftCols(nq), G.middleCols(nq, nv),
                                G.rightCols(nv));
  }
};

}  // namespace

RegressorCorrection regressor_correction(const Model& model, const ParameterLayout& layout,
                                         const BaseParameters& base) {
  // G = dh/dx linearises the mixture in x = [q; qd; qdd]: quaternion coordinates have no such
  // derivative (the tangent columns of regressor_times_derivatives are nv, not nq).
  if (model.has_multi_dof_joints())
    detail::throw_multi_dof_unsupported(
        "regressor_correction", model,
        "differentiates in x = [q; qd; qdd], which needs single-coordinate joints");
  if (base.full_size() != layout.size())
    throw InvalidArgumentError("regressor_correction(): the base parameters have " +
                               std::to_string(base.full_size()) + " columns, the layout " +
                               std::to_string(layout.size()) + " (model \"" + model.name() + "\")");
  auto state = std::make_shared<CorrectionState>(model, layout, base);
  return [state](const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& dtheta,
                 Eigen::Ref<Eigen::VectorXd> h, Eigen::Ref<Eigen::MatrixXd> G) { (*state)(x, dtheta, h, G); };
}

}  // namespace ardl::control
