// The hip height the planner chooses when none is stated (control/hip_height.hpp): the edge of
// reach less kKneeBendMargin ℓ, measured against compile_gait's reachability on either side of
// it; its scaling with the robot; a stated height winning; and the refusals of plans that no
// hip height reaches, whose limit is the edge of reach with the height chosen.
#include <gtest/gtest.h>

#include <string>

#include "control/gait.hpp"
#include "control/hip_height.hpp"
#include "io/input_error.hpp"
#include "sim/scenario.hpp"
#include "support/number_after.hpp"

namespace biped9::control {
namespace {

using Source = HipHeight::Source;

// Table II's thigh + shank, m.
constexpr double kTable2Leg = 0.58 + 0.58;
// The chosen height's tolerance: the bisection's resolution on the edge (m per m of leg), twice
// (either end of its last bracket), on a leg of ℓ.
double bisection_tolerance(double leg) {
  return 2 * kHipHeightResolution * leg;
}

WalkParams walk_at(double step_length, HipHeight hip) {
  WalkParams p;
  p.step_length = step_length;
  p.hip_height = hip;
  return p;
}

bool reachable(const model::Robot& robot, const WalkParams& p) {
  try {
    compile_gait(robot, walk_phases(robot, p, "walk"), model::Ground(), "walk");
    return true;
  } catch (const UnreachablePlan&) {
    return false;
  }
}

// Table II's walk of 0.5 m steps: the plan reaches up to 1.048 m (the edge the refusal of a
// stated 1.3 m names, tests/sim/test_gait.cpp), reachable at the edge and not 1 mm above it; the
// height chosen 0.05 ℓ = 0.058 m below, 0.990233 m, is what the phases carry.
TEST(HipHeight, TableTwosWalkChoosesTheEdgeOfReachLessTheMargin) {
  const model::Robot robot = model::Robot::table2();
  const GaitSpec spec = walk_phases(robot, walk_at(0.5, {1.0, Source::chosen}), "walk");
  ASSERT_TRUE(spec.chosen_hip_height.has_value());
  const double h = *spec.chosen_hip_height, edge = h + kKneeBendMargin * kTable2Leg;
  EXPECT_NEAR(edge, 1.048, 1e-3);  // the refusal's 4 digits
  EXPECT_TRUE(reachable(robot, walk_at(0.5, {edge, Source::stated})));
  EXPECT_FALSE(reachable(robot, walk_at(0.5, {edge + 1e-3, Source::stated})));
  EXPECT_TRUE(reachable(robot, walk_at(0.5, {h, Source::stated})));
  EXPECT_EQ(spec.phases.front().hip_height, h);
  EXPECT_NEAR(h, 0.990233, 1e-6);
}

// Every length of the robot (legs, feet, torso) and of the step 20 % longer, with gravity 20 %
// stronger so that the pendulum's rate √(g / z_c) and so the timing are the same: the whole plan
// is similar, and the chosen height 20 % higher.
TEST(HipHeight, LegsLongerBySChooseAHeightHigherByS) {
  constexpr double kScale = 1.2;
  const model::Robot robot = model::Robot::table2();
  model::Robot longer = robot;
  for (auto& leg : longer.legs)
    for (model::Link& link : leg) link.length *= kScale;
  longer.torso.length *= kScale;
  longer.torso.r_cv *= kScale;
  longer.gravity *= kScale;
  WalkParams p = walk_at(0.5, {1.0, Source::chosen}), q = p;
  q.step_length *= kScale;
  q.clearance *= kScale;
  q.touchdown_speed *= kScale;
  const double h = *walk_phases(robot, p, "walk").chosen_hip_height;
  const double h_longer = *walk_phases(longer, q, "walk").chosen_hip_height;
  EXPECT_NEAR(h_longer, kScale * h, bisection_tolerance(kScale * kTable2Leg));
}

// A stated height is the plan's, reachable or not; none is chosen.
TEST(HipHeight, AStatedHeightWins) {
  const model::Robot robot = model::Robot::table2();
  const GaitSpec spec = walk_phases(robot, walk_at(0.5, {0.95, Source::stated}), "walk");
  EXPECT_FALSE(spec.chosen_hip_height.has_value());
  EXPECT_EQ(spec.phases.front().hip_height, 0.95);
  EXPECT_FALSE(reachable(robot, walk_at(0.8, {1.0, Source::stated})));
}

// Scenario files: a hip height the file states is stated (the built-ins state theirs), one it
// leaves out is chosen.
sim::Scenario walk_file(const std::string& fields) {
  return sim::load_scenario_text(R"({"kind": "walk")" + fields + "}", "walk.json");
}

std::string refusal(const sim::Scenario& s) {
  try {
    sim::plan_of(s, model::Robot::table2());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(HipHeight, AFileStatesItsHeightOrLeavesItToThePlanner) {
  EXPECT_EQ(sim::find_scenario("walk").walk.hip_height.source, Source::stated);
  EXPECT_EQ(walk_file("").walk.hip_height.source, Source::chosen);
  const sim::Scenario stated = walk_file(R"(, "hip_height": 0.97)");
  EXPECT_EQ(stated.walk.hip_height.source, Source::stated);
  EXPECT_EQ(stated.walk.hip_height.m, 0.97);
  // Table II's 0.8 m steps: reachable with the height chosen, not at the built-in's 1.0 m.
  EXPECT_EQ(refusal(walk_file(R"(, "step_length": 0.8)")), "");
  EXPECT_NE(refusal(walk_file(R"(, "step_length": 0.8, "hip_height": 1.0)")), "");
}

// With the height chosen, the longest step the refusal names is the edge of reach: reachable
// there, refused 1 mm beyond.
TEST(HipHeight, ARefusalsLimitWithTheHeightChosenIsTheEdgeOfReach) {
  const std::string why = refusal(walk_file(R"(, "step_length": 1.5)"));
  EXPECT_EQ(why.rfind("walk.json: step_length = 1.5 (at most ", 0), 0u) << why;
  const double limit = test::number_after(why, "(at most ");
  EXPECT_NEAR(limit, 1.276, 1e-9) << why;  // 1.0 m stated: 0.623
  EXPECT_EQ(refusal(walk_file(R"(, "step_length": )" + std::to_string(limit))), "");
  EXPECT_NE(refusal(walk_file(R"(, "step_length": )" + std::to_string(limit + 1e-3))), "");
}

}  // namespace
}  // namespace biped9::control
