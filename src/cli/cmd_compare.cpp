// biped9 compare: the model and the Box2D ragdoll side by side (src/ragdoll/compare.hpp), one
// CSV row per sample, the metrics against their thresholds as JSON; with --engine mujoco the
// simulator's run checked by MuJoCo instead (cmd_compare_mujoco.cpp). Exit 0 when every metric
// passes, 1 when one fails, 2 for bad input.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/compare_mujoco.hpp"
#include "cli/interrupt.hpp"
#include "cli/json_arrays.hpp"
#include "cli/output_paths.hpp"
#include "cli/robot_option.hpp"
#include "io/csv.hpp"
#include "io/part_file.hpp"
#include "model/phase.hpp"
#include "ragdoll/scenarios.hpp"
#include "ragdoll/sim_replay.hpp"
#include "sim/csv_schema.hpp"
#include "sim/run_options.hpp"
#include "sim/scenario.hpp"

namespace biped9::cli {
namespace {

using ragdoll::VectorQ;

constexpr double kMinDuration = 1e-3;   // s: one sample
constexpr double kMaxDuration = 100.0;  // s: the rows are held in memory
constexpr int kMaxSubsteps = 1000, kMaxIterations = 10000;

int bounded_count(const po::variables_map& vm, const std::string& option, int max) {
  const int n = vm[option].as<int>();
  if (n < 1 || n > max)
    throw InputError("--" + option + ": must be from 1 to " + std::to_string(max) + ", got " +
                     std::to_string(n));
  return n;
}

VectorQ state_option(const po::variables_map& vm, const std::string& option,
                     const VectorQ& fallback) {
  if (!vm.count(option)) return fallback;
  return parse_vector(option, vm[option].as<std::string>(), model::kNq);
}

void append_cells(std::string& line, const Eigen::Ref<const Eigen::VectorXd>& values) {
  for (int i = 0; i < values.size(); ++i) {
    io::append_number(line, values(i));
    line += ',';
  }
}

void write_csv(const ragdoll::Comparison& c, io::CsvWriter& csv) {
  std::string line;
  for (const ragdoll::Row& r : c.rows) {
    line.clear();
    io::append_number(line, r.t);
    line += ',';
    append_cells(line, r.model.q);
    append_cells(line, r.ragdoll.q);
    append_cells(line, r.com_model);
    append_cells(line, r.com_ragdoll);
    append_cells(line, r.model.F_c);
    append_cells(line, r.ragdoll.F_c);
    line += std::string(model::phase_name(model::phase_of(r.model.contacts))) + ",";
    io::append_number(line, r.drift);
    line += r.wrench_before_switch ? ",1" : ",0";
    csv.write_line(line);
  }
}

// What a metric's threshold means (docs/box2d.md).
const char* threshold_basis(const std::string& metric) {
  if (metric == "com_position_max")
    return "1 mm: the CoM agreement required of the 1 s flight, kept in closed loop, where both "
           "sides track the same references with feedback that rejects Box2D's errors instead "
           "of letting them grow";
  if (metric == "angle_max")
    return "0.01 rad: the angle agreement required of the 1 s flight, kept in closed loop (as "
           "the CoM's)";
  if (metric == "wrench_force_rms")
    return "5 % of the weight: the stance toe's force agreement required over single support";
  if (metric == "wrench_moment_rms")
    return "5 % of the weight times the shorter foot (n = (p_x - toe_x) f_y spans the foot)";
  return "a tenth of the CoM goal (a joint coming apart moves the CoM)";
}

// Why the CoM of a flight misses: symplectic Euler's closed-form offset, and what is left.
std::string flight_com_note(const ragdoll::Metric& m, const ragdoll::Comparison& c) {
  char text[400];
  std::snprintf(text, sizeof text,
                "Box2D's symplectic Euler puts the CoM 1/2 g T h = %.4g m below the parabola at "
                "the end (h = %g s, T = %g s): the gap grows with T h, not from bookkeeping; the "
                "gap differs from that offset by %.3g m (float32 rounding)",
                c.gravity_offset, c.time_step, c.rows.back().t,
                std::abs(m.value - c.gravity_offset));
  return text;
}

// Why the angles of a flight miss: the float32 text, or, when the gap grew past the threshold
// after the 1 s the thresholds are set for, the chaotic divergence that grew it.
std::string flight_angle_note(const ragdoll::Metric& m, const ragdoll::Comparison& c) {
  const bool free = std::all_of(c.rows.begin(), c.rows.end(), [](const ragdoll::Row& r) {
    return r.model.contacts.count() == 0;
  });
  const auto d = free ? ragdoll::angle_divergence(c.rows, m.threshold) : std::nullopt;
  if (!d)
    return "float32 positions and velocities: every step rounds x + h v, so the error grows "
           "with the number of steps and solver iterations, not only with h";
  char text[480];
  std::snprintf(text, sizeof text,
                "chaotic divergence: a free chain of seven bodies amplifies any difference of "
                "state (here Box2D's float32 rounding, whatever h); the gap grew from %.3g rad at "
                "t = %g s (the 1 s flight the threshold is set for) past %g rad at t = %.4g s, a "
                "factor e every %.3g s; after that the two runs' angles no longer correspond",
                d->gap_reference, ragdoll::kDivergenceReference, m.threshold, d->t_threshold,
                d->e_folding);
  return text;
}

// Why a metric fails, from what the investigation of Box2D 2.4 found (docs/box2d.md).
std::string failure_note(const ragdoll::Metric& m, const ragdoll::Comparison& c, bool closed_loop) {
  if (!closed_loop && m.name == "com_position_max") return flight_com_note(m, c);
  if (!closed_loop && m.name == "angle_max") return flight_angle_note(m, c);
  char text[320];
  if (m.name == "com_position_max" || m.name == "angle_max")
    std::snprintf(text, sizeof text,
                  "in closed loop the feedback bounds Box2D's float32 and integration errors; a "
                  "larger gap comes from the welds: each foot is welded where the ragdoll's foot "
                  "is when the model's touches down (see welds)");
  else if (m.name == "joint_drift_max")
    std::snprintf(text, sizeof text,
                  "Box2D's position solver stops once every joint error is below b2_linearSlop = "
                  "%g m, so joints get one Gauss-Seidel sweep per step",
                  ragdoll::box2d_limits().linear_slop);
  else
    std::snprintf(text, sizeof text,
                  "a new weld starts without warm starting: the sequential-impulse solver "
                  "needs several steps to carry the load (or the impact) through the chain; "
                  "more velocity iterations shorten the transient (see welds)");
  return text;
}

// The Box2D side's settings and what its run counted.
nlohmann::ordered_json ragdoll_json(const ragdoll::RagdollSettings& settings,
                                    const ragdoll::Comparison& c) {
  const ragdoll::Box2dLimits limits = ragdoll::box2d_limits();
  return {{"engine", "Box2D (b2_version " + limits.version + "), float32"},
          {"time_step", c.time_step},
          {"substeps", settings.substeps},
          {"velocity_iterations", settings.iterations.velocity},
          {"position_iterations", settings.iterations.position},
          {"weld_velocity_iterations", settings.weld_velocity_iterations},
          {"weld_window", ragdoll::kWeldWindow},
          {"warm_starting", true},
          {"steps", c.ragdoll_steps},
          {"max_switch_shift", c.max_switch_shift},
          {"clamped_steps", c.clamped_steps},
          {"gravity_offset", c.gravity_offset},
          {"max_translation_per_step", limits.max_translation},
          {"max_rotation_per_step", limits.max_rotation},
          {"linear_slop", limits.linear_slop}};
}

// Each metric with its threshold, what the threshold means, its verdict and, when it fails, why.
nlohmann::ordered_json metrics_json(const ragdoll::Comparison& c, bool closed_loop) {
  nlohmann::ordered_json metrics;
  for (const ragdoll::Metric& m : c.metrics) {
    // A metric that covers no sample has no value (null).
    nlohmann::ordered_json j = {{"value", m.applicable() ? nlohmann::ordered_json(m.value)
                                                         : nlohmann::ordered_json(nullptr)},
                                {"threshold", m.threshold},
                                {"unit", m.unit},
                                {"basis", threshold_basis(m.name)},
                                {"samples", m.samples},
                                {"verdict", !m.applicable() ? "not applicable"
                                            : m.pass()      ? "pass"
                                                            : "fail"}};
    if (m.excluded > 0) {
      j["excluded"] = m.excluded;
      j["excluded_why"] =
          "rows with wrench_before_switch: the model's sample is just after a switch at which "
          "its toe wrench jumps, the ragdoll's wrench is its last step's, before the switch";
    }
    if (!m.pass()) j["note"] = failure_note(m, c, closed_loop);
    metrics[m.name] = j;
  }
  return metrics;
}

// The contact switches, when the model made them and when the ragdoll applied them.
nlohmann::ordered_json switches_json(const ragdoll::Comparison& c) {
  nlohmann::ordered_json switches = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < c.switches.size(); ++i) {
    const ragdoll::ContactSwitch& s = c.switches[i];
    switches.push_back({{"t", s.t},
                        {"applied_at", c.applied_at[i]},
                        {"phase", model::phase_name(model::phase_of(s.contacts))},
                        {"plan_index", s.plan_index},
                        {"impact", s.impact}});
  }
  return switches;
}

// Each new weld's transient against the model's impulse.
nlohmann::ordered_json welds_json(const ragdoll::Comparison& c) {
  nlohmann::ordered_json welds = nlohmann::ordered_json::array();
  for (const ragdoll::WeldTransient& w : c.welds)
    welds.push_back({{"t", w.t},
                     {"foot", w.foot + 1},
                     {"first_step_fy", w.first_step_fy},
                     {"settle_time", w.settle_time},
                     {"impulse", w.impulse},
                     {"model_impulse", w.model_impulse},
                     {"steps", w.steps}});
  return welds;
}

nlohmann::ordered_json report(const ragdoll::ComparisonSetup& setup,
                              const ragdoll::RagdollSettings& settings,
                              const ragdoll::Comparison& c, const std::string& integrator,
                              bool closed_loop) {
  nlohmann::ordered_json out;
  out["scenario"] = setup.scenario;
  out["duration"] = c.rows.back().t;
  out["sample_dt"] = setup.sample_dt();
  out["samples"] = c.rows.size();
  out["q0"] = json_list<nlohmann::ordered_json>(setup.q0);
  out["qd0"] = json_list<nlohmann::ordered_json>(setup.qd0);
  out["model"] = {{"integrator", integrator}};
  out["ragdoll"] = ragdoll_json(settings, c);
  if (closed_loop)
    out["controller"] =
        "GaitController of the same plan on each side, evaluated on that side's own state "
        "(the ragdoll's before every Box2D step, drift correction gamma = 0: its welds hold the "
        "feet); the ragdoll's welds and plan phase switch at the model's transition times";
  out["metrics"] = metrics_json(c, closed_loop);
  out["switches"] = switches_json(c);
  out["welds"] = welds_json(c);
  out["pass"] = c.pass();
  return out;
}

}  // namespace

