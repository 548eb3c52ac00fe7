// The comparison scenarios built in so far: a setup for the engine (compare.hpp) and the
// contact schedule for a ScheduledModel. `step` and `walk` (the closed-loop controller of
// src/sim) plug in the same way: a TorqueSource and the model's phase as contacts.
#pragma once

#include "ragdoll/compare.hpp"

namespace biped9::ragdoll {

struct Scenario {
  ComparisonSetup setup;
  ContactSchedule contacts;
};

// `flight`: zero torques, no contact. Defaults: a mid-air pose with the legs apart and
// velocities on every coordinate; ẏ_v = 4.9 m/s brings the hip back to its height at t = 1 s.
VectorQ flight_default_q0();
VectorQ flight_default_qd0();
Scenario flight_scenario(const model::Robot& robot, const VectorQ& q0, const VectorQ& qd0,
                         double duration);

// `standing`: single support on leg 1 throughout, constant torques that hold (q0, q̇ = 0) at
// rest (model::inverse_dynamics_single with q̈ = 0). Default q0: the standing pose
// (0, 1.16, 0, …, 0), both feet flat.
VectorQ standing_default_q0();
model::Vector6 holding_torques(const model::Robot& robot, const VectorQ& q0, int leg);
Scenario standing_scenario(const model::Robot& robot, const VectorQ& q0, const VectorQ& qd0,
                           double duration);

}  // namespace biped9::ragdoll
