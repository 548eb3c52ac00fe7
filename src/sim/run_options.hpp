// What a run of a scenario takes beside the scenario: its name or file checked, and the options
// biped9 simulate calls --duration, --output-dt, --q0 and --qd0 (the Python module's keywords
// duration, output_dt, q0, qd0), each checked and applied. A gait's duration may cut its plan
// short, never run past its end. The messages name the command line's options.
#pragma once

#include <optional>
#include <string>

#include "model/robot.hpp"
#include "sim/scenario.hpp"

namespace biped9::sim {

// Throws InputError("--scenario: 'x' is neither a built-in scenario (…) nor a readable file")
// unless VALUE is a built-in scenario's name or a regular file.
void check_scenario_option(const std::string& value);

// Throws InputError("--duration: 9 s is longer than the plan (5.3 s)") when S is a gait and
// DURATION (s) is longer than its plan for ROBOT.
void check_plan_duration(const Scenario& s, const model::Robot& robot, double duration);

// The options given (nothing: the scenario's own).
struct RunOptions {
  std::optional<double> duration;         // s, in (0, kMaxDuration]
  std::optional<double> output_dt;        // s, in [kMinOutputDt, 1]
  std::optional<model::VectorQ> q0, qd0;  // flight only
};

// Applies OPTIONS to S (for ROBOT: a gait's plan), each checked; InputError naming the option.
void apply_run_options(const RunOptions& options, const model::Robot& robot, Scenario& s);

}  // namespace biped9::sim
