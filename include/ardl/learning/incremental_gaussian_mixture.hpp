// Incremental Gaussian mixture model in precision form (FIGMN, Pinto & Engel 2015), Gaussian
// mixture regression, and the affine component map of the semi-parametric consistency transform
// (docs/algorithms.md §9).
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "ardl/learning/residual_model.hpp"

namespace ardl::learning {

/// The x with P(X <= x) = p for X chi-square distributed with `dof` degrees of freedom: the
/// Wilson-Hilferty approximation refined by safeguarded Newton steps on the exact CDF (the
/// regularised incomplete gamma function), to about 1e-14 relative.
/// @throws InvalidArgumentError for dof < 1 or p outside (0, 1).
double chi_square_quantile(int dof, double p);

/// The x with P(X > x) = alpha (the critical value chi2_{dof, 1 - alpha}), accurate also for an
/// alpha far below the spacing of doubles near 1.
/// @throws InvalidArgumentError for dof < 1 or alpha outside (0, 1).
double chi_square_critical_value(int dof, double alpha);

/// What IncrementalGaussianMixture::learn() does with a novel sample when max_components
/// components exist.
enum class CapacityPolicy {
  /// The component with the smallest accumulated posterior sp is replaced by the new one (the
  /// default): the mixture keeps covering the region the data are in now, and the component
  /// given up is the one with the least evidence. Stretching an existing component to a far
  /// sample instead would blow up its covariance and spoil its predictions where it was good.
  ReplaceWeakest,
  /// No component is created: the sample updates the existing ones as a non-novel sample would.
  UpdateExisting,
};

/// Settings of IncrementalGaussianMixture. The joint vector is z = [x; y] of size
/// D = inputs + outputs.
struct IncrementalGaussianMixtureOptions {
  int inputs = 0;   ///< size of x (positive)
  int outputs = 0;  ///< size of y (positive)
  /// The range r of each entry of z (size D, positive and finite): a new component's covariance
  /// is C_ini = diag(delta r)^2.
  Eigen::VectorXd range;
  /// Initial standard deviation as a fraction of the range (positive and finite).
  double delta = 0.1;
  /// Novelty level beta in (0, 1): a sample whose squared Mahalanobis distance to every
  /// component is at least chi2_{D, 1 - beta} creates a component.
  double novelty = 0.1;
  /// Most components stored (at least 1); the storage for all of them is allocated at
  /// construction.
  int max_components = 50;
  /// Pruning age v_min (non-negative; negative: the default 2 D). A component is removed when
  /// v > v_min and sp < sp_min; prediction skips components with v < v_min unless none is older.
  double min_age = -1.0;
  /// Pruning support sp_min (non-negative, 0: no pruning; negative: the default D + 1).
  double min_support = -1.0;
  /// Forgetting sp <- (1 - 1 / max_support) sp + p(j|z) (at least 1; +infinity: none, the
  /// default). The weight of a sample is then at most 1 / 2 (a component's first update).
  double max_support = std::numeric_limits<double>::infinity();
  /// What a novel sample does when max_components components exist.
  CapacityPolicy capacity_policy = CapacityPolicy::ReplaceWeakest;
};

/// A Gaussian mixture over z = [x; y] learned one sample at a time. Component j stores its mean
/// mu_j, precision Lambda_j = C_j^{-1}, log|C_j|, accumulated posterior sp_j and age v_j; the
/// prior is p(j) = sp_j / sum sp. Per learn(z):
/// @code{.unparsed}
///   d_j^2 = (z - mu_j)^T Lambda_j (z - mu_j)     for every j
///   if no component or every d_j^2 >= chi2_{D,1-beta}: create mu = z, Lambda = C_ini^{-1},
///                                                        sp = v = 1 (see CapacityPolicy)
///   else, with p(j|z) ~ p(j) N(z; mu_j, C_j) (log-sum-exp), for every j:
///     v += 1, sp += p(j|z), w = p(j|z) / sp, e = z - mu_j
///     mu_j += w e
///     C_j  <- (1 - w) C_j + w (1 - w) e e^T          (the running covariance)
///   remove every j with v_j > v_min and sp_j < sp_min
/// @endcode
/// The covariance update is applied to the precision by one Sherman-Morrison step,
/// Lambda <- [Lambda - w u u^T / (1 + w s)] / (1 - w) with u = Lambda e, s = e^T u (u and s
/// are those of the distance, so a component costs one D x D product and one rank-one update),
/// and log|C| += D log(1 - w) + log(1 + w s). This is the exact running estimate: with one
/// component, mu is the sample mean and C = (C_ini + sum (z_i - mu)(z_i - mu)^T) / n. (The
/// printed FIGMN form (1 - w) C + w e* e*^T - dmu dmu^T with e* = z - mu_new is not, and can
/// lose positive definiteness on a new component's first updates.) A sample either creates a
/// component or updates the existing ones. A component whose update is below rounding
/// (w (1 + d_j^2) < 2^-56, e.g. a posterior that underflows) keeps its mean and precision.
///
/// predict() is Gaussian mixture regression with n x n solves only (n = outputs): per component
/// y_j = mu_y - Lambda_yy^{-1} Lambda_yx (x - mu_x), weights p(j) N(x; mu_x, C_xx) with
/// log|C_xx| = log|C| + log|Lambda_yy|.
///
/// transform() maps a component's data by y -> y - h - G (x - mu_x), i.e. z -> T z + b with
/// T = [1 0; -G 1]: the mean is moved, and the precision T^-T Lambda T^-1 is kept in factored
/// form, Lambda = T_S^-T Lambda~ T_S^-1 with the accumulated slope S (T(S) T(G) = T(S + G)), so
/// a transform costs O(n inputs) per component. learn() and predict() work on Lambda~ with
/// e~ = T_S^-1 e = [e_x; e_y + S e_x] (Lambda's rank-one update is Lambda~'s with u~ = Lambda~ e~;
/// Lambda_yy = Lambda~_yy and log|C| are unchanged by T), which adds O(n inputs) to each
/// component's O(D^2).
///
/// Storage for max_components components is allocated at construction; learn(), predict() and
/// transform() do not allocate. Cost per sample O(K D^2) (K components).
class IncrementalGaussianMixture {
 public:
  /// Gives h(mu_x) (size outputs) and G = dh/dx at mu_x (outputs x inputs) for a component with
  /// input mean mu_x: the affine map y -> y - h(mu_x) - G (x - mu_x) that transform() applies.
  using ComponentMap = std::function<void(const VectorRef& mean_x, Eigen::Ref<Eigen::VectorXd> h,
                                          Eigen::Ref<Eigen::MatrixXd> G)>;

