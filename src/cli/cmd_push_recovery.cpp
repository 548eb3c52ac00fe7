// biped9 push-recovery: the largest horizontal push a gait recovers from, forward and backward,
// at moments of its cycle (sim/push_recovery.hpp: bisection on the impulse), as a table on
// stdout. Each moment and direction is a bisection of its own, run on the machine's cores.
#include <algorithm>
#include <cstdio>
#include <future>
#include <iostream>
#include <thread>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/robot_option.hpp"
#include "sim/push_recovery.hpp"
#include "sim/run_options.hpp"
#include "sim/scenario.hpp"

namespace biped9::cli {
namespace {

po::options_description push_recovery_options() {
  po::options_description options("options");
  options.add_options()("scenario", po::value<std::string>()->required()->value_name("NAME|FILE"),
                        "a gait scenario: built-in or a scenario file")(
      "duration", po::value<std::string>()->default_value("0.1")->value_name("S"),
      "each push's duration, s: above 0, at most 1")(
      "max", po::value<std::string>()->default_value("60")->value_name("N_S"),
      "the largest impulse tried, N s: above 0, at most 1000")(
      "resolution", po::value<std::string>()->default_value("0.25")->value_name("N_S"),
      "the bisection's resolution, N s: above 0, at most --max");
  add_robot_option(options);
  return options;
}

// Option NAME's number, in (0, hi].
double positive_option(const po::variables_map& vm, const char* name, double hi) {
  const double v = parse_number(name, vm[name].as<std::string>());
  if (!(v > 0 && v <= hi))
    throw InputError(std::string("--") + name + ": must be above 0 and at most " +
                     format_number(hi) + ", got " + format_number(v));
  return v;
}

void print_table(const sim::Scenario& s, const std::vector<sim::PushRecovery>& rows,
                 double impulse_max, double resolution) {
  std::printf("%s: the largest push recovered (every check passing), to %s N s up to %s N s\n",
              s.name.c_str(), format_number(resolution).c_str(),
              format_number(impulse_max).c_str());
  std::printf("%-24s %7s %9s %7s %8s %9s  %s\n", "moment", "t (s)", "direction", "J (N s)",
              "dv (m/s)", "dxi/foot", "limit (first failed check above)");
  for (const sim::PushRecovery& r : rows)
    std::printf("%-24s %7.3f %9s %7.2f %8.3f %9.3f  %s\n", r.moment.name.c_str(), r.moment.t,
                r.direction == sim::PushDirection::forward ? "forward" : "backward", r.impulse,
                r.delta_v, r.capture_shift_over_foot, r.limit.empty() ? "-" : r.limit.c_str());
}

}  // namespace

int run_push_recovery(const std::vector<std::string>& args) {
  po::variables_map vm;
  if (!parse_options("push-recovery", "--scenario NAME|FILE [options]", push_recovery_options(),
                     args, vm))
    return 0;
  sim::check_scenario_option(vm["scenario"].as<std::string>());
  sim::Scenario s = sim::find_scenario(vm["scenario"].as<std::string>());
  if (!sim::kind_info(s.kind).gait())
    throw InputError("--scenario: push-recovery takes a gait (" +
                     sim::kind_names(sim::Kinds::gaits) + "), not " + sim::kind_info(s.kind).name);
  const model::Robot robot = robot_from(vm);
  const double duration = positive_option(vm, "duration", 1.0);
  const double impulse_max = positive_option(vm, "max", 1000.0);
  const double resolution = positive_option(vm, "resolution", impulse_max);
  const Interrupt interrupt;
  s.settings.cancel = interrupt.flag();
  return guarded("push-recovery", [&] {
    const sim::ScenarioRun unpushed = sim::run_scenario(s, robot);
    const std::vector<sim::PushMoment> moments = sim::push_moments(*unpushed.plan, duration);
    std::vector<std::future<sim::PushRecovery>> jobs;
    for (const sim::PushMoment& m : moments)
      for (const sim::PushDirection d : {sim::PushDirection::forward, sim::PushDirection::backward})
        jobs.push_back(std::async(std::launch::async, [&, m, d] {
          return sim::largest_push(unpushed, robot, m, d, impulse_max, resolution);
        }));
    std::vector<sim::PushRecovery> rows;
    for (auto& job : jobs) rows.push_back(job.get());
    stop_if_cancelled(s.settings.cancel);
    print_table(s, rows, impulse_max, resolution);
    return 0;
  });
}

}  // namespace biped9::cli
