#include "ardl/regressors/regressor_derivatives.hpp"

#include <cmath>
#include <string>

#include "../algorithms/common.hpp"
#include "../algorithms/rnea_derivatives.hpp"
#include "ardl/core/errors.hpp"

namespace ardl {

void regressor_times_derivatives(const Model& model, Workspace& ws, const ParameterLayout& layout,
                                 const VectorRef& q, const VectorRef& qd, const VectorRef& qdd,
                                 const VectorRef& theta, Eigen::Ref<Eigen::VectorXd> tau,
                                 Eigen::Ref<Eigen::MatrixXd> dtau_dq, Eigen::Ref<Eigen::MatrixXd> dtau_dqd,
                                 Eigen::Ref<Eigen::MatrixXd> dtau_dqdd) {
  const char* fn = "regressor_times_derivatives";
  detail::check_workspace_any_joints(fn, model, ws);
  if (!layout.fits(model))
    throw DimensionError(std::string(fn) + "(): the parameter layout was made for another model "
                         "than \"" + model.name() + "\"");
  detail::check_state_and_outputs(fn, model, ws, q, qd, qdd, dtau_dq, dtau_dqd);
  detail::check_output(fn, "dtau_dqdd", dtau_dqdd.rows(), dtau_dqdd.cols(), model.nv(), model.nv(),
                       model);
  if (tau.size() != model.nv())
    detail::check_output(fn, "tau", tau.size(), 1, model.nv(), 1, model);
  detail::check_arg(fn, "theta", theta, layout.size(), "layout.size()", model, ws);
  detail::rnea_derivatives(model, ws.scratch(), q, qd, qdd, theta.data(), dtau_dq, dtau_dqd,
                           &dtau_dqdd, tau.data());
  // The joint columns: one group per velocity coordinate v, on the diagonal.
  if (layout.per_joint() == 0) return;
  for (int v = 0; v < model.nv(); ++v) {
    if (int c = layout.joint_column(v, JointParameter::Viscous); c >= 0) {
      dtau_dqd(v, v) += theta[c];
      tau[v] += theta[c] * qd[v];
    }
    if (int c = layout.joint_column(v, JointParameter::Coulomb); c >= 0) {
      const double width = layout.coulomb_width(v), t = std::tanh(qd[v] / width);
      dtau_dqd(v, v) += theta[c] * (1.0 - t * t) / width;
      tau[v] += theta[c] * t;
    }
    if (int c = layout.joint_column(v, JointParameter::Offset); c >= 0) tau[v] += theta[c];
    if (int c = layout.joint_column(v, JointParameter::Armature); c >= 0) {
      dtau_dqdd(v, v) += theta[c];
      tau[v] += theta[c] * qdd[v];
    }
  }
}

void regressor_times_derivatives(const Model& model, Workspace& ws, const ParameterLayout& layout,
                                 const VectorRef& q, const VectorRef& qd, const VectorRef& qdd,
                                 const VectorRef& theta, Eigen::Ref<Eigen::MatrixXd> dtau_dq,
                                 Eigen::Ref<Eigen::MatrixXd> dtau_dqd,
                                 Eigen::Ref<Eigen::MatrixXd> dtau_dqdd) {
  auto tau = ws.scratch().derivatives.tau_out.head(model.nv());
  regressor_times_derivatives(model, ws, layout, q, qd, qdd, theta, tau, dtau_dq, dtau_dqd, dtau_dqdd);
}

}  // namespace ardl
