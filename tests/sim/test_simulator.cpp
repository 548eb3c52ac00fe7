// The simulator follows its plan: planned events happen, inside their windows, at the plan's
// times over long runs; a plan that leaves its window fails by name.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario_runs.hpp"
#include "sim/checks.hpp"
#include "sim/run.hpp"
#include "support/number_after.hpp"

namespace biped9::sim {
namespace {

using test::table2;

// A step lands at its planned 0.7 s whatever the toe's speed, heel first: the landing foot's
// impulse is its own rotational momentum, m_foot v_td / 2 upwards, and every check passes.
TEST(Simulator, StepTouchesDownAtAnyTouchdownSpeed) {
  for (const double v : {0.05, 0.5, 1.0, 2.0, 5.0}) {
    SCOPED_TRACE(v);
    Scenario s = find_scenario("step");
    s.step.touchdown_speed = v;
    const ScenarioRun run = run_scenario(s, table2());
    ASSERT_EQ(run.sim.failure, "");
    EXPECT_EQ(run.sim.phases_ended, 1);
    ASSERT_EQ(run.sim.transitions.size(), 1u);
    const Transition& t = run.sim.transitions[0];
    EXPECT_TRUE(t.impact);
    EXPECT_NEAR(t.t, 0.7, 1e-6);
    EXPECT_NEAR(run.sim.end_time, t.t, 0.0);
    EXPECT_NEAR(t.impulse(4), 1.5 * v / 2, 1e-4 * v);
    EXPECT_LT(t.impulse.head<3>().norm(), 1e-6);
    for (const Check& c : physics_checks(run, table2()))
      EXPECT_TRUE(c.pass()) << c.name << ": " << failure_message(c);
  }
}

// Over a 20-step walk every touchdown stays within 1e-9 s of its planned time and every release
// is at its planned time: the events' small lags do not add up.
TEST(Simulator, LongWalkTransitionsStayOnThePlansClock) {
  Scenario s = find_scenario("walk");
  s.walk.steps = 20;
  const ScenarioRun run = run_scenario(s, table2());
  ASSERT_EQ(run.sim.failure, "");
  int touchdowns = 0, releases = 0;
  for (const Transition& t : run.sim.transitions) {
    if (t.impact) {
      ++touchdowns;
      EXPECT_NEAR(t.t, 0.8 * touchdowns - 0.2, 1e-9) << touchdowns;
    } else if (t.cause == "released by the controller") {
      ++releases;
      EXPECT_NEAR(t.t, 0.8 * releases, 1e-12) << releases;
    }
  }
  EXPECT_EQ(touchdowns, 20);
  EXPECT_EQ(releases, 19);
}

// A 4 m/s jump leaves the ground 26 ms into its 0.35 s push: far from its plan, a failed run.
TEST(Simulator, AnEventFarFromItsPlanFailsTheRun) {
  Scenario s = find_scenario("jump");
  s.jump.takeoff_speed = 4.0;
  const ScenarioRun run = run_scenario(s, table2());
  const std::string& failure = run.sim.failure;
  const std::string events =
      "lift-off of foot 1 (normal force reached zero), lift-off of foot 2 (normal force reached "
      "zero) ";
  EXPECT_EQ(failure.rfind(events, 0), 0u) << failure;
  // The event's time into the push, its planned length, and the window about it (phase_window:
  // half the phase).
  EXPECT_NEAR(test::number_after(failure, events), 0.026, 0.001) << failure;
  EXPECT_NE(failure.find("into phase double, far from its plan ("), std::string::npos) << failure;
  EXPECT_EQ(test::number_after(failure, "far from its plan ("), 0.35) << failure;
  EXPECT_EQ(test::number_after(failure, ", at least "), 0.175) << failure;
  EXPECT_LT(run.sim.end_time, 0.63);
  const std::vector<Check> checks = physics_checks(run, table2());
  EXPECT_FALSE(checks.front().pass());  // run completed
}

}  // namespace
}  // namespace biped9::sim
