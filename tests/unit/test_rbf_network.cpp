// The RBF network and its semi-parametric consistency transform (docs/algorithms.md §8): RLS
// against batch ridge regression, approximation of a smooth function, the transform against
// retraining, the fast step against a plain reference step, sparse against dense, bad input and
// no allocation. malloc is interposed in this executable (support/allocation_counter.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "ardl/core/errors.hpp"
#include "ardl/learning/rbf_network.hpp"
#include "ardl/learning/semi_parametric_rbf_network.hpp"
#include "support/allocation_counter.hpp"

namespace ardl::test {
namespace {

using learning::RbfNetwork;
using learning::RbfNetworkOptions;
using learning::SemiParametricRbfNetwork;

RbfNetworkOptions box_options(int inputs, int outputs, int k, double half_width = 1.0) {
  RbfNetworkOptions o;
  o.input_lower = Eigen::VectorXd::Constant(inputs, -half_width);
  o.input_upper = Eigen::VectorXd::Constant(inputs, half_width);
  o.outputs = outputs;
  o.basis_count = k;
  return o;
}

Eigen::VectorXd uniform(std::mt19937& rng, int n, double a = -1.0, double b = 1.0) {
  std::uniform_real_distribution<double> u(a, b);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

Eigen::MatrixXd uniform(std::mt19937& rng, int r, int c) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd m(r, c);
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < r; ++i) m(i, j) = u(rng);
  return m;
}

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
}

// The per-step algorithm of docs/algorithms.md §8 written out plainly: full P, D as n matrices
// k x p, every pass separate. The fast SemiParametricRbfNetwork is compared with it.
struct ReferenceStep {
  ReferenceStep(const RbfNetworkOptions& o, int p)
      : net(o), rho(o.forgetting), W(Eigen::MatrixXd::Zero(o.outputs, o.basis_count)),
        P(o.p0 * Eigen::MatrixXd::Identity(o.basis_count, o.basis_count)),
        D(static_cast<std::size_t>(o.outputs), Eigen::MatrixXd::Zero(o.basis_count, p)) {}

  void learn(const Eigen::VectorXd& x, const Eigen::VectorXd& tau, const Eigen::MatrixXd& Y,
             const Eigen::VectorXd& theta, const Eigen::VectorXd& dtheta) {
    Eigen::VectorXd t(net.basis_count());
    net.activations(x, t);
    for (int a = 0; a < W.rows(); ++a) W.row(a) += (D[a] * dtheta).transpose();  // step 4
    const Eigen::VectorXd f = tau - Y * theta;                                    // step 5
    const Eigen::VectorXd e = f - W * t;
    const Eigen::VectorXd u = P * t;                                              // step 6
    const double sigma = rho + t.dot(u);
    const Eigen::VectorXd g = u / sigma;
    W += e * g.transpose();                                                       // step 7
    for (int a = 0; a < W.rows(); ++a) {                                          // step 8
      const Eigen::RowVectorXd E = -Y.row(a) - t.transpose() * D[a];
      D[a] += g * E;
    }
    P = (P - g * u.transpose()) / rho;                                            // step 9
    P = 0.5 * (P + P.transpose()).eval();
  }

  RbfNetwork net;
  double rho;
  Eigen::MatrixXd W, P;
  std::vector<Eigen::MatrixXd> D;
};

