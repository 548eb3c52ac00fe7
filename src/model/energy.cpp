// Body by body, b ∈ {torso, 3 links × 2 legs}, with CoM p_b, velocity v_b, angular rate ω_b:
//   K = Σ ½ m_b |v_b|² + ½ I_b ω_b²,   V = Σ m_b g y_b,   c = Σ m_b p_b / M,
//   L_c = Σ m_b (p_b − c) × v_b + I_b ω_b.
#include "model/energy.hpp"

#include "model/bodies.hpp"

namespace biped9::model {

Energetics compute_energetics(const Robot& robot, const Data& data) {
  Energetics e{0.0, 0.0, Vector2::Zero(), Vector2::Zero(), Vector2::Zero(), 0.0};
  double M = 0.0;
  for_each_body(robot, data, [&](const Body& b) {
    e.kinetic += 0.5 * (b.mass * b.v.squaredNorm() + b.inertia * b.omega * b.omega);
    e.potential += b.mass * robot.gravity * b.p.y();
    e.com += b.mass * b.p;
    e.linear_momentum += b.mass * b.v;
    M += b.mass;
  });
  e.com /= M;
  e.com_velocity = e.linear_momentum / M;
  for_each_body(robot, data, [&](const Body& b) {
    e.angular_momentum += b.mass * cross(b.p - e.com, b.v) + b.inertia * b.omega;
  });
  return e;
}

}  // namespace biped9::model
