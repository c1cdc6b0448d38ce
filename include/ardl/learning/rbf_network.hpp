// Radial basis function network with per-sample recursive least squares: the non-parametric
// half of the semi-parametric model of [ARDL] eqs. 4-9 (docs/algorithms.md §8).
#pragma once

#include <cstddef>
#include <new>
#include <vector>

#include <Eigen/Core>

#include "ardl/learning/residual_model.hpp"

namespace ardl::learning {

namespace detail {
/// std::allocator with 64-byte (cache line, AVX-512 vector) alignment, for the streamed buffers
/// of RbfNetwork and SemiParametricRbfNetwork.
template <class T>
struct CacheAlignedAllocator {
  using value_type = T;
  CacheAlignedAllocator() = default;
  template <class U>
  CacheAlignedAllocator(const CacheAlignedAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64))); }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t(64)); }
  template <class U>
  bool operator==(const CacheAlignedAllocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const CacheAlignedAllocator<U>&) const noexcept { return false; }
};
/// A 64-byte aligned vector of doubles.
using AlignedDoubles = std::vector<double, CacheAlignedAllocator<double>>;
}  // namespace detail

/// Settings of RbfNetwork.
struct RbfNetworkOptions {
  ///@{
  /// The box of the centres (size inputs(), input_lower < input_upper entry by entry, finite).
  /// Inputs are normalised to [0,1] by it; inputs outside it are allowed.
  Eigen::VectorXd input_lower, input_upper;
  ///@}
  /// Number of outputs (>= 1).
  int outputs = 1;
  /// Number of basis functions k (>= 1); [ARDL] used 2048. P takes k(k+1)/2 doubles.
  int basis_count = 2048;
  /// Multiplies the width rule beta = width_scale / median(d_nn^2) (positive, finite). The
  /// default 0.25 (an activation of exp(-1/4) at the typical nearest-centre distance) gave 6x
  /// (2-D) and 5x (6-D) lower test errors than 1 on smooth functions; 0.1 is better still on
  /// very smooth targets at the price of a worse-conditioned P.
  double width_scale = 0.25;
  /// Initial gain P0 = p0 1 (positive, finite): a ridge of 1/p0 on the weights.
  double p0 = 100.0;
  /// Forgetting factor rho in (0, 1] of the RLS (1: none).
  double forgetting = 1.0;
  /// Sparse updates when positive: only the basis functions with an activation above it are
  /// learned (the RLS restricted to the active block of P, W and D: an approximation, see
  /// RbfNetwork). 0 (the default): every basis function, exactly.
  double activation_threshold = 0.0;
  /// Rank-one gain updates held back before they are folded into the stored gain (>= 1): the
  /// dense step reads the stored P once per sample and writes it once per `update_batch`
  /// samples (exact up to rounding). 1 folds every update at once. The default 4 was the fastest
  /// at k = 2048 on the LWR IV shapes (bench/README.md): the fold costs update_batch
  /// multiply-adds per stored entry, and the held-back terms of D cost n k update_batch per step.
  int update_batch = 4;
};

/// y ~ W Theta(x): k Gaussian basis functions theta_j(x) = exp(-beta ||z - c_j||^2) of the
/// normalised input z = (x - input_lower) ./ (input_upper - input_lower), with the centres c_j
/// the points 1..k of the Sobol' sequence in [0,1)^inputs (point 0, the origin, left out) and
/// one width beta = width_scale / median_j(min_{i != j} ||c_i - c_j||^2) (beta = width_scale
/// for k = 1): an activation of about exp(-width_scale) at the typical distance to the nearest
/// centre, so neighbouring basis functions overlap whatever the dimension and k.
///
/// The sparse option (activation_threshold > 0) is an approximation: before the update the
/// covariances between the active and the inactive basis functions are set to zero (P_AI = 0),
/// which keeps P positive definite (block diagonal with principal blocks of a positive definite
/// matrix) at the price of the information those covariances held; the figures are in the
/// tests (SparseUpdateErrorAgainstDense). In 21-D inputs every basis function is active at
/// useful widths, and the option saves nothing.
///
/// learn(x, y) is one step of recursive least squares with forgetting rho, with one gain P
/// (k x k) shared by all outputs (they share Theta):
/// @code{.unparsed}
///   e = y - W Theta;  u = P Theta;  sigma = rho + Theta^T u;  g = u / sigma
///   W += e g^T;  P = (P - g u^T) / rho
/// @endcode
/// from W = 0, P = p0 1; after N samples W^T is the minimiser of
/// sum_s rho^(N-s) ||y_s - W Theta_s||^2 + rho^N / p0 ||W||_F^2. P is kept as its upper triangle
/// (packed) plus up to update_batch pending rank-one terms: u = P_stored Theta minus the pending
/// terms, and the terms are folded into P_stored in the same pass over it that forms u (so a step
/// reads the k(k+1)/2 doubles of P once, and writes them once per update_batch steps). Each
/// packed column starts on a 64-byte boundary and is zero-padded to a multiple of 8 doubles
/// (about 4 k extra doubles), so the pass (AVX-512 when compiled for it, four columns at a time)
/// uses aligned loads only.
///
/// With activation_threshold > 0 a step updates only the active set A = {j : theta_j >
/// threshold}: P_AI = 0, u_A = P_AA Theta_A, W_A += e g_A^T, P_AA = (P_AA - g_A u_A^T) / rho,
/// P_II and W_I unchanged (the forgetting too acts on P_AA only); prediction still uses every
/// basis function. Cost O(|A| k + n |A|) instead of O(k^2 + n k).
///
/// No allocation after construction in activations(), predict() and learn().
class RbfNetwork {
 public:
  /// Places the centres, computes the width (O(k^2 inputs)) and sizes every buffer; then as after
  /// reset().
  /// @throws DimensionError if input_lower and input_upper differ in size or are empty;
  ///         InvalidArgumentError for outputs < 1, basis_count < 1, update_batch < 1, more inputs
  ///         than SobolSequence::max_dimensions, input_lower >= input_upper in some entry,
  ///         width_scale or p0 not positive and finite, forgetting outside (0, 1], a negative or
  ///         non-finite activation_threshold; NonFiniteError for a non-finite box.
  explicit RbfNetwork(const RbfNetworkOptions& options);

