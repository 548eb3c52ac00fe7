// Scenario runs shared by the simulator tests, each computed once per test binary.
#pragma once

#include <map>
#include <string>

#include "sim/run.hpp"

namespace biped9::test {

inline const model::Robot& table2() {
  static const model::Robot r = model::Robot::table2();
  return r;
}

inline const sim::ScenarioRun& scenario_run(const std::string& name) {
  static std::map<std::string, sim::ScenarioRun> runs;
  auto it = runs.find(name);
  if (it == runs.end())
    it = runs.emplace(name, sim::run_scenario(sim::find_scenario(name), table2())).first;
  return it->second;
}

}  // namespace biped9::test