TEST(RbfNetwork, RlsEqualsBatchRidgeRegression) {
  for (double rho : {1.0, 0.98}) {
    for (int batch : {1, 5}) {
      RbfNetworkOptions o = box_options(3, 2, 64);
      o.forgetting = rho;
      o.update_batch = batch;
      o.p0 = 10.0;
      RbfNetwork net(o);
      std::mt19937 rng(7);
      const int N = 203;
      Eigen::MatrixXd A = Eigen::MatrixXd::Identity(64, 64) * (std::pow(rho, N) / o.p0);
      Eigen::MatrixXd B = Eigen::MatrixXd::Zero(64, 2);
      Eigen::VectorXd t(64);
      for (int s = 1; s <= N; ++s) {
        const Eigen::VectorXd x = uniform(rng, 3), y = uniform(rng, 2);
        net.learn(x, y);
        net.activations(x, t);
        const double w = std::pow(rho, N - s);
        A += w * t * t.transpose();
        B += w * t * y.transpose();
      }
      const Eigen::MatrixXd Wbatch = A.ldlt().solve(B).transpose();
      const double error = relative(net.weights(), Wbatch);
      const double gain_error = relative(net.gain(), A.inverse());
      std::cout << "rho " << rho << " batch " << batch << ": W rel. error " << error
                << ", P rel. error " << gain_error << "\n";
      EXPECT_LT(error, 1e-10);
      EXPECT_LT(gain_error, 1e-10);
    }
  }
}

TEST(RbfNetwork, ApproximatesSmoothFunctionOnCompactSet) {
  // f(x) = [sin(2 x0) cos(x1), 0.5 x0 x1 + exp(-x0^2)] on [-1, 1]^2, 256 basis functions, 4000
  // random samples, the default width; RMS error on 2000 other points of the box below 1.5e-2
  // (measured 1.05e-2; the functions' RMS values are about 0.3 and 0.7).
  RbfNetworkOptions o = box_options(2, 2, 256);
  RbfNetwork net(o);
  auto f = [](const Eigen::VectorXd& x) {
    return Eigen::Vector2d(std::sin(2 * x[0]) * std::cos(x[1]), 0.5 * x[0] * x[1] + std::exp(-x[0] * x[0]));
  };
  std::mt19937 rng(11);
  for (int s = 0; s < 4000; ++s) {
    const Eigen::VectorXd x = uniform(rng, 2);
    net.learn(x, f(x));
  }
  double sum = 0.0;
  Eigen::VectorXd y(2);
  for (int s = 0; s < 2000; ++s) {
    const Eigen::VectorXd x = uniform(rng, 2);
    net.predict(x, y);
    sum += (y - f(x)).squaredNorm();
  }
  const double rms = std::sqrt(sum / 4000.0);
  std::cout << "RMS error " << rms << " (beta " << net.width() << ")\n";
  EXPECT_LT(rms, 1.5e-2);
}

struct History {
  std::vector<Eigen::VectorXd> x, tau, theta, dtheta;
  std::vector<Eigen::MatrixXd> Y;
};

History random_history(int steps, int inputs, int n, int p, unsigned seed, bool move = true) {
  std::mt19937 rng(seed);
  History h;
  Eigen::VectorXd theta = uniform(rng, p);
  for (int s = 0; s < steps; ++s) {
    const Eigen::VectorXd dtheta = move ? Eigen::VectorXd(0.05 * uniform(rng, p)) : Eigen::VectorXd::Zero(p);
    theta += dtheta;
    h.x.push_back(uniform(rng, inputs));
    h.tau.push_back(uniform(rng, n));
    h.Y.push_back(uniform(rng, n, p));
    h.theta.push_back(theta);
    h.dtheta.push_back(dtheta);
  }
  return h;
}

// The network trained from scratch on the whole history with the targets tau - Y theta_final.
Eigen::MatrixXd retrained(const RbfNetworkOptions& o, const History& h, const Eigen::VectorXd& theta) {
  RbfNetwork net(o);
  for (std::size_t s = 0; s < h.x.size(); ++s) net.learn(h.x[s], h.tau[s] - h.Y[s] * theta);
  return net.weights();
}