// The CSV and the JSON (stdout without --json), both under temporary names until both are
// written. Exit status: 0 when everything passed, else 1.
int finish_compare(const po::variables_map& vm, const std::vector<std::string>& columns,
                   const CompareRows& rows, const std::string& json, bool pass,
                   const std::atomic<bool>* cancel) {
  stop_if_cancelled(cancel);
  std::unique_ptr<io::CsvWriter> csv;
  if (vm.count("csv")) {
    csv = std::make_unique<io::CsvWriter>(vm["csv"].as<std::string>(), columns);
    rows(*csv);
  }
  if (!vm.count("json")) {
    if (csv) csv->commit();
    std::cout << json;
    return pass ? 0 : 1;
  }
  const std::string json_path = vm["json"].as<std::string>();
  io::write_part(json_path, json);
  try {
    if (csv) csv->commit();
  } catch (const InputError&) {
    io::discard_part(json_path);
    throw;
  }
  io::commit_part(json_path);
  return pass ? 0 : 1;
}

namespace {

int finish(const po::variables_map& vm, const ragdoll::Comparison& c, const std::string& json,
           bool pass, const std::atomic<bool>* cancel) {
  return finish_compare(
      vm, sim::compare_columns(), [&](io::CsvWriter& csv) { write_csv(c, csv); }, json, pass,
      cancel);
}

// One line on stderr per failed metric (and for a model run that stopped early), as biped9
// report prints its failures: "FAILED compare walk: com_position_max: 0.00123 m > 0.001 m".
void print_failures(const std::string& scenario, const ragdoll::Comparison& c,
                    const std::string& model_failure) {
  for (const ragdoll::Metric& m : c.metrics)
    if (!m.pass())
      std::fprintf(stderr, "FAILED compare %s: %s: %.4g %s > %.4g %s\n", scenario.c_str(),
                   m.name.c_str(), m.value, m.unit.c_str(), m.threshold, m.unit.c_str());
  if (!model_failure.empty())
    std::fprintf(stderr, "FAILED compare %s: model: the simulation stopped early: %s\n",
                 scenario.c_str(), model_failure.c_str());
}

// What --scenario names: the two comparisons of this command and the built-in gaits.
std::string comparisons() {
  return "flight, standing, " + sim::builtin_names(sim::Kinds::gaits);
}

po::options_description compare_options() {
  const ragdoll::RagdollSettings defaults;
  po::options_description options("options");
  const std::string counts = ", 1 to ";
  options.add_options()("scenario", po::value<std::string>()->required()->value_name("NAME|FILE"),
                        (comparisons() + " or a scenario file").c_str())(
      "engine", po::value<std::string>()->default_value("box2d")->value_name("box2d|mujoco"),
      "box2d: the Box2D ragdoll side by side; mujoco: the run's equations of motion and its "
      "flights checked by MuJoCo (flight and the gaits)")(
      "duration", po::value<std::string>()->value_name("S"),
      ("simulated time, s, from " + format_number(kMinDuration) + " to " +
       format_number(kMaxDuration) +
       " (whole 1 ms samples; default 1; gaits: the plan's, and at most that)")
          .c_str())("q0", po::value<std::string>()->value_name("9 values"),
                    "flight, standing: initial q (m, rad); default: the scenario's")(
      "qd0", po::value<std::string>()->value_name("9 values"),
      "flight, standing: initial q̇ (m/s, rad/s); default: the scenario's")(
      "substeps", po::value<int>()->default_value(defaults.substeps),
      ("Box2D steps per 1 ms sample" + counts + std::to_string(kMaxSubsteps)).c_str())(
      "velocity-iterations", po::value<int>()->default_value(defaults.iterations.velocity),
      ("Box2D velocity iterations" + counts + std::to_string(kMaxIterations)).c_str())(
      "position-iterations", po::value<int>()->default_value(defaults.iterations.position),
      ("Box2D position iterations" + counts + std::to_string(kMaxIterations)).c_str())(
      "weld-velocity-iterations",
      po::value<int>()->default_value(defaults.weld_velocity_iterations),
      ("Box2D velocity iterations while a new weld settles (2 ms)" + counts +
       std::to_string(kMaxIterations))
          .c_str())("csv", path_value()->value_name("FILE"), "one row per sample")(
      "json", path_value()->value_name("FILE"), "settings and metrics (default: stdout)");
  add_robot_option(options);
  return options;
}

// What --scenario names: a local comparison (flight, standing) or a gait or flight file.
struct ComparedScenario {
  std::string name;
  bool local = false;   // flight or standing, set up here
  bool gait = false;    // a gait plan, compared in closed loop
  bool flight = false;  // a flight, the local one or a file's
  sim::Scenario file;   // when not local
  double duration = 1.0;
};

ComparedScenario compared_scenario(const po::variables_map& vm) {
  ComparedScenario s;
  s.name = vm["scenario"].as<std::string>();
  s.local = s.name == "flight" || s.name == "standing";
  if (!s.local) {
    const auto& builtins = sim::builtin_scenarios();
    if (std::find(builtins.begin(), builtins.end(), s.name) == builtins.end() &&
        !std::filesystem::is_regular_file(s.name))
      throw InputError("--scenario: '" + s.name + "' is neither a comparison (" + comparisons() +
                       ") nor a readable scenario file");
    s.file = sim::find_scenario(s.name);
    if (!sim::kind_info(s.file.kind).box2d)
      throw InputError(
          "--scenario: " + s.name +
          ": a torso scenario has no legs to compare (use flight, standing or a gait)");
    s.duration = s.file.duration;
  }
  s.gait = !s.local && sim::kind_info(s.file.kind).gait();
  s.flight = s.name == "flight" || (!s.local && !s.gait);
  if (vm.count("duration")) {
    s.duration = parse_number("duration", vm["duration"].as<std::string>());
    if (!(s.duration >= kMinDuration && s.duration <= kMaxDuration))
      throw InputError("--duration: must be from " + format_number(kMinDuration) + " to " +
                       format_number(kMaxDuration) + " s, got " + vm["duration"].as<std::string>());
  }
  for (const char* opt : {"q0", "qd0"})
    if (s.gait && vm.count(opt))
      throw InputError(std::string("--") + opt +
                       ": applies to flight and standing only (a gait starts from its plan)");
  return s;
}

// The robot, refused when Box2D's float32 cannot hold one of its values.
model::Robot compared_robot(const po::variables_map& vm) {
  const model::Robot robot = robot_from(vm);
  if (const auto bad = ragdoll::float32_unrepresentable(robot))
    throw InputError(vm["robot"].as<std::string>() + ": " + bad->field + ": " + bad->reason);
  return robot;
}

ragdoll::RagdollSettings ragdoll_settings(const po::variables_map& vm) {
  ragdoll::RagdollSettings settings;
  settings.substeps = bounded_count(vm, "substeps", kMaxSubsteps);
  settings.iterations.velocity = bounded_count(vm, "velocity-iterations", kMaxIterations);
  settings.iterations.position = bounded_count(vm, "position-iterations", kMaxIterations);
  settings.weld_velocity_iterations = bounded_count(vm, "weld-velocity-iterations", kMaxIterations);
  return settings;
}

// A gait in closed loop on both sides; when the model's run gives nothing to compare, the
// outputs say why, every metric not applicable.
int compare_gait(const po::variables_map& vm, const model::Robot& robot, sim::Scenario file,
                 double duration, const ragdoll::RagdollSettings& settings,
                 const std::atomic<bool>* cancel) {
  file.duration = duration;
  const ragdoll::GaitComparison g = ragdoll::gait_comparison(robot, file);
  if (!g.comparable()) {
    ragdoll::Comparison none;
    none.metrics = ragdoll::comparison_metrics({}, ragdoll::default_thresholds(robot));
    nlohmann::ordered_json out = {
        {"scenario", file.name}, {"model", {{"failure", g.run.failure}}}, {"pass", false}};
    const int status = finish(vm, none, out.dump(2) + "\n", false, cancel);
    print_failures(file.name, none, g.run.failure);
    return status;
  }
  ragdoll::SimReplay model(g.run, g.setup.sample_dt(), ragdoll::simulator_summary(g.settings));
  const ragdoll::Comparison c = ragdoll::run_comparison(robot, g.setup, model, settings);
  nlohmann::ordered_json out = report(g.setup, settings, c, model.integrator(), true);
  if (!g.run.failure.empty()) out["model"]["failure"] = g.run.failure;
  const bool pass = c.pass() && g.run.failure.empty();
  out["pass"] = pass;
  const int status = finish(vm, c, out.dump(2) + "\n", pass, cancel);
  print_failures(g.setup.scenario, c, g.run.failure);
  return status;
}

// q0 and q̇0 of a flight or a standing robot: --q0 and --qd0, else the scenario's.
struct InitialState {
  VectorQ q0, qd0;
};

InitialState initial_state(const po::variables_map& vm, const model::Robot& robot,
                           const ComparedScenario& s) {
  const VectorQ q0 = state_option(vm, "q0",
                                  !s.local   ? s.file.q0
                                  : s.flight ? ragdoll::flight_default_q0()
                                             : ragdoll::standing_default_q0(robot));
  if (s.name == "standing")
    if (const std::string problem = ragdoll::standing_q0_problem(robot, q0); !problem.empty())
      throw InputError("--q0: " + problem);
  const VectorQ qd0 = state_option(vm, "qd0",
                                   !s.local   ? s.file.qd0
                                   : s.flight ? ragdoll::flight_default_qd0()
                                              : VectorQ::Zero().eval());
  return {q0, qd0};
}

// A flight or a standing robot, its torques and contacts scheduled.
int compare_scheduled(const po::variables_map& vm, const model::Robot& robot,
                      const ComparedScenario& s, const InitialState& x0,
                      const ragdoll::RagdollSettings& settings, const std::atomic<bool>* cancel) {
  const ragdoll::ScheduledComparison scenario =
      s.flight ? ragdoll::flight_comparison(robot, x0.q0, x0.qd0, s.duration)
               : ragdoll::standing_comparison(robot, x0.q0, x0.qd0, s.duration);
  ragdoll::ScheduledModel model(robot, x0.q0, x0.qd0, scenario.torques, scenario.contacts,
                                scenario.setup.sample_dt());
  const ragdoll::Comparison c = ragdoll::run_comparison(robot, scenario.setup, model, settings);
  const std::string json =
      report(scenario.setup, settings, c, model.integrator(), false).dump(2) + "\n";
  const int status = finish(vm, c, json, c.pass(), cancel);
  print_failures(scenario.setup.scenario, c, "");
  return status;
}

enum class Engine { box2d, mujoco };

// --engine, and the options of the other engine refused.
Engine engine_option(const po::variables_map& vm, const ComparedScenario& s) {
  const std::string name = vm["engine"].as<std::string>();
  if (name == "box2d") return Engine::box2d;
  if (name != "mujoco") throw InputError("--engine: must be box2d or mujoco, got '" + name + "'");
  for (const char* opt :
       {"substeps", "velocity-iterations", "position-iterations", "weld-velocity-iterations"})
    if (!vm[opt].defaulted())
      throw InputError(std::string("--") + opt + ": applies to --engine box2d only");
  if (s.local && !s.flight)
    throw InputError(
        "--engine: mujoco checks a run of the simulator (flight, a gait or a scenario file); "
        "standing is Box2D's contact schedule");
  return Engine::mujoco;
}

// The simulator's run that MuJoCo checks: a flight's (zero torques) or the gait's.
int compare_mujoco(const po::variables_map& vm, const model::Robot& robot,
                   const ComparedScenario& s, const std::optional<InitialState>& x0,
                   const std::atomic<bool>* cancel) {
  MujocoCompared in;
  in.scenario = s.name;
  if (s.local) {
    in.settings.output_dt = 1e-3;
    in.run = sim::Simulator(robot, in.settings).run_flight(x0->q0, x0->qd0, s.duration);
  } else {
    sim::Scenario file = s.file;
    file.duration = s.duration;
    if (x0) file.q0 = x0->q0, file.qd0 = x0->qd0;
    file.settings.progress = nullptr;
    file.settings.cancel = cancel;
    sim::ScenarioRun run = sim::run_scenario(file, robot);
    in.scenario = file.name;
    in.settings = file.settings;
    in.run = std::move(run.sim);
    in.plan = std::move(run.plan);
  }
  return compare_in_mujoco(vm, robot, in, cancel);
}

}  // namespace

