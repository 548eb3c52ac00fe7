// The changing side of the model: the state (q, q̇) and everything computed from it.
//
// model::Robot is constant; a Data is a workspace that the stages of terms.hpp fill in, in
// order (kinematics → mass matrix → Coriolis → gravity → contact Jacobian). Positions and
// velocities are in Σ0 unless the name says _v (in Σ_v). No member allocates.
#pragma once

#include <array>

#include <Eigen/Core>

#include "model/robot.hpp"

namespace biped9::model {

using Matrix26 = Eigen::Matrix<double, 2, 6>;
using Matrix23 = Eigen::Matrix<double, 2, 3>;
using MatrixC = Eigen::Matrix<double, kNc, kNq>;
using VectorC = Eigen::Matrix<double, kNc, 1>;

// A leg's chain (18) from the hip: the joints (hip, knee, ankle, toe) and the link CoMs relative
// to the hip, their velocities relative to it and their accelerations at q̈ = 0 (J̇ q̇).
struct LegChain {
  std::array<Vector2, 4> r_joint, rd_joint, rdd_joint;
  std::array<Vector2, kNlinks> r_cm, rd_cm, rdd_cm;
};

// Fixed-base kinematics of one leg in Σ_v, (18) and (23) (kinematics.hpp: leg_fixed_base).
struct LegFixedBase {
  std::array<double, kNlinks> phi;         // link angles in Σ_v: φ_thigh, φ_shank, φ_foot
  std::array<double, kNlinks> phid;        // their rates
  LegChain chain_v;                        // the chain in Σ_v, relative to Σ_v
  std::array<Matrix23, kNlinks> Jv_cm;     // J_v of each CoM (23): ṙ = J_v q̇_m
  std::array<Matrix23, kNlinks> Jvdot_cm;  // d/dt J_v
  Matrix23 Jv_toe, Jvdot_toe;              // the same for the toe
  // J_ω of link k is (1, …, 1, 0, …) with k+1 ones: constant in the plane.
};

// A point of leg j in Σ0 with its mobile-manipulator Jacobian (26)–(34); columns are
// q_pj = (x_v, y_v, ψ_v, q_j1, q_j2, q_j3) (21).
// mmJ̇_v itself is kinematics.hpp's mmJdot_v, outside the per-state stages.
struct PointMotion {
  Vector2 p;        // position (20), m
  Vector2 v;        // velocity, m/s
  Vector2 Jdot_qd;  // mmJ̇_v q̇_pj: the acceleration at q̈ = 0, m/s²
  Matrix26 mmJ_v;   // (33)
};

struct LegData {
  std::array<PointMotion, kNlinks> cm;  // link CoMs
  PointMotion toe;                      // contact point (docs/CONVENTIONS.md "Contact")
  std::array<Vector2, 4> r_joint;       // hip, knee, ankle, toe in Σ0
  std::array<Vector2, 4> v_joint;       // their velocities, m/s
  std::array<double, kNlinks> theta;    // absolute link angles in Σ0 (ψ_v + φ)
  std::array<double, kNlinks> omega;    // absolute angular velocities, rad/s
};

struct Data {
  VectorQ q = VectorQ::Zero();
  VectorQ qd = VectorQ::Zero();

  // Kinematics.
  Eigen::Matrix2d R0v;           // R(ψ_v) (2)
  Vector2 torso_cm, torso_cm_v;  // torso CoM position and velocity
  std::array<LegData, kNlegs> leg;

  // Dynamics (41): H_T q̈ + C_T q̇ + g_T = τ + J_cᵀ F_c.
  MatrixQ H;         // H_T (40)
  VectorQ C_qd;      // C_T q̇ (the matrix C_T itself: terms.hpp's coriolis_matrix)
  VectorQ g;         // g_T (42)–(43)
  MatrixC Jc;        // J_c (48)
  VectorC Jcdot_qd;  // J̇_c q̇
};

}  // namespace biped9::model