TEST(SemiParametricRbfNetwork, ConsistencyTransformEqualsRetraining) {
  const int d = 4, n = 3, p = 6;
  for (double threshold : {0.0, 0.05}) {
    for (double rho : {1.0, 0.99}) {
      RbfNetworkOptions o = box_options(d, n, 96);
      o.forgetting = rho;
      o.activation_threshold = threshold;
      o.update_batch = 4;
      const History h = random_history(250, d, n, p, 3);
      SemiParametricRbfNetwork model(o, p);
      for (std::size_t s = 0; s < h.x.size(); ++s) model.learn(h.x[s], h.tau[s], h.Y[s], h.theta[s], h.dtheta[s]);
      std::mt19937 rng(5);
      const Eigen::VectorXd last = 0.3 * uniform(rng, p);
      model.apply_parameter_change(last);
      const Eigen::MatrixXd W = retrained(o, h, h.theta.back() + last);
      const double error = relative(model.weights(), W);
      std::cout << "threshold " << threshold << " rho " << rho << ": transformed vs retrained rel. error "
                << error << " (active " << model.network().last_active_count() << " of 96)\n";
      EXPECT_LT(error, 1e-10);
      // Without the transform the weights are those of the stale targets.
      SemiParametricRbfNetwork stale(o, p, false);
      for (std::size_t s = 0; s < h.x.size(); ++s) stale.learn(h.x[s], h.tau[s], h.Y[s], h.theta[s], h.dtheta[s]);
      EXPECT_GT(relative(stale.weights(), W), 1e-2);
    }
  }
}

TEST(SemiParametricRbfNetwork, ZeroParameterChangeLeavesPlainRls) {
  const int d = 3, n = 2, p = 4;
  RbfNetworkOptions o = box_options(d, n, 80);
  const History h = random_history(150, d, n, p, 9, false);
  SemiParametricRbfNetwork model(o, p);
  for (std::size_t s = 0; s < h.x.size(); ++s) model.learn(h.x[s], h.tau[s], h.Y[s], h.theta[s], h.dtheta[s]);
  const Eigen::MatrixXd W = retrained(o, h, h.theta.back());
  EXPECT_LT(relative(model.weights(), W), 1e-12);
  EXPECT_GT(model.sensitivity(0).cwiseAbs().maxCoeff(), 1e-3);  // D was learned, and had no effect
}

TEST(SemiParametricRbfNetwork, FastStepEqualsReferenceStep) {
  // The LWR IV shapes (21 inputs, 7 outputs, 43 parameters) with k = 192.
  const int d = 21, n = 7, p = 43, k = 192;
  for (int batch : {1, 3, 8}) {
    for (bool consistency : {true, false}) {
      RbfNetworkOptions o = box_options(d, n, k, 2.0);
      o.forgetting = 0.995;
      o.update_batch = batch;
      SemiParametricRbfNetwork fast(o, p, consistency);
      ReferenceStep reference(o, p);
      const History h = random_history(41, d, n, p, 21);
      for (std::size_t s = 0; s < h.x.size(); ++s) {
        fast.learn(h.x[s], h.tau[s], h.Y[s], h.theta[s], h.dtheta[s]);
        reference.learn(h.x[s], h.tau[s], h.Y[s], h.theta[s], consistency ? h.dtheta[s] : Eigen::VectorXd::Zero(p));
      }
      const double w = relative(fast.weights(), reference.W);
      const double g = relative(fast.network().gain(), reference.P);
      double dmax = 0.0;
      for (int a = 0; a < n; ++a) dmax = std::max(dmax, relative(fast.sensitivity(a), reference.D[a]));
      std::cout << "batch " << batch << (consistency ? "" : " (no transform)") << ": W " << w << ", P " << g
                << ", D " << dmax << "\n";
      EXPECT_LT(w, 1e-11);
      EXPECT_LT(g, 1e-11);
      EXPECT_LT(dmax, 1e-11);
    }
  }
}