// --csv, --json (or standard output) against each other and against the scenario and robot
// files.
void check_outputs(const po::variables_map& vm) {
  std::vector<PathOption> outputs, inputs;
  add_scenario_input(inputs, vm["scenario"].as<std::string>(), {"flight", "standing"});
  if (vm.count("csv")) outputs.push_back({"--csv", vm["csv"].as<std::string>()});
  outputs.push_back(vm.count("json")
                        ? PathOption{"--json", vm["json"].as<std::string>()}
                        : PathOption{"standard output (without --json)", "/dev/stdout"});
  if (vm.count("robot")) inputs.push_back({"--robot", vm["robot"].as<std::string>()});
  check_output_paths(outputs, inputs);
}

// Every input is checked before anything runs.
int run_compare(const std::vector<std::string>& args) {
  po::variables_map vm;
  if (!parse_options("compare",
                     "--scenario NAME|FILE [--engine box2d|mujoco] [--duration S] [--q0 Q] [--qd0 "
                     "QD] [--robot FILE] "
                     "[--csv FILE] [--json FILE] [Box2D options]",
                     compare_options(), args, vm))
    return 0;
  check_outputs(vm);
  const ComparedScenario s = compared_scenario(vm);
  const Engine engine = engine_option(vm, s);
  const model::Robot robot = engine == Engine::box2d ? compared_robot(vm) : robot_from(vm);
  const ragdoll::RagdollSettings settings = ragdoll_settings(vm);
  if (s.gait && vm.count("duration")) sim::check_plan_duration(s.file, robot, s.duration);
  const std::optional<InitialState> x0 =
      s.gait ? std::nullopt : std::optional(initial_state(vm, robot, s));
  // Ctrl-C and SIGTERM: the runs finish, then nothing is written (exit 130).
  const Interrupt interrupt;
  return guarded("compare", [&] {
    if (engine == Engine::mujoco) return compare_mujoco(vm, robot, s, x0, interrupt.flag());
    return s.gait ? compare_gait(vm, robot, s.file, s.duration, settings, interrupt.flag())
                  : compare_scheduled(vm, robot, s, *x0, settings, interrupt.flag());
  });
}

}  // namespace biped9::cli
