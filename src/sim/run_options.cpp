#include "sim/run_options.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "io/input_error.hpp"

namespace biped9::sim {
namespace {

bool builtin(const std::string& value) {
  const auto& builtins = builtin_scenarios();
  return std::find(builtins.begin(), builtins.end(), value) != builtins.end();
}

// A number as the command line's messages print it.
std::string number_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

}  // namespace

void check_scenario_option(const std::string& value) {
  if (builtin(value) || std::filesystem::is_regular_file(value)) return;
  const auto& builtins = builtin_scenarios();
  std::string names;
  for (const std::string& n : builtins) names += (names.empty() ? "" : ", ") + n;
  throw InputError("--scenario: '" + value + "' is neither a built-in scenario (" + names +
                   ") nor a readable file");
}

void check_plan_duration(const Scenario& s, const model::Robot& robot, double duration) {
  if (!kind_info(s.kind).gait()) return;
  const double length = plan_length(s, robot);
  if (!longer_than_plan(duration, length)) return;
  char text[96];
  // 12 digits: the plan's length as printed is a duration that covers it (within 1e-9 s).
  std::snprintf(text, sizeof text, "--duration: %.12g s is longer than the plan (%.12g s)",
                duration, length);
  throw InputError(text);
}

void apply_run_options(const RunOptions& options, const model::Robot& robot, Scenario& s) {
  if (options.duration) {
    s.duration = *options.duration;
    if (!(s.duration > 0 && s.duration <= kMaxDuration))
      throw InputError("--duration: must be above 0 and at most " + number_text(kMaxDuration) +
                       " s, got " + number_text(s.duration));
    check_plan_duration(s, robot, s.duration);
  }
  if (options.output_dt) {
    s.settings.output_dt = *options.output_dt;
    if (!(s.settings.output_dt >= kMinOutputDt && s.settings.output_dt <= 1.0))
      throw InputError("--output-dt: must be from " + number_text(kMinOutputDt) + " to 1 s, got " +
                       number_text(s.settings.output_dt));
  }
  for (const auto& [option, given, target] :
       {std::tuple{"--q0", &options.q0, &s.q0}, std::tuple{"--qd0", &options.qd0, &s.qd0}}) {
    if (!*given) continue;
    if (kind_info(s.kind).simulation != Simulation::flight)
      throw InputError(std::string(option) + ": applies to the flight scenario only");
    *target = **given;
  }
}

}  // namespace biped9::sim
