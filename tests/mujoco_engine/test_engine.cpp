// MuJoCo's checks of biped9's runs: the residual of the equations of motion is within its
// rounding bound for the built-in runs, and a torque offset by 1 N·m on one joint gives a
// residual of exactly 1 N·m in that row (to the same bound); each flight of flight, run and
// jump lands within its bound, MuJoCo's RK4 converging at order 4 (the gap at h/2 a sixteenth
// of the gap at h, where biped9's own error is below it), and the same flight under torques off
// by 1 N·m misses its bound by orders of magnitude; a walk has no flight to check.
#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <string>

#include "mujoco_engine/engine.hpp"
#include "sim/run.hpp"
#include "sim/scenario.hpp"

namespace biped9 {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
// engine.cpp's rounding bound on the residual, × ε ‖terms‖ (its derivation there).
constexpr double kResidualRounding = 33.0;

struct Checked {
  sim::Scenario scenario;
  sim::ScenarioRun run;
  mujoco_engine::MujocoComparison mujoco;
};

// Each scenario run and checked once for the tests that share it.
const Checked& checked(const std::string& name) {
  static std::map<std::string, Checked> runs;
  if (const auto it = runs.find(name); it != runs.end()) return it->second;
  Checked& c = runs[name];
  const model::Robot robot = model::Robot::table2();
  c.scenario = sim::find_scenario(name);
  c.run = sim::run_scenario(c.scenario, robot);
  c.mujoco = mujoco_engine::compare_with_mujoco(
      robot, c.run.sim, c.run.plan ? &*c.run.plan : nullptr, c.scenario.settings, !c.run.plan);
  return c;
}

const mujoco_engine::Check& check(const Checked& c, const std::string& name) {
  for (const mujoco_engine::Check& k : c.mujoco.checks)
    if (k.name == name) return k;
  throw std::runtime_error("no check " + name);
}

TEST(MujocoEngine, ResidualsOfTheBuiltInRunsAreRounding) {
  // slope and stairs, the longest runs, are checked by the report (tests/cli).
  for (const char* name : {"flight", "step", "walk", "jump", "run"}) {
    const Checked& c = checked(name);
    ASSERT_TRUE(c.run.sim.failure.empty()) << name << c.run.sim.failure;
    const mujoco_engine::ResidualSummary& r = c.mujoco.residual;
    EXPECT_EQ(r.samples, long(c.run.sim.samples.size())) << name;
    EXPECT_LE(r.force, kResidualRounding * kEpsilon * r.force_terms) << name;
    EXPECT_LE(r.moment, kResidualRounding * kEpsilon * r.moment_terms) << name;
    EXPECT_TRUE(check(c, "residual_force_max").pass()) << name;
    EXPECT_TRUE(check(c, "residual_moment_max").pass()) << name;
  }
}

// τ3 (the ankle of leg 1, row q3) 1 N·m more than the run's at every sample: r_q3 = −1 N·m
// more, the other rows as they were.
TEST(MujocoEngine, ATorqueOffByOneNewtonMetreIsAResidualOfOne) {
  const Checked& c = checked("step");
  std::vector<sim::Sample> wrong = c.run.sim.samples;
  for (sim::Sample& s : wrong) s.tau(2) += 1.0;
  mujoco_engine::MujocoRobot mujoco(model::Robot::table2());
  const mujoco_engine::ResidualSummary r = mujoco_engine::run_residual(mujoco, wrong);
  const double bound = kResidualRounding * kEpsilon * (r.moment_terms + 1.0);
  EXPECT_NEAR(r.moment, 1.0, bound);
  EXPECT_LE(r.force, kResidualRounding * kEpsilon * r.force_terms);
  for (std::size_t i = 0; i < wrong.size(); ++i) {
    const model::VectorQ& right = c.mujoco.residual.per_sample[i];
    model::VectorQ change = r.per_sample[i] - right;
    EXPECT_NEAR(change(5), -1.0, bound) << wrong[i].t;
    change(5) = 0.0;
    EXPECT_LE(change.cwiseAbs().maxCoeff(), bound) << wrong[i].t;
  }
  EXPECT_FALSE(check(c, "residual_moment_max").threshold >= r.moment);
}

TEST(MujocoEngine, FlightsLandWithinTheIntegratorsBounds) {
  for (const auto& [name, flights] : std::initializer_list<std::pair<const char*, std::size_t>>{
           {"flight", 1}, {"jump", 1}, {"run", 12}}) {
    const Checked& c = checked(name);
    ASSERT_EQ(c.mujoco.flights.size(), flights) << name;
    for (const char* k : {"flight_com_gap_max", "flight_angle_gap_max"}) {
      EXPECT_EQ(check(c, k).samples, long(flights)) << name;
      EXPECT_TRUE(check(c, k).pass()) << name << " " << k;
    }
    for (const mujoco_engine::FlightGap& g : c.mujoco.flights) {
      EXPECT_TRUE(g.pass()) << name << " " << g.t0;
      EXPECT_GT(g.t1, g.t0) << name;
      // Order 4: halving h divides the gap by 2⁴ = 16, to within the h⁵ term and biped9's own
      // error (a tenth of it for the gaits' flights; the free flight's RK4 error at h is
      // already at biped9's 1e-12 tolerances, and its CoM's parabola is exact for RK4).
      if (std::string(name) != "flight") {
        EXPECT_LT(g.com_half, g.com / 10) << name << " " << g.t0;
        EXPECT_LT(g.angle_half, g.angle / 10) << name << " " << g.t0;
      }
    }
  }
}

// The jump's flight under torques 1 N·m off at every joint: the same bound is missed.
TEST(MujocoEngine, AFlightUnderWrongTorquesMissesItsBound) {
  const Checked& c = checked("jump");
  const model::Robot robot = model::Robot::table2();
  mujoco_engine::MujocoRobot mujoco(robot);
  const mujoco_engine::Flight f = mujoco_engine::flights_of(c.run.sim, false).front();
  mujoco_engine::FlightTorques torques =
      mujoco_engine::flight_torques(robot, &*c.run.plan, c.run.sim, f);
  const mujoco_engine::Torques right = torques.law;
  torques.law = [right](double t, const model::VectorQ& q, const model::VectorQ& qd) {
    return (right(t, q, qd).array() + 1.0).matrix().eval();
  };
  const mujoco_engine::FlightEnd end =
      mujoco_engine::integrate_flight(mujoco, f, torques, {}, mujoco_engine::kFlightStep);
  const double gap = (end.q.tail<7>() - f.q1.tail<7>()).cwiseAbs().maxCoeff();
  EXPECT_GT(gap, 1e3 * c.mujoco.flights.front().angle_bound) << gap;
}

TEST(MujocoEngine, AWalkHasNoFlightToCheck) {
  const Checked& c = checked("walk");
  EXPECT_TRUE(c.mujoco.flights.empty());
  for (const char* k : {"flight_com_gap_max", "flight_angle_gap_max"}) {
    EXPECT_FALSE(check(c, k).applicable());
    EXPECT_TRUE(check(c, k).pass());
  }
  EXPECT_TRUE(c.mujoco.pass());
}

}  // namespace
}  // namespace biped9
