// Floating-base benchmark: a humanoid-like tree (a torso, two arms and two legs of six revolute
// joints each) on three roots, each with the nominal inertias:
//   fixed     the torso welded to the world: 24 DOF, the fast passes;
//   six_axis  the torso on three prismatic and three revolute joints (massless links between):
//             30 DOF of single-coordinate joints, the fast passes;
//   floating  the torso on a floating joint (position and unit quaternion): 30 DOF, the
//             single-coordinate passes on the tree below the root (Model::floating_base_subtree()).
// Benchmarks are named ARDL/<algorithm>/<root>: rnea (inverse_dynamics), crba (mass_matrix),
// aba (forward_dynamics), regressor (inverse_dynamics_regressor, inertial layout), derivatives
// (inverse_dynamics_derivatives: on a floating root the textbook pass). With ardl::sim
// (ARDL_BENCH_MJCF_DIR), also ARDL/<algorithm>/<model>_mjcf_free and <model>_mjcf_welded for the
// MJCF models of the floating-base tests (tests/data/mjcf): as written, and with the free joint
// removed (the root body welded to the world, MuJoCo's reading of a body without joints).
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include "ardl/ardl.hpp"
#ifdef ARDL_BENCH_MJCF_DIR
#include "ardl/sim/mjcf.hpp"
#endif

