// The terms of the biped's equation of motion (41), (49):
//   H_T(q) q̈ + C_T(q, q̇) q̇ + g_T(q) = τ + J_c(q)ᵀ F_c
// each computed by its own stage, in this order, into a model::Data.
#pragma once

#include "model/data.hpp"

namespace biped9::model {

void compute_mass_matrix(const Robot& robot, Data& data);  // H_T (37)–(40)
void compute_coriolis(const Robot& robot, Data& data);     // C_T q̇
void compute_gravity(const Robot& robot, Data& data);      // g_T (42)–(43), from H_T
void compute_contact_jacobian(Data& data);                 // J_c (48) and J̇_c q̇

// C_T itself (Ḣ_T − 2 C_T skew), at a Data whose kinematics are done: for the identity checks.
MatrixQ coriolis_matrix(const Robot& robot, const Data& data);

// All stages at (q, q̇): kinematics, H_T, C_T, g_T, J_c. Allocates nothing.
void compute_terms(const Robot& robot, const VectorQ& q, const VectorQ& qd, Data& data);

// Actuation (44): τ = (0, 0, 0, τ_m1, τ_m2).
inline VectorQ actuation(const Eigen::Matrix<double, 6, 1>& tau_m) {
  VectorQ tau;
  tau << 0.0, 0.0, 0.0, tau_m;
  return tau;
}

}  // namespace biped9::model
