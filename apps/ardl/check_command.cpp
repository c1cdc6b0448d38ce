#include "check_command.hpp"

#include <ardl/ardl.hpp>
#include <ardl/sim/mujoco_parity.hpp>

#include <filesystem>
#include <algorithm>
#include <iostream>
#include <optional>
#include <random>

#include "format.hpp"

namespace ardl::app {

namespace {

/// Parity above this relative difference means the two files describe different robots; files
/// of one robot written with 7 or more significant digits agree better (the bundled LWR IV's
/// URDF and MJCF: 2.3e-10).
constexpr double kParityTolerance = 1e-6;

/// FILE.xml beside FILE.urdf, if it exists.
std::string mjcf_beside(const std::string& urdf) {
  std::filesystem::path p(urdf);
  p.replace_extension(".xml");
  return std::filesystem::exists(p) ? p.string() : std::string();
}

/// Forward dynamics at random states within the limits: M positive definite there.
std::string forward_dynamics_problem(const Model& model, int samples, unsigned seed) {
  Workspace ws(model);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::VectorXd lower = model.lower_position_limits(), upper = model.upper_position_limits();
  const int n = model.nv();
  Eigen::VectorXd q(n);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < samples; ++k) {
    for (int i = 0; i < n; ++i) {
      const double lo = std::isfinite(lower[i]) ? lower[i] : -M_PI;
      const double hi = std::isfinite(upper[i]) ? upper[i] : M_PI;
      q[i] = lo + (hi - lo) * unit(rng);
    }
    try {
      forward_dynamics(model, ws, q, zero, zero);
    } catch (const PhysicalConsistencyError& e) {
      return e.what();
    }
  }
  return {};
}

}  // namespace

int run_check(const CheckOptions& o) {
  int problems = 0;
  std::cout << "ardl check " << o.model << "\n";
  ModelCheckOptions load;
  load.strict = false;  // list every diagnostic; --strict counts them as problems below
  load.mimic_joints = o.mimic_independent ? MimicJoints::Independent : MimicJoints::Reject;
  std::optional<Model> loaded;
  try {
    loaded.emplace(io::load_urdf(o.model, load));
  } catch (const Error& e) {
    std::cout << "  load: FAILED: " << e.what() << "\n  result: the file does not load\n";
    return 1;
  }
  const Model& model = *loaded;
  std::cout << "  load: model \"" << model.name() << "\", " << model.nv() << " moving joints, "
            << model.frames().size() << " frames, total mass "
            << sig([&] {
                 double m = 0.0;
                 for (int i = 0; i < model.num_bodies(); ++i) m += model.body_parameters(i)[0];
                 return m;
               }())
            << " kg (moving bodies)\n";
  std::cout << "  diagnostics: " << (model.diagnostics().empty() ? "none" : std::to_string(model.diagnostics().size()))
            << "\n";
  for (const ModelDiagnostic& d : model.diagnostics()) {
    const bool problem = o.strict && d.kind == ModelDiagnostic::Kind::ImpossibleInertia;
    problems += problem ? 1 : 0;
    std::cout << "    " << (problem ? "PROBLEM " : "") << "[" << to_string(d.kind) << "] " << d.to_string() << "\n";
  }

  if (model.nv() > 0) {
    const std::string fd = forward_dynamics_problem(model, o.samples, o.seed);
    const bool massless = std::any_of(model.diagnostics().begin(), model.diagnostics().end(), [](const auto& d) {
      return d.kind == ModelDiagnostic::Kind::MasslessSubtree;
    });
    // A massless subtree is a loading diagnostic already: a singular M is then expected.
    std::cout << "  forward dynamics at " << o.samples << " random states: "
              << (fd.empty() ? "ok" : massless ? "M singular, as the massless-subtree diagnostic says (" + fd + ")" : fd)
              << "\n";
    if (!fd.empty() && !massless) ++problems;
  }

  const std::string mjcf = o.no_mujoco ? std::string() : (o.mjcf.empty() ? mjcf_beside(o.model) : o.mjcf);
  if (mjcf.empty()) {
    std::cout << "  MuJoCo parity: skipped (no MJCF given and none beside the file)\n";
  } else if (model.nv() > 0) {
    try {
      const sim::MujocoParity p = sim::compare_with_mujoco(model, mjcf, o.samples, o.seed);
      const bool ok = p.mass_matrix_error <= kParityTolerance && p.bias_error <= kParityTolerance;
      problems += ok ? 0 : 1;
      std::cout << "  MuJoCo parity with " << mjcf << " at " << p.samples
                << " random states: max |M - M_mujoco| / max |M_mujoco| = " << sig(p.mass_matrix_error, 2)
                << ", bias forces " << sig(p.bias_error, 2) << (ok ? ": ok" : ": MISMATCH (tolerance ")
                << (ok ? "" : sig(kParityTolerance, 2) + ")")
                << (p.armature.cwiseAbs().maxCoeff() > 0.0 ? " (MuJoCo's armature added to M)" : "") << "\n";
    } catch (const Error& e) {
      ++problems;
      std::cout << "  MuJoCo parity with " << mjcf << ": FAILED: " << e.what() << "\n";
    }
  }
  std::cout << "  result: " << (problems == 0 ? "ok" : std::to_string(problems) + (problems == 1 ? " problem" : " problems"))
            << "\n";
  return problems == 0 ? 0 : 1;
}

}  // namespace ardl::app
