// The comparison's model side is ragdoll::SimReplay of the simulator's run: the flight's own run
// (when its samples are 1 ms apart, else a second run at 1 ms), a gait's from
// ragdoll::gait_comparison. Per sample i: com_error = |c_model − c_ragdoll|, angle_error =
// max_k |q_k,model − q_k,ragdoll| over k = ψ_v, q1..q6.
#include "report/box2d.hpp"

#include <cstdio>

#include "io/csv.hpp"
#include "model/phase.hpp"
#include "ragdoll/scenarios.hpp"
#include "ragdoll/sim_replay.hpp"
#include "ragdoll/weld_transient.hpp"
#include "report/wall_clock.hpp"
#include "sim/csv_schema.hpp"

namespace biped9::report {
namespace {

constexpr double kSampleDt = 1e-3;  // s, the comparison's samples

std::vector<std::string> settings_lines(const ragdoll::Comparison& c,
                                        const ragdoll::RagdollSettings& settings,
                                        const std::string& model_side) {
  const ragdoll::Box2dLimits limits = ragdoll::box2d_limits();
  char line[320];
  std::vector<std::string> out = {"model: " + model_side};
  std::snprintf(line, sizeof line,
                "ragdoll: Box2D (b2_version %s), float32, h = %g s (%d steps per %g s sample), "
                "%d velocity (%d while a new weld settles, %g s) and %d position iterations, "
                "warm starting",
                limits.version.c_str(), c.time_step, settings.substeps, kSampleDt,
                settings.iterations.velocity, settings.weld_velocity_iterations,
                ragdoll::kWeldWindow, settings.iterations.position);
  out.push_back(line);
  std::snprintf(line, sizeof line,
                "%ld Box2D steps of h (%ld at the per-step translation or rotation limit); "
                "contact switches applied at the nearest step boundary, moved by at most %.3g s; "
                "symplectic Euler's gravity offset at the end: %.3g m",
                c.ragdoll_steps, c.clamped_steps, c.max_switch_shift, c.gravity_offset);
  out.push_back(line);
  return out;
}

Box2dRun compare(const model::Robot& robot, const ragdoll::ComparisonSetup& setup,
                 const sim::SimResult& result, const sim::SimSettings& settings) {
  ragdoll::SimReplay model(result, kSampleDt, ragdoll::simulator_summary(settings));
  const ragdoll::RagdollSettings ragdoll_settings;
  Box2dRun out{ragdoll::run_comparison(robot, setup, model, ragdoll_settings), {}, ""};
  out.settings = settings_lines(out.comparison, ragdoll_settings, model.integrator());
  return out;
}

// The metric's name in the report.
std::string metric_title(const std::string& name) {
  if (name == "com_position_max") return "CoM position difference, max";
  if (name == "angle_max") return "angle difference (psi, q1..q6), max";
  if (name == "wrench_force_rms") return "stance toe force difference, RMS over single support";
  if (name == "wrench_moment_rms") return "stance toe moment difference, RMS over single support";
  if (name == "joint_drift_max") return "ragdoll joint drift, max";
  return name;
}

}  // namespace

bool compared_with_box2d(const sim::Scenario& s) {
  return sim::kind_info(s.kind).box2d;
}

namespace {

// A comparison that cannot be made: every metric not applicable, for `reason`.
Box2dRun not_compared(const model::Robot& robot, const std::string& reason) {
  Box2dRun b;
  b.not_applicable = reason;
  b.settings = {"not compared: " + reason};
  b.comparison.metrics = ragdoll::comparison_metrics({}, ragdoll::default_thresholds(robot));
  return b;
}

}  // namespace

ScenarioRuns run_with_box2d(const sim::Scenario& s, const model::Robot& robot) {
  ScenarioRuns out;
  const auto unrepresentable =
      compared_with_box2d(s) ? ragdoll::float32_unrepresentable(robot) : std::nullopt;
  if (!compared_with_box2d(s) || unrepresentable) {
    out.run = timed(out.simulation_seconds, [&] { return sim::run_scenario(s, robot); });
    if (unrepresentable)
      out.box2d = not_compared(
          robot, "the robot's " + unrepresentable->field + ": " + unrepresentable->reason);
    return out;
  }
  if (sim::kind_info(s.kind).simulation == sim::Simulation::flight) {
    out.run = timed(out.simulation_seconds, [&] { return sim::run_scenario(s, robot); });
    sim::SimSettings settings = s.settings;
    settings.output_dt = kSampleDt;
    settings.progress = nullptr;
    const bool own = s.settings.output_dt == kSampleDt;
    const sim::SimResult resampled = timed(out.simulation_seconds, [&] {
      return own ? sim::SimResult{}
                 : sim::Simulator(robot, settings).run_flight(s.q0, s.qd0, s.duration);
    });
    const sim::SimResult& result = own ? out.run.sim : resampled;
    if (result.samples.size() < 2) return out;
    const ragdoll::ScheduledComparison flight = ragdoll::flight_comparison(
        robot, s.q0, s.qd0, double(result.samples.size() - 1) * kSampleDt);
    out.box2d =
        timed(out.box2d_seconds, [&] { return compare(robot, flight.setup, result, settings); });
    return out;
  }
  // A gait: the comparison's run is the scenario's when its samples are 1 ms apart.
  const ragdoll::GaitComparison g =
      timed(out.simulation_seconds, [&] { return ragdoll::gait_comparison(robot, s); });
  if (s.settings.output_dt == kSampleDt) {
    out.run.scenario = s;
    out.run.plan = g.plan;
    out.run.sim = g.run;
  } else {
    out.run = timed(out.simulation_seconds, [&] { return sim::run_scenario(s, robot); });
  }
  out.box2d = g.comparable() ? timed(out.box2d_seconds,
                                     [&] { return compare(robot, g.setup, g.run, g.settings); })
                             : not_compared(robot,
                                            "the simulation stopped before its first 1 ms "
                                            "sample (" +
                                                g.run.failure + ")");
  return out;
}

std::vector<ReportCheck> box2d_checks(const Box2dRun& b) {
  std::vector<ReportCheck> out;
  for (const ragdoll::Metric& m : b.comparison.metrics) {
    const std::string detail = m.applicable() ? "over " + std::to_string(m.samples) + " samples"
                               : b.not_applicable.empty() ? "not applicable: no sample to measure"
                                                          : "not applicable: " + b.not_applicable;
    out.push_back({kBox2dGroup,
                   {metric_title(m.name), m.value, m.threshold, false, m.unit, detail,
                    m.applicable(), "box2d_" + m.name}});
  }
  return out;
}

std::string ragdoll_csv_text(const ragdoll::Comparison& c) {
  std::string out;
  for (const std::string& c : sim::ragdoll_columns()) out += (out.empty() ? "" : ",") + c;
  out += '\n';
  for (const ragdoll::Row& r : c.rows) {
    io::append_number(out, r.t);
    out += ',';
    out += model::phase_name(model::phase_of(r.model.contacts));
    out += ',';
    for (int i = 0; i < model::kNq; ++i) io::append_number(out, r.ragdoll.q(i)), out += ',';
    for (int i = 0; i < model::kNc; ++i) io::append_number(out, r.ragdoll.F_c(i)), out += ',';
    const double angle = (r.model.q.tail<7>() - r.ragdoll.q.tail<7>()).cwiseAbs().maxCoeff();
    for (double x :
         {r.com_ragdoll.x(), r.com_ragdoll.y(), (r.com_model - r.com_ragdoll).norm(), angle}) {
      io::append_number(out, x);
      out += ',';
    }
    io::append_number(out, r.drift);
    out += '\n';
  }
  return out;
}

}  // namespace biped9::report
