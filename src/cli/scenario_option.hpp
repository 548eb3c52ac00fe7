// --duration for a gait scenario: it may cut the plan short, never run past its end.
#pragma once

#include <string>

#include "model/robot.hpp"
#include "sim/scenario.hpp"

namespace biped9::cli {

// Throws InputError("--duration: 9 s is longer than the plan (5.3 s)") when S is a gait and
// DURATION (s) is longer than its plan for ROBOT.
void check_plan_duration(const sim::Scenario& s, const model::Robot& robot, double duration);

}  // namespace biped9::cli