  /// Size of the input x.
  int inputs() const { return static_cast<int>(lower_.size()); }
  /// Number of outputs n.
  int outputs() const { return options_.outputs; }
  /// Number of basis functions k.
  int basis_count() const { return options_.basis_count; }
  /// The width beta of every basis function (in normalised coordinates).
  double width() const { return beta_; }
  /// The centres in input coordinates (inputs() x k, one per column).
  Eigen::MatrixXd centres() const;
  /// The options as given at construction.
  const RbfNetworkOptions& options() const { return options_; }

  /// Theta(x) (size k) for x (size inputs()). No allocation.
  /// @throws DimensionError for wrong sizes, NonFiniteError for a non-finite x.
  void activations(const VectorRef& x, Eigen::Ref<Eigen::VectorXd> theta) const;
  /// y = W Theta(x) (x size inputs(), y size outputs()). No allocation.
  /// @throws DimensionError for wrong sizes, NonFiniteError for a non-finite x.
  void predict(const VectorRef& x, Eigen::Ref<Eigen::VectorXd> y);
  /// One RLS step on the sample (x, y) (sizes inputs(), outputs()). No allocation.
  /// @throws DimensionError for wrong sizes, NonFiniteError for NaN or infinity.
  void learn(const VectorRef& x, const VectorRef& y);

  /// The weights W (outputs() x k).
  const Eigen::MatrixXd& weights() const { return W_; }
  /// The gain P (k x k, symmetric), assembled from the stored triangle and the pending terms
  /// (allocates, O(k^2 update_batch): for inspection, not for the control loop).
  Eigen::MatrixXd gain() const;
  /// The activations of the last learn() (size k).
  const Eigen::VectorXd& last_activations() const { return theta_; }
  /// Number of basis functions the last learn() updated (k for dense updates; 0 after reset()).
  int last_active_count() const { return active_count_; }
  /// Number of samples learned since construction or reset().
  long samples() const { return samples_; }

  /// W = 0, P = p0 1, no pending terms. No allocation.
  void reset();
  /// Bytes of the state and scratch: P (k(k+1)/2 doubles), the pending terms, W, the centres and
  /// the step buffers.
  std::size_t memory_bytes() const;

 private:
  friend class SemiParametricRbfNetwork;

  RbfNetworkOptions options_;
  Eigen::VectorXd lower_, inverse_range_;
  Eigen::MatrixXd centres_;          // normalised, inputs x k
  Eigen::VectorXd centre_norms_;     // ||c_j||^2
  double beta_ = 1.0;
  Eigen::MatrixXd W_;                // n x k
  detail::AlignedDoubles P_;         // packed upper triangle, column j at P_offset_[j], padded
  std::vector<std::size_t> P_offset_;  // k + 1 column offsets (multiples of 8)
  int k_padded_ = 0;                 // k rounded up to a multiple of 8
  double scale_ = 1.0;               // P = scale_ (P_stored - sum_s alpha_s u_s u_s^T)
  detail::AlignedDoubles pending_u_;  // k_padded x update_batch, column s at s k_padded (zero padded)
  detail::AlignedDoubles theta_padded_, u_padded_, fold_scratch_;  // k_padded, aligned copies for the P pass
  Eigen::VectorXd pending_alpha_;    // update_batch
  int pending_ = 0;
  long samples_ = 0;
  int active_count_ = 0;
  // Scratch of a step.
  mutable Eigen::VectorXd z_;
  Eigen::VectorXd theta_, u_, g_, e_, pending_dot_, theta_active_, u_active_;
  std::vector<int> active_;

  void check_input(const char* function, const VectorRef& x) const;
  void compute_activations(const VectorRef& x, Eigen::Ref<Eigen::VectorXd> theta) const;
  // The gain step on theta_ (dense or sparse by the options): fills g_ (dense: size k; sparse:
  // g_ on active_, zero elsewhere is not written) and updates P. Returns sigma.
  void gain_step();
  void dense_gain_step();
  void sparse_gain_step();
  void select_active();
};

}  // namespace ardl::learning
