// The report's paragraph on a scenario: the paper's settings and this scenario's own values,
// read from the scenario as loaded, and what drives the robot.
#pragma once

#include <string>

namespace biped9::sim {
struct Scenario;
}

namespace biped9::report {

// Plain text (the page escapes it).
std::string scenario_about(const sim::Scenario& s);

}  // namespace biped9::report
