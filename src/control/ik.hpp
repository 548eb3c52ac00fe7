// Closed-form inverse kinematics of one leg (docs/CONVENTIONS.md "Leg geometry"), in Σ0.
#pragma once

#include <optional>
#include <string>

#include "model/robot.hpp"

namespace biped9::control {

// A foot's pose in Σ0: ankle (heel) position, m, and pitch, rad (0: flat, pointing +x; the
// foot's absolute angle is π/2 + pitch).
struct FootPose {
  model::Vector2 ankle;
  double pitch;
};

// The toe of a foot pose, and the pose of a foot whose toe is at `toe`.
model::Vector2 toe_of(const model::Link& foot, const FootPose& pose);
FootPose foot_with_toe(const model::Link& foot, const model::Vector2& toe, double pitch);

// Joint angles (q_j1, q_j2, q_j3) of leg `leg` that put its foot at `pose` with the hip at
// r_v and the torso at ψ_v, knee flexed (q_j2 < 0). Empty when the ankle is out of reach or the
// knee would be within `min_knee` rad of straight (there J_c is singular).
std::optional<model::Vector3> leg_ik(const model::Robot& robot, int leg, const model::Vector2& r_v,
                                     double psi, const FootPose& pose, double min_knee = 0.05);

}  // namespace biped9::control
