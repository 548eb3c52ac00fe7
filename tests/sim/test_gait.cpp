// The gait scenarios, measured from their samples and transitions: contact forces physical,
// stance toes held, impacts plastic, the planned progress made (Sec. IV-B and beyond).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "io/input_error.hpp"
#include "model/terms.hpp"
#include "scenario_runs.hpp"
#include "sim/checks.hpp"
#include "sim/impact.hpp"
#include "support/number_after.hpp"

namespace biped9::sim {
namespace {

using test::scenario_run;
using test::table2;

// Every held foot's wrench: f_y > 0, |f_x| ≤ μ f_y, CoP p = toe + n / f_y on the foot.
void expect_physical_forces(const ScenarioRun& run, double min_fy) {
  for (const Sample& s : run.sim.samples) {
    const model::Contacts held = model::contacts_of(s.phase);
    for (int j = 0; j < 2; ++j) {
      if (!held.held(j)) {
        EXPECT_EQ(s.F_c.segment<3>(3 * j).norm(), 0.0);
        continue;
      }
      const double fx = s.F_c(3 * j), fy = s.F_c(3 * j + 1), n = s.F_c(3 * j + 2);
      if (fy < min_fy) continue;  // unloading for a release: the moment form below still holds
      EXPECT_GT(fy, 0.0) << s.t;
      EXPECT_LE(std::abs(fx), 0.8 * fy) << s.t;
      const double cop = s.toe[j].x() + n / fy;
      EXPECT_GE(cop, s.ankle[j].x() - 1e-9) << s.t;
      EXPECT_LE(cop, s.toe[j].x() + 1e-9) << s.t;
    }
  }
}

// Each held toe stays where it was when its contact began.
double max_stance_toe_motion(const ScenarioRun& run) {
  double worst = 0;
  model::Vector2 anchor[2] = {model::Vector2::Zero(), model::Vector2::Zero()};
  bool held_before[2] = {false, false};
  for (const Sample& s : run.sim.samples) {
    const model::Contacts held = model::contacts_of(s.phase);
    for (int j = 0; j < 2; ++j) {
      if (held.held(j) && !held_before[j]) anchor[j] = s.toe[j];
      if (held.held(j)) worst = std::max(worst, (s.toe[j] - anchor[j]).norm());
      held_before[j] = held.held(j);
    }
  }
  return worst;
}

TEST(Step, SingleSupportOfSecIVB) {
  const ScenarioRun& run = scenario_run("step");
  ASSERT_EQ(run.sim.failure, "");
  const auto& v = run.sim.samples;
  double sum = 0;
  for (const Sample& s : v) {
    EXPECT_EQ(s.phase, model::Phase::single1);
    sum += s.F_c(1);
  }
  EXPECT_LT(std::abs(sum / v.size() / table2().weight() - 1.0), 0.02);
  expect_physical_forces(run, 0.0);
  EXPECT_LT(max_stance_toe_motion(run), 1e-6);
  EXPECT_NEAR(v.back().q(0) - v.front().q(0), 0.5, 1e-9);
  // The swing toe goes from 0.5 m behind the stance toe to 0.5 m ahead of it.
  EXPECT_NEAR(v.front().toe[1].x() - v.front().toe[0].x(), -0.5, 1e-12);
  EXPECT_NEAR(v.back().toe[1].x() - v.back().toe[0].x(), 0.5, 1e-6);
  // Touchdown located at the instant the reference lands (0.7 s), not at a step boundary.
  ASSERT_EQ(run.sim.transitions.size(), 1u);
  EXPECT_NEAR(run.sim.transitions[0].t, 0.7, 1e-9);
  EXPECT_EQ(run.sim.transitions[0].to, model::Phase::double_support);
}

TEST(Walk, SixAlternatingStepsAdvanceThreeMetres) {
  const ScenarioRun& run = scenario_run("walk");
  ASSERT_EQ(run.sim.failure, "");
  std::vector<model::Phase> singles = {run.sim.samples.front().phase};
  int touchdowns = 0;
  for (const Transition& t : run.sim.transitions) {
    if (t.to == model::Phase::single1 || t.to == model::Phase::single2) singles.push_back(t.to);
    touchdowns += t.impact;
  }
  ASSERT_EQ(singles.size(), 6u);
  for (std::size_t i = 0; i < singles.size(); ++i)
    EXPECT_EQ(singles[i], i % 2 ? model::Phase::single2 : model::Phase::single1);
  EXPECT_EQ(touchdowns, 6);
  expect_physical_forces(run, 1e-3 * table2().weight());
  EXPECT_LT(max_stance_toe_motion(run), 1e-6);
  const auto& v = run.sim.samples;
  EXPECT_NEAR(v.back().q(0) - v.front().q(0), 3.0, 1e-6);
  EXPECT_LT(v.back().qd.cwiseAbs().maxCoeff(), 1e-6);  // at rest at the end
}

// A 10 s walk (12 steps): the stance toes move less than 1e-6 m.
TEST(Walk, TenSecondWalkKeepsStanceToes) {
  Scenario s = find_scenario("walk");
  s.walk.steps = 12;
  s.settings.output_dt = 1e-2;
  const ScenarioRun run = run_scenario(s, table2());
  ASSERT_EQ(run.sim.failure, "");
  EXPECT_GT(run.sim.samples.back().t, 10.0);
  EXPECT_LT(max_stance_toe_motion(run), 1e-6);
}

// Every output sample is on the grid k Δt, none missing at the events (a touchdown within
// 1e-9 Δt before a sample once skipped it), then the run's end.
TEST(Walk, SamplesAreOnTheOutputGridThroughEvents) {
  for (const double dt : {0.01, 0.3, 0.5, 1.0}) {
    Scenario s = find_scenario("walk");
    s.settings.output_dt = dt;
    const ScenarioRun run = run_scenario(s, table2());
    ASSERT_EQ(run.sim.failure, "") << dt;
    const auto& v = run.sim.samples;
    const long n = long(std::floor(run.sim.end_time / dt + 1e-9));
    ASSERT_GE(v.size(), std::size_t(n) + 1) << dt;
    for (long k = 0; k <= n; ++k) EXPECT_EQ(v[k].t, k * dt) << dt << " sample " << k;
    EXPECT_LE(v.size(), std::size_t(n) + 2) << dt;  // at most the end besides
  }
}

TEST(Jump, FlightFollowsGravityAndLandsStanding) {
  const ScenarioRun& run = scenario_run("jump");
  ASSERT_EQ(run.sim.failure, "");
  double up = -1, down = -1;
  for (const Transition& t : run.sim.transitions) {
    if (t.to == model::Phase::flight) up = t.t;
    if (t.from == model::Phase::flight) down = t.t;
  }
  ASSERT_GT(up, 0);
  EXPECT_GE(down - up, 0.1);
  const Sample* first = nullptr;
  int n = 0;
  for (const Sample& s : run.sim.samples) {
    if (s.phase != model::Phase::flight) continue;
    if (!first) first = &s;
    ++n;
    const double t = s.t - first->t;
    EXPECT_NEAR(s.e.linear_momentum.x(), first->e.linear_momentum.x(), 1e-8);
    EXPECT_NEAR(s.e.linear_momentum.y(), first->e.linear_momentum.y() - 90.0 * 9.81 * t, 1e-8);
    EXPECT_NEAR(s.e.angular_momentum, first->e.angular_momentum, 1e-8);
  }
  EXPECT_GT(n, 100);
  expect_physical_forces(run, 1e-3 * table2().weight());
  const Sample& end = run.sim.samples.back();
  EXPECT_NEAR(end.q(1), 1.05, 1e-6);
  EXPECT_LT(end.qd.cwiseAbs().maxCoeff(), 1e-6);
}

// Every touchdown of every gait: J_c q̇⁺ = 0 and no kinetic energy gained.
TEST(Impacts, ArePlasticInEveryGait) {
  int impacts = 0;
  for (const char* name : {"step", "walk", "jump"}) {
    for (const Transition& t : scenario_run(name).sim.transitions) {
      if (!t.impact) continue;
      ++impacts;
      EXPECT_LT(t.residual, 1e-10) << name << " " << t.t;
      EXPECT_LE(t.kinetic_after, t.kinetic_before) << name << " " << t.t;
    }
  }
  EXPECT_EQ(impacts, 1 + 6 + 1);
}

TEST(Determinism, SameScenarioSameBytes) {
  for (const char* name : {"walk", "jump", "torso"}) {
    const Scenario s = find_scenario(name);
    EXPECT_EQ(csv_text(run_scenario(s, table2())), csv_text(scenario_run(name))) << name;
  }
}

TEST(Integrators, Rk4AndDormandPrinceAgree) {
  Scenario s = find_scenario("step");
  s.settings.integrator = {Method::rk4, 2.5e-4, 0, 0};
  const ScenarioRun rk4 = run_scenario(s, table2());
  const ScenarioRun& dp = scenario_run("step");
  // Both locate the touchdown at 0.7 s; the sample on it may fall either side.
  EXPECT_NEAR(rk4.sim.transitions.at(0).t, dp.sim.transitions.at(0).t, 1e-9);
  const std::size_t n = std::min(rk4.sim.samples.size(), dp.sim.samples.size());
  EXPECT_GE(n, 700u);
  // Sample 700 is the touchdown's: 2e-11 m/s apart in q̇ elsewhere, 7e-11 there (1.6e-8 when
  // the event's state came from the dense output).
  for (std::size_t i = 0; i < n; i += 50) {
    EXPECT_LT((rk4.sim.samples[i].q - dp.sim.samples[i].q).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((rk4.sim.samples[i].qd - dp.sim.samples[i].qd).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT(std::abs(rk4.sim.samples[i].F_c(1) - dp.sim.samples[i].F_c(1)), 1e-6);
  }
}

TEST(Checks, AllPassOnTheBuiltInScenarios) {
  for (const std::string& name : builtin_scenarios()) {
    for (const Check& c : physics_checks(scenario_run(name), table2()))
      EXPECT_TRUE(c.pass()) << name << ": " << c.name << " = " << c.value << " " << c.detail;
  }
}

// A duration that reaches the plan's end, to within the rounding of its phases' sum, is the
// whole run: the same samples and every check passing (it had cut the last phase's end). So is
// the length as the refusal of a longer duration prints it (12 digits; %g's 6 had cut the jump).
TEST(Checks, ADurationOfThePlansLengthIsTheWholeRun) {
  for (const char* name : {"walk", "stairs", "jump", "run"}) {
    Scenario s = find_scenario(name);
    const double length = plan_length(s, table2());
    char printed[32];
    std::snprintf(printed, sizeof printed, "%.12g", length);
    for (const double duration : {length, length - 5e-10, length + 5e-10, std::stod(printed)}) {
      s.duration = duration;
      const ScenarioRun run = run_scenario(s, table2());
      EXPECT_EQ(csv_text(run), csv_text(scenario_run(name))) << name << " " << duration;
      for (const Check& c : physics_checks(run, table2()))
        EXPECT_TRUE(c.pass()) << name << " " << duration << ": " << c.name << " " << c.detail;
    }
  }
}

// The check NAME of CHECKS (fails the test when there is none).
const Check& named(const std::vector<Check>& checks, const std::string& name) {
  for (const Check& c : checks)
    if (c.name == name) return c;
  ADD_FAILURE() << "no check " << name;
  static const Check none{};
  return none;
}

// A check that does not apply is kept, says why and has no value; where it applies it measures.
TEST(Checks, NotApplicableSayWhy) {
  const auto expect_na = [](const Check& c, const std::string& reason) {
    EXPECT_FALSE(c.applicable) << c.name;
    EXPECT_TRUE(c.pass()) << c.name;
    EXPECT_TRUE(std::isnan(c.value)) << c.name;
    EXPECT_EQ(c.detail, "not applicable: " + reason) << c.name;
  };
  // The jump: no forward travel, and stance feet that carry its flight.
  const std::vector<Check> jump = physics_checks(scenario_run("jump"), table2());
  expect_na(named(jump, "hip advance - planned"), "the plan sets no forward travel of the hip");
  expect_na(named(jump, "mean single-support normal force / (weight - push fy) - 1"),
            "the plan has flights: a stance foot carries more than the weight on average");
  EXPECT_TRUE(named(jump, "flight time / planned, shortest").applicable);
  // The walk cut at 0.3 s, before its first touchdown (0.6 s): nothing landed, nothing to
  // advance or count yet.
  Scenario cut = find_scenario("walk");
  cut.duration = 0.3;
  const std::vector<Check> walk = physics_checks(run_scenario(cut, table2()), table2());
  const std::string reason =
      "the scenario's duration (0.3 s) ends the run before the plan's end (5.3 s)";
  expect_na(named(walk, "impact |J_c qd+|, max"), reason + ", before its first touchdown");
  expect_na(named(walk, "impact centre of pressure off the foot, worst moment"),
            reason + ", before its first touchdown");
  expect_na(named(walk, "hip advance - planned"), reason);
  expect_na(named(walk, "alternating single supports"), reason);
  // The weight is carried on average over whole steps only.
  expect_na(named(walk, "mean single-support normal force / (weight - push fy) - 1"), reason);
  EXPECT_TRUE(named(walk, "stance toe drift, max").applicable);
  // The whole walk: all of them apply and measure.
  for (const Check& c : physics_checks(scenario_run("walk"), table2())) {
    EXPECT_TRUE(c.applicable) << c.name << ": " << c.detail;
    EXPECT_TRUE(std::isfinite(c.value)) << c.name;
  }
}

// The message of a plan refused before the run, "" when it is not refused.
std::string refusal(const Scenario& s, const model::Robot& robot = table2()) {
  try {
    plan_of(s, robot);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Plans, UnreachableTargetsAreRefusedBeforeTheRun) {
  Scenario s = find_scenario("step");
  s.step.step_length = 1.2;
  EXPECT_EQ(
      refusal(s).rfind("step: step_length = 1.2 (at most 0.5799; reachable with 0.5): the plan is "
                       "unreachable: at t = 0 s of phase single1, leg 2's ankle is",
                       0),
      0u)
      << refusal(s);
  s = find_scenario("walk");
  s.walk.hip_height = 1.3;
  EXPECT_EQ(
      refusal(s).rfind("walk: hip_height = 1.3 (at most 1.048; reachable with 1): the plan is "
                       "unreachable: leg 1 cannot reach the ground from a hip height of 1.3 m",
                       0),
      0u)
      << refusal(s);
}

// The limit a refusal names is the edge of reach: the walk's steps at most 0.623 m (Table II, hip
// 1.0 m), that step reachable and one a millimetre longer not (beyond the bisection's 4.5e-4 m
// and the rounding of the 4 digits shown).
TEST(Plans, ARefusalsLimitIsTheEdgeOfReach) {
  Scenario s = find_scenario("walk");
  s.walk.step_length = 0.95;
  EXPECT_EQ(refusal(s).rfind("walk: step_length = 0.95 (at most 0.623; reachable with 0.5)", 0), 0u)
      << refusal(s);
  s.walk.step_length = 0.623;
  EXPECT_EQ(refusal(s), "");
  s.walk.step_length = 0.624;
  EXPECT_NE(refusal(s), "");
}

// The refusal names the fields that make the plan unreachable, not the ones left alone.
TEST(Plans, UnreachablePlansNameTheFieldsThatMakeThemSo) {
  Scenario s = find_scenario("step");
  s.step.duration = 3.0;
  s.step.clearance = 0.06;  // changed, but not the cause
  EXPECT_EQ(refusal(s).rfind("step: step_time = 3 (at most 1.845; reachable with 0.7): the plan is "
                             "unreachable",
                             0),
            0u)
      << refusal(s);

  model::Robot heavy = table2();
  heavy.gravity = 100;
  EXPECT_EQ(refusal(find_scenario("step"), heavy)
                .rfind("step: the robot's gravity = 100 (at most 61.77; reachable with Table II's "
                       "9.81): the "
                       "plan is unreachable",
                       0),
            0u)
      << refusal(find_scenario("step"), heavy);

  heavy.gravity = 1e308;
  const std::string why = refusal(find_scenario("walk"), heavy);
  EXPECT_NE(why.find("the robot's gravity = 1e+308"), std::string::npos) << why;
  EXPECT_NE(why.find("the torso's references are not finite"), std::string::npos) << why;
  EXPECT_EQ(why.find("nan"), std::string::npos) << why;

  // Either of two changes, each fine alone, set back makes it reachable: both are named.
  s = find_scenario("step");
  s.step.step_length = 0.55;
  ASSERT_EQ(refusal(s), "");
  s.step.hip_height = 1.06;
  EXPECT_EQ(refusal(s).rfind("step: step_length = 0.55 (at most 0.5467; reachable with 0.5); "
                             "hip_height = 1.06 (at most 1.059; reachable with 1.05): the plan is "
                             "unreachable",
                             0),
            0u)
      << refusal(s);

  // Four shorter leg links: no one of them set back is enough.
  model::Robot short_legs = table2();
  for (auto& leg : short_legs.legs) leg[0].length = leg[1].length = 0.56;
  const std::string all = refusal(find_scenario("step"), short_legs);
  EXPECT_EQ(all.rfind("step: the robot's leg1.thigh.length = 0.56, the robot's leg1.shank.length "
                      "= 0.56, the robot's leg2.thigh.length = 0.56, the robot's "
                      "leg2.shank.length = 0.56 (together; no one of them alone): the plan is "
                      "unreachable",
                      0),
            0u)
      << all;
}

}  // namespace
}  // namespace biped9::sim

namespace biped9::sim {
namespace {

// A run that goes wrong stops at the first sign, with the time and the cause.
TEST(Failures, SaturationStopsTheRunWithTimeAndCause) {
  Scenario s = find_scenario("step");
  s.settings.torque_limit = 100.0;  // the step needs about 200 N·m
  const ScenarioRun run = run_scenario(s, test::table2());
  EXPECT_EQ(run.sim.failure.rfind("the controller saturated (|tau| > ", 0), 0u) << run.sim.failure;
  EXPECT_EQ(test::number_after(run.sim.failure, "|tau| > "), 100.0) << run.sim.failure;
  EXPECT_NEAR(test::number_after(run.sim.failure, " at t = "), run.sim.end_time, 5e-7);  // to µs
  EXPECT_GT(run.sim.end_time, 0.0);
  EXPECT_LT(run.sim.end_time, 0.7);
  EXPECT_LE(run.sim.samples.back().t, run.sim.end_time);
}

}  // namespace
}  // namespace biped9::sim

namespace biped9::sim {
namespace {

// A flight whose integrator blows up stops at the first state beyond any physical range and
// fails its "run completed" check, though every sample written up to there is finite.
TEST(Failures, DivergedFlightFailsRunCompleted) {
  Scenario s = find_scenario("flight");
  s.settings.integrator = {Method::rk4, 0.2, 1e-10, 1e-10};
  s.qd0 *= 20.0;
  const ScenarioRun run = run_scenario(s, test::table2());
  EXPECT_EQ(run.sim.failure.rfind("the state diverged (a coordinate or velocity beyond 1e+06) at "
                                  "t = ",
                                  0),
            0u)
      << run.sim.failure;
  EXPECT_LT(run.sim.end_time, s.duration);
  for (const Sample& x : run.sim.samples)
    EXPECT_LE(x.qd.cwiseAbs().maxCoeff(), s.settings.state_limit) << x.t;
  const std::vector<Check> checks = physics_checks(run, test::table2());
  ASSERT_FALSE(checks.empty());
  EXPECT_EQ(checks.front().name, "run completed");
  EXPECT_FALSE(checks.front().pass());
  EXPECT_EQ(checks.front().detail, run.sim.failure);
}

// Runs whose adaptive steps shrink without end had run for hours: a foot of 1e8 kg in flight
// and a torso spinning at 1e5 rad/s, whose steps stay small, stop once the integrator's budget
// of steps is spent (a step that no longer advances t: test_integrator's jump inside a step).
// A push of 1e11 N starts at a step boundary, and the played-back controller's first answer to
// it saturates (balanced on the capture point, its answer is softer: the state diverges). Each
// by name, with its "run completed" check failed.
TEST(Failures, AnIntegratorThatCannotFollowGivesUpByName) {
  const std::string spent =
      "the integrator took more than 20000 steps (integrator.max_steps), the last ";
  const std::string saturated = "the controller saturated (|tau| > 5000 N m) at t = 1.000000 s";
  const auto expect_gave_up = [](Scenario s, const model::Robot& robot, const std::string& why) {
    s.settings.integrator.max_steps = 20000;
    const ScenarioRun run = run_scenario(s, robot);
    EXPECT_EQ(run.sim.failure.rfind(why, 0), 0u) << run.sim.failure;
    const std::string what = run.sim.failure;
    const std::vector<Check> checks = physics_checks(run, robot);
    ASSERT_FALSE(checks.empty()) << what;
    EXPECT_EQ(checks.front().name, "run completed") << what;
    EXPECT_FALSE(checks.front().pass()) << what;
    EXPECT_LT(run.sim.end_time, run.plan ? control::plan_length(*run.plan) : s.duration) << what;
  };
  model::Robot heavy_foot = test::table2();
  heavy_foot.legs[0][2].mass = 1e8;
  expect_gave_up(find_scenario("flight"), heavy_foot, spent);
  Scenario spun = find_scenario("torso");
  spun.torso_nu0 << 0.0, 0.0, 1e5;
  expect_gave_up(spun, test::table2(), spent);
  Scenario pushed = find_scenario("walk");
  pushed.settings.pushes = {{1.0, 0.1, model::Vector2(1e11, 0.0)}};
  pushed.walk.balance = control::Balance::playback;
  expect_gave_up(pushed, test::table2(), saturated);
}

// The jump stands each foot with its middle under the hip, whatever its length.
TEST(Plans, JumpCentresEachFootUnderTheHip) {
  model::Robot robot = table2();
  robot.legs[1][2].length = 0.22;
  const control::GaitPlan plan = plan_of(find_scenario("jump"), robot);
  for (int j = 0; j < 2; ++j) {
    const control::FootPose& f = plan.phases.front().feet[j];
    const double toe_x = f.ankle.x() + robot.legs[j][2].length * std::cos(f.pitch);
    EXPECT_NEAR(0.5 * (f.ankle.x() + toe_x), 0.0, 1e-15) << j;
  }
}

}  // namespace
}  // namespace biped9::sim

namespace biped9::sim {
namespace {

// Each gait on ground raised by 0.3 m everywhere (a profile whose extensions are all there is)
// is the flat run moved up by 0.3 m: the same phases and transitions, hip heights 0.3 m higher,
// every other coordinate and every toe wrench as on the flat floor to rounding (measured: q to
// 9e-11 m, transition times to 8e-14 s, toe wrenches to 1.13e-5 N of the 883 N weight; the
// worst at the first sample of a double support, where q agrees to 8e-13 m and the split of the
// weight between the feet, a solve of the six contact rows, amplifies the rounding most); the
// wrenches are held to 1e-7 of the weight, seven significant digits; all checks pass.
TEST(Ground, RaisedFloorMovesEachGaitUp) {
  for (const std::string name : {"step", "walk", "jump"}) {
    Scenario s = find_scenario(name);
    s.ground = model::Ground({model::Vector2(-1, 0.3), model::Vector2(1, 0.3)});
    const ScenarioRun raised = run_scenario(s, table2());
    const ScenarioRun& flat = scenario_run(name);
    ASSERT_EQ(raised.sim.failure, "") << name;
    ASSERT_EQ(raised.sim.samples.size(), flat.sim.samples.size()) << name;
    ASSERT_EQ(raised.sim.transitions.size(), flat.sim.transitions.size()) << name;
    double dq = 0, dF = 0, dt = 0;
    for (std::size_t i = 0; i < flat.sim.samples.size(); ++i) {
      const Sample &a = raised.sim.samples[i], &b = flat.sim.samples[i];
      EXPECT_EQ(a.phase, b.phase);
      model::VectorQ q = a.q;
      q(1) -= 0.3;
      dq = std::max(dq, (q - b.q).cwiseAbs().maxCoeff());
      dF = std::max(dF, (a.F_c - b.F_c).cwiseAbs().maxCoeff());
    }
    for (std::size_t i = 0; i < flat.sim.transitions.size(); ++i)
      dt = std::max(dt, std::abs(raised.sim.transitions[i].t - flat.sim.transitions[i].t));
    EXPECT_LT(dq, 1e-9) << name;
    EXPECT_LT(dF, 1e-7 * table2().weight()) << name;
    EXPECT_LT(dt, 1e-9) << name;
    for (const Check& c : physics_checks(raised, table2()))
      EXPECT_TRUE(c.pass()) << name << ": " << c.name << ": " << failure_message(c);
  }
}

}  // namespace
}  // namespace biped9::sim

namespace biped9::sim {
namespace {

// The walks of assets/scenarios/slope.json (up a 5° ramp and down one) and stairs.json (up 4
// steps of 0.12 m, a landing, down 4): every check passes, and each touchdown puts the landing
// toe on the profile to 1e-9 m.
TEST(Ground, SlopeAndStairsWalksLandOnTheProfile) {
  for (const std::string name : {"slope", "stairs"}) {
    const ScenarioRun run = run_scenario(
        load_scenario(std::string(BIPED9_ASSETS) + "/scenarios/" + name + ".json"), table2());
    EXPECT_EQ(run.sim.failure, "") << name;
    int landings = 0;
    for (const Transition& t : run.sim.transitions)
      for (int j = 0; j < model::kNlegs && t.impact; ++j)
        if (model::contacts_of(t.to).held(j) && !model::contacts_of(t.from).held(j)) {
          EXPECT_LT(std::abs(run.plan->ground.clearance(t.toe[j])), 1e-9) << name << " " << t.t;
          ++landings;
        }
    EXPECT_EQ(landings, run.scenario.walk.steps) << name;
    for (const Check& c : physics_checks(run, table2()))
      EXPECT_TRUE(c.pass()) << name << ": " << c.name << ": " << failure_message(c);
  }
}

}  // namespace
}  // namespace biped9::sim

namespace biped9::sim {
namespace {

// The run (plan_run) up to its last touchdown: 8 strides at 1.55 m/s and 4 slowing to 0.4 m/s,
// each single support then flight, alternating legs, no double support before the last landing;
// each flight at least 0.06 s and ballistic (the CoM on the parabola of its first sample, the
// angular momentum about the CoM constant); every landing toe on the ground to 1e-9 m, every
// impact plastic and pushing; the hip's mean speed over the 8 running strides (up to the
// touchdown that ends the 8th) at least 1.5 m/s.
TEST(Run, StridesAlternateSingleSupportAndBallisticFlights) {
  const control::RunParams params;
  const control::GaitPlan plan = control::plan_run(table2(), params, "run");
  const SimResult r = Simulator(table2(), SimSettings{}).run_plan(plan);
  int strides = 0, doubles = 0;
  double last_touchdown = 0, running_end = 0, shortest = 1e9, t_up = -1;
  model::Phase last_single = model::Phase::flight;
  for (const Transition& t : r.transitions) {
    if (t.to == model::Phase::flight) {
      EXPECT_NE(t.from, last_single) << t.t;  // alternating legs
      last_single = t.from;
      ++strides;
      t_up = t.t;
    }
    if (t.from == model::Phase::flight) {
      shortest = std::min(shortest, t.t - t_up);
      last_touchdown = t.t;
      if (strides == params.strides) running_end = t.t;
      ASSERT_TRUE(t.impact);
      EXPECT_LT(t.residual, 1e-10);
      EXPECT_LE(t.kinetic_after, t.kinetic_before);
      for (int j = 0; j < model::kNlegs; ++j)
        if (model::contacts_of(t.to).held(j)) {
          EXPECT_LT(std::abs(plan.ground.clearance(t.toe[j])), 1e-9) << t.t;
          EXPECT_GT(t.impulse(3 * j + 1), 0.0) << t.t;
        }
    }
    if (t.to == model::Phase::double_support && t.t < last_touchdown) ++doubles;
  }
  EXPECT_EQ(strides, params.strides + params.stop_strides);
  EXPECT_EQ(doubles, 0);
  EXPECT_GE(shortest, 0.06);
  EXPECT_EQ(r.transitions.back().to, model::Phase::double_support);
  // Ballistic flights, from each flight's first sample.
  double parabola = 0, momentum = 0;
  const Sample* first = nullptr;
  for (const Sample& s : r.samples) {
    if (s.phase != model::Phase::flight) {
      first = nullptr;
      continue;
    }
    if (!first) first = &s;
    const double t = s.t - first->t;
    const model::Vector2 c = first->e.com + t * first->e.com_velocity +
                             model::Vector2(0, -0.5 * table2().gravity * t * t);
    parabola = std::max(parabola, (s.e.com - c).norm());
    momentum = std::max(momentum, std::abs(s.e.angular_momentum - first->e.angular_momentum));
  }
  std::printf(
      "run: %d strides, shortest flight %.4f s, CoM off its parabola %.3g m, L drift "
      "%.3g kg m^2/s\n",
      strides, shortest, parabola, momentum);
  EXPECT_LT(parabola, 1e-9);
  EXPECT_LT(momentum, 1e-9);
  const Sample* at_end = nullptr;
  for (const Sample& s : r.samples)
    if (s.t <= running_end) at_end = &s;
  const double speed = (at_end->q(0) - r.samples.front().q(0)) / at_end->t;
  std::printf("run: mean hip speed %.4f m/s up to the 8th stride's touchdown at %.4f s\n", speed,
              running_end);
  EXPECT_GE(speed, 1.5);
}

// Each stance of the run holds the torso upright and at rest until its foot unloads, and the
// legs scissor (RunParams), so that L about the CoM at lift-off is what the flight needs: over
// every flight that lands on one foot but the first the torso stays within 0.06 rad of upright
// (0.047 rad measured; 0.31-0.37 rad when L was held from mid-stance on and the swing leg
// swung only in stance); the first, from the plan's initial state (the swing foot at rest, L
// -18 kg m^2/s against -5 in the strides that follow), within 0.12 rad (0.114 measured). The
// CoM's horizontal force vanishes with the normal force: every stance wrench inside the
// friction cone up to the last touchdown.
TEST(Run, TorsoStaysUprightInFlightAndStancesInsideTheCone) {
  const control::GaitPlan plan = control::plan_run(table2(), control::RunParams{}, "run");
  const SimResult r = Simulator(table2(), SimSettings{}).run_plan(plan);
  // The flights that land on one foot (all but the last), [lift-off, touchdown].
  std::vector<std::pair<double, double>> flights;
  for (const Transition& t : r.transitions) {
    if (t.to == model::Phase::flight) flights.push_back({t.t, 1e9});
    if (t.from == model::Phase::flight) flights.back().second = t.t;
    if (t.from == model::Phase::flight && t.to == model::Phase::double_support) flights.pop_back();
  }
  ASSERT_EQ(flights.size(), 11u);
  std::vector<double> pitch(flights.size(), 0.0);
  double friction = -1e9;
  for (const Sample& s : r.samples) {
    for (std::size_t i = 0; i < flights.size(); ++i)
      if (s.t >= flights[i].first && s.t <= flights[i].second)
        pitch[i] = std::max(pitch[i], std::abs(s.q(2)));
    if (s.t > r.transitions.back().t) continue;  // up to the last touchdown
    for (int j = 0; j < model::kNlegs; ++j)
      if (model::contacts_of(s.phase).held(j))
        friction = std::max(friction, std::abs(s.F_c(3 * j)) - plan.mu * s.F_c(3 * j + 1));
  }
  for (std::size_t i = 0; i < flights.size(); ++i) {
    const Sample* at = nullptr;
    for (const Sample& s : r.samples)
      if (s.t <= flights[i].first) at = &s;
    std::printf(
        "run: lift-off at %.4f s: L about the CoM %.3f kg m^2/s, torso %.4f rad, in flight "
        "at most %.4f rad\n",
        flights[i].first, at->e.angular_momentum, at->q(2), pitch[i]);
    EXPECT_LT(pitch[i], i == 0 ? 0.12 : 0.06) << flights[i].first;
  }
  std::printf("run: friction |fx| - mu fy %.3g N\n", friction);
  EXPECT_LT(friction, 1e-6 * table2().weight());
}

// The built-in run through every check of its kind: every gait check (it decelerates from 1.55
// to 0.4 m/s over 4 strides, the centre of pressure leading the CoM inside the sole, the
// friction cone held, and stops standing on both feet), its 12 strides, the flights' times as
// planned (0.1 s, to 1e-5 s), their parabola and momenta, the CoM's mean speed over the 8
// running strides within 1 % of the plan's 1.55 m/s.
TEST(Run, BuiltinPassesEveryCheckOfItsKind) {
  const ScenarioRun& run = scenario_run("run");
  const std::vector<Check> checks = physics_checks(run, table2());
  const auto value = [&](const std::string& name) {
    for (const Check& c : checks)
      if (c.name == name) return c.value;
    ADD_FAILURE() << name;
    return 0.0;
  };
  EXPECT_EQ(value("strides alternating single support and flight"), 12.0);
  EXPECT_EQ(value("double supports before the last landing"), 0.0);
  EXPECT_NEAR(value("flight time / planned, shortest"), 1.0, 1e-9);
  EXPECT_LT(value("mean CoM speed over the running strides / planned - 1"), 0.01);
  EXPECT_LT(value("flight: CoM off its parabola"), 1e-9);
  for (const Check& c : checks) {
    std::printf("run: %s: %s (%s)\n", c.name.c_str(), value_text(c).c_str(),
                condition_text(c).c_str());
    EXPECT_TRUE(c.pass()) << c.name << ": " << failure_message(c);
  }
}

// The checks of the built-in NAME's run against the plan of NAME edited by EDIT.
template <class Edit>
std::vector<Check> checked_against(const std::string& name, Edit edit) {
  ScenarioRun run = scenario_run(name);
  Scenario s = find_scenario(name);
  edit(s);
  run.plan = plan_of(s, table2());
  return physics_checks(run, table2());
}

// The run's checks follow its plan: at 1.2 and 1.8 m/s (1.55 by default) the CoM's mean speed
// over the running strides is the plan's to 1 % (0.8-0.9 % measured), its flights last their
// planned 0.1 s, or 0.08 s when so planned, to 1e-10 s; the samples of the 1.55 m/s run checked
// against the plan for 1.2 m/s fail the speed by name, 30 % off; against flights planned at
// 0.15 s, the flight time (two thirds of the plan's).
TEST(Run, ChecksFollowThePlan) {
  const std::string speed = "mean CoM speed over the running strides / planned - 1",
                    flight = "flight time / planned, shortest";
  for (const auto& [v, Tf] : {std::pair{1.2, 0.1}, {1.8, 0.1}, {1.55, 0.08}}) {
    Scenario s = find_scenario("run");
    s.run.speed = v;
    s.run.flight_time = Tf;
    const ScenarioRun run = run_scenario(s, table2());
    const std::vector<Check> checks = physics_checks(run, table2());
    EXPECT_LT(named(checks, speed).value, 0.01) << v << ": " << named(checks, speed).detail;
    EXPECT_TRUE(named(checks, speed).pass()) << v;
    EXPECT_NEAR(named(checks, flight).value, 1.0, 1e-9)
        << v << ": " << named(checks, flight).detail;
    std::printf("run at %g m/s, flights %g s: %s; %s\n", v, Tf, named(checks, speed).detail.c_str(),
                named(checks, flight).detail.c_str());
  }
  const std::vector<Check> slow = checked_against("run", [](Scenario& s) { s.run.speed = 1.2; });
  const Check& c = named(slow, speed);
  EXPECT_FALSE(c.pass());
  EXPECT_NEAR(c.value, 1.563 / 1.2 - 1, 0.01);
  EXPECT_NE(c.detail.find("plan 1.2 m/s ± 3 %"), std::string::npos) << c.detail;
  std::printf("run at 1.55 m/s against the plan for 1.2: %s\n", failure_message(c).c_str());
  const std::vector<Check> longer =
      checked_against("run", [](Scenario& s) { s.run.flight_time = 0.15; });
  const Check& f = named(longer, flight);
  EXPECT_FALSE(f.pass());
  EXPECT_NEAR(f.value, 0.1 / 0.15, 1e-9) << f.detail;
}

// The jump's flight against its plan: 2 v/g for the take-off speed v, 1.2 m/s by default and
// 1.0 or 1.4 here; the tucked feet reach the ground later, 24, 12 and 4 % (Table II); checked
// against the plan of a take-off at 2 m/s, 0.41 s, the default's flight is two thirds of it.
TEST(Jump, FlightTimeFollowsThePlan) {
  const std::string flight = "flight time / planned, shortest";
  for (const double v : {1.0, 1.2, 1.4}) {
    Scenario s = find_scenario("jump");
    s.jump.takeoff_speed = v;
    const std::vector<Check> checks = physics_checks(run_scenario(s, table2()), table2());
    EXPECT_TRUE(named(checks, flight).pass()) << v << ": " << named(checks, flight).detail;
    std::printf("jump at %g m/s: %s\n", v, named(checks, flight).detail.c_str());
  }
  const std::vector<Check> higher =
      checked_against("jump", [](Scenario& s) { s.jump.takeoff_speed = 2.0; });
  const Check& f = named(higher, flight);
  EXPECT_FALSE(f.pass()) << f.detail;
  EXPECT_NEAR(f.value, 0.2746 / (2 * 2.0 / table2().gravity), 1e-3) << f.detail;
}

}  // namespace
}  // namespace biped9::sim
