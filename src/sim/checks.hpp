// The physics checks of a scenario run: each a measured value against a threshold, the
// numbers the tests assert and the report shows. Values are violations or errors in SI units.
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
  std::string detail;  // where the worst value is
  bool pass() const { return at_least ? value >= threshold : value <= threshold; }
};

std::vector<Check> physics_checks(const ScenarioRun& run, const model::Robot& robot);

}  // namespace biped9::sim
