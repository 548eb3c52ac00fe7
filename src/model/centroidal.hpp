// The whole robot's centre of mass and centroidal momentum (centroidal.cpp): p_G, J_G, J̇_G q̇,
// the centroidal momentum matrix A_G and Ȧ_G q̇. Σ0; the angular row is about G, around +z.
#pragma once

#include "model/data.hpp"

namespace biped9::model {

using Matrix2Q = Eigen::Matrix<double, 2, kNq>;
using Matrix3Q = Eigen::Matrix<double, 3, kNq>;

struct Centroidal {
  double mass;          // M, kg
  Vector2 com;          // p_G, m
  Matrix2Q J_com;       // J_G: ṗ_G = J_G q̇
  Vector2 Jdot_qd_com;  // J̇_G q̇: p̈_G at q̈ = 0, m/s²
  Matrix3Q A;           // A_G: h_G = A_G q̇, rows (M ẋ_G, M ẏ_G, k_G)
  Vector3 Adot_qd;      // Ȧ_G q̇: ḣ_G at q̈ = 0 (N, N, N·m)
  Vector3 h;            // h_G = (M ṗ_G, k_G), kg·m/s and kg·m²/s
};

// Needs the terms up to C_T q̇ on data (terms.hpp: compute_terms): A_G and J_G are H_T's first
// rows, J̇_G q̇ from C_T q̇'s.
Centroidal compute_centroidal(const Robot& robot, const Data& data);

// ḣ_G = A_G q̈ + Ȧ_G q̇ for an acceleration q̈.
inline Vector3 momentum_rate(const Centroidal& c, const VectorQ& qdd) {
  return c.A * qdd + c.Adot_qd;
}

}  // namespace biped9::model