TEST(RbfNetwork, SparseUpdateErrorAgainstDense) {
  // A smooth 6-D function on [-1, 1]^6, 256 basis functions, 3000 samples: test RMS error of the
  // dense RLS and of the sparse one. A threshold below every activation gives the dense result;
  // above, the decoupled update stays bounded and costs accuracy (figures printed).
  const int d = 6, kBasis = 256, kSamples = 3000;
  auto f = [](const Eigen::VectorXd& x) {
    Eigen::VectorXd y(2);
    y[0] = std::sin(x[0] + x[1]) * std::cos(x[2]) + 0.3 * x[3] * x[4];
    y[1] = std::exp(-0.5 * x.squaredNorm() / d) + 0.2 * std::sin(2 * x[5]);
    return y;
  };
  double dense_rms = 0.0;
  for (double threshold : {0.0, 1e-300, 1e-3, 1e-2, 1e-1}) {
    RbfNetworkOptions o = box_options(d, 2, kBasis);
    o.activation_threshold = threshold;
    RbfNetwork net(o);
    std::mt19937 rng(13);
    double active = 0.0;
    for (int s = 0; s < kSamples; ++s) {
      const Eigen::VectorXd x = uniform(rng, d);
      net.learn(x, f(x));
      active += net.last_active_count();
    }
    double sum = 0.0;
    Eigen::VectorXd y(2);
    for (int s = 0; s < 2000; ++s) {
      const Eigen::VectorXd x = uniform(rng, d);
      net.predict(x, y);
      sum += (y - f(x)).squaredNorm();
    }
    const double rms = std::sqrt(sum / 4000.0);
    if (threshold == 0.0) dense_rms = rms;
    std::cout << "threshold " << threshold << ": RMS error " << rms << ", mean active "
              << active / kSamples << " of " << kBasis << "\n";
    if (threshold == 1e-300) EXPECT_NEAR(rms, dense_rms, 1e-9 * dense_rms);
    if (threshold > 1e-300) {
      EXPECT_LT(rms, 0.2) << threshold;  // the function's RMS is about 0.6
      EXPECT_LT(active / kSamples, kBasis) << threshold;
      const Eigen::MatrixXd P = net.gain();
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P).eigenvalues().minCoeff(), 0.0) << threshold;
    }
  }
}

TEST(RbfNetwork, BadInputGivesTypedErrors) {
  const RbfNetworkOptions good = box_options(3, 2, 16);
  auto with = [&](auto change) {
    RbfNetworkOptions o = good;
    change(o);
    return o;
  };
  EXPECT_THROW(RbfNetwork(with([](RbfNetworkOptions& o) { o.basis_count = 0; })), InvalidArgumentError);
  EXPECT_THROW(RbfNetwork(with([](RbfNetworkOptions& o) { o.outputs = 0; })), InvalidArgumentError);
  EXPECT_THROW(RbfNetwork(with([](RbfNetworkOptions& o) { o.update_batch = 0; })), InvalidArgumentError);
  EXPECT_THROW(RbfNetwork(with([](RbfNetworkOptions& o) { o.input_upper[1] = o.input_lower[1]; })),
               InvalidArgumentError);
  EXPECT_THROW(RbfNetwork(with([](RbfNetworkOptions& o) { o.input_upper.resize(2); })), DimensionError);
  EXPECT_THROW(RbfNetwork(with([](RbfNetworkOptions& o) { o.input_lower[0] = NAN; })), NonFiniteError);
  for (double rho : {0.0, -0.5, 1.5, double(NAN)}) {
    EXPECT_THROW(RbfNetwork(with([&](RbfNetworkOptions& o) { o.forgetting = rho; })), InvalidArgumentError);
  }
  for (double p0 : {0.0, -1.0, double(INFINITY)}) {
    EXPECT_THROW(RbfNetwork(with([&](RbfNetworkOptions& o) { o.p0 = p0; })), InvalidArgumentError);
  }
  EXPECT_THROW(RbfNetwork(with([](RbfNetworkOptions& o) { o.width_scale = 0.0; })), InvalidArgumentError);
  EXPECT_THROW(RbfNetwork(with([](RbfNetworkOptions& o) { o.activation_threshold = -1.0; })),
               InvalidArgumentError);
  EXPECT_THROW(SemiParametricRbfNetwork(good, 0), InvalidArgumentError);

  RbfNetwork net(good);
  Eigen::VectorXd y(2), bad_y(3), t(16);
  EXPECT_THROW(net.predict(Eigen::VectorXd::Zero(2), y), DimensionError);
  EXPECT_THROW(net.predict(Eigen::VectorXd::Zero(3), bad_y), DimensionError);
  EXPECT_THROW(net.predict(Eigen::Vector3d(0, NAN, 0), y), NonFiniteError);
  EXPECT_THROW(net.learn(Eigen::VectorXd::Zero(3), Eigen::Vector2d(INFINITY, 0)), NonFiniteError);
  Eigen::VectorXd short_theta(15);
  EXPECT_THROW(net.activations(Eigen::VectorXd::Zero(3), short_theta), DimensionError);

  SemiParametricRbfNetwork model(good, 4);
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(3), tau = Eigen::VectorXd::Zero(2), th = Eigen::VectorXd::Zero(4);
  const Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(2, 4);
  EXPECT_NO_THROW(model.learn(x, tau, Y, th, th));
  EXPECT_THROW(model.learn(Eigen::VectorXd::Zero(4), tau, Y, th, th), DimensionError);
  EXPECT_THROW(model.learn(x, Eigen::VectorXd::Zero(3), Y, th, th), DimensionError);
  EXPECT_THROW(model.learn(x, tau, Eigen::MatrixXd::Zero(2, 5), th, th), DimensionError);
  EXPECT_THROW(model.learn(x, tau, Y, Eigen::VectorXd::Zero(5), th), DimensionError);
  EXPECT_THROW(model.learn(x, tau, Y, th, Eigen::VectorXd::Zero(3)), DimensionError);
  Eigen::MatrixXd Ynan = Y;
  Ynan(1, 2) = NAN;
  EXPECT_THROW(model.learn(x, tau, Ynan, th, th), NonFiniteError);
  EXPECT_THROW(model.learn(x, tau, Y, th, Eigen::Vector4d(0, 0, NAN, 0)), NonFiniteError);
  EXPECT_THROW(model.apply_parameter_change(Eigen::VectorXd::Zero(3)), DimensionError);
  EXPECT_THROW(model.sensitivity(2), InvalidArgumentError);
  EXPECT_EQ(model.name(), "rbf_network");
}

