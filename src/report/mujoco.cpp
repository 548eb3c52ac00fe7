// Each mujoco_engine::Check as a report check, id "mujoco_<name>", its basis the detail.
#include "report/mujoco.hpp"

#include <stdexcept>

#include "mujoco_engine/engine.hpp"

namespace biped9::report {
namespace {

std::string check_title(const std::string& name) {
  if (name == "residual_force_max") return "equations of motion in MuJoCo, residual (x, y), max";
  if (name == "residual_moment_max")
    return "equations of motion in MuJoCo, residual (psi, q1..q6), max";
  if (name == "flight_com_gap_max") return "flights by MuJoCo's RK4, CoM gap at touchdown";
  return "flights by MuJoCo's RK4, angle gap (psi, q1..q6) at touchdown";
}

ReportCheck report_check(const mujoco_engine::Check& c, std::string why_not) {
  if (why_not.empty())
    why_not = c.name.starts_with("flight") ? "the run has no flight" : "the run has no sample";
  const std::string detail =
      c.applicable() ? "over " + std::to_string(c.samples) +
                           (c.name.starts_with("flight") ? " flights; " : " samples; ") + c.basis
                     : "not applicable: " + why_not;
  return {kMujocoGroup,
          {check_title(c.name), c.value, c.threshold, false, c.unit, detail, c.applicable(),
           "mujoco_" + c.name}};
}

}  // namespace

bool checked_by_mujoco(const sim::Scenario& s) {
  return sim::kind_info(s.kind).box2d;
}

MujocoSection mujoco_section(const sim::ScenarioRun& run, const model::Robot& robot) {
  MujocoSection out;
  mujoco_engine::MujocoComparison c;
  std::string why_not;  // empty: the checks' own reasons
  try {
    c = mujoco_engine::compare_with_mujoco(robot, run.sim, run.plan ? &*run.plan : nullptr,
                                           run.scenario.settings, !run.plan);
    out.settings = c.settings;
  } catch (const std::runtime_error& e) {
    why_not = e.what();
    out.settings = {why_not};
    c.checks = mujoco_engine::mujoco_checks({}, {});
  }
  for (const mujoco_engine::Check& k : c.checks) out.checks.push_back(report_check(k, why_not));
  return out;
}

}  // namespace biped9::report