  /// Checks the options, computes chi2_{D,1-beta} and allocates the storage of max_components
  /// components and the scratch of a step; the mixture starts empty.
  /// @throws InvalidArgumentError for inputs or outputs < 1, delta or a range entry not
  ///         positive and finite, novelty outside (0, 1), max_components < 1, a non-finite
  ///         min_age or min_support, or max_support < 1 (or NaN); DimensionError for a range of
  ///         a size other than inputs + outputs.
  explicit IncrementalGaussianMixture(const IncrementalGaussianMixtureOptions& options);

  /// One learning step on the joint sample z = [x; y] (size dimension()), as described above.
  /// No allocation.
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or infinity.
  void learn(const VectorRef& z);

  /// Gaussian mixture regression: the expected y at x (size inputs()) written into y (size
  /// outputs()); y = 0 while the mixture is empty. Components younger than v_min are skipped
  /// unless no component is older. No allocation.
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or infinity.
  void predict(const VectorRef& x, Eigen::Ref<Eigen::VectorXd> y);

  /// As predict(x, y), and the predictive covariance sum_j w_j (Lambda_yy,j^{-1} + y_j y_j^T)
  /// - y y^T written into variance (outputs x outputs; zero while the mixture is empty).
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or infinity.
  void predict(const VectorRef& x, Eigen::Ref<Eigen::VectorXd> y,
               Eigen::Ref<Eigen::MatrixXd> variance);

  /// The affine map z' = [x; y - h - G (x - mu_x)] applied to component j: mu_y -= h,
  /// Lambda_xx += Lambda_xy G + G^T Lambda_yx + G^T Lambda_yy G, Lambda_yx += Lambda_yy G;
  /// Lambda_yy, log|C| (|C'| = |C|), sp and v are unchanged. Exact for data mapped by an h
  /// affine in x. The precision's slope is accumulated (see the class comment): O(n inputs), no
  /// allocation.
  /// @throws DimensionError for j outside [0, components()) or wrong sizes (h: outputs,
  ///         G: outputs x inputs), NonFiniteError for NaN or infinity.
  void transform(int j, const VectorRef& h, const MatrixRef& G);

  /// transform(j, h, G) for every component, with h and G given by `map` at the component's
  /// input mean. No allocation (beyond what `map` does).
  /// @throws as transform(j, h, G).
  void transform(const ComponentMap& map);

  /// Adds a component with the given mean (size D), covariance (D x D, symmetric positive
  /// definite), support sp and age v, for warm starts and tests; when max_components exist, the
  /// one with the smallest sp is replaced. Factorises the covariance (may allocate).
  /// @throws DimensionError for wrong sizes, InvalidArgumentError for a covariance that is not
  ///         positive definite or a support not positive, NonFiniteError for NaN or infinity.
  void insert(const VectorRef& mean, const MatrixRef& covariance, double support = 1.0,
              double age = 1.0);

