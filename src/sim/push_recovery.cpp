// Bisection on the push's impulse J over [lo, hi], lo recovered and hi not (or hi = J_max
// recovered): each run at the middle halves the bracket, ⌈log₂(J_max / resolution)⌉ runs.
#include "sim/push_recovery.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/gait_build.hpp"
#include "sim/checks.hpp"

namespace biped9::sim {
namespace {

// Whether RUN reached its plan's end with every physics check passing; else why not (the first
// failed check's id).
std::string failed_check(const ScenarioRun& run, const model::Robot& robot) {
  for (const Check& c : physics_checks(run, robot))
    if (!c.pass()) return c.id;
  return "";
}

ScenarioRun pushed_run(Scenario s, const model::Robot& robot, const PushMoment& m,
                       PushDirection direction, double impulse) {
  const double sign = direction == PushDirection::forward ? 1.0 : -1.0;
  s.settings.pushes.push_back({m.t, m.duration, model::Vector2(sign * impulse / m.duration, 0)});
  return run_scenario(s, robot);
}

}  // namespace

std::vector<PushMoment> push_moments(const control::GaitPlan& plan, double duration) {
  std::vector<PushMoment> out;
  const auto add = [&](const std::string& name, double t) { out.push_back({name, t, duration}); };
  double start = 0.0;
  bool single_seen = false, double_seen = false, flight_seen = false;
  for (std::size_t i = 0; i < plan.phases.size(); start += plan.phases[i].duration, ++i) {
    const control::GaitPhase& ph = plan.phases[i];
    const double T = ph.duration, mid = start + 0.5 * T;
    const bool single = ph.phase == model::Phase::single1 || ph.phase == model::Phase::single2;
    if (single && i > 0 && !single_seen) {
      single_seen = true;
      add("single support, start", start);
      add("single support, middle", mid);
      add("single support, end", start + T - duration);
    } else if (ph.phase == model::Phase::double_support && single_seen && !double_seen) {
      double_seen = true;
      add("double support, start", start);
      add("double support, middle", mid);
    }
  }
  if (single_seen) return out;
  start = 0.0;
  for (std::size_t i = 0; i < plan.phases.size(); start += plan.phases[i].duration, ++i) {
    const control::GaitPhase& ph = plan.phases[i];
    bool& seen = ph.phase == model::Phase::flight ? flight_seen : double_seen;
    if (seen || (ph.phase != model::Phase::flight && ph.phase != model::Phase::double_support))
      continue;
    seen = true;
    const std::string what = ph.phase == model::Phase::flight ? "flight" : "double support";
    add(what + ", start", start);
    add(what + ", middle", start + 0.5 * ph.duration);
  }
  return out;
}

PushRecovery largest_push(const ScenarioRun& unpushed, const model::Robot& robot,
                          const PushMoment& moment, PushDirection direction, double impulse_max,
                          double resolution) {
  PushRecovery r{moment, direction, 0.0, 0.0, 0.0, 0.0, ""};
  const Scenario& scenario = unpushed.scenario;
  r.limit = failed_check(unpushed, robot);
  if (r.limit.empty()) {
    double lo = 0.0, hi = impulse_max;
    const std::string at_max =
        failed_check(pushed_run(scenario, robot, moment, direction, hi), robot);
    if (at_max.empty()) {
      lo = hi;
      r.failed_at = std::numeric_limits<double>::infinity();
    } else {
      r.limit = at_max;
      while (hi - lo > resolution) {
        const double mid = 0.5 * (lo + hi);
        const std::string why =
            failed_check(pushed_run(scenario, robot, moment, direction, mid), robot);
        (why.empty() ? lo : hi) = mid;
        if (!why.empty()) r.limit = why;
      }
    }
    r.impulse = lo;
    if (!at_max.empty()) r.failed_at = hi;
  }
  // The CoM's height above the ground at the push's start, from the unpushed run.
  const auto at = std::lower_bound(unpushed.sim.samples.begin(), unpushed.sim.samples.end(),
                                   moment.t, [](const Sample& s, double t) { return s.t < t; });
  const Sample& start = at != unpushed.sim.samples.end() ? *at : unpushed.sim.samples.back();
  const model::Vector2 com = start.e.com;
  const double z = com.y() - unpushed.plan->ground.height(com.x());
  r.delta_v = r.impulse / robot.total_mass();
  r.capture_shift_over_foot =
      r.delta_v / std::sqrt(robot.gravity / z) / control::build::foot_length(robot, 0);
  return r;
}

}  // namespace biped9::sim
