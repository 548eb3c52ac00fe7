// The torso as a free body (paper Sec. II): Kirchhoff's equations in the twist ν and their
// Lagrange equivalent in q_t = (x_v, y_v, ψ_v).
//
// Frames: ν = (v_x, v_y, ω) is expressed in Σ_v (the hip frame); q_t and q̇_t in Σ0.
// Wrenches (f_x, f_y, n) acting on the torso are expressed in Σ_v, moments about Σ_v's origin.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "model/robot.hpp"

namespace biped9::model {

using Matrix3 = Eigen::Matrix3d;

// (2), Σ_v → Σ0, from cos ψ_v and sin ψ_v, or from ψ_v.
inline Eigen::Matrix2d R(double c, double s) {
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}
inline Eigen::Matrix2d R(double psi) {
  return R(std::cos(psi), std::sin(psi));
}
Matrix3 J_v(double psi);                  // (9), ν = J_v q̇_t
Matrix3 Jdot_v(double psi, double psid);  // d/dt J_v

// The torso's inertia about the hip, [[m I₂, m ẑ × r], [(m ẑ × r)ᵀ, I + m |r_c/v|²]], with r
// its CoM's place from the hip in the frame of the twist: r_c/v for M_v (Σ_v), R r_c/v for M_q
// (Σ0).
inline Matrix3 inertia_about_hip(const Torso& torso, const Vector2& r) {
  const double m = torso.mass;
  Matrix3 M;
  M << m, 0, -m * r.y(),  //
      0, m, m * r.x(),    //
      -m * r.y(), m * r.x(), torso.inertia + m * torso.r_cv.squaredNorm();
  return M;
}

// Kirchhoff form (13)–(14): M_v ν̇ + C_v(ν) ν + g_v(ψ) = F.
// (7), constant.
inline Matrix3 M_v(const Torso& torso) {
  return inertia_about_hip(torso, torso.r_cv);
}
Matrix3 C_v(const Torso& torso, const Vector3& nu);           // (10), C_v + C_vᵀ = 0 (15)
Vector3 g_v(const Torso& torso, double gravity, double psi);  // (12), general r_c/v
Vector3 kirchhoff_nudot(const Torso& torso, double gravity, double psi, const Vector3& nu,
                        const Vector3& F);

// Lagrange form (16): M_q q̈_t + C_q q̇_t + g_q = τ_q, with τ_q = J_vᵀ F.
Matrix3 M_q(const Torso& torso, double psi);                       // J_vᵀ M_v J_v
Matrix3 C_q(const Torso& torso, double psi, const Vector3& qd_t);  // ½Ṁ_q − C_q skew (17)
Vector3 g_q(const Torso& torso, double gravity, double psi);       // J_vᵀ g_v
Vector3 lagrange_qdd(const Torso& torso, double gravity, const Vector3& q_t, const Vector3& qd_t,
                     const Vector3& F);

// The same three given R(ψ_v) = R0v, inline: M_q for the mass matrix stage, C_q for
// coriolis_matrix (terms.hpp), and all three for the ψ_v overloads above. With J_v = diag(Rᵀ, 1),
// J̇_v = diag(d/dt Rᵀ, 0), S = ẑ× (R Ṙᵀ = −ψ̇ S, Ṙ S r = −ψ̇ R r) and P = R p = m_v (ṙ_v + ψ̇ ẑ × R r)
// the torso's momentum in Σ0, (16) works out to
//   M_q = [[R M_v,11 Rᵀ, R M_v,12], [M_v,21 Rᵀ, M_v,22]]   (M_v in blocks of 2 and 1)
//       = [[m I₂, m ẑ × R r], [(m ẑ × R r)ᵀ, I + m |r|²]]   (M_v,11 = m I₂, M_v,12 = m ẑ × r)
//   C_q = [[−m ψ̇ S, ẑ × P], [−m ψ̇ (R r)ᵀ − (ẑ × P)ᵀ, 0]],   g_q = (0, m g, m g (R r)_x).
inline Matrix3 M_q(const Torso& torso, const Eigen::Matrix2d& R0v) {
  return inertia_about_hip(torso, R0v * torso.r_cv);
}

inline Matrix3 C_q(const Torso& torso, const Eigen::Matrix2d& R0v, const Vector3& qd_t) {
  const double m = torso.mass, psid = qd_t.z();
  const Vector2 Rr = R0v * torso.r_cv;
  const Vector2 P = m * (qd_t.head<2>() + psid * Vector2(-Rr.y(), Rr.x()));
  const Vector2 zP(-P.y(), P.x());
  Matrix3 C;
  C << 0, m * psid, zP.x(),  //
      -m * psid, 0, zP.y(),  //
      -m * psid * Rr.x() - zP.x(), -m * psid * Rr.y() - zP.y(), 0;
  return C;
}

inline Vector3 g_q(const Torso& torso, double gravity, const Eigen::Matrix2d& R0v) {
  const double mg = torso.mass * gravity;
  return {0.0, mg, mg * (R0v * torso.r_cv).x()};
}

}  // namespace biped9::model
