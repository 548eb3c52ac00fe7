// The pieces gait plans are built of (gait.cpp, gait_phases.cpp), inside src/sim only: feet on
// the ground profile, the CoM height of a pose, swing paths, and the checks and initial state of
// a finished plan. All in Σ0, SI units.
#pragma once

#include <string>

#include "control/gait.hpp"

namespace biped9::control::build {

std::string fmt(double x);
// Throws InputError("WHERE: phases[i].field: (support) why"); field "" names the phase alone.
[[noreturn]] void phase_failure(const std::string& where, const std::vector<PhaseSpec>& phases,
                                std::size_t i, const std::string& field, const std::string& why);
double foot_length(const model::Robot& r, int leg);
// A foot lying on the ground under its toe at x = toe_x (flat on the surface under it);
// UnreachablePlan when its sole would then pass more than kFootBelowGround under the profile.
FootPose foot_on_ground(const model::Robot& r, const model::Ground& ground, int leg, double toe_x);
// The ground's height under the middle of a foot whose toe is at x = toe_x.
double mid_foot_ground(const model::Robot& r, const model::Ground& ground, int leg, double toe_x);
// CoM height with the hip at `hip_height` over both ankles at the origin; UnreachablePlan when
// a leg cannot reach that far.
double com_height(const model::Robot& robot, double hip_height);
// A phase of PHASE ending by END after DURATION, hip x on X, the hip at HIP_Y, the torso upright.
GaitPhase torso_held(model::Phase phase, PhaseEnd end, double duration, HipX x, double hip_y);
// A path from rest at FROM to TO in T, landing there at touchdown_speed (or, 0, ending at
// to_velocity).
SwingPath swing_path(const model::Robot& robot, int leg, double T, const FootPose& from,
                     const FootPose& to, double clearance, double touchdown_speed,
                     const model::Vector2& to_velocity = model::Vector2::Zero());
// Refuses PLAN (UnreachablePlan, with the phase's index) with any leg out of reach, then sets its
// q0 from the first phase's references by IK and q̇0 from their velocities through J_c.
void finish(const model::Robot& robot, GaitPlan& plan);

}  // namespace biped9::control::build
