// The ragdoll's bodies and the biped9 state (q, q̇), both ways, in double precision.
//
// Body b = 0 is the torso, then thigh, shank, foot of leg 1, then of leg 2 (the order of
// model::body_poses). Each body's frame has its origin at the body's proximal joint (the
// torso's at the hip, i.e. Σ_v) and its angle is the link's absolute angle θ in Σ0 (the torso's
// ψ_v, a link's ψ_v + φ); in a link's frame the link points along −y, since R(θ)(0, −1) = u(θ)
// (docs/CONVENTIONS.md "Leg geometry"). SI units, Σ0.
#pragma once

#include <array>

#include "model/data.hpp"

namespace biped9::ragdoll {

using model::Vector2;
using model::VectorQ;

inline constexpr int kNbodies = 1 + model::kNlegs * model::kNlinks;
inline constexpr int kNjoints = model::kNlegs * model::kNlinks;

inline constexpr int link_body(int leg, int link) {
  return 1 + model::kNlinks * leg + link;
}

// Constant mass properties and points of one body in its own frame.
struct BodyFrame {
  double mass;           // kg
  double inertia_cm;     // about the CoM, kg·m²
  Vector2 local_center;  // CoM, m
  Vector2 local_distal;  // the distal joint (knee, ankle, toe; the torso's: the hip, 0), m
};

// A revolute joint: body `distal`'s origin pinned to `anchor_proximal` in body `proximal`'s frame.
struct JointFrame {
  int proximal, distal;
  Vector2 anchor_proximal;
};

struct BodyLayout {
  std::array<BodyFrame, kNbodies> bodies;
  std::array<JointFrame, kNjoints> joints;  // hip, knee, ankle of leg 1, then of leg 2
};

BodyLayout body_layout(const model::Robot& robot);

// The pose and velocity of one body: frame origin and angle, CoM velocity and angular rate.
struct BodyState {
  Vector2 origin;        // m, Σ0
  double angle;          // rad
  Vector2 com_velocity;  // m/s, Σ0
  double omega;          // rad/s
};
using BodyStates = std::array<BodyState, kNbodies>;

// (q, q̇) → every body's state, by model::forward_kinematics.
BodyStates bodies_from_state(const model::Robot& robot, const VectorQ& q, const VectorQ& qd);

// Bodies → (q, q̇): the torso gives (x_v, y_v, ψ_v) and its rates (hip velocity
// v_cm − ω ẑ × (c − origin)); the joints are differences of the bodies' angles,
//   q1 = θ_thigh − ψ_v,  q2 = θ_shank − θ_thigh,  q3 = θ_foot − θ_shank − π/2,
// and of their rates. The links' origins are not read (they carry the joints' drift).
void state_from_bodies(const model::Robot& robot, const BodyStates& bodies, VectorQ& q,
                       VectorQ& qd);

}  // namespace biped9::ragdoll
