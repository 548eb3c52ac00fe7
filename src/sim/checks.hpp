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

// A number for people: 4 significant digits ("0.0001234" as "1.234e-04", "882.9").
std::string format_number(double x);
// The measured value with its unit: "1.234e-04 m", "0.5".
std::string value_text(const Check& c);
// "≤ 1e-09 m", "≥ 6 steps".
std::string condition_text(const Check& c);
// Why it fails: "0.0123 N > 0.000883 N (t = 1.234 s, foot 1)"; empty when it passes.
std::string failure_message(const Check& c);

}  // namespace biped9::sim
