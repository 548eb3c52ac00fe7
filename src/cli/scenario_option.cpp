#include "cli/scenario_option.hpp"

#include <cstdio>

#include "sim/input_error.hpp"

namespace biped9::cli {

void check_plan_duration(const sim::Scenario& s, const model::Robot& robot, double duration) {
  if (s.kind != sim::ScenarioKind::step && s.kind != sim::ScenarioKind::walk &&
      s.kind != sim::ScenarioKind::jump)
    return;
  const double length = sim::plan_length(s, robot);
  if (!sim::longer_than_plan(duration, length)) return;
  char text[96];
  std::snprintf(text, sizeof text, "--duration: %g s is longer than the plan (%g s)", duration,
                length);
  throw InputError(text);
}

}  // namespace biped9::cli
