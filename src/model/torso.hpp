// The torso as a free body (paper Sec. II): Kirchhoff's equations in the twist ν and their
// Lagrange equivalent in q_t = (x_v, y_v, ψ_v).
//
// Frames: ν = (v_x, v_y, ω) is expressed in Σ_v (the hip frame); q_t and q̇_t in Σ0.
// Wrenches (f_x, f_y, n) acting on the torso are expressed in Σ_v, moments about Σ_v's origin.
#pragma once

#include <Eigen/Core>

#include "model/robot.hpp"

namespace biped9::model {

using Matrix3 = Eigen::Matrix3d;

Eigen::Matrix2d R(double psi);            // (2), Σ_v → Σ0
Matrix3 J_v(double psi);                  // (9), ν = J_v q̇_t
Matrix3 Jdot_v(double psi, double psid);  // d/dt J_v

// Kirchhoff form (13)–(14): M_v ν̇ + C_v(ν) ν + g_v(ψ) = F.
Matrix3 M_v(const Torso& torso);                              // (7), constant
Matrix3 C_v(const Torso& torso, const Vector3& nu);           // (10), C_v + C_vᵀ = 0 (15)
Vector3 g_v(const Torso& torso, double gravity, double psi);  // (12), general r_c/v
Vector3 kirchhoff_nudot(const Torso& torso, double gravity, double psi, const Vector3& nu,
                        const Vector3& F);

// Lagrange form (16): M_q q̈_t + C_q q̇_t + g_q = τ_q, with τ_q = J_vᵀ F.
Matrix3 M_q(const Torso& torso, double psi);                       // J_vᵀ M_v J_v
Matrix3 C_q(const Torso& torso, double psi, const Vector3& qd_t);  // ½Ṁ_q − C_q skew (17)
Vector3 g_q(const Torso& torso, double gravity, double psi);       // J_vᵀ g_v
// The same three given R(ψ_v) (computed once per state: model::Data::R0v).
Matrix3 M_q(const Torso& torso, const Eigen::Matrix2d& R0v);
Matrix3 C_q(const Torso& torso, const Eigen::Matrix2d& R0v, const Vector3& qd_t);
Vector3 g_q(const Torso& torso, double gravity, const Eigen::Matrix2d& R0v);
Vector3 lagrange_qdd(const Torso& torso, double gravity, const Vector3& q_t, const Vector3& qd_t,
                     const Vector3& F);

}  // namespace biped9::model
