#include "sweep/variant_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/input_error.hpp"
#include "report/box2d.hpp"
#include "sim/checks.hpp"
#include "sim/robot_file.hpp"

namespace biped9::sweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Each margin column's check's margin (NaN: the kind has no such check).
void physics_margins(const std::vector<sim::Check>& checks, Outcome& o) {
  for (std::size_t k = 0; k < kMargins; ++k) {
    const sim::Check* c = sim::find_check(checks, kMarginColumns[k].check_id);
    o.margins[k] = c ? sim::check_margin(*c) : kNaN;
  }
}

void fail_with(Outcome& o, const sim::Check& c, const std::string& name, const std::string& why) {
  if (o.verdict != Verdict::pass) return;
  o.verdict = Verdict::fail;
  o.check = c.id;
  o.cause = name + " — " + why;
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
    physics_margins(checks, o);
    for (const sim::Check& c : checks)
      if (!c.pass()) fail_with(o, c, c.name, sim::failure_message(c));
    if (!runs.box2d) return o;
    const auto& metrics = runs.box2d->comparison.metrics;
    for (std::size_t k = 0; k < std::min(metrics.size(), kBox2dMetrics); ++k)
      if (metrics[k].applicable()) o.box2d[k] = metrics[k].value;
    for (const report::ReportCheck& c : report::box2d_checks(*runs.box2d))
      if (!c.pass()) fail_with(o, c.check, "Box2D: " + c.check.name, report::failure_message(c));
  } catch (const InputError& e) {
    o = Outcome{};
    o.margins.fill(kNaN);
    o.box2d.fill(kNaN);
    o.verdict = Verdict::refused;
    o.check = "refused";
    o.cause = e.what();
  }
  return o;
}

}  // namespace biped9::sweep
