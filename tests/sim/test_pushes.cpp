// Pushes on the torso's CoM (sim::Push): in flight the push changes H q̈ by exactly J_cmᵀ f,
// whose power J_cmᵀ f · q̇ is f · ṗ_cm (the CoM's velocity); only pushes active at t count;
// the scenario field is read and refused by name; a push the controller cannot reject ends the
// run by name. The checks' laws count the stated pushes (push_loads.hpp), and a push hidden from
// them fails them by its own size; the pushes' edges are step boundaries.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "field_cases.hpp"
#include "io/input_error.hpp"
#include "scenario_runs.hpp"
#include "sim/checks.hpp"
#include "sim/hybrid_system.hpp"
#include "sim/push_loads.hpp"
#include "sim/run.hpp"
#include "sim/scenario.hpp"

namespace biped9::sim {
namespace {

TEST(Pushes, AddTheCoMJacobiansTransposeTimesTheForce) {
  const model::Robot robot = model::Robot::table2();
  SimSettings pushed, free;
  pushed.pushes = {{0.5, 0.2, model::Vector2(120.0, -35.0)}};
  HybridSystem with(robot, pushed, nullptr), without(robot, free, nullptr);
  HybridSystem::State x;
  const double q[18] = {0.1, 1.2,  0.3, 0.2, -0.5, 0.1,  -0.3, 0.4, 0.2,
                        0.7, -0.4, 1.1, 0.3, 0.9,  -0.6, 0.2,  0.5, -0.8};
  std::copy(q, q + 18, x.begin());
  HybridSystem::Eval a, b;
  with.eval(0.6, x, push_force(pushed.pushes, 0.6), a);
  without.eval(0.6, x, b);
  const model::VectorQ Q = a.d.H * (a.fd.qdd - b.fd.qdd);
  const model::Vector2 f(120.0, -35.0), r = a.d.torso_cm - a.d.q.head<2>();
  EXPECT_NEAR(Q(0), f.x(), 1e-9);
  EXPECT_NEAR(Q(1), f.y(), 1e-9);
  EXPECT_NEAR(Q(2), r.x() * f.y() - r.y() * f.x(), 1e-9);
  EXPECT_LT(Q.tail<6>().cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(Q.dot(a.d.qd), f.dot(a.d.torso_cm_v), 1e-9);
  EXPECT_EQ(with.sample(0.6, a).push, f);
  // Acting from t to t + duration: none at 0.49 s or 0.7 s.
  EXPECT_EQ(push_force(pushed.pushes, 0.7), model::Vector2::Zero());
  EXPECT_EQ(push_force(pushed.pushes, 0.49), model::Vector2::Zero());
  // The system's own force, held over a step, is its interval's (none until the run sets it):
  // eval without a force uses it.
  const model::VectorQ qdd = a.fd.qdd;
  with.eval(0.6, x, a);
  EXPECT_EQ(a.push, model::Vector2::Zero());
  EXPECT_EQ(a.fd.qdd, b.fd.qdd);
  with.push = f;
  with.eval(0.6, x, a);
  EXPECT_EQ(a.fd.qdd, qdd);
}

TEST(Pushes, AreReadFromAGaitScenarioAndRefusedByName) {
  const Scenario s = load_scenario_text(
      R"({"kind": "walk", "pushes": [{"t": 1, "duration": 0.1, "force": [50, -5]}]})", "w.json");
  ASSERT_EQ(s.settings.pushes.size(), 1u);
  EXPECT_EQ(s.settings.pushes[0].force, model::Vector2(50, -5));
  test::expect_texts_refused(
      {{R"({"kind": "walk", "pushes": [{"t": 1, "duration": 0, "force": [1, 0]}]})",
        "w.json: pushes[0].duration: must be above 0 and at most 100.0 (got 0.0)"},
       {R"({"kind": "walk", "pushes": [{"t": -1, "duration": 1, "force": [1, 0]}]})",
        "w.json: pushes[0].t: must be from 0.0 to 100.0"},
       {R"({"kind": "walk", "pushes": [{"t": 1, "duration": 1, "force": [1]}]})",
        "w.json: pushes[0].force: must be an array of 2 numbers"},
       {R"({"kind": "walk", "pushes": [{"t": 1, "duration": 1, "force": [1, 0], "at": 2}]})",
        "w.json: pushes[0].at: unknown key"},
       {R"({"kind": "walk", "pushes": {"t": 1}})",
        "w.json: pushes: must be an array of at most 100"},
       {R"({"kind": "flight", "pushes": []})", "w.json: pushes: unknown key"}},
      [](const char* text) { load_scenario_text(text, "w.json"); });
}

// A step pushed forward lands its swing foot's heel first, its toe a little above the ground:
// the foot has landed flat, and its touchdown is the heel's event, located where the heel is
// kSoleEventDepth under the floor (to TOMS 748's bracket), just before the planned 0.7 s.
TEST(Pushes, AStepPushedForwardLandsHeelFirstAtTheHeelsEvent) {
  const Scenario s = load_scenario_text(
      R"({"kind": "step", "pushes": [{"t": 0.3, "duration": 0.2, "force": [5, 0]}]})", "s.json");
  const ScenarioRun run = run_scenario(s, model::Robot::table2());
  ASSERT_FALSE(run.sim.transitions.empty());
  const Transition& td = run.sim.transitions.front();
  EXPECT_EQ(td.cause.rfind("touchdown of foot 2", 0), 0u) << td.cause;
  EXPECT_GT(td.t, 0.69);
  EXPECT_LT(td.t, 0.7);
  EXPECT_NEAR(td.heel[1].y(), -model::kSoleEventDepth, 1e-13);
  EXPECT_GT(td.toe[1].y(), 0.0);
}

const Check& check_named(const std::vector<Check>& checks, const std::string& name) {
  for (const Check& c : checks)
    if (c.name == name) return c;
  ADD_FAILURE() << name;
  return checks.front();
}

const std::string kLinear = "flight: linear momentum off gravity's and the pushes' line",
                  kAngular = "flight: angular momentum about the CoM drift";

// The run of S, and the same samples checked as if the file stated no push.
std::pair<std::vector<Check>, std::vector<Check>> stated_and_hidden(const Scenario& s) {
  ScenarioRun run = run_scenario(s, test::table2());
  const std::vector<Check> stated = physics_checks(run, test::table2());
  run.scenario.settings.pushes.clear();
  return {stated, physics_checks(run, test::table2())};
}

// Jumps pushed in their flight (0.944-1.219 s) by random pushes, some straddling its start or
// end, up to 20 N: the flight's linear and angular momentum keep their laws to 1e-8 with the
// pushes counted; hidden from the checks, the same samples are off gravity's line by the pushes'
// impulse over the flight's samples (to 1e-8) and the angular momentum's drift fails. A push
// that tilts the landing so that one foot lands first (heel first, the foot's touchdown) fails
// the plan's double support by name; its flight is checked all the same (which pushes land so
// depends on the last bits of the arithmetic, so it is not counted).
TEST(Pushes, AFlightsMomentaCountTheStatedPushesAndAHiddenOneFails) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 6; ++i) {
    Scenario s = find_scenario("jump");
    // The issue's nudge first (0.01 N s), then random ones.
    const Push p = i == 0 ? Push{1.0, 0.1, model::Vector2(0.1, 0.0)}
                          : Push{0.9 + 0.3 * unit(rng), 0.02 + 0.1 * unit(rng),
                                 model::Vector2(40 * unit(rng) - 20, 40 * unit(rng) - 20)};
    s.settings.pushes = {p};
    const auto [stated, hidden] = stated_and_hidden(s);
    if (!check_named(stated, "run completed").pass()) {
      EXPECT_NE(check_named(stated, "run completed").detail.find("left the robot in single"),
                std::string::npos)
          << check_named(stated, "run completed").detail;
    }
    for (const char* name : {kLinear.c_str(), kAngular.c_str()}) {
      EXPECT_TRUE(check_named(stated, name).pass())
          << i << ": " << failure_message(check_named(stated, name));
      EXPECT_FALSE(check_named(hidden, name).pass()) << i << ": " << name;
    }
    // The flight's samples, from the first at or after lift-off to the last before touchdown.
    const ScenarioRun run = run_scenario(s, test::table2());
    double first = -1, last = 0;
    for (const Sample& x : run.sim.samples)
      if (x.phase == model::Phase::flight) first = first < 0 ? x.t : first, last = x.t;
    const double J = push_impulse(s.settings.pushes, first, last).norm();
    EXPECT_NEAR(check_named(hidden, kLinear).value, J, 1e-8) << i;
    std::printf(
        "jump pushed %g N s in flight (%g, %g N from %.3f s for %.3f s): linear %.3g N s, "
        "angular %.3g kg m^2/s; hidden %.6g N s, %.3g kg m^2/s\n",
        J, p.force.x(), p.force.y(), p.t, p.duration, check_named(stated, kLinear).value,
        check_named(stated, kAngular).value, check_named(hidden, kLinear).value,
        check_named(hidden, kAngular).value);
  }
}

// The run pushed in its flights: the CoM off its parabola counts the pushes' displacement; hidden,
// the same samples fail it.
TEST(Pushes, ARunsParabolaCountsTheStatedPushes) {
  Scenario s = find_scenario("run");
  s.settings.pushes = {{0.19, 0.05, model::Vector2(15, -10)}, {0.7, 0.2, model::Vector2(-5, 8)}};
  const auto [stated, hidden] = stated_and_hidden(s);
  const std::string parabola = "flight: CoM off its parabola";
  for (const std::string& name : {parabola, kLinear, kAngular}) {
    EXPECT_TRUE(check_named(stated, name).pass()) << failure_message(check_named(stated, name));
    EXPECT_FALSE(check_named(hidden, name).pass()) << name;
  }
  std::printf("run pushed: parabola %.3g m (hidden %.3g m)\n", check_named(stated, parabola).value,
              check_named(hidden, parabola).value);
}

// Walks pressed down by 40 or 25 N, or lifted by 25 N, throughout: the stance foot carries the
// weight less the push on average (the check against weight − f_y passes, 0.3 % off as
// unpushed); hidden, the mean normal force is off the weight by the push itself, to the pushed
// and unpushed offsets, and fails.
TEST(Pushes, TheMeanNormalForceCountsTheStatedPushes) {
  const std::string name = "mean single-support normal force / (weight - push fy) - 1";
  const double W = test::table2().weight();
  const double unpushed =
      check_named(physics_checks(test::scenario_run("walk"), test::table2()), name).value;
  for (const double fy : {-40.0, -25.0, 25.0}) {
    Scenario s = find_scenario("walk");
    s.settings.pushes = {{0.0, 100.0, model::Vector2(0.0, fy)}};
    const auto [stated, hidden] = stated_and_hidden(s);
    const Check& pushed = check_named(stated, name);
    EXPECT_TRUE(pushed.pass()) << fy << ": " << failure_message(pushed);
    EXPECT_FALSE(check_named(hidden, name).pass()) << fy;
    EXPECT_NEAR(check_named(hidden, name).value * W, std::abs(fy),
                (pushed.value + unpushed) * (W + std::abs(fy)))
        << fy;
    std::printf("walk pushed by %g N up: %s (unpushed %.3g); hidden %s\n", fy,
                pushed.detail.c_str(), unpushed,
                failure_message(check_named(hidden, name)).c_str());
  }
}

// The flight (no ground, zero torques) pushed by 360 N for 0.05 s and by 85 N for 0.4 s: each edge
// a step boundary, no step smaller than the unpushed flight's smallest (its first, 1e-4 s), the
// short push costing no more steps than its two edges; the CoM's velocity changes by g t + J / M,
// the unpushed flight's change plus J / M, to 1e-12 of J / M (2.7e-13 measured).
TEST(Pushes, EdgesAreStepBoundaries) {
  const Scenario flight = find_scenario("flight");
  const double M = test::table2().total_mass();
  SimSettings plain = flight.settings;
  const SimResult free = Simulator(test::table2(), plain).run_flight(flight.q0, flight.qd0, 1.0);
  for (const Push& p :
       {Push{0.1, 0.05, model::Vector2(300, -200)}, Push{0.2, 0.4, model::Vector2(-30, 80)}}) {
    SimSettings pushed = plain;
    pushed.pushes = {p};
    const SimResult r = Simulator(test::table2(), pushed).run_flight(flight.q0, flight.qd0, 1.0);
    ASSERT_TRUE(r.failure.empty()) << r.failure;
    EXPECT_GE(r.smallest_step, free.smallest_step);
    EXPECT_GE(r.smallest_step, 1e-6);
    if (p.duration < 0.1) {
      EXPECT_LE(r.steps, free.steps + 2);
    }
    const model::Vector2 dv =
        (r.samples.back().e.com_velocity - r.samples.front().e.com_velocity) -
        (free.samples.back().e.com_velocity - free.samples.front().e.com_velocity);
    const model::Vector2 J = push_impulse(pushed.pushes, 0.0, 1.0);
    EXPECT_LT((dv - J / M).norm(), 1e-12 * (J / M).norm());
    std::printf(
        "flight pushed %g N s: %ld steps (unpushed %ld), smallest %.3g s (unpushed %.3g "
        "s); CoM velocity change off J/M by %.3g m/s of %.3g\n",
        J.norm(), r.steps, free.steps, r.smallest_step, free.smallest_step, (dv - J / M).norm(),
        (J / M).norm());
  }
}

// A row at a phase's end carries that phase's contacts, and so the force of the push interval
// ending there: the walk's first release is at 0.8 s, and a push from then on is in the row after
// (0.801 s), felt by the single support, not in the double support's last row with its foot
// at zero load; every other row carries the force from its time on.
TEST(Pushes, AtAPhasesEndBelongToThePhaseAfter) {
  Scenario s = find_scenario("walk");
  const model::Vector2 f(-60.0, 0.0);
  s.settings.pushes = {{0.8, 0.1, f}, {1.0, 0.05, f}};
  const ScenarioRun run = run_scenario(s, test::table2());
  const auto row = [&](double t) {
    for (const Sample& x : run.sim.samples)
      if (std::abs(x.t - t) < 1e-9) return x;
    ADD_FAILURE() << t;
    return run.sim.samples.front();
  };
  EXPECT_EQ(row(0.8).phase, model::Phase::double_support);
  EXPECT_EQ(row(0.8).push, model::Vector2::Zero());
  EXPECT_EQ(row(0.801).push, f);
  EXPECT_EQ(row(0.9).push, model::Vector2::Zero());
  EXPECT_EQ(row(1.0).push, f);  // a push starting inside a phase: from its row on
  EXPECT_TRUE(find_check(physics_checks(run, test::table2()), "normal_force")->pass());
}

// Pushes whose sum is zero (a zero force; a force and its opposite) and pushes that sum to the same
// force (two that adjoin, one over both windows) give the same bytes.
TEST(Pushes, OfTheSameSumGiveTheSameBytes) {
  const auto csv = [](std::vector<Push> pushes) {
    Scenario s = find_scenario("walk");
    s.settings.pushes = std::move(pushes);
    return csv_text(run_scenario(s, test::table2()));
  };
  const model::Vector2 f(12.0, -3.0), zero = model::Vector2::Zero();
  const std::string unpushed = csv({});
  EXPECT_EQ(csv({{1.0, 0.1, zero}, {0.37, 2.0, zero}}), unpushed);
  EXPECT_EQ(csv({{1.0, 0.1, f}, {1.0, 0.1, -f}}), unpushed);
  const std::string whole = csv({{1.0, 0.5, f}});
  EXPECT_NE(whole, unpushed);
  EXPECT_EQ(csv({{1.0, 0.25, f}, {1.25, 0.25, f}}), whole);
}

}  // namespace
}  // namespace biped9::sim
