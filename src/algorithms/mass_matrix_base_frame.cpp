// The mass matrix with every quantity in base coordinates about the base origin.
//
// With the joint axis S_i = (z_i, p_i x z_i) (revolute; (0, z_i) prismatic) and each body's inertia
// I_i moved to base coordinates about the base origin, the composite of a subtree is the plain sum
// IC_i = sum of I_k over subtree(i), and with F_i = IC_i S_i
//   M(j, i) = S_j . F_i  for j = i or an ancestor of i,  M(j, i) = F_j . S_i  for j a descendant,
// zero for joints on different branches. Bodies are numbered depth-first (Model), so subtree(i)
// is [i, subtree_end), and each joint has one coordinate, at the body's index (idx_v).
//
// Passes: (1) sin and cos of all joint angles in SIMD lanes; (2) the recursion (scalar: R, p and
// S per body; on a chain the pose passes to the next body in registers); (3) each body's inertia
// about the base origin, eight bodies at a time in lanes; (4) the subtree sums (scalar);
// (5) F_i = IC_i S_i in lanes; (6) the entries, eight rows at a time (on a chain four columns at
// a time, sharing the loads). An inertia I = [Ibar, [c]x; -[c]x, m 1] is stored as m, c, Ibar
// (xx, xy, yy, xz, yz, zz).
#include "mass_matrix_base_frame.hpp"

#include <algorithm>

#include "../kernels/joint_rotation.hpp"
#include "../kernels/joint_sines.hpp"
#include "common.hpp"

