// The largest push a gait recovers from (push_recovery.hpp): the moments are the plan's (the
// walk's second step: its single support from 0.8 s for 0.6 s, its double support from 1.4 s for
// 0.2 s); the bisection's bracket holds, the impulse found recovered and the one above it,
// within the resolution, failed by the check it names; Δv and Δξ follow from the impulse.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "control/gait_build.hpp"
#include "scenario_runs.hpp"
#include "sim/checks.hpp"
#include "sim/push_recovery.hpp"
#include "sim/scenario.hpp"

namespace biped9::sim {
namespace {

TEST(PushRecovery, MomentsAreThePlansStartsMiddlesAndEnds) {
  const control::GaitPlan plan = plan_of(find_scenario("walk"), test::table2());
  const std::vector<PushMoment> m = push_moments(plan, 0.1);
  const double t[] = {0.8, 1.1, 1.3, 1.4, 1.5};
  ASSERT_EQ(m.size(), 5u);
  for (std::size_t i = 0; i < m.size(); ++i) {
    EXPECT_NEAR(m[i].t, t[i], 1e-12) << m[i].name;
    EXPECT_EQ(m[i].duration, 0.1);
  }
  // No single support (the jump): its first double support's and flight's starts and middles.
  const std::vector<PushMoment> jump =
      push_moments(plan_of(find_scenario("jump"), test::table2()), 0.05);
  ASSERT_EQ(jump.size(), 4u);
  EXPECT_EQ(jump[0].name, "double support, start");
  EXPECT_EQ(jump[0].t, 0.0);
  EXPECT_EQ(jump[2].name, "flight, start");
}

// Forward at the start of the walk's second single support: the run at the impulse found passes
// every check; the one at failed_at, within the resolution above, fails the check named.
TEST(PushRecovery, TheBracketRecoversBelowAndFailsAbove) {
  const Scenario walk = find_scenario("walk");
  const model::Robot& robot = test::table2();
  const PushMoment m = push_moments(plan_of(walk, robot), 0.1).front();
  constexpr double kResolution = 1.0;  // N s
  const PushRecovery r =
      largest_push(test::scenario_run("walk"), robot, m, PushDirection::forward, 60.0, kResolution);
  std::printf("walk pushed forward at %.1f s: recovers %.2f N s, fails at %.2f N s (%s)\n", m.t,
              r.impulse, r.failed_at, r.limit.c_str());
  ASSERT_GT(r.impulse, 0.0);
  ASSERT_LE(r.failed_at - r.impulse, kResolution);
  const auto run_at = [&](double J) {
    Scenario s = walk;
    s.settings.pushes = {{m.t, m.duration, model::Vector2(J / m.duration, 0.0)}};
    return physics_checks(run_scenario(s, robot), robot);
  };
  for (const Check& c : run_at(r.impulse)) EXPECT_TRUE(c.pass()) << failure_message(c);
  EXPECT_FALSE(find_check(run_at(r.failed_at), r.limit)->pass()) << r.limit;
  // Δv = J / M; Δξ = Δv / ω over the foot's length, ω = √(g / z) from the CoM's height z in
  // the unpushed run's row at the push's start (flat ground).
  EXPECT_NEAR(r.delta_v, r.impulse / robot.total_mass(), 1e-15);
  const double w = r.delta_v / (r.capture_shift_over_foot * control::build::foot_length(robot, 0));
  for (const Sample& x : test::scenario_run("walk").sim.samples)
    if (std::abs(x.t - m.t) < 1e-9) {
      EXPECT_NEAR(robot.gravity / (w * w), x.e.com.y(), 1e-12);
    }
}

}  // namespace
}  // namespace biped9::sim
