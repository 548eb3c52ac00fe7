// The report's MuJoCo section of a scenario with legs: its run checked by MuJoCo
// (src/mujoco_engine): the residual of the equations of motion at every sample, in N and N·m,
// and each flight integrated by MuJoCo's RK4, the CoM's and the angles' gaps at touchdown; a
// scenario without a flight has its flight checks not applicable. The checks are the group
// kMujocoGroup.
#pragma once

#include <string>
#include <vector>

#include "report/check_format.hpp"
#include "sim/run.hpp"

namespace biped9::report {

struct MujocoSection {
  std::vector<std::string> settings;  // lines
  std::vector<ReportCheck> checks;    // also in the scenario's checks
};

bool checked_by_mujoco(const sim::Scenario& s);
// RUN of ROBOT; a robot MuJoCo refuses gets every check not applicable, with MuJoCo's message.
MujocoSection mujoco_section(const sim::ScenarioRun& run, const model::Robot& robot);

}  // namespace biped9::report
