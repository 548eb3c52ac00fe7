// A simulated scenario as biped9.Run holds it (run.cpp makes it, render.cpp draws it): the run,
// the robot it ran, its physics checks and its columns (NumPy views, made once).
#pragma once

#include <vector>

#include <pybind11/pybind11.h>

#include "model/robot.hpp"
#include "sim/checks.hpp"
#include "sim/run.hpp"

namespace biped9::python {

struct Run {
  sim::ScenarioRun run;
  model::Robot robot;
  std::vector<sim::Check> checks;
  pybind11::dict columns;
};

}  // namespace biped9::python
