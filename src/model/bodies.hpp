// The robot's seven bodies as the sums over bodies see them (energy.cpp, centroidal.cpp): the
// torso, then thigh, shank and foot of leg 1 and of leg 2, each with its mass, its inertia about
// its CoM, and its CoM's position, velocity and acceleration at q̈ = 0 (J̇ q̇) in Σ0, from a Data
// whose kinematics are done (kinematics.hpp: forward_kinematics).
#pragma once

#include "model/data.hpp"

namespace biped9::model {

struct Body {
  double mass, inertia;  // kg, kg·m² about the CoM
  Vector2 p, v;          // CoM position (m) and velocity (m/s)
  Vector2 Jdot_qd;       // CoM acceleration at q̈ = 0, m/s²
  double omega;          // angular velocity, rad/s
};

// f(body) for the torso (its CoM turns about the hip: J̇ q̇ = −ψ̇² R r_c/v), then each leg's links.
template <class F>
void for_each_body(const Robot& robot, const Data& data, F&& f) {
  const double psid = data.qd(2);
  const Vector2 Rr_c = data.torso_cm - data.q.head<2>();
  f(Body{robot.torso.mass, robot.torso.inertia, data.torso_cm, data.torso_cm_v,
         -(psid * psid) * Rr_c, psid});
  for (int j = 0; j < kNlegs; ++j)
    for (int k = 0; k < kNlinks; ++k) {
      const Link& link = robot.legs[j][k];
      const PointMotion& cm = data.leg[j].cm[k];
      f(Body{link.mass, link.inertia, cm.p, cm.v, cm.Jdot_qd, data.leg[j].omega[k]});
    }
}

}  // namespace biped9::model
