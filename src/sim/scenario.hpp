// Scenarios: built in by name (scenario_kind.hpp's table of built-ins) or loaded from a JSON
// file (assets/scenarios/*.json, docs/files.md "Scenario files").
#pragma once

#include <string>
#include <vector>

#include "control/gait.hpp"
#include "model/ground.hpp"
#include "model/robot.hpp"
#include "sim/scenario_kind.hpp"
#include "sim/simulator.hpp"

namespace biped9::sim {

// Limits that keep a run's time and memory bounded (whatever sets them: a file, an option).
constexpr double kMaxDuration = 100.0;    // s of simulated time (the rows are held in memory)
constexpr double kMinOutputDt = 1e-4;     // s between rows: at most a million rows
constexpr double kMaxBaumgarte = 1e3;     // rad/s: beyond it the drift correction is stiff
constexpr double kMinStepDt = 1e-6;       // s: the integrator's (first) step
constexpr double kMinTolerance = 1e-15;   // the integrator's abs_tol and rel_tol
constexpr int kMaxSteps = 1'000'000'000;  // the integrator's max_steps
// A scenario's name names output files (biped9 report's data/NAME.csv, frames/NAME/).
constexpr std::size_t kMaxNameLength = 64;
constexpr std::size_t kMaxPushes = 100;  // a gait scenario's pushes

struct Scenario {
  std::string name;
  std::string source;  // the file it was loaded from ("" for a built-in), named in messages
  ScenarioKind kind = ScenarioKind::flight;
  double duration = 0.0;  // s; 0: the plan's own length (gaits)
  SimSettings settings;
  model::Ground ground;  // gaits: the ground profile (file field "ground"), flat y = 0 by default

  // torso: Sec. IV-A with Table I.
  model::Torso torso = model::Torso::table1(model::Vector2::Zero());
  model::Vector3 torso_q0, torso_nu0;
  // flight: zero torques from (q0, q̇0).
  model::VectorQ q0, qd0;
  // gaits
  control::StepParams step;
  control::WalkParams walk;
  control::JumpParams jump;
  control::RunParams run;
  control::GaitSpec gait;  // gait: the file's phases
};

// The numeric fields of a gait scenario by key, pointing into `s` (none for the other kinds;
// whole numbers such as the walk's `steps` are not among them: kind_info(kind).counts).
std::vector<GaitField> gait_fields(Scenario& s);

// What is wrong with NAME as a scenario name, "" when nothing: at most kMaxNameLength
// characters, only letters, digits, '.', '_' and '-' (safe in a file name on every system),
// not starting with '.' (a hidden file).
std::string name_problem(const std::string& name);

const std::vector<std::string>& builtin_scenarios();
// A built-in name, else a file path; throws InputError for neither.
Scenario find_scenario(const std::string& name_or_file);
Scenario load_scenario(const std::string& file);
// The same for the text of a scenario file; NAME stands for the file in messages and gives
// the default scenario name (its stem).
Scenario load_scenario_text(const std::string& text, const std::string& name);

// The phases of a gait scenario (its kind's generator, or a gait file's own), which compile_gait
// turns into its plan; InputError for parameters out of range and for the other kinds.
control::GaitSpec gait_phases(const Scenario& s, const model::Robot& robot);
// The gait plan of a gait scenario (validated, reachable, at most kMaxDuration
// long unless the scenario's duration cuts it). A duration longer than the plan is refused
// ("FILE: duration: 9 s is longer than the plan (5.3 s)").
control::GaitPlan plan_of(const Scenario& s, const model::Robot& robot);
// The planned length of the gait scenario S, s (its duration not applied).
double plan_length(const Scenario& s, const model::Robot& robot);
// Whether DURATION runs past a plan of LENGTH (s), beyond the rounding of the phases' sum.
inline bool longer_than_plan(double duration, double length) {
  return duration > length + 1e-9;
}

}  // namespace biped9::sim
