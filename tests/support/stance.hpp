// Standing states of the biped for the tests: torso upright, both feet flat on y = 0 pointing
// forward, knees bent the human way (docs/CONVENTIONS.md "Leg geometry"), from each leg's
// two-link inverse kinematics in closed form.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "model/energy.hpp"
#include "model/terms.hpp"

namespace biped9::test {

// A point that a few closed-form operations on lengths under 2 m place (a toe on the ground, a
// CoM the secant method puts): a few ε of a metre.
inline constexpr double kPlacementRounding = 1e-15;  // m

// q with the hip at (x_hip, y_hip) and leg j's ankle (its heel) at (ankle_x[j], 0). A leg's
// hip-to-ankle vector d = L1 u(q1) + L2 u(q1 + q2) fixes cos q2 = (|d|² − L1² − L2²) / (2 L1 L2),
// q2 ≤ 0, and q1 = α − atan2(L2 sin q2, L1 + L2 cos q2) with u(α) = d / |d|; the flat foot
// (φ_foot = π/2) is q3 = −q1 − q2.
inline model::VectorQ flat_feet_stance(const model::Robot& robot, double x_hip, double y_hip,
                                       const std::array<double, 2>& ankle_x) {
  model::VectorQ q = model::VectorQ::Zero();
  q.head<2>() << x_hip, y_hip;
  for (int j = 0; j < model::kNlegs; ++j) {
    const double L1 = robot.legs[j][0].length, L2 = robot.legs[j][1].length;
    const double dx = ankle_x[j] - x_hip, dy = -y_hip;
    const double c2 =
        std::clamp((dx * dx + dy * dy - L1 * L1 - L2 * L2) / (2 * L1 * L2), -1.0, 1.0);
    const double q2 = -std::acos(c2);
    const double q1 = std::atan2(dx, -dy) - std::atan2(L2 * std::sin(q2), L1 + L2 * std::cos(q2));
    q.segment<3>(model::leg_offset(j)) << q1, q2, -q1 - q2;
  }
  return q;
}

// The stance above with the hip's x moved (by the secant method) until the CoM's x is com_x.
inline model::VectorQ flat_feet_stance_with_com_at(const model::Robot& robot, double com_x,
                                                   double y_hip,
                                                   const std::array<double, 2>& ankle_x) {
  const auto com_error = [&](double x_hip) {
    model::Data d;
    model::compute_terms(robot, flat_feet_stance(robot, x_hip, y_hip, ankle_x),
                         model::VectorQ::Zero(), d);
    return model::compute_energetics(robot, d).com.x() - com_x;
  };
  double x0 = com_x, x1 = com_x + 0.01, e0 = com_error(x0), e1 = com_error(x1);
  for (int i = 0; i < 50 && e1 != 0.0 && e1 != e0; ++i) {
    const double x2 = x1 - e1 * (x1 - x0) / (e1 - e0);
    x0 = x1;
    e0 = e1;
    x1 = x2;
    e1 = com_error(x1);
  }
  return flat_feet_stance(robot, x1, y_hip, ankle_x);
}

}  // namespace biped9::test
