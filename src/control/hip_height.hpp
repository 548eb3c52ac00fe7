// The hip height a planner chooses when the user states none: the highest at which the legs
// reach every reference of the whole plan (compile_gait's reachability, by bisection: the reach
// is an interval of heights, its top the edge where some leg stretches to leg_ik's limit), less
// kKneeBendMargin of the legs' length ℓ = thigh + shank. All lengths scale with ℓ: on a robot and
// step scaled by s (with gravity, so that the pendulum's rate is the same) the height is s times.
#pragma once

#include <functional>
#include <string>

#include "control/gait_phases.hpp"
#include "model/ground.hpp"
#include "model/robot.hpp"

namespace biped9::control {

// Below the edge of reach, as a fraction of ℓ (the shorter leg's thigh + shank): lowered by
// 0.05 ℓ, the knee in the plan's most stretched pose bends by about 2 acos(1 − 0.05) ≈ 0.64 rad
// (36°) instead of leg_ik's 0.05 rad from straight, where the leg's Jacobian is near singular
// and a tracking error asks joint speeds growing as 1 / sin of the knee angle (for Table II's
// walk of 0.5 m steps, ℓ = 1.16 m: 0.9902 m, near the built-in walk's 1.0 m).
constexpr double kKneeBendMargin = 0.05;
// The bisection's resolution on the edge of reach, as a fraction of ℓ (1 µm on a 1 m leg).
constexpr double kHipHeightResolution = 1e-6;

// The shorter leg's thigh + shank, m.
double leg_reach(const model::Robot& robot);

// The top of the hip heights h at which compile_gait(robot, spec_at(h), ground) is reachable,
// to kHipHeightResolution ℓ (the reachable side of the bisection's bracket). When no height
// from 0.05 ℓ to 1.5 ℓ reaches, throws the UnreachablePlan of the lowest.
double reach_edge(const model::Robot& robot, const std::function<GaitSpec(double)>& spec_at,
                  const model::Ground& ground, const std::string& where);

// The chosen hip height: reach_edge less kKneeBendMargin ℓ, m.
double choose_hip_height(const model::Robot& robot, const std::function<GaitSpec(double)>& spec_at,
                         const model::Ground& ground, const std::string& where);

}  // namespace biped9::control