namespace ardl::detail {

namespace {

/// Rows of MassMatrixScratch::pose: R column-major (element (r, c) at row kR + 3 c + r), p.
constexpr int kR = 0, kP = 9;
/// Rows of MassMatrixScratch::composite.
constexpr int kM = kInertiaMass, kC = kInertiaFirstMoment, kI = kInertiaRotational;

/// A body's pose in the recursion: R (body -> base, R[row][col]) and the origin p.
struct Pose3 {
  double R[3][3];
  double p[3];
};

/// Body i's pose from its parent's, and its joint axis S (angular, linear) in base coordinates.
__attribute__((always_inline)) inline void step(const JointModel& J, const Pose3& parent, double q,
                                                double c, double s, Pose3& x, double* S) {
  double z[3];
  compose_joint_pose(J, parent.R, parent.p, q, c, s, x.R, x.p, z);
  if (J.rotational()) {
    for (int k = 0; k < 3; ++k) S[k] = z[k];
    S[3] = x.p[1] * z[2] - x.p[2] * z[1];
    S[4] = x.p[2] * z[0] - x.p[0] * z[2];
    S[5] = x.p[0] * z[1] - x.p[1] * z[0];
  } else {
    for (int k = 0; k < 3; ++k) S[k] = 0.0, S[3 + k] = z[k];
  }
}

/// Pass (2): poses and axes into the structure of arrays, and the parameters transposed into it.
template <bool kChain>
void recursion(const Model& model, MassMatrixScratch& d, const JointSines& js, const double* q,
               const double* theta) {
  const auto& bodies = model.bodies();
  const auto& joints = model.joint_models();
  const Eigen::Index n = d.stride;
  double* pose = d.pose.data();
  double* Scol = d.S.data();
  double* par = d.parameters.data();
  Pose3 base{};
  for (int k = 0; k < 3; ++k) base.R[k][k] = 1.0;
  Pose3 previous = base;
  for (int i = 0; i < model.num_bodies(); ++i) {
    const JointModel& J = joints[i];
    const int parent_index = bodies[i].parent;
    Pose3 x;
    double S[6];
    if constexpr (kChain) {
      step(J, previous, q[J.idx_q()], js.cos[i], js.sin[i], x, S);
      previous = x;
    } else {
      Pose3 parent;
      if (parent_index >= 0) {
        for (int e = 0; e < 9; ++e) parent.R[e % 3][e / 3] = pose[(kR + e) * n + parent_index];
        for (int k = 0; k < 3; ++k) parent.p[k] = pose[(kP + k) * n + parent_index];
      }
      step(J, parent_index >= 0 ? parent : base, q[J.idx_q()], js.cos[i], js.sin[i], x, S);
    }
    for (int e = 0; e < 9; ++e) pose[(kR + e) * n + i] = x.R[e % 3][e / 3];
    for (int k = 0; k < 3; ++k) pose[(kP + k) * n + i] = x.p[k];
    for (int k = 0; k < 6; ++k) Scol[k * n + i] = S[k];
    for (int e = 0; e < 10; ++e) par[e * n + i] = theta[10 * i + e];
  }
}

/// Pass (3): c = m p + R h_b and Ibar = R Ibar_b R^T + 2 (p . cr) 1 - cr p^T - p cr^T +
/// m ((p . p) 1 - p p^T) with cr = R h_b, for every body (the padding bodies give zero).
void inertias_about_base_origin(MassMatrixScratch& d, Eigen::Index lanes) {
  const Eigen::Index n = d.stride;
  const double* pose = d.pose.data();
  const double* par = d.parameters.data();
  double* out = d.composite.data();
  for (Eigen::Index i = 0; i < lanes; i += 8) {
    auto get = [&](const double* a, int e) -> Lanes { return Eigen::Map<const Lanes>(a + e * n + i); };
    auto put = [&](int e, const Lanes& value) { Eigen::Map<Lanes>(out + e * n + i) = value; };
    Lanes R[3][3], p[3];
    for (int e = 0; e < 9; ++e) R[e % 3][e / 3] = get(pose, kR + e);
    for (int k = 0; k < 3; ++k) p[k] = get(pose, kP + k);
    const Lanes m = get(par, 0);
    const Lanes h[3] = {get(par, 1), get(par, 2), get(par, 3)};
    const Lanes Ixx = get(par, 4), Ixy = get(par, 5), Iyy = get(par, 6), Ixz = get(par, 7),
                Iyz = get(par, 8), Izz = get(par, 9);
    const Lanes* Ib[3][3] = {{&Ixx, &Ixy, &Ixz}, {&Ixy, &Iyy, &Iyz}, {&Ixz, &Iyz, &Izz}};
    Lanes cr[3], B[3][3];  // B = R Ibar_b
    for (int r = 0; r < 3; ++r) {
      cr[r] = R[r][0] * h[0] + R[r][1] * h[1] + R[r][2] * h[2];
      for (int col = 0; col < 3; ++col)
        B[r][col] = R[r][0] * *Ib[0][col] + R[r][1] * *Ib[1][col] + R[r][2] * *Ib[2][col];
    }
    const Lanes pc = p[0] * cr[0] + p[1] * cr[1] + p[2] * cr[2];
    const Lanes pp = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
    const Lanes diagonal = 2.0 * pc + m * pp;
    put(kM, m);
    for (int k = 0; k < 3; ++k) put(kC + k, m * p[k] + cr[k]);
    static constexpr int kRow[6] = {0, 0, 1, 0, 1, 2}, kCol[6] = {0, 1, 1, 2, 2, 2};
    for (int e = 0; e < 6; ++e) {
      const int r = kRow[e], col = kCol[e];
      Lanes I = B[r][0] * R[col][0] + B[r][1] * R[col][1] + B[r][2] * R[col][2];
      I -= cr[r] * p[col] + p[r] * cr[col] + m * (p[r] * p[col]);
      if (r == col) I += diagonal;
      put(kI + e, I);
    }
  }
}

/// Pass (4): each of `rows` rows of a structure of arrays the sum over its subtree (children
/// have larger indices).
template <bool kChain>
void subtree_sums(const Model& model, double* C, Eigen::Index n, int rows) {
  const int nb = model.num_bodies();
  if constexpr (kChain) {
    for (int e = 0; e < rows; ++e) {
      double sum = 0.0;
      for (int i = nb - 1; i >= 0; --i) sum += C[e * n + i], C[e * n + i] = sum;
    }
  } else {
    const auto& bodies = model.bodies();
    for (int i = nb - 1; i > 0; --i) {
      const int p = bodies[i].parent;
      if (p >= 0)
        for (int e = 0; e < rows; ++e) C[e * n + p] += C[e * n + i];
    }
  }
}

/// Pass (5): F = IC S = (Ibar Sa + c x Sl, m Sl - c x Sa).
void composite_times_axes(MassMatrixScratch& d, Eigen::Index lanes) {
  const Eigen::Index n = d.stride;
  const double* C = d.composite.data();
  const double* Scol = d.S.data();
  double* Fcol = d.F.data();
  for (Eigen::Index i = 0; i < lanes; i += 8) {
    auto get = [&](const double* a, int e) -> Lanes { return Eigen::Map<const Lanes>(a + e * n + i); };
    const Lanes m = get(C, kM), c[3] = {get(C, kC), get(C, kC + 1), get(C, kC + 2)};
    const Lanes Ixx = get(C, kI), Ixy = get(C, kI + 1), Iyy = get(C, kI + 2), Ixz = get(C, kI + 3),
                Iyz = get(C, kI + 4), Izz = get(C, kI + 5);
    const Lanes a[3] = {get(Scol, 0), get(Scol, 1), get(Scol, 2)};
    const Lanes l[3] = {get(Scol, 3), get(Scol, 4), get(Scol, 5)};
    Lanes F[6];
    F[0] = Ixx * a[0] + Ixy * a[1] + Ixz * a[2] + (c[1] * l[2] - c[2] * l[1]);
    F[1] = Ixy * a[0] + Iyy * a[1] + Iyz * a[2] + (c[2] * l[0] - c[0] * l[2]);
    F[2] = Ixz * a[0] + Iyz * a[1] + Izz * a[2] + (c[0] * l[1] - c[1] * l[0]);
    F[3] = m * l[0] - (c[1] * a[2] - c[2] * a[1]);
    F[4] = m * l[1] - (c[2] * a[0] - c[0] * a[2]);
    F[5] = m * l[2] - (c[0] * a[1] - c[1] * a[0]);
    for (int k = 0; k < 6; ++k) Eigen::Map<Lanes>(Fcol + k * n + i) = F[k];
  }
}

/// y[r] = sum_k cols[k * n + r] x[k] for the eight rows from r0. Every product is added to a
/// running sum that starts at zero, so that each step can only contract to fma(c, x, y): the
/// same rounding for S_j . F_i as for F_i . S_j, and M exactly symmetric.
__attribute__((always_inline)) inline Lanes dot_rows(const double* cols, Eigen::Index n,
                                                     Eigen::Index r0, const double* x) {
  Lanes y = Lanes::Zero();
  for (int k = 0; k < 6; ++k) y += Eigen::Map<const Lanes>(cols + k * n + r0) * x[k];
  return y;
}

/// Rows [j0, j0 + 8) of kCols vectors of dot products with the same columns: y[c] = cols . x[c]
/// (each load serves all of them), summed as dot_rows does.
template <int kCols>
__attribute__((always_inline)) inline void dot_rows_multi(const double* cols, Eigen::Index n,
                                                          Eigen::Index j0,
                                                          const double (&x)[kCols][6],
                                                          Lanes (&y)[kCols]) {
  for (int c = 0; c < kCols; ++c) y[c] = Lanes::Zero();
  for (int k = 0; k < 6; ++k) {
    const Lanes a = Eigen::Map<const Lanes>(cols + k * n + j0);
    for (int c = 0; c < kCols; ++c) y[c] += a * x[c][k];
  }
}

/// Rows [j0, j0 + rows) of column i of a chain, with the diagonal in the block or rows < 8.
__attribute__((always_inline)) inline void chain_block(const double* Scol, const double* Fcol,
                                                       Eigen::Index n, const double* Si,
                                                       const double* Fi, Eigen::Index i,
                                                       Eigen::Index j0, Eigen::Index rows,
                                                       double* col) {
  const Lanes below = dot_rows(Fcol, n, j0, Si);
  const Lanes above = j0 < i ? dot_rows(Scol, n, j0, Fi) : below;
  // A fixed count with a condition per row (a copy of a variable count of rows compiles to a
  // memcpy call).
  for (Eigen::Index r = 0; r < 8; ++r)
    if (r < rows) col[j0 + r] = j0 + r < i ? above[r] : below[r];
}

/// Pass (6) for a chain: column i is S_j . F_i above the diagonal and F_j . S_i from it down;
/// kCols columns at a time where all read the same rows.
template <int kCols>
void chain_entries(int nb, const MassMatrixScratch& d, Eigen::Ref<Eigen::MatrixXd>& M) {
  const Eigen::Index n = d.stride;
  const double* Scol = d.S.data();
  const double* Fcol = d.F.data();
  int i = 0;
  for (; i + kCols <= nb; i += kCols) {
    double S[kCols][6], F[kCols][6];
    double* col[kCols];
    for (int c = 0; c < kCols; ++c) {
      for (int k = 0; k < 6; ++k) S[c][k] = Scol[k * n + i + c], F[c][k] = Fcol[k * n + i + c];
      col[c] = M.col(i + c).data();
    }
    for (Eigen::Index j0 = 0; j0 < nb; j0 += 8) {
      const Eigen::Index rows = std::min<Eigen::Index>(8, nb - j0);
      Lanes y[kCols];
      if (j0 + 8 <= i) {  // above the diagonal in every column
        dot_rows_multi<kCols>(Scol, n, j0, F, y);
      } else if (j0 >= i + kCols - 1 && rows == 8) {  // on or below it in every column
        dot_rows_multi<kCols>(Fcol, n, j0, S, y);
      } else {
        for (int c = 0; c < kCols; ++c) chain_block(Scol, Fcol, n, S[c], F[c], i + c, j0, rows, col[c]);
        continue;
      }
      for (int c = 0; c < kCols; ++c) Eigen::Map<Lanes>(col[c] + j0) = y[c];
    }
  }
  for (; i < nb; ++i) {
    double Si[6], Fi[6];
    for (int k = 0; k < 6; ++k) Si[k] = Scol[k * n + i], Fi[k] = Fcol[k * n + i];
    double* col = M.col(i).data();
    for (Eigen::Index j0 = 0; j0 < nb; j0 += 8) {
      const Eigen::Index rows = std::min<Eigen::Index>(8, nb - j0);
      if (j0 + 8 <= i)
        Eigen::Map<Lanes>(col + j0) = dot_rows(Scol, n, j0, Fi);
      else
        chain_block(Scol, Fcol, n, Si, Fi, i, j0, rows, col);
    }
  }
}

/// Pass (6) for a tree: the rows of subtree(i) and of the ancestors of i; the rest is zero.
void tree_entries(const Model& model, const MassMatrixScratch& d, Eigen::Ref<Eigen::MatrixXd>& M) {
  const auto& bodies = model.bodies();
  const int nb = model.num_bodies();
  const Eigen::Index n = d.stride;
  const double* Scol = d.S.data();
  const double* Fcol = d.F.data();
  M.setZero();
  for (int i = 0; i < nb; ++i) {
    double Si[6], Fi[6];
    for (int k = 0; k < 6; ++k) Si[k] = Scol[k * n + i], Fi[k] = Fcol[k * n + i];
    double* col = M.col(i).data();
    for (int j = i; j < bodies[i].subtree_end; ++j) {
      double y = 0.0;
      for (int k = 0; k < 6; ++k) y += Fcol[k * n + j] * Si[k];
      col[j] = y;
    }
    for (int j = bodies[i].parent; j >= 0; j = bodies[j].parent) {
      double y = 0.0;
      for (int k = 0; k < 6; ++k) y += Scol[k * n + j] * Fi[k];
      col[j] = y;
    }
  }
}

}  // namespace

void base_frame_stage(const Model& model, Scratch& s, const double* q, const double* theta) {
  MassMatrixScratch& d = s.crba;
  compute_joint_sines(model, s.sines, q);
  if (model.is_chain())
    recursion<true>(model, d, s.sines, q, theta);
  else
    recursion<false>(model, d, s.sines, q, theta);
  inertias_about_base_origin(d, lane_count(model));
}

void subtree_sums(const Model& model, double* rows_data, Eigen::Index stride, int rows) {
  if (model.is_chain())
    subtree_sums<true>(model, rows_data, stride, rows);
  else
    subtree_sums<false>(model, rows_data, stride, rows);
}

void mass_matrix_base_frame(const Model& model, Scratch& s, const double* q, const double* theta,
                            Eigen::Ref<Eigen::MatrixXd> M) {
  MassMatrixScratch& d = s.crba;
  base_frame_stage(model, s, q, theta);
  subtree_sums(model, d.composite.data(), d.stride, 10);
  composite_times_axes(d, lane_count(model));
  if (model.is_chain())
    chain_entries<4>(model.num_bodies(), d, M);
  else
    tree_entries(model, d, M);
}

void floating_base_mass_matrix(const Model& model, Scratch& s, const double* q, const double* theta,
                               Eigen::Ref<Eigen::MatrixXd> M) {
  const Model& sub = *model.floating_base_subtree();
  const int n = sub.nv();
  mass_matrix_base_frame(sub, s, q + 7, theta + 10, M.bottomRightCorner(n, n));
  const MassMatrixScratch& d = s.crba;
  const Eigen::Index stride = d.stride;
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < 6; ++k) M(k, 6 + j) = M(6 + j, k) = d.F[k * stride + j];
  // The composite of the subtree of each child of the root, about the root's origin.
  Vector10d composite = Eigen::Map<const Vector10d>(theta);
  for (int c = 0; c < n; ++c)
    if (sub.parents()[c] < 0)
      for (int e = 0; e < 10; ++e) composite[e] += d.composite[e * stride + c];
  M.topLeftCorner<6, 6>() = spatial_inertia_matrix(composite);
}

}  // namespace ardl::detail
