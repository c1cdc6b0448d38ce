// Scratch of the fast forward dynamics (src/algorithms/forward_dynamics.cpp).
#pragma once

#include <vector>

namespace ardl::detail {

/// One body of the articulated-body algorithm, in its own coordinates, and its joint transform
/// X = [E 0; -E r x, E]: E is stored whole where `rotates` (a rotated placement or a general
/// axis), else it is the joint's own rotation about e_k, given by cos q and sign sin q (revolute)
/// or the identity (prismatic).
struct ArticulatedBody {
  double IA[21];   // articulated inertia, lower triangle by rows: (i, j), i >= j, at i (i + 1) / 2 + j
  double pA[6];    // bias force
  double c[6];     // velocity-product acceleration
  double S[6];     // joint motion subspace (joints that are not axis-aligned)
  double E[9];     // rotation, row-major (where `rotates`)
  double r[3];     // translation
  double cos_q, sin_q, sign;  // axis-aligned joints: sign of the axis; revolute: cos q, sign sin q
  double u, D, D_removed;     // tau - S^T pA, S^T IA S, bound on the inertia removed by children
  int kind;        // 0..5: S = sign e_kind (revolute about e_kind, prismatic along e_{kind - 3}); 6: other
  int parent;
  int v_index;
  bool rotates;
};

struct ArticulatedBodyScratch {
  explicit ArticulatedBodyScratch(int nb) : body(nb) {}
  std::vector<ArticulatedBody> body;
};

}  // namespace ardl::detail
