// The physics checks of a scenario run: each a measured value against a threshold, the
// numbers the tests assert and the report shows. Values are violations or errors in SI units.
// A check that does not apply to a run (a gait without single support, a run cut before its
// plan's end) is kept, not applicable, with the reason in its detail and no value (NaN).
#pragma once

#include <string>
#include <vector>

#include "sim/run.hpp"

namespace biped9::sim {

struct Check {
  std::string name;
  double value;
  double threshold;
  bool at_least = false;  // pass when value ≥ threshold (else value ≤ threshold)
  std::string unit;
  std::string detail;      // where the worst value is; not applicable: why not
  bool applicable = true;  // false: the check does not apply to this run (counted as passed)
  std::string id{};        // stable, whatever the name says: "friction_cone" (runs.csv, …)
  bool pass() const { return !applicable || (at_least ? value >= threshold : value <= threshold); }
};

// The check C (its name, threshold, sense and unit as when it applies) not applicable because
// of REASON: no value (NaN), "not applicable: REASON" as its detail.
Check not_applicable(Check c, const std::string& reason);

// "run completed" and the checks of the run's kind (scenario_kind.hpp), each with its id.
std::vector<Check> physics_checks(const ScenarioRun& run, const model::Robot& robot);

// The checks of each kind, appended to OUT (the table's `checks`).
// Torso: Kirchhoff against Lagrange and both against the closed form.
void torso_checks(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out);
// Flight: energy, horizontal CoM velocity and angular momentum constant, the CoM's parabola.
void flight_checks(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out);
// Every gait: contact wrenches, drift, tracking, the plan's phases, impacts, hip advance.
void gait_checks(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out);
// gait_checks and the walk's alternating single supports.
void walk_checks(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out);
// gait_checks and the jump's flight (its time against the plan's, its momenta) and return to
// standing.
void jump_checks(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out);
// Run: gait_checks; strides alternating single support and flight, no double support before
// the last landing, the CoM's mean speed over the running strides against the plan's, each
// flight's time against the plan's, on its parabola, with its momenta; back to standing. The
// flights' laws include the pushes the scenario states (push_loads.hpp).
void run_checks(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out);
// A gait file's (kind gait): gait_checks, ballistic flights (not applicable without one) and the
// return to standing (not applicable when the file sets no stand_height).
void phase_checks(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out);

// The check of id ID in CHECKS, nullptr when there is none.
const Check* find_check(const std::vector<Check>& checks, const std::string& id);
// How far a check is inside its threshold, in its unit: threshold − value (≤ checks) or
// value − threshold (≥ checks); negative exactly when it fails, NaN when not applicable or
// its value is NaN (a failure without a measure).
double check_margin(const Check& c);

// A number for people: 4 significant digits ("0.0001234" as "1.234e-04", "882.9").
std::string format_number(double x);
// The measured value with its unit: "1.234e-04 m", "0.5".
std::string value_text(const Check& c);
// "≤ 1e-09 m", "≥ 6 steps".
std::string condition_text(const Check& c);
// Why it fails: "0.0123 N > 0.000883 N (t = 1.234 s, foot 1)"; empty when it passes.
std::string failure_message(const Check& c);

}  // namespace biped9::sim
