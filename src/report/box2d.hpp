// The Box2D part of a report: a scenario's run of the simulator replayed next to the Box2D
// ragdoll (src/ragdoll, compare.hpp) from the same initial state, for the flight and the gaits
// (step, walk, jump; a torso scenario has no legs). The ragdoll runs its own controller of the
// same plan on its own state; the metrics (CoM, angles, toe wrenches, joint drift) become
// checks. SI units, Σ0.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ragdoll/compare.hpp"
#include "report/check_format.hpp"
#include "sim/run.hpp"

namespace biped9::report {

struct Box2dRun {
  ragdoll::Comparison comparison;
  std::vector<std::string> settings;  // the two sides' integrators and solvers, one line each
  // Why the comparison did not run, e.g. "leg1.foot.inertia: 1e-09 kg m^2 is below what the
  // float32 ragdoll can represent (…)"; empty when it ran. Then comparison has no rows, its
  // metrics cover no sample and settings is that reason.
  std::string not_applicable;
};

// The simulator's run of the scenario and, when it has one, its Box2D comparison: for a gait
// the run is the one the comparison replays (1 ms samples), so the scenario is simulated once.
// A robot the ragdoll cannot represent (ragdoll::float32_unrepresentable) gets a Box2dRun with
// not_applicable set, and no Box2D call.
struct ScenarioRuns {
  sim::ScenarioRun run;
  std::optional<Box2dRun> box2d;
  double simulation_seconds = 0, box2d_seconds = 0;  // wall time of the two sides
};

bool compared_with_box2d(const sim::Scenario& s);
ScenarioRuns run_with_box2d(const sim::Scenario& s, const model::Robot& robot);

// The metrics as checks (group kBox2dGroup); a metric covering no sample is not applicable (with
// b.not_applicable as the reason when set).
std::vector<ReportCheck> box2d_checks(const Box2dRun& b);

// The ragdoll's side of the comparison as CSV in the simulator's column names, one row per
// sample: t, phase (the model's contacts), x..q6, fx1..n2 and com_x, com_y of the ragdoll,
// then com_error (|CoM difference|, m), angle_error (max |difference| of ψ_v, q1..q6, rad) and
// drift (ragdoll joint drift, m). render::Trajectory reads it as the ghost.
std::string ragdoll_csv_text(const ragdoll::Comparison& c);

}  // namespace biped9::report
