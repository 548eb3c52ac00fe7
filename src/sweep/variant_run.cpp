#include "sweep/variant_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/input_error.hpp"
#include "report/box2d.hpp"
#include "sim/checks.hpp"
#include "sim/phase.hpp"
#include "sim/robot_file.hpp"

namespace biped9::sweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The contact margins over the single-support samples (NaN: none): the stance foot's smallest
// normal force, friction margin μ f_y − |f_x| and centre-of-pressure distance inside the foot
// min(−n, n − (x_ankle − x_toe) f_y) / f_y (n about the toe: CoP at −n / f_y from it).
void contact_margins(const sim::ScenarioRun& run, Outcome& o) {
  const double mu = run.plan ? run.plan->mu : kNaN;
  bool first = true;
  for (const sim::Sample& x : run.sim.samples) {
    const model::Contacts held = sim::contacts_of(x.phase);
    if (held.count() != 1) continue;
    const int j = held.held(0) ? 0 : 1;
    const double fx = x.F_c(3 * j), fy = x.F_c(3 * j + 1), n = x.F_c(3 * j + 2);
    const double m[3] = {fy, mu * fy - std::abs(fx),
                         std::min(-n, n - (x.ankle[j].x() - x.toe[j].x()) * fy) / fy};
    for (int k = 0; k < 3; ++k) o.margins[k] = first ? m[k] : std::min(o.margins[k], m[k]);
    first = false;
  }
}

// A check's value by name (NaN: absent).
double check_value(const std::vector<sim::Check>& checks, const char* name) {
  for (const sim::Check& c : checks)
    if (c.name == name) return c.value;
  return kNaN;
}

void physics_margins(const sim::ScenarioRun& run, const std::vector<sim::Check>& checks,
                     Outcome& o) {
  contact_margins(run, o);
  o.margins[3] = check_value(checks, "tracking error, max");
  o.margins[4] = check_value(checks, "stance toe drift, max");
  o.margins[5] = check_value(checks, "hip advance - planned");
}

void fail_with(Outcome& o, const std::string& check, const std::string& why) {
  if (o.verdict != Verdict::pass) return;
  o.verdict = Verdict::fail;
  o.cause = check + " — " + why;
}

}  // namespace

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::pass:
      return "pass";
    case Verdict::fail:
      return "fail";
    case Verdict::refused:
      return "refused";
  }
  return "?";
}

Outcome run_variant(const Variant& v, bool with_box2d, const VariantFiles& files) {
  Outcome o;
  o.margins.fill(kNaN);
  o.box2d.fill(kNaN);
  try {
    const model::Robot robot = sim::load_robot_text(v.robot.dump(), files.robot);
    const sim::Scenario s = sim::load_scenario_text(v.scenario.dump(), files.scenario);
    report::ScenarioRuns runs;
    if (with_box2d)
      runs = report::run_with_box2d(s, robot);
    else
      runs.run = sim::run_scenario(s, robot);
    const std::vector<sim::Check> checks = sim::physics_checks(runs.run, robot);
    physics_margins(runs.run, checks, o);
    for (const sim::Check& c : checks)
      if (!c.pass()) fail_with(o, c.name, sim::failure_message(c));
    if (!runs.box2d) return o;
    const auto& metrics = runs.box2d->comparison.metrics;
    for (std::size_t k = 0; k < std::min(metrics.size(), kBox2dMetrics); ++k)
      if (metrics[k].applicable()) o.box2d[k] = metrics[k].value;
    for (const report::ReportCheck& c : report::box2d_checks(*runs.box2d))
      if (!c.pass()) fail_with(o, "Box2D: " + c.check.name, report::failure_message(c));
  } catch (const InputError& e) {
    o = Outcome{};
    o.margins.fill(kNaN);
    o.box2d.fill(kNaN);
    o.verdict = Verdict::refused;
    o.cause = e.what();
  }
  return o;
}

}  // namespace biped9::sweep
