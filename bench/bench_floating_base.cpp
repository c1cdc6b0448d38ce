// Floating-base benchmark: a humanoid-like tree (a torso, two arms and two legs of six revolute
// joints each) on three roots, each with the nominal inertias:
//   fixed     the torso welded to the world: 24 DOF, the fast passes;
//   six_axis  the torso on three prismatic and three revolute joints (massless links between):
//             30 DOF of single-coordinate joints, the fast passes;
//   floating  the torso on a floating joint (position and unit quaternion): 30 DOF, the
//             single-coordinate passes on the tree below the root (Model::floating_base_subtree()).
// Benchmarks are named ARDL/<algorithm>/<root>: rnea (inverse_dynamics), crba (mass_matrix),
// aba (forward_dynamics), regressor (inverse_dynamics_regressor, inertial layout).
#include <random>
#include <string>

#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include "ardl/ardl.hpp"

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
  explicit Fixture(Root root)
      : model(humanoid(root)), layout(ParameterLayout::inertial(model)), ws(model, layout) {
    std::mt19937_64 rng(1);
    q = random_configuration(model, rng);
    qd = Eigen::VectorXd::Random(model.nv());
    qdd = Eigen::VectorXd::Random(model.nv());
    tau = inverse_dynamics(model, ws, q, qd, qdd);
  }
  Model model;
  ParameterLayout layout;
  Workspace ws;
  Eigen::VectorXd q, qd, qdd, tau;
};

template <class F>
void run(benchmark::State& state, Root root, F f) {
  Fixture x(root);
  for (auto _ : state) benchmark::DoNotOptimize(f(x).data());
  state.counters["nv"] = x.model.nv();
}

void rnea(benchmark::State& s, Root r) {
  run(s, r, [](Fixture& x) -> const Eigen::VectorXd& { return inverse_dynamics(x.model, x.ws, x.q, x.qd, x.qdd); });
}
void crba(benchmark::State& s, Root r) {
  run(s, r, [](Fixture& x) -> const Eigen::MatrixXd& { return mass_matrix(x.model, x.ws, x.q); });
}
void aba(benchmark::State& s, Root r) {
  run(s, r, [](Fixture& x) -> const Eigen::VectorXd& { return forward_dynamics(x.model, x.ws, x.q, x.qd, x.tau); });
}
void regressor(benchmark::State& s, Root r) {
  run(s, r, [](Fixture& x) -> const Eigen::MatrixXd& {
    return inverse_dynamics_regressor(x.model, x.ws, x.layout, x.q, x.qd, x.qdd);
  });
}

const char* kRoots[] = {"fixed", "six_axis", "floating"};

const bool kRegistered = [] {
  for (int r = 0; r < 3; ++r) {
    const Root root = static_cast<Root>(r);
    benchmark::RegisterBenchmark((std::string("ARDL/rnea/") + kRoots[r]).c_str(), rnea, root);
    benchmark::RegisterBenchmark((std::string("ARDL/crba/") + kRoots[r]).c_str(), crba, root);
    benchmark::RegisterBenchmark((std::string("ARDL/aba/") + kRoots[r]).c_str(), aba, root);
    benchmark::RegisterBenchmark((std::string("ARDL/regressor/") + kRoots[r]).c_str(), regressor, root);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