namespace {

using namespace ardl;

enum Root { kFixed = 0, kSixAxis = 1, kFloating = 2 };

Model humanoid(Root root) {
  ModelBuilder b("humanoid");
  auto link = [&](const std::string& name, double m, const Eigen::Vector3d& c) {
    b.add_link(name, m, c, Eigen::Vector3d(0.02 + 0.05 * m / 8.0, 0.02, 0.015).asDiagonal());
  };
  auto joint = [&](const std::string& name, JointType type, const std::string& parent,
                   const std::string& child, const Eigen::Vector3d& at, const Eigen::Vector3d& axis) {
    JointSpec j;
    j.name = name, j.type = type, j.parent = parent, j.child = child;
    j.origin.translation = at;
    j.axis = axis;
    b.add_joint(j);
  };
  auto massless = [&](const std::string& name) {
    LinkSpec l;
    l.name = name;
    b.add_link(l);
  };
  massless("world");
  link("torso", 20.0, {0.0, 0.0, 0.2});
  if (root == kFixed) {
    joint("root", JointType::Fixed, "world", "torso", {0, 0, 1}, {0, 0, 1});
  } else if (root == kFloating) {
    joint("root", JointType::Floating, "world", "torso", {0, 0, 1}, {0, 0, 1});
  } else {
    const char* names[] = {"tx", "ty", "tz", "rx", "ry"};
    const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                                    Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
    std::string parent = "world";
    for (int k = 0; k < 5; ++k) {
      massless(names[k]);
      joint(std::string("root_") + names[k], k < 3 ? JointType::Prismatic : JointType::Continuous,
            parent, names[k], k == 0 ? Eigen::Vector3d(0, 0, 1) : Eigen::Vector3d::Zero(), axes[k]);
      parent = names[k];
    }
    joint("root_rz", JointType::Continuous, parent, "torso", Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  }
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  const struct { const char* name; Eigen::Vector3d at, step; } limbs[] = {
      {"arm_l", {0.0, 0.2, 0.4}, {0.0, 0.05, -0.12}}, {"arm_r", {0.0, -0.2, 0.4}, {0.0, -0.05, -0.12}},
      {"leg_l", {0.0, 0.1, -0.1}, {0.0, 0.0, -0.18}}, {"leg_r", {0.0, -0.1, -0.1}, {0.0, 0.0, -0.18}}};
  for (const auto& limb : limbs) {
    std::string parent = "torso";
    for (int k = 0; k < 6; ++k) {
      const std::string child = std::string(limb.name) + std::to_string(k);
      link(child, 1.5 - 0.15 * k, 0.5 * limb.step);
      joint(child + "_joint", JointType::Revolute, parent, child, k == 0 ? limb.at : limb.step, axes[k % 3]);
      parent = child;
    }
  }
  return b.build();
}

struct Fixture {
  explicit Fixture(Model m) : model(std::move(m)), layout(ParameterLayout::inertial(model)), ws(model, layout) {
    std::mt19937_64 rng(1);
    q = random_configuration(model, rng);
    qd = Eigen::VectorXd::Random(model.nv());
    qdd = Eigen::VectorXd::Random(model.nv());
    tau = inverse_dynamics(model, ws, q, qd, qdd);
    dtau_dq.resize(model.nv(), model.nv());
    dtau_dqd.resize(model.nv(), model.nv());
  }
  Model model;
  ParameterLayout layout;
  Workspace ws;
  Eigen::VectorXd q, qd, qdd, tau;
  Eigen::MatrixXd dtau_dq, dtau_dqd;
};

#ifdef ARDL_BENCH_MJCF_DIR
/// An MJCF model of tests/data/mjcf, as written or with its free joint removed (welded).
Model mjcf_model(const std::string& name, bool welded) {
  std::ifstream in(std::string(ARDL_BENCH_MJCF_DIR) + "/" + name + ".xml");
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  if (welded) {
    const std::string::size_type at = xml.find("<freejoint");
    if (at != std::string::npos) xml.erase(at, xml.find("/>", at) + 2 - at);
  }
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("ardl_bench_" + name + (welded ? "_welded" : "") + ".xml")).string();
  std::ofstream(path) << xml;
  return sim::load_mjcf(path);
}
#endif

/// The model of a benchmark: the humanoid on one of its roots, or an MJCF model.
struct Case {
  Root root = kFixed;
  std::string mjcf;  // empty: the humanoid
  bool welded = false;
  Model model() const {
#ifdef ARDL_BENCH_MJCF_DIR
    if (!mjcf.empty()) return mjcf_model(mjcf, welded);
#endif
    return humanoid(root);
  }
};

template <class F>
void run(benchmark::State& state, const Case& c, F f) {
  Fixture x(c.model());
  for (auto _ : state) benchmark::DoNotOptimize(f(x).data());
  state.counters["nv"] = x.model.nv();
}

void rnea(benchmark::State& s, const Case& r) {
  run(s, r, [](Fixture& x) -> const Eigen::VectorXd& { return inverse_dynamics(x.model, x.ws, x.q, x.qd, x.qdd); });
}
void crba(benchmark::State& s, const Case& r) {
  run(s, r, [](Fixture& x) -> const Eigen::MatrixXd& { return mass_matrix(x.model, x.ws, x.q); });
}
void aba(benchmark::State& s, const Case& r) {
  run(s, r, [](Fixture& x) -> const Eigen::VectorXd& { return forward_dynamics(x.model, x.ws, x.q, x.qd, x.tau); });
}
void regressor(benchmark::State& s, const Case& r) {
  run(s, r, [](Fixture& x) -> const Eigen::MatrixXd& {
    return inverse_dynamics_regressor(x.model, x.ws, x.layout, x.q, x.qd, x.qdd);
  });
}

void derivatives(benchmark::State& s, const Case& r) {
  run(s, r, [](Fixture& x) -> const Eigen::MatrixXd& {
    inverse_dynamics_derivatives(x.model, x.ws, x.q, x.qd, x.qdd, x.dtau_dq, x.dtau_dqd);
    return x.dtau_dq;
  });
}

const char* kRoots[] = {"fixed", "six_axis", "floating"};

void register_case(const std::string& name, const Case& c) {
  benchmark::RegisterBenchmark(("ARDL/rnea/" + name).c_str(), rnea, c);
  benchmark::RegisterBenchmark(("ARDL/crba/" + name).c_str(), crba, c);
  benchmark::RegisterBenchmark(("ARDL/aba/" + name).c_str(), aba, c);
  benchmark::RegisterBenchmark(("ARDL/regressor/" + name).c_str(), regressor, c);
  benchmark::RegisterBenchmark(("ARDL/derivatives/" + name).c_str(), derivatives, c);
}

const bool kRegistered = [] {
  for (int r = 0; r < 3; ++r) register_case(kRoots[r], Case{static_cast<Root>(r), "", false});
#ifdef ARDL_BENCH_MJCF_DIR
  const char* files[][2] = {{"floating_humanoid", "humanoid_mjcf"}, {"floating_quadruped", "quadruped_mjcf"},
                            {"space_robot", "space_robot_mjcf"}};
  for (const auto& file : files)
    for (const bool welded : {false, true})
      register_case(std::string(file[1]) + (welded ? "_welded" : "_free"), Case{kFixed, file[0], welded});
#endif
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
