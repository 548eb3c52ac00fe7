// Body frames (body_map.hpp): a link of length L with CoM fraction f has its CoM at (0, −f L)
// and its distal joint at (0, −L); the torso's CoM is r_c/v. Poses from (18), (20):
// a link's origin is its proximal joint r_k in Σ0, its angle θ_k = ψ_v + φ_k, its CoM velocity
// that of model::forward_kinematics. Inverse: q_t from the torso, joint angles from
//   φ_thigh = q1, φ_shank = q1 + q2, φ_foot = q1 + q2 + q3 + π/2.
#include "ragdoll/body_map.hpp"

#include <numbers>

#include "model/kinematics.hpp"
#include "model/torso.hpp"

namespace biped9::ragdoll {
namespace {

Vector2 z_cross(const Vector2& a) {
  return {-a.y(), a.x()};
}

// θ_link − θ_parent − q_k: π/2 at the ankle (φ_foot), zero at the hip and knee.
constexpr std::array<double, model::kNlinks> kJointOffset = {0.0, 0.0, std::numbers::pi / 2};

}  // namespace

BodyLayout body_layout(const model::Robot& robot) {
  BodyLayout layout;
  layout.bodies[0] = {robot.torso.mass, robot.torso.inertia, robot.torso.r_cv, Vector2::Zero()};
  for (int j = 0; j < model::kNlegs; ++j)
    for (int k = 0; k < model::kNlinks; ++k) {
      const model::Link& link = robot.legs[j][k];
      layout.bodies[link_body(j, k)] = {link.mass, link.inertia,
                                        Vector2(0.0, -link.com_fraction * link.length),
                                        Vector2(0.0, -link.length)};
      const int proximal = k == 0 ? 0 : link_body(j, k - 1);
      layout.joints[model::kNlinks * j + k] = {proximal, link_body(j, k),
                                               layout.bodies[proximal].local_distal};
    }
  return layout;
}

BodyStates bodies_from_state(const model::Robot& robot, const VectorQ& q, const VectorQ& qd) {
  model::Data data;
  data.q = q;
  data.qd = qd;
  model::forward_kinematics(robot, data);
  BodyStates bodies;
  bodies[0] = {q.head<2>(), q(2), data.torso_cm_v, qd(2)};
  for (int j = 0; j < model::kNlegs; ++j) {
    const model::LegData& leg = data.leg[j];
    for (int k = 0; k < model::kNlinks; ++k)
      bodies[link_body(j, k)] = {leg.r_joint[k], leg.theta[k], leg.cm[k].v, leg.omega[k]};
  }
  return bodies;
}

void state_from_bodies(const model::Robot& robot, const BodyStates& bodies, VectorQ& q,
                       VectorQ& qd) {
  const BodyState& torso = bodies[0];
  const Vector2 r_cv = model::R(torso.angle) * robot.torso.r_cv;
  q.head<2>() = torso.origin;
  q(2) = torso.angle;
  qd.head<2>() = torso.com_velocity - torso.omega * z_cross(r_cv);
  qd(2) = torso.omega;
  for (int j = 0; j < model::kNlegs; ++j)
    for (int k = 0; k < model::kNlinks; ++k) {
      const BodyState& link = bodies[link_body(j, k)];
      const BodyState& parent = k == 0 ? torso : bodies[link_body(j, k - 1)];
      q(model::leg_offset(j) + k) = link.angle - parent.angle - kJointOffset[k];
      qd(model::leg_offset(j) + k) = link.omega - parent.omega;
    }
}

}  // namespace biped9::ragdoll
