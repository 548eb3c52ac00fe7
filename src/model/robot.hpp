// The robot's constant parameters (docs/CONVENTIONS.md "Parameters").
//
// Everything here is fixed for a run; the changing state and the workspace live in
// model::Data (data.hpp). SI units throughout: m, kg, kg·m², m/s².
#pragma once

#include <array>

#include <Eigen/Core>

namespace biped9::model {

inline constexpr int kNq = 9;  // q = (x_v, y_v, ψ_v, q1..q6), (19)
inline constexpr int kNc = 6;  // rows of J_c (48): toe ẋ, ẏ, foot ω per leg
inline constexpr int kNlegs = 2;
inline constexpr int kNlinks = 3;  // thigh, shank, foot per leg

using VectorQ = Eigen::Matrix<double, kNq, 1>;
using MatrixQ = Eigen::Matrix<double, kNq, kNq>;
using Vector3 = Eigen::Vector3d;
using Vector2 = Eigen::Vector2d;

// The scalar cross product of two plane vectors, a_x b_y − a_y b_x (ẑ · (a × b)).
inline double cross(const Vector2& a, const Vector2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// One rigid link of a leg: the segment from its proximal joint along u(φ) (18), as in
// docs/CONVENTIONS.md "Leg geometry".
struct Link {
  double length;        // m, proximal joint to distal joint (foot: ankle to toe)
  double mass;          // kg
  double inertia;       // kg·m², about the link's CoM, around z
  double com_fraction;  // CoM at com_fraction · length from the proximal joint (0.5: midpoint)
};

// The torso: a free body whose frame Σ_v has its origin at the hip.
struct Torso {
  double length;   // L_h, m (hip to the top; used for drawing)
  double mass;     // m_v, kg
  double inertia;  // about its CoM, kg·m²
  Vector2 r_cv;    // r_c/v: torso CoM in Σ_v, m

  static Torso table1(Vector2 r_cv);  // Sec. IV-A, Table I: 58 kg, 4.20 kg·m²
};

struct Robot {
  Torso torso;
  std::array<std::array<Link, kNlinks>, kNlegs> legs;  // [leg][thigh, shank, foot]
  double gravity;                                      // m/s², acting along −y of Σ0

  double total_mass() const;
  double weight() const { return total_mass() * gravity; }

  static Robot table2();  // Table II, r_c/v = (0, L_h/2), g = 9.81
};

// Index of the first leg coordinate of leg j (0 or 1) in q.
inline constexpr int leg_offset(int j) {
  return 3 + 3 * j;
}

}  // namespace biped9::model
