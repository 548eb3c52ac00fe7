// Centroidal dynamics in the plane (Orin, Goswami and Lee, "Centroidal dynamics of a humanoid
// robot", Autonomous Robots 35, 2013), over the bodies b (bodies.hpp) with mass m_b, inertia I_b,
// CoM p_b, CoM Jacobian J_b (2×9) and angular row J_ωb (1×9, constant in the plane):
//   M = Σ m_b,   p_G = Σ m_b p_b / M,   J_G = Σ m_b J_b / M,   J̇_G q̇ = Σ m_b J̇_b q̇ / M,
//   h_G = (M ṗ_G, k_G) = A_G q̇,   k_G = Σ I_b ω_b + m_b (p_b − p_G) × v_b.
// H_T = Σ m_b J_bᵀ J_b + I_b J_ωbᵀ J_ωb (40), and the torso's coordinates move every body alike:
// J_b e_x = (1, 0), J_b e_y = (0, 1), J_b e_ψ = ẑ × (p_b − r_v), J_ωb e_ψ = 1, J_ωb e_x = J_ωb e_y
// = 0. So H_T's first three rows are momenta (as its y_v column is gravity's, gravity.cpp):
//   H_T[x, y] q̇ = Σ m_b v_b = M ṗ_G,   H_T[ψ] q̇ = Σ I_b ω_b + m_b (p_b − r_v) × v_b = k_v,
// the angular momentum about the hip, and with k_G = k_v − (p_G − r_v) × M ṗ_G,
//   J_G = H_T[x, y] / M,   A_G = [ H_T[x, y] ;  H_T[ψ] − (p_G − r_v) × H_T[x, y] ]
// (a × B for a plane vector a and a 2-row B: a_x B_y − a_y B_x, column by column).
// The rate at q̈ = 0: the linear rows are Σ m_b J̇_b q̇, which is C_T q̇'s x, y rows (K does not
// depend on x_v, y_v, so (C_T q̇)_xy = (Ḣ_T q̇)_xy; coriolis.cpp sums exactly these). Since
// Σ m_b (ṗ_b − ṗ_G) × v_b = Σ m_b v_b × v_b − ṗ_G × M ṗ_G = 0 and J_ωb is constant,
//   k̇_G = Σ I_b ω̇_b + m_b (p_b − p_G) × p̈_b,   (Ȧ_G q̇)_k = Σ m_b (p_b − p_G) × J̇_b q̇.
// Newton and Euler on the whole robot (the joint torques are internal) give, with the toe
// wrenches (f_j, n_j) at p_cj, ḣ_G = (Σ f_j + M g⃗, Σ (p_cj − p_G) × f_j + n_j) (zmp.hpp).
#include "model/centroidal.hpp"

#include "model/bodies.hpp"

namespace biped9::model {

Centroidal compute_centroidal(const Robot& robot, const Data& data) {
  Centroidal c;
  c.mass = 0.0;
  Vector2 m_p = Vector2::Zero();
  for_each_body(robot, data, [&](const Body& b) {
    c.mass += b.mass;
    m_p += b.mass * b.p;
  });
  c.com = m_p / c.mass;

  // A_G and J_G from H_T's base rows.
  const auto H_xy = data.H.topRows<2>();
  const Vector2 d = c.com - data.q.head<2>();  // p_G − r_v
  c.J_com = H_xy / c.mass;
  c.A.topRows<2>() = H_xy;
  c.A.row(2) = data.H.row(2) - d.x() * H_xy.row(1) + d.y() * H_xy.row(0);

  // Ȧ_G q̇: C_T q̇'s linear rows, and the bodies' accelerations at q̈ = 0 about G.
  c.Adot_qd.head<2>() = data.C_qd.head<2>();
  c.Adot_qd(2) = 0.0;
  for_each_body(robot, data,
                [&](const Body& b) { c.Adot_qd(2) += b.mass * cross(b.p - c.com, b.Jdot_qd); });
  c.Jdot_qd_com = c.Adot_qd.head<2>() / c.mass;
  c.h = c.A * data.qd;
  return c;
}

}  // namespace biped9::model
