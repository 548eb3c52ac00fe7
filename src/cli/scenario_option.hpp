// --scenario NAME|FILE and, for a gait, --duration: it may cut the plan short, never run past
// its end.
#pragma once

#include <string>

#include "model/robot.hpp"
#include "sim/scenario.hpp"

namespace biped9::cli {

// Throws InputError("--scenario: 'x' is neither a built-in scenario (…) nor a readable file")
// unless VALUE is a built-in scenario's name or a regular file.
void check_scenario_option(const std::string& value);

// Throws InputError("--duration: 9 s is longer than the plan (5.3 s)") when S is a gait and
// DURATION (s) is longer than its plan for ROBOT.
void check_plan_duration(const sim::Scenario& s, const model::Robot& robot, double duration);

}  // namespace biped9::cli