  /// Back to the empty mixture. No allocation.
  void reset();

  /// Number of components now.
  int components() const { return count_; }
  /// Size of x.
  int inputs() const { return nx_; }
  /// Size of y.
  int outputs() const { return ny_; }
  /// D = inputs() + outputs().
  int dimension() const { return d_; }
  /// The mean of component j (size D; j in [0, components())).
  VectorRef mean(int j) const;
  /// The precision Lambda_j = C_j^{-1} of component j (D x D, symmetric), formed from the
  /// stored factors (allocates; not for the control loop).
  Eigen::MatrixXd precision(int j) const;
  /// log|C_j| of component j.
  double log_determinant(int j) const;
  /// The prior p(j) = sp_j / sum sp of component j.
  double prior(int j) const;
  /// The accumulated posterior sp_j of component j.
  double support(int j) const;
  /// The age v_j of component j (learning steps since its creation, counting that one).
  double age(int j) const;
  /// chi2_{D, 1 - beta}, the squared distance from which a sample is novel.
  double novelty_threshold() const { return threshold_; }
  /// The pruning age v_min in use (the option or its default 2 D).
  double min_age() const { return min_age_; }
  /// The pruning support sp_min in use (the option or its default D + 1).
  double min_support() const { return min_support_; }
  /// Whether the last learn() created a component.
  bool created_last() const { return created_last_; }
  /// Number of components whose mean and precision the last learn() changed (0 when it created
  /// one).
  int updated_last() const { return updated_last_; }
  /// The options as given at construction.
  const IncrementalGaussianMixtureOptions& options() const { return options_; }
  /// Bytes of the component storage (for max_components) and the scratch.
  std::size_t memory_bytes() const;

 private:
  IncrementalGaussianMixtureOptions options_;
  int nx_, ny_, d_, max_;
  int ld_ = 0, lds_ = 0;  // D and outputs rounded up to a multiple of 8 (padded storage)
  int count_ = 0, updated_last_ = 0;
  double threshold_, min_age_, min_support_, forgetting_;
  double log_det_ini_;
  bool created_last_ = false;
  Eigen::VectorXd precision_ini_;  // diag(C_ini)^{-1}
  // Component storage: mean j = means_.col(j), precision j = the top D rows of
  // precisions_.middleCols(j D, D) (the padding rows below stay zero).
  Eigen::MatrixXd means_, precisions_;
  Eigen::VectorXd log_det_, support_, age_;
  // Scratch of a step.
  Eigen::MatrixXd u_;          // D x K: Lambda_j (z - mu_j)
  Eigen::VectorXd distance_;   // K: squared distances
  Eigen::VectorXd log_weight_; // K
  Eigen::VectorXd e_;          // D
  Eigen::MatrixXd y_j_;        // n x K: component predictions
  Eigen::VectorXd t_;          // D
  // Slope S_j of component j's accumulated map (n x inputs, rows padded to lds_):
  // shears_.middleCols(j inputs, inputs); sheared_[j] is 0 while S_j = 0.
  Eigen::MatrixXd shears_;
  std::vector<unsigned char> sheared_;
  Eigen::VectorXd shear_product_;  // S e_x
  // Cholesky factor of Lambda_yy,j (column j, n x n column-major), kept until learn() changes
  // the component (transform() leaves Lambda_yy as it is).
  Eigen::MatrixXd factors_;
  std::vector<unsigned char> factor_state_;
  static constexpr unsigned char kFactorStale = 0, kFactorValid = 1, kFactorFailed = 2;
  Eigen::VectorXd h_;          // n
  Eigen::MatrixXd g_;          // n x nx
  Eigen::VectorXd solve_;      // n
  Eigen::MatrixXd inverse_yy_;  // n x n

  double* precision_data(int j) { return precisions_.data() + static_cast<std::ptrdiff_t>(j) * ld_ * d_; }
  double* shear_data(int j) { return shears_.data() + static_cast<std::ptrdiff_t>(j) * lds_ * nx_; }
  void shear_forward(int j, double* e);
  void clear_shear(int j);
  const double* factor_yy(int j);
  void check_index(const char* who, int j) const;
  void create(const VectorRef& z);
  void remove(int j);
  void prune();
  void set_component(int j, const VectorRef& mean, double support, double age);
  void regress(const char* who, const VectorRef& x, Eigen::Ref<Eigen::VectorXd> y,
               Eigen::Ref<Eigen::MatrixXd>* variance);
  void apply_transform(int j, const VectorRef& h, const MatrixRef& G);
};

}  // namespace ardl::learning
