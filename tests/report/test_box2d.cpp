// The Box2D part of a report: a robot the float32 ragdoll cannot represent leaves the scenario's
// own run and checks in place and marks every Box2D check not applicable with the reason, without
// a Box2D call (the report then writes the section with that reason, the checks and a CSV with
// no rows, and draws nothing); a robot it can represent is compared.
#include <gtest/gtest.h>

#include "report/box2d.hpp"
#include "sim/scenario.hpp"

namespace biped9::report {
namespace {

sim::Scenario short_flight() {
  sim::Scenario s = sim::find_scenario("flight");
  s.duration = 0.05;
  return s;
}

TEST(Box2dReport, AnUnrepresentableRobotMakesTheComparisonNotApplicable) {
  model::Robot robot = model::Robot::table2();
  robot.legs[0][2].inertia = 1e-9;
  const ScenarioRuns runs = run_with_box2d(short_flight(), robot);
  EXPECT_EQ(runs.run.sim.samples.size(), 51u);
  ASSERT_TRUE(runs.box2d);
  const std::string reason = runs.box2d->not_applicable;
  EXPECT_EQ(reason.rfind(
                "the robot's leg1.foot.inertia: 1e-09 kg m^2 is below what the float32 ragdoll can "
                "represent (",
                0),
            0u)
      << reason;
  EXPECT_EQ(runs.box2d->settings, std::vector<std::string>{"not compared: " + reason});
  EXPECT_TRUE(runs.box2d->comparison.rows.empty());
  EXPECT_EQ(runs.box2d->comparison.ragdoll_steps, 0);
  const std::vector<ReportCheck> checks = box2d_checks(*runs.box2d);
  ASSERT_EQ(checks.size(), 5u);
  for (const ReportCheck& c : checks) {
    EXPECT_FALSE(c.applicable()) << c.check.name;
    EXPECT_TRUE(c.pass());
    EXPECT_EQ(c.group, kBox2dGroup);
    EXPECT_EQ(c.check.detail, "not applicable: " + reason);
  }
  EXPECT_EQ(checks[0].check.threshold, 1e-3);
}

TEST(Box2dReport, ARepresentableRobotIsCompared) {
  const ScenarioRuns runs = run_with_box2d(short_flight(), model::Robot::table2());
  ASSERT_TRUE(runs.box2d);
  EXPECT_EQ(runs.box2d->not_applicable, "");
  EXPECT_EQ(runs.box2d->comparison.rows.size(), 51u);
  EXPECT_EQ(runs.box2d->comparison.ragdoll_steps, 50 * 20);
  const std::vector<ReportCheck> checks = box2d_checks(*runs.box2d);
  ASSERT_EQ(checks.size(), 5u);
  EXPECT_TRUE(checks[0].applicable());
  EXPECT_EQ(checks[0].check.detail, "over 51 samples");
  EXPECT_LE(checks[0].check.value, 1e-3);
}

// A gait whose run stops before its first 1 ms sample has nothing to compare: the scenario's
// run is kept (and fails), every Box2D check is not applicable with the stop as the reason.
TEST(Box2dReport, ARunStoppedBeforeItsFirstSampleMakesTheComparisonNotApplicable) {
  sim::Scenario s = sim::find_scenario("step");
  s.step.duration = 0.05;
  const ScenarioRuns runs = run_with_box2d(s, model::Robot::table2());
  EXPECT_EQ(runs.run.sim.failure.rfind("the controller saturated", 0), 0u) << runs.run.sim.failure;
  ASSERT_TRUE(runs.box2d);
  EXPECT_EQ(runs.box2d->not_applicable,
            "the simulation stopped before its first 1 ms sample (" + runs.run.sim.failure + ")");
  for (const ReportCheck& c : box2d_checks(*runs.box2d)) {
    EXPECT_FALSE(c.applicable()) << c.check.name;
    EXPECT_EQ(c.check.detail, "not applicable: " + runs.box2d->not_applicable);
  }
}

}  // namespace
}  // namespace biped9::report
