// Solvers on the equation of motion (49): H_T q̈ + C_T q̇ + g_T = τ + J_cᵀ F_c.
// All take a Data whose terms are computed (terms.hpp) and allocate nothing.
// F_c = (f_x1, f_y1, n1, f_x2, f_y2, n2): toe wrenches in Σ0 (N, N·m), zero for a free foot.
#pragma once

#include "model/data.hpp"

namespace biped9::model {

using Vector6 = Eigen::Matrix<double, 6, 1>;

// Which feet are held (46): none is flight, one is single support, both double support.
struct Contacts {
  bool foot1 = false, foot2 = false;
  bool held(int leg) const { return leg == 0 ? foot1 : foot2; }
  int count() const { return int(foot1) + int(foot2); }
  bool operator==(const Contacts&) const = default;
};

// The inverse of a symmetric 3×3 A from its upper triangle by cofactors: six of them and one
// determinant (a general inverse takes nine), and the result exactly symmetric.
inline Eigen::Matrix3d inverse_symmetric_3x3(const Eigen::Matrix3d& A) {
  const double a = A(0, 0), b = A(0, 1), c = A(0, 2), d = A(1, 1), e = A(1, 2), f = A(2, 2);
  const double c00 = d * f - e * e, c01 = c * e - b * f, c02 = b * e - c * d;
  const double inv_det = 1.0 / (a * c00 + b * c01 + c * c02);
  const double i00 = c00 * inv_det, i01 = c01 * inv_det, i02 = c02 * inv_det;
  const double i11 = (a * f - c * c) * inv_det, i12 = (b * c - a * e) * inv_det,
               i22 = (a * d - b * b) * inv_det;
  Eigen::Matrix3d A_inv;
  A_inv << i00, i01, i02, i01, i11, i12, i02, i12, i22;
  return A_inv;
}

// A x = r for a symmetric 3×3 A: its closed-form inverse, with one step of iterative refinement
// (x ← x + A⁻¹ (r − A x), with the whole of A) to bring the residual down to that of a
// backward-stable solve.
// (Inline, as is solve_leg_block, so that the result stays in registers.)
inline Vector3 solve_3x3(const Eigen::Matrix3d& A, const Vector3& r) {
  const Eigen::Matrix3d A_inv = inverse_symmetric_3x3(A);
  const Vector3 x = A_inv * r;
  return x + A_inv * (r - A * x);
}

// J_mj x = b for a foot's leg block J_mj of J_c (48): column i is (ẑ × (p_toe − r_i), 1) over the
// leg's joints r_1, r_2, r_3, so the foot's row gives x_3 = b_3 − x_1 − x_2 and the toe's rows
// the 2×2 system [ẑ × (r_3 − r_1), ẑ × (r_3 − r_2)] (x_1, x_2) = b_xy − b_3 ẑ × (p_toe − r_3),
// solved by Cramer's rule; its determinant is L_1 L_2 sin(q_j2), zero at a straight knee.
inline Vector3 solve_leg_block(const Eigen::Matrix3d& J_m, const Vector3& b) {
  const Vector2 c_3 = J_m.col(2).head<2>();
  const Vector2 d_1 = J_m.col(0).head<2>() - c_3, d_2 = J_m.col(1).head<2>() - c_3;
  const Vector2 r = b.head<2>() - b(2) * c_3;
  const double det = cross(d_1, d_2);
  const double x_1 = cross(r, d_2) / det, x_2 = cross(d_1, r) / det;
  return {x_1, x_2, b(2) - x_1 - x_2};
}

// Flight (41) with F_c = 0.
VectorQ forward_dynamics_flight(const Data& data, const VectorQ& tau);

// Constrained forward dynamics: the KKT system of (49) with J_c q̈ + J̇_c q̇ = −γ on the held
// feet's rows (γ: a drift correction, zero for the exact constraint).
struct ContactDynamics {
  VectorQ qdd;
  VectorC F_c;
};
ContactDynamics forward_dynamics_contact(const Data& data, const VectorQ& tau, Contacts contacts,
                                         const VectorC& gamma = VectorC::Zero());

// The left side of (49), H_T q̈ + C_T q̇ + g_T = τ + J_cᵀ F_c, over H_T's nonzero blocks (40).
VectorQ inverse_dynamics(const Data& data, const VectorQ& qdd);

// Inverse dynamics in single support on `leg`: the 6 joint torques and the toe wrench that
// produce q̈ (the 9 equations of (49) in 9 unknowns).
struct SingleSupportWrench {
  Vector6 tau_m;  // τ1..τ6, N·m
  Vector3 F_c;    // (f_x, f_y, n) at the stance toe, Σ0
};
SingleSupportWrench inverse_dynamics_single(const Data& data, int leg, const VectorQ& qdd);

}  // namespace biped9::model
