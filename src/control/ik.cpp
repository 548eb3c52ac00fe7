// In Σ_v the ankle is a_v = Rᵀ(a − r_v) = L1 u(q1) + L2 u(q1 + q2), u(φ) = (sin φ, −cos φ):
//   cos q2 = (|a_v|² − L1² − L2²) / (2 L1 L2),   q2 = −acos(·)  (knee flexed, shank back)
//   q1 = atan2(a_x, −a_y) − atan2(L2 sin q2, L1 + L2 cos q2)
// and the foot's absolute angle ψ + q1 + q2 + q3 + π/2 = π/2 + pitch gives q3.
#include "control/ik.hpp"

#include <cmath>
#include <numbers>

#include "model/torso.hpp"

namespace biped9::control {

using model::Vector2;

model::Vector2 toe_of(const model::Link& foot, const FootPose& pose) {
  return pose.ankle + foot.length * Vector2(std::cos(pose.pitch), std::sin(pose.pitch));
}

FootPose foot_with_toe(const model::Link& foot, const model::Vector2& toe, double pitch) {
  return {toe - foot.length * Vector2(std::cos(pitch), std::sin(pitch)), pitch};
}

std::optional<model::Vector3> leg_ik(const model::Robot& robot, int leg, const model::Vector2& r_v,
                                     double psi, const FootPose& pose, double min_knee) {
  const double L1 = robot.legs[leg][0].length, L2 = robot.legs[leg][1].length;
  const Vector2 a_v = model::R(psi).transpose() * (pose.ankle - r_v);
  const double c2 = (a_v.squaredNorm() - L1 * L1 - L2 * L2) / (2.0 * L1 * L2);
  if (!(c2 <= std::cos(min_knee)) || c2 < -1.0) return std::nullopt;
  const double q2 = -std::acos(c2);
  const double q1 =
      std::atan2(a_v.x(), -a_v.y()) - std::atan2(L2 * std::sin(q2), L1 + L2 * std::cos(q2));
  const double q3 = pose.pitch - psi - q1 - q2;
  return model::Vector3(q1, q2, q3);
}

}  // namespace biped9::control
