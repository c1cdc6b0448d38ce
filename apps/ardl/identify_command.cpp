#include "identify_command.hpp"

#include <ardl/ardl.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "format.hpp"
#include "identified_urdf.hpp"
#include "installed_files.hpp"
#include "trajectory_csv.hpp"

namespace ardl::app {

namespace {

// Keys in the order written (the report reads top-down: data, method, parameters, fit).
using json = nlohmann::ordered_json;

/// The rows of the stacked problem that belong to joint j: j, j + nv, j + 2 nv, ...
double joint_rms(const Eigen::VectorXd& v, int nv, int j) {
  const Eigen::Index samples = v.size() / nv;
  double sum = 0.0;
  for (Eigen::Index k = 0; k < samples; ++k) sum += v[k * nv + j] * v[k * nv + j];
  return samples > 0 ? std::sqrt(sum / static_cast<double>(samples)) : 0.0;
}

/// The sampling period of t, which the filtered path needs uniform.
double uniform_period(const Eigen::VectorXd& t, const std::string& source) {
  if (t.size() < 2)
    throw InvalidArgumentError(source + ": the filtered path (no qdd columns) needs a column 't' with "
                               "at least two sample times");
  const double dt = (t[t.size() - 1] - t[0]) / static_cast<double>(t.size() - 1);
  if (!(dt > 0.0)) throw InvalidArgumentError(source + ": column 't' does not increase");
  for (Eigen::Index k = 1; k < t.size(); ++k)
    if (std::abs(t[k] - t[k - 1] - dt) > 1e-6 * dt)
      throw InvalidArgumentError(source + ": row " + std::to_string(k + 2) + ": t - t(previous row) = " +
                                 sig(t[k] - t[k - 1], 9) + " s, the mean period is " + sig(dt, 9) +
                                 " s: the filtered path needs uniform sampling (or give qdd columns)");
  return dt;
}

ParameterLayout make_layout(const Model& model, const IdentifyOptions& o) {
  if (!o.friction && !o.armature && !o.offset) return ParameterLayout::inertial(model);
  JointParameterOptions j;
  j.viscous = j.coulomb = o.friction;
  j.armature = o.armature;
  j.offset = o.offset;
  j.coulomb_width = o.coulomb_width;
  return ParameterLayout::with_joint_parameters(model, j);
}

/// The model's own parameters when every body is physically consistent (the prior and start of
/// the physically consistent fit), else empty (the identification's default start).
Eigen::VectorXd feasible_nominal(const Model& model, const ParameterLayout& layout) {
  const Eigen::VectorXd theta = layout.parameters(model);
  for (int i = 0; i < model.num_bodies(); ++i)
    if (!is_physically_consistent(theta.segment<10>(10 * i), 1e-9)) return {};
  return theta;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  f.close();
  if (!f) throw Error("cannot write " + path.string());
}

/// fit.csv: per row of the problem's samples, the time, and per joint the measured (or filtered)
/// torque, the base-parameter fit and the physically consistent fit.
void write_fit_csv(const std::filesystem::path& path, const Model& model, const Eigen::VectorXd& times,
                   const Eigen::VectorXd& T, const Eigen::VectorXd& fit, const Eigen::VectorXd& physical) {
  std::ofstream f(path);
  const int nv = model.nv();
  f << "t";
  for (int j = 0; j < nv; ++j) f << ",tau_" << model.body(j).joint_name;
  for (int j = 0; j < nv; ++j) f << ",fit_" << model.body(j).joint_name;
  if (physical.size() > 0)
    for (int j = 0; j < nv; ++j) f << ",physical_" << model.body(j).joint_name;
  f << "\n";
  f.precision(17);
  const Eigen::Index samples = T.size() / nv;
  for (Eigen::Index k = 0; k < samples; ++k) {
    f << times[k];
    for (int j = 0; j < nv; ++j) f << ',' << T[k * nv + j];
    for (int j = 0; j < nv; ++j) f << ',' << fit[k * nv + j];
    if (physical.size() > 0)
      for (int j = 0; j < nv; ++j) f << ',' << physical[k * nv + j];
    f << '\n';
  }
  f.close();
  if (!f) throw Error("cannot write " + path.string());
}

}  // namespace

int run_identify(const IdentifyOptions& o) {
  const Model model = io::load_urdf(o.model);
  // The CSV has one column per joint coordinate (q, qd, qdd and tau alike).
  for (int i = 0; i < model.num_bodies() && model.has_multi_dof_joints(); ++i)
    if (!model.joint_model(i).single_dof())
      throw ModelError("ardl identify: " + o.model + ": joint '" + model.body(i).joint_name + "' is " +
                       to_string(model.joint_model(i).type()) +
                       "; identification from a CSV takes revolute, continuous and prismatic joints only");
  const TrajectoryCsv csv = read_trajectory_csv(o.data, model);
  const int nv = model.nv();
  const Eigen::Index samples = csv.data.q.cols();
  const ParameterLayout layout = make_layout(model, o);
  const BaseParameters base = compute_base_parameters(model, layout);

  // With accelerations, every sample is a row block; without, the filtered regressor (no qdd)
  // over uniformly sampled rows, its first samples (the filter's start) skipped.
  json report;
  RegressionProblem reduced, full;
  Eigen::VectorXd times;
  const bool filtered = !csv.has_qdd;
  if (!filtered) {
    reduced = stack_regressors(model, layout, csv.data, &base);
    if (o.physical) full = stack_regressors(model, layout, csv.data);
    times = csv.t.size() > 0 ? csv.t : Eigen::VectorXd::LinSpaced(samples, 0.0, static_cast<double>(samples - 1));
    report["method"] = "accelerations";
  } else {
    const double dt = uniform_period(csv.t, o.data);
    if (!(o.cutoff_hz < 0.5 / dt))
      throw InvalidArgumentError("--cutoff " + sig(o.cutoff_hz) + " Hz is not below the Nyquist frequency " +
                                 sig(0.5 / dt) + " Hz of the data");
    // The filter's start decays as a^k, a = exp(-2 pi f_c dt): skip to a^k < 1e-3.
    const int skip = static_cast<int>(std::ceil(std::log(1e3) / (2.0 * M_PI * o.cutoff_hz * dt)));
    if (skip >= samples)
      throw InvalidArgumentError(o.data + ": " + std::to_string(samples) + " samples, the filter's start at " +
                                 sig(o.cutoff_hz) + " Hz takes " + std::to_string(skip));
    reduced = stack_filtered_regressors(model, layout, csv.data, o.cutoff_hz, dt, skip, &base);
    if (o.physical) full = stack_filtered_regressors(model, layout, csv.data, o.cutoff_hz, dt, skip);
    times = csv.t.tail(samples - skip);
    report["method"] = "filtered";
    report["cutoff_hz"] = o.cutoff_hz;
    report["dt"] = dt;
    report["skipped_samples"] = skip;
  }
  const LeastSquaresResult ls = o.weighted ? weighted_least_squares(reduced) : least_squares(reduced);
  const Eigen::VectorXd fit = reduced.W * ls.estimate;

  Eigen::VectorXd physical_fit;
  PhysicalIdentificationResult phys;
  if (o.physical) {
    PhysicalIdentificationOptions po;
    po.initial = po.prior = feasible_nominal(model, layout);
    phys = identify_physically_consistent(model, layout, full, po);
    physical_fit = full.W * phys.theta;
  }

  const std::filesystem::path out(o.output);
  std::filesystem::create_directories(out);
  report["ardl_version"] = ARDL_VERSION_STRING;
  report["data"] = o.data;
  report["model"] = o.model;
  report["samples"] = samples;
  report["weighted"] = o.weighted;
  report["layout"] = layout.names();
  json parameters = json::array();
  for (int k = 0; k < base.size(); ++k)
    parameters.push_back({{"name", base.names()[k]},
                          {"value", ls.estimate[k]},
                          {"standard_deviation", ls.standard_deviation[k]},
                          {"identifiable_alone", base.identifiable_alone(k)}});
  report["base_parameters"] = parameters;
  report["condition_number"] = ls.condition_number;
  report["residual_rms"] = ls.residual_rms;
  json joints = json::array();
  const Eigen::VectorXd residual = reduced.T - fit;
  Eigen::VectorXd residual_rms(nv), torque_rms(nv);
  for (int j = 0; j < nv; ++j) {
    residual_rms[j] = joint_rms(residual, nv, j);
    torque_rms[j] = joint_rms(reduced.T, nv, j);
  }
  for (int j = 0; j < nv; ++j)
    joints.push_back({{"name", model.body(j).joint_name},
                      {"residual_rms", residual_rms[j]},
                      {"torque_rms", torque_rms[j]},
                      {"noise", ls.joint_noise[j]}});
  report["joints"] = joints;
  if (o.physical) {
    json theta = json::array();
    for (int k = 0; k < layout.size(); ++k) theta.push_back({{"name", layout.names()[k]}, {"value", phys.theta[k]}});
    report["physically_consistent"] = {{"parameters", theta},
                                       {"residual_rms", phys.residual_rms},
                                       {"converged", phys.converged},
                                       {"newton_iterations", phys.newton_iterations},
                                       {"urdf", (out / "identified.urdf").string()}};
    write_text(out / "identified.urdf", urdf_with_parameters(o.model, model, layout, phys.theta));
  }
  write_text(out / "identification.json", report.dump(2) + "\n");
  write_fit_csv(out / "fit.csv", model, times, reduced.T, fit, physical_fit);

  int status = 0;
  std::string plot_note;
  if (o.plots) {
    const std::string command = "/usr/bin/python3 '" + plot_script() + "' torque-fit '" + (out / "fit.csv").string() +
                                "' '" + (out / "fit.png").string() + "'" + (filtered ? " --filtered" : "");
    if (std::system(command.c_str()) != 0) {
      std::cerr << "ardl identify: the plot could not be drawn (" << command
                << "; needs Debian's python3-matplotlib)\n";
      status = 1;
    } else {
      plot_note = ", " + (out / "fit.png").string();
    }
  }
  if (!o.quiet) {
    std::cout << "ardl identify: " << samples << " samples of " << nv << " joints from " << o.data << " ("
              << (filtered ? "no accelerations: filtered regressor, cut-off " + sig(o.cutoff_hz) + " Hz"
                           : std::string("accelerations given"))
              << ")\n"
              << base.size() << " base parameters of " << layout.size() << " ("
              << (o.weighted ? "weighted " : "") << "least squares), condition number "
              << sig(ls.condition_number) << ", residual rms " << sig(ls.residual_rms) << " N m\n\n"
              << "joint                      residual rms [N m]  torque rms [N m]\n";
    for (int j = 0; j < nv; ++j) {
      std::string name = model.body(j).joint_name;
      if (name.size() < 26) name += std::string(26 - name.size(), ' ');
      std::cout << name << column(residual_rms[j], 19) << column(torque_rms[j], 18) << "\n";
    }
    if (o.physical)
      std::cout << "\nphysically consistent full parameters: residual rms " << sig(phys.residual_rms) << " N m, "
                << (phys.converged ? "converged" : "not converged") << " after " << phys.newton_iterations
                << " Newton iterations\n";
    std::cout << "\nwrote " << (out / "identification.json").string() << ", " << (out / "fit.csv").string()
              << (o.physical ? ", " + (out / "identified.urdf").string() : std::string()) << plot_note << "\n";
  }
  return status;
}

}  // namespace ardl::app
