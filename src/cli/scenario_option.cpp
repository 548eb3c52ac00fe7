#include "cli/scenario_option.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "io/input_error.hpp"

namespace biped9::cli {
namespace {

bool builtin(const std::string& value) {
  const auto& builtins = sim::builtin_scenarios();
  return std::find(builtins.begin(), builtins.end(), value) != builtins.end();
}

}  // namespace

void check_scenario_option(const std::string& value) {
  if (builtin(value) || std::filesystem::is_regular_file(value)) return;
  const auto& builtins = sim::builtin_scenarios();
  std::string names;
  for (const std::string& n : builtins) names += (names.empty() ? "" : ", ") + n;
  throw InputError("--scenario: '" + value + "' is neither a built-in scenario (" + names +
                   ") nor a readable file");
}

void check_plan_duration(const sim::Scenario& s, const model::Robot& robot, double duration) {
  if (!sim::kind_info(s.kind).gait()) return;
  const double length = sim::plan_length(s, robot);
  if (!sim::longer_than_plan(duration, length)) return;
  char text[96];
  // 12 digits: the plan's length as printed is a duration that covers it (within 1e-9 s).
  std::snprintf(text, sizeof text, "--duration: %.12g s is longer than the plan (%.12g s)",
                duration, length);
  throw InputError(text);
}

}  // namespace biped9::cli
