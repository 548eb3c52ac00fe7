// The comparison scenarios: `flight` and `standing`, a setup for the engine (compare.hpp) and
// the contact schedule for a ScheduledModel; and the gaits (`step`, `walk`, any gait scenario
// of src/sim), whose model side is the simulator's run of the plan (SimReplay) and whose ragdoll
// runs its own GaitControl of the same plan, closed loop on its own state.
#pragma once

#include <string>

#include "ragdoll/compare.hpp"
#include "sim/scenario.hpp"

namespace biped9::ragdoll {

// A comparison whose model side follows a fixed contact schedule (not sim::Scenario: its
// `flight` has the ragdoll comparison's own defaults, below).
struct ScheduledComparison {
  ComparisonSetup setup;     // its controller: a TorqueLaw of `torques`
  TorqueSource torques;      // the law of both sides
  ContactSchedule contacts;  // the ScheduledModel's
};

// `flight`: zero torques, no contact. Defaults: a mid-air pose with the legs apart and
// velocities on every coordinate; ẏ_v = 4.9 m/s brings the hip back to its height at t = 1 s.
VectorQ flight_default_q0();
VectorQ flight_default_qd0();
ScheduledComparison flight_comparison(const model::Robot& robot, const VectorQ& q0,
                                      const VectorQ& qd0, double duration);

// `standing`: single support on leg 1 throughout, constant torques that hold (q0, q̇ = 0) at
// rest (model::inverse_dynamics_single with q̈ = 0). Default q0: the standing pose
// (0, L1 + L2 of leg 1, 0, …, 0), both feet flat, leg 1's toe at y = 0 (Table II: y = 1.16 m).
VectorQ standing_default_q0(const model::Robot& robot = model::Robot::table2());
// Single support needs the stance foot (leg 1's) on the ground: its toe at y = 0 and the foot
// flat (absolute angle π/2), each to kStandingTolerance (m, rad). Empty when q0 is, else why not
// ("its toe is 3.84 m above the ground (y = 3.84 m, tolerance 1e-09 m)").
inline constexpr double kStandingTolerance = 1e-9;
std::string standing_q0_problem(const model::Robot& robot, const VectorQ& q0);
model::Vector6 holding_torques(const model::Robot& robot, const VectorQ& q0, int leg);
ScheduledComparison standing_comparison(const model::Robot& robot, const VectorQ& q0,
                                        const VectorQ& qd0, double duration);

// The gait comparison of scenario `s` (kind step, walk or jump): the simulator's run at 1 ms
// output samples (s.settings otherwise) over s.duration (0: the plan's length), the setup from
// the plan's initial state over the run's samples. Thresholds: default_thresholds.
// A run that stops before its second sample has nothing to compare: setup is then empty.
struct GaitComparison {
  sim::SimSettings settings;
  control::GaitPlan plan;
  sim::SimResult run;
  ComparisonSetup setup;
  bool comparable() const { return run.samples.size() >= 2; }
};
GaitComparison gait_comparison(const model::Robot& robot, const sim::Scenario& s);

}  // namespace biped9::ragdoll
