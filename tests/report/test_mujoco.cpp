// The MuJoCo part of a report: the scenarios with legs are checked, four checks in the group
// MuJoCo with stable ids; a run with a flight has its flight checks applicable and passing, a
// walk has them not applicable saying why; a robot MuJoCo's compiler refuses makes every check
// not applicable with MuJoCo's message, the run itself untouched.
#include <gtest/gtest.h>

#include "report/mujoco.hpp"
#include "sim/run.hpp"
#include "sim/scenario.hpp"

namespace biped9::report {
namespace {

MujocoSection section(const std::string& name, const model::Robot& robot) {
  return mujoco_section(sim::run_scenario(sim::find_scenario(name), robot), robot);
}

TEST(MujocoReport, OnlyScenariosWithLegsAreChecked) {
  EXPECT_FALSE(checked_by_mujoco(sim::find_scenario("torso")));
  for (const char* name : {"flight", "step", "walk", "jump", "run"})
    EXPECT_TRUE(checked_by_mujoco(sim::find_scenario(name))) << name;
}

TEST(MujocoReport, AJumpPassesEveryCheck) {
  const MujocoSection m = section("jump", model::Robot::table2());
  ASSERT_EQ(m.checks.size(), 4u);
  const char* ids[] = {"mujoco_residual_force_max", "mujoco_residual_moment_max",
                       "mujoco_flight_com_gap_max", "mujoco_flight_angle_gap_max"};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(m.checks[i].group, kMujocoGroup);
    EXPECT_EQ(m.checks[i].check.id, ids[i]);
    EXPECT_TRUE(m.checks[i].applicable()) << ids[i];
    EXPECT_TRUE(m.checks[i].pass()) << ids[i];
  }
  EXPECT_EQ(m.checks[2].check.detail.rfind("over 1 flights; ", 0), 0u) << m.checks[2].check.detail;
}

TEST(MujocoReport, AWalksFlightChecksAreNotApplicable) {
  const MujocoSection m = section("walk", model::Robot::table2());
  ASSERT_EQ(m.checks.size(), 4u);
  EXPECT_TRUE(m.checks[0].applicable());
  for (std::size_t i : {2u, 3u}) {
    EXPECT_FALSE(m.checks[i].applicable());
    EXPECT_EQ(m.checks[i].check.detail, "not applicable: the run has no flight");
  }
}

TEST(MujocoReport, ARobotMujocoRefusesMakesEveryCheckNotApplicable) {
  model::Robot robot = model::Robot::table2();
  robot.legs[0][2].mass = 1e-20;  // below MuJoCo's mjMINVAL for a moving body
  robot.legs[0][2].inertia = 1e-20;
  sim::Scenario s = sim::find_scenario("flight");
  s.duration = 0.05;
  const MujocoSection m = mujoco_section(sim::run_scenario(s, robot), robot);
  ASSERT_EQ(m.checks.size(), 4u);
  ASSERT_EQ(m.settings.size(), 1u);
  EXPECT_EQ(m.settings[0].rfind("MuJoCo refused the robot's MJCF: ", 0), 0u) << m.settings[0];
  for (const ReportCheck& c : m.checks) {
    EXPECT_FALSE(c.applicable());
    EXPECT_EQ(c.check.detail, "not applicable: " + m.settings[0]);
  }
}

}  // namespace
}  // namespace biped9::report
