// Pushes on the torso's CoM (sim::Push): in flight the push changes H q̈ by exactly J_cmᵀ f,
// whose power J_cmᵀ f · q̇ is f · ṗ_cm (the CoM's velocity); only pushes active at t count;
// the scenario field is read and refused by name; a push the controller cannot reject ends the
// run by name.
#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "sim/hybrid_system.hpp"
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
  with.eval(0.6, x, a);
  without.eval(0.6, x, b);
  const model::VectorQ Q = a.d.H * (a.fd.qdd - b.fd.qdd);
  const model::Vector2 f(120.0, -35.0), r = a.d.torso_cm - a.d.q.head<2>();
  EXPECT_NEAR(Q(0), f.x(), 1e-9);
  EXPECT_NEAR(Q(1), f.y(), 1e-9);
  EXPECT_NEAR(Q(2), r.x() * f.y() - r.y() * f.x(), 1e-9);
  EXPECT_LT(Q.tail<6>().cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(Q.dot(a.d.qd), f.dot(a.d.torso_cm_v), 1e-9);
  EXPECT_EQ(with.sample(0.6, a).push, f);
  with.eval(0.7, x, a);  // the push has ended (t < t0 + duration)
  EXPECT_EQ(a.push, model::Vector2::Zero());
  with.eval(0.49, x, a);
  EXPECT_EQ(a.push, model::Vector2::Zero());
}

TEST(Pushes, AreReadFromAGaitScenarioAndRefusedByName) {
  const Scenario s = load_scenario_text(
      R"({"kind": "walk", "pushes": [{"t": 1, "duration": 0.1, "force": [50, -5]}]})", "w.json");
  ASSERT_EQ(s.settings.pushes.size(), 1u);
  EXPECT_EQ(s.settings.pushes[0].force, model::Vector2(50, -5));
  const std::pair<const char*, const char*> bad[] = {
      {R"({"kind": "walk", "pushes": [{"t": 1, "duration": 0, "force": [1, 0]}]})",
       "w.json: pushes[0].duration: must be above 0 and at most 100.0 (got 0.0)"},
      {R"({"kind": "walk", "pushes": [{"t": -1, "duration": 1, "force": [1, 0]}]})",
       "w.json: pushes[0].t: must be from 0.0 to 100.0"},
      {R"({"kind": "walk", "pushes": [{"t": 1, "duration": 1, "force": [1]}]})",
       "w.json: pushes[0].force: must be an array of 2 numbers"},
      {R"({"kind": "walk", "pushes": [{"t": 1, "duration": 1, "force": [1, 0], "at": 2}]})",
       "w.json: pushes[0].at: unknown key"},
      {R"({"kind": "walk", "pushes": {"t": 1}})",
       "w.json: pushes: must be an array of at most 100"},
      {R"({"kind": "flight", "pushes": []})", "w.json: pushes: unknown key"}};
  for (const auto& [text, message] : bad) {
    try {
      load_scenario_text(text, "w.json");
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

// A step pushed forward lands its swing foot's heel first (its toe still above the ground): the
// model holds a foot by its toe only, so the run stops there and says so, just before the planned
// touchdown at 0.7 s.
TEST(Pushes, AStepPushedForwardStopsWhereItsHeelLandsFirst) {
  const Scenario s = load_scenario_text(
      R"({"kind": "step", "pushes": [{"t": 0.3, "duration": 0.2, "force": [5, 0]}]})", "s.json");
  const ScenarioRun run = run_scenario(s, model::Robot::table2());
  EXPECT_EQ(run.sim.failure.rfind("foot 2's heel reached the ground before its toe", 0), 0u)
      << run.sim.failure;
  ASSERT_FALSE(run.sim.samples.empty());
  EXPECT_GT(run.sim.samples.back().t, 0.69);
  EXPECT_LT(run.sim.samples.back().t, 0.7);
}

}  // namespace
}  // namespace biped9::sim