TEST(RbfNetwork, PredictAndLearnDoNotAllocate) {
  const int d = 21, n = 7, p = 43;
  for (double threshold : {0.0, 1e-3}) {
    RbfNetworkOptions o = box_options(d, n, 300, 2.0);
    o.activation_threshold = threshold;
    o.update_batch = 4;
    RbfNetwork net(o);
    SemiParametricRbfNetwork model(o, p);
    const History h = random_history(12, d, n, p, 1);
    Eigen::VectorXd y(n), t(300);
    const long count = allocations_during([&] {
      for (std::size_t s = 0; s < h.x.size(); ++s) {
        net.predict(h.x[s], y);
        net.learn(h.x[s], h.tau[s]);
        net.activations(h.x[s], t);
        model.predict(h.x[s], y);
        model.learn(h.x[s], h.tau[s], h.Y[s], h.theta[s], h.dtheta[s]);
        model.apply_parameter_change(h.dtheta[s]);
      }
      model.reset();
      net.reset();
    });
    if (count >= 0) EXPECT_EQ(count, 0) << "threshold " << threshold;
  }
}

TEST(RbfNetwork, MemoryGrowsWithTheTriangleOfP) {
  const RbfNetwork a(box_options(21, 7, 256, 2.0)), b(box_options(21, 7, 512, 2.0));
  EXPECT_GT(a.memory_bytes(), 256u * 257u / 2u * sizeof(double));
  EXPECT_LT(a.memory_bytes(), 2u * 256u * 256u * sizeof(double));
  EXPECT_GT(b.memory_bytes(), 3 * a.memory_bytes());
  const SemiParametricRbfNetwork m(box_options(21, 7, 256, 2.0), 43);
  EXPECT_GT(m.memory_bytes(), a.memory_bytes() + 7u * 256u * 43u * sizeof(double));
}

}  // namespace
}  // namespace ardl::test
