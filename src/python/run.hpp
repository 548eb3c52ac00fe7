// A simulated scenario as biped9.Run holds it (run.cpp makes it, render.cpp draws it): the run,
// the robot it ran, its physics checks and its columns (NumPy views, made once).
#pragma once

#include <vector>

#include <pybind11/pybind11.h>

#include "model/robot.hpp"
#include "sim/checks.hpp"
#include "sim/run.hpp"
#include "sim/scenario.hpp"

namespace biped9::python {

struct Run {
  sim::ScenarioRun run;
  model::Robot robot;
  std::vector<sim::Check> checks;
  pybind11::dict columns;
};

// The arguments simulate and compare share: SCENARIO (a built-in name, a file or a dict) with
// the keyword options applied for ROBOT (None: Table II), and its cancel flag and progress set
// from POLL.
struct ScenarioArgs {
  model::Robot robot;
  sim::Scenario scenario;
};
ScenarioArgs scenario_args(const pybind11::handle& scenario, const pybind11::handle& robot,
                           const pybind11::kwargs& options);
// A finished run as biped9.Run: its physics checks and columns (the scenario's settings'
// callbacks cleared, since neither outlives the call).
Run checked_run(sim::ScenarioRun run, const model::Robot& robot);
pybind11::dict check_dict(const sim::Check& c);

}  // namespace biped9::python
