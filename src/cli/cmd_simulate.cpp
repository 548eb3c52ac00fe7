// biped9 simulate: runs a scenario and writes its samples as CSV (to --csv FILE or stdout,
// streamed). Ctrl-C and SIGTERM stop it (exit 130) with nothing of its own left behind.
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/output_paths.hpp"
#include "cli/robot_option.hpp"
#include "sim/checks.hpp"
#include "sim/gait_file.hpp"
#include "sim/run.hpp"
#include "sim/run_options.hpp"

namespace biped9::cli {
namespace {

// --print-phases: the gait file that runs to the same bytes as S.
int print_phases(const sim::Scenario& s, const model::Robot& robot, const po::variables_map& vm) {
  if (vm.count("csv"))
    throw InputError("--print-phases: prints the phases, not a CSV (drop --csv)");
  if (!sim::kind_info(s.kind).gait())
    throw InputError("--print-phases: applies to gait scenarios only (" +
                     sim::kind_names(sim::Kinds::gaits) + "), not " + sim::kind_info(s.kind).name);
  const std::string text = sim::gait_file_json(s, robot).dump(2) + "\n";
  std::cout << text;
  return 0;
}

}  // namespace

namespace {

po::options_description simulate_options() {
  po::options_description options("options");
  options.add_options()("scenario", po::value<std::string>()->required()->value_name("NAME|FILE"),
                        (sim::builtin_names() + ", or a scenario file (JSON, see README)").c_str())(
      "duration", po::value<std::string>()->value_name("S"),
      ("simulated time, s: above 0, at most " + format_number(sim::kMaxDuration) +
       " (gaits: at most the plan's length; shorter cuts the run)")
          .c_str())("q0", po::value<std::string>()->value_name("9 values"),
                    "flight: initial q (m, rad)")(
      "qd0", po::value<std::string>()->value_name("9 values"), "flight: initial q̇ (m/s, rad/s)")(
      "output-dt", po::value<std::string>()->value_name("S"),
      ("time between CSV rows, s, from " + format_number(sim::kMinOutputDt) +
       " to 1 (default 0.001)")
          .c_str())("csv", path_value()->value_name("FILE"), "CSV output (default: stdout)")(
      "quiet", po::bool_switch(),
      "no transition log on stderr (failures and failed checks are still reported)")(
      "print-phases", po::bool_switch(),
      ("gaits (" + sim::kind_names(sim::Kinds::gaits) +
       "): print the scenario as a gait file (kind gait: its phases, settings, ground and "
       "pushes; JSON) to stdout instead of running it")
          .c_str());
  add_robot_option(options);
  return options;
}

// --duration, --output-dt, --q0 and --qd0 as given, parsed (applied by sim::apply_run_options).
sim::RunOptions run_options(const po::variables_map& vm) {
  sim::RunOptions o;
  if (vm.count("duration")) o.duration = parse_number("duration", vm["duration"].as<std::string>());
  if (vm.count("output-dt"))
    o.output_dt = parse_number("output-dt", vm["output-dt"].as<std::string>());
  if (vm.count("q0")) o.q0 = parse_vector("q0", vm["q0"].as<std::string>(), model::kNq);
  if (vm.count("qd0")) o.qd0 = parse_vector("qd0", vm["qd0"].as<std::string>(), model::kNq);
  return o;
}

// The run's CSV (to --csv or stdout) and, unless --quiet, its transition log (stderr). Interrupted
// while it streams to stdout, the rows already there stay (Cancelled is thrown with that said).
void write_run(const po::variables_map& vm, const sim::ScenarioRun& run,
               const std::atomic<bool>* cancel) {
  if (vm.count("csv")) {
    sim::write_csv(run, vm["csv"].as<std::string>(), cancel);
  } else {
    try {
      sim::write_csv(run, std::cout, cancel);
    } catch (const Cancelled&) {
      std::cout.flush();
      throw Cancelled("the CSV on stdout ends early");
    }
  }
  if (!vm["quiet"].as<bool>()) std::cerr << sim::transition_log(run.sim);
}

// --csv may be neither the scenario file nor the robot file.
void check_csv_option(const po::variables_map& vm) {
  if (!vm.count("csv")) return;
  std::vector<PathOption> inputs;
  add_scenario_input(inputs, vm["scenario"].as<std::string>());
  if (vm.count("robot")) inputs.push_back({"--robot", vm["robot"].as<std::string>()});
  check_output_paths({{"--csv", vm["csv"].as<std::string>()}}, inputs);
}

// 1 for a run that stopped early or that completed but fails a physics check (one line each on
// stderr), else 0.
int run_status(const sim::Scenario& s, const sim::ScenarioRun& run, const model::Robot& robot) {
  if (!run.sim.failure.empty()) {
    std::cerr << "biped9: simulate: " << s.name << ": " << run.sim.failure << "\n";
    return 1;
  }
  int failed = 0;
  for (const sim::Check& c : sim::physics_checks(run, robot))
    if (!c.pass()) {
      std::cerr << "FAILED simulate " << s.name << ": " << c.name << ": " << sim::failure_message(c)
                << "\n";
      ++failed;
    }
  return failed ? 1 : 0;
}

}  // namespace

int run_simulate(const std::vector<std::string>& args) {
  po::variables_map vm;
  if (!parse_options("simulate", "--scenario NAME|FILE [options]", simulate_options(), args, vm))
    return 0;
  sim::check_scenario_option(vm["scenario"].as<std::string>());
  check_csv_option(vm);
  sim::Scenario s = sim::find_scenario(vm["scenario"].as<std::string>());
  const model::Robot robot = robot_from(vm);
  sim::apply_run_options(run_options(vm), robot, s);
  if (vm["print-phases"].as<bool>()) return print_phases(s, robot, vm);
  if (!vm["quiet"].as<bool>() && isatty(STDERR_FILENO))
    s.settings.progress = [](double t, double t_end) {
      std::fprintf(stderr, "\rsimulating %.1f / %.1f s", t, t_end);
    };
  const Interrupt interrupt;
  s.settings.cancel = interrupt.flag();
  return guarded("simulate", [&] {
    const sim::ScenarioRun run = sim::run_scenario(s, robot);
    if (s.settings.progress) std::fprintf(stderr, "\r%40s\r", "");
    stop_if_cancelled(s.settings.cancel);
    write_run(vm, run, s.settings.cancel);
    return run_status(s, run, robot);
  });
}

}  // namespace biped9::cli
