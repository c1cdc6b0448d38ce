#include "ardl/control/gain_design.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <string>

#include "../model/check_inputs.hpp"
#include "ardl/algorithms/dynamics.hpp"
#include "ardl/core/errors.hpp"
#include "ardl/regressors/regressors.hpp"

namespace ardl::control {

namespace {

void check_samples(const char* fn, const Model& model, const Eigen::Ref<const Eigen::MatrixXd>& q) {
  if (q.rows() != model.nq())
    throw DimensionError(std::string(fn) + "(): q has " + std::to_string(q.rows()) +
                         " rows, expected model.nq() = " + std::to_string(model.nq()) + " (model \"" +
                         model.name() + "\")");
  if (q.cols() < 1) throw InvalidArgumentError(std::string(fn) + "(): no sample (q has no column)");
  ardl::detail::check_finite(fn, "q", q);
}

}  // namespace

Eigen::VectorXd inertia_scaled_feedback_gains(const Model& model, const Eigen::Ref<const Eigen::MatrixXd>& q,
                                              double bandwidth, double dt, double max_radius) {
  const char* fn = "inertia_scaled_feedback_gains";
  check_samples(fn, model, q);
  ardl::detail::check_positive_finite(fn, "bandwidth", bandwidth);
  ardl::detail::check_positive_finite(fn, "dt", dt);
  if (!(max_radius > 0))  // +inf allowed: no bound
    ardl::detail::throw_invalid_value(fn, "max_radius", max_radius, "positive");
  Workspace ws(model);
  Eigen::VectorXd kd = bandwidth * mass_matrix(model, ws, q.col(0)).diagonal();
  const Eigen::VectorXd root = kd.cwiseSqrt();
  double radius = 0.0;
  for (Eigen::Index k = 0; k < q.cols(); ++k) {
    // M^-1 K_D is similar to the symmetric K^1/2 M^-1 K^1/2: real, positive eigenvalues.
    Eigen::LLT<Eigen::MatrixXd> llt(mass_matrix(model, ws, q.col(k)));
    if (llt.info() != Eigen::Success)
      throw PhysicalConsistencyError(std::string(fn) + "(): the mass matrix is not positive definite at sample " +
                                     std::to_string(k));
    const Eigen::MatrixXd A = root.asDiagonal() * llt.solve(Eigen::MatrixXd(root.asDiagonal()));
    radius = std::max(radius, dt * Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A, Eigen::EigenvaluesOnly)
                                       .eigenvalues().maxCoeff());
  }
  if (radius > max_radius) kd *= max_radius / radius;
  return kd;
}

Eigen::VectorXd mass_normalized_adaptation_gains(const Model& model, const ParameterLayout& layout,
                                                 const BaseParameters& base,
                                                 const Eigen::Ref<const Eigen::MatrixXd>& q,
                                                 const Eigen::Ref<const Eigen::MatrixXd>& qd,
                                                 const Eigen::Ref<const Eigen::MatrixXd>& qdd, double rate) {
  const char* fn = "mass_normalized_adaptation_gains";
  check_samples(fn, model, q);
  if (qd.rows() != model.nv() || qdd.rows() != model.nv() || qd.cols() != q.cols() || qdd.cols() != q.cols())
    throw DimensionError(std::string(fn) + "(): qd and qdd must be model.nv() x " + std::to_string(q.cols()) +
                         " like q, got " + std::to_string(qd.rows()) + " x " + std::to_string(qd.cols()) +
                         " and " + std::to_string(qdd.rows()) + " x " + std::to_string(qdd.cols()));
  ardl::detail::check_finite(fn, "qd", qd);
  ardl::detail::check_finite(fn, "qdd", qdd);
  if (!layout.fits(model))
    throw DimensionError(std::string(fn) + "(): the parameter layout was made for another model "
                         "than \"" + model.name() + "\"");
  if (base.full_size() != layout.size())
    throw DimensionError(std::string(fn) + "(): the base parameters were computed for another layout");
  ardl::detail::check_positive_finite(fn, "rate", rate);
  Workspace ws(model, layout);
  Eigen::VectorXd scale = Eigen::VectorXd::Zero(base.size());
  for (Eigen::Index k = 0; k < q.cols(); ++k) {
    const Eigen::VectorXd m = mass_matrix(model, ws, q.col(k)).diagonal();
    for (Eigen::Index j = 0; j < m.size(); ++j)
      if (!(m[j] > 0.0))
        throw PhysicalConsistencyError(
            std::string(fn) + "(): M(" + std::to_string(j) + ", " + std::to_string(j) + ") = " +
            std::to_string(m[j]) + " at sample " + std::to_string(k) + ": joint '" +
            model.body(ardl::detail::body_of_coordinate(model, static_cast<int>(j))).joint_name +
            "' moves no mass");
    const Eigen::MatrixXd Yb = base.reduce(slotine_li_regressor(model, ws, layout, q.col(k), qd.col(k),
                                                                qd.col(k), qdd.col(k)));
    scale += (m.cwiseInverse().asDiagonal() * Yb.cwiseAbs2()).colwise().sum().transpose();
  }
  scale /= static_cast<double>(q.cols());
  const double largest = scale.maxCoeff();
  Eigen::VectorXd gains(base.size());
  double largest_gain = 0.0;
  for (int c = 0; c < base.size(); ++c)
    if (scale[c] > 1e-12 * largest) largest_gain = std::max(largest_gain, rate / scale[c]);
  for (int c = 0; c < base.size(); ++c) gains[c] = scale[c] > 1e-12 * largest ? rate / scale[c] : largest_gain;
  return gains;
}

}  // namespace ardl::control
