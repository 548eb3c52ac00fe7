// Gaits as data: the built-in gaits as phase files run to the same bytes; a phase file's fields
// are read with their ranges and its sequence compiled or refused by name (docs/files.md "Gait
// files").
#include <gtest/gtest.h>

#include <cmath>

#include "io/input_error.hpp"
#include "scenario_runs.hpp"
#include "sim/checks.hpp"
#include "sim/gait_file.hpp"

namespace biped9::sim {
namespace {

using test::scenario_run;
using test::table2;

// Each built-in gait, written as a gait file from its generator's phases and read back, runs
// to the same CSV bytes as the built-in.
TEST(GaitFile, EachBuiltInGaitAsPhasesRunsToTheSameBytes) {
  for (const char* name : {"step", "walk", "jump", "slope", "stairs"}) {
    const std::string text = gait_file_json(find_scenario(name), table2()).dump(2);
    const Scenario phases = load_scenario_text(text, std::string(name) + "-phases.json");
    EXPECT_EQ(phases.kind, ScenarioKind::gait);
    const ScenarioRun run = run_scenario(phases, table2());
    EXPECT_EQ(run.plan->phases.size(), scenario_run(name).plan->phases.size()) << name;
    EXPECT_TRUE(csv_text(run) == csv_text(scenario_run(name))) << name;
    for (const Check& c : physics_checks(run, table2()))
      EXPECT_TRUE(c.pass()) << name << ": " << c.name << ": " << failure_message(c);
  }
}

// The walk's phases: a single support on each leg in turn with its pendulum, a double support
// between steps, the last coming to rest; the ends follow from the supports.
TEST(GaitFile, WalkPhasesAndTheirEnds) {
  const control::GaitSpec spec = gait_phases(find_scenario("walk"), table2());
  ASSERT_EQ(spec.phases.size(), 12u);
  EXPECT_EQ(spec.phases[0].support, model::Phase::single1);
  EXPECT_EQ(spec.phases[2].support, model::Phase::single2);
  EXPECT_EQ(spec.phases[1].support, model::Phase::double_support);
  EXPECT_EQ(spec.phases[1].toes, (std::array{0.0, 0.5}));
  EXPECT_EQ(*spec.phases[2].swing_to, 1.0);
  EXPECT_EQ(spec.hip_advance, 3.0);
  const control::GaitPlan& plan = *scenario_run("walk").plan;
  EXPECT_EQ(plan.phases[0].end, control::PhaseEnd::touchdown);
  EXPECT_EQ(plan.phases[1].end, control::PhaseEnd::release);
  EXPECT_TRUE(plan.phases[1].release.foot1 && !plan.phases[1].release.foot2);
  EXPECT_EQ(plan.phases[11].end, control::PhaseEnd::time);
  // The double support joins the pendulums: the hip's x, speed and acceleration continuous
  // (the pendulum's closed form against its evaluation, to rounding).
  for (int i : {0, 2}) {
    const double T = plan.phases[i].duration;
    const control::Ref a = plan.phases[i].hip_x(T), b = plan.phases[i + 1].hip_x(0);
    EXPECT_NEAR(a.p, b.p, 1e-12);
    EXPECT_NEAR(a.v, b.v, 1e-12);
    EXPECT_NEAR(a.a, b.a, 1e-11);
  }
  const control::GaitPlan jump = *scenario_run("jump").plan;
  EXPECT_EQ(jump.phases[1].end, control::PhaseEnd::liftoff);
  EXPECT_TRUE(jump.phases[1].regulate_L);
  EXPECT_EQ(jump.phases[2].end, control::PhaseEnd::touchdown);
}

// The message of a gait file refused, "" when it is not.
std::string refusal(const std::string& text) {
  try {
    plan_of(load_scenario_text(text, "g.json"), table2());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string gait(const std::string& phases) {
  return R"({"kind": "gait", "phases": [)" + phases + "]}";
}

const std::string kStep =
    R"({"support": "leg1", "duration": 0.7, "toes": [0, -0.5], "hip_height": 1.05,
        "hip_travel": 0.5, "swing_to": 0.5, "clearance": 0.05, "touchdown_speed": 0.05})";

TEST(GaitFile, BadPhasesAreRefusedByName) {
  EXPECT_EQ(refusal(gait(kStep)), "");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {gait(R"({"support": "legs", "duration": 1})"),
       "g.json: phases[0].support: \"legs\": expected one of leg1, leg2, both, none"},
      {gait(kStep + R"(, {"support": "both", "duration": -1, "toes": [0, 0.5]})"),
       "g.json: phases[1].duration: (both) must be from 1e-06 to 100 s (got -1)"},
      {gait(kStep + R"(, {"support": "both", "duration": 0, "toes": [0, 0.5]})"),
       "g.json: phases[1].duration: (both) must be from 1e-06 to 100 s (got 0)"},
      {gait(kStep + R"(, {"support": "both", "duration": 0.5, "toes": [0, 0.5], "tuck": 1})"),
       "g.json: phases[1].tuck: does not apply to a phase on support both"},
      {gait(kStep + R"(, {"support": "both", "duration": 0.5, "toes": [0, 0.5],
                          "tuck_speed": 1})"),
       "g.json: phases[1].tuck_speed: does not apply to a phase on support both"},
      {gait(kStep + R"(, {"support": "none", "duration": 0.1, "tuck_time": 0.1,
                          "tuck_speed": 200})"),
       "g.json: phases[1].tuck_speed: must be from -100.0 to 100.0 (got 200.0)"},
      {gait(kStep + R"(, {"support": "both", "duration": 0.5, "toes": [0, 0.5]})"),
       "g.json: phases[1].com_x: (both) a double support needs com_x, rest_x or com_rest, unless "
       "it "
       "leads into a single support with hip_travel"},
      {gait(kStep + R"(, {"support": "leg2", "duration": 0.5, "toes": [0, 0.5]})"),
       "g.json: phases[1].support: (leg2) leg2 after leg1: a single support ends when its swing "
       "foot "
       "lands, in double support (both)"},
      {gait(R"({"support": "none", "duration": 0.3, "tuck": 0.1, "tuck_time": 0.1})"),
       "g.json: phases[0].support: (none) a gait starts on the ground (leg1, leg2 or both), not in "
       "flight"},
      {gait(kStep + R"(, {"support": "both", "duration": 0.5, "toes": [0, 0.5], "rest_x": 0.3})"),
       "g.json: phases[1].rest_time: (both) required with rest_x: above 0, at most the phase's "
       "duration"},
      {gait(kStep + R"(, {"support": "both", "duration": 0.5, "toes": [0, 0.5], "rest_x": 0.3,
                          "com_x": [0, 0]})"),
       "g.json: phases[1].rest_x: not with com_x: one hip x target"},
      {gait(kStep + R"(, {"support": "both", "duration": 0.5, "toes": [0, 0.5], "rest_y": 1})"),
       "g.json: phases[1].rest_y: goes with com_rest, which this phase does not set"},
      {gait(R"({"support": "leg1", "duration": 0.7, "toes": [0, -0.5], "hip_height": 1.05,
                "hip_travel": 0.5, "clearance": 0.05, "touchdown_speed": 0.05})"),
       "g.json: phases[0].swing_to: (leg1) required in single support: where the swing toe lands"},
      {gait(R"({"support": "leg1", "duration": 0.7, "toes": [0, 2000], "hip_height": 1.05,
                "hip_travel": 0.5, "swing_to": 0.5, "touchdown_speed": 0.05})"),
       "g.json: phases[0].toes: each value must be within ±1000.0 (got 2000.0)"},
      {R"({"kind": "gait", "phases": []})", "g.json: phases: must hold at least one phase"},
  };
  for (const auto& [text, message] : cases) EXPECT_EQ(refusal(text), message) << text;
  // Out of the legs' reach: the phase and the field named, the swing's start its toe, its way
  // to the end swing_to.
  const std::string far = R"({"support": "leg1", "duration": 0.7, "toes": [0, -0.9],
      "hip_height": 1.05, "hip_travel": 0.5, "swing_to": 0.9, "touchdown_speed": 0.05})";
  EXPECT_EQ(refusal(gait(far)).rfind(
                "g.json: phases[0].toes: (leg1) the plan is unreachable: at t = 0 s", 0),
            0u)
      << refusal(gait(far));
  const std::string beyond = R"({"support": "leg1", "duration": 0.7, "toes": [0, -0.5],
      "hip_height": 1.05, "hip_travel": 0.5, "swing_to": 2.5, "touchdown_speed": 0.05})";
  EXPECT_EQ(refusal(gait(beyond))
                .rfind("g.json: phases[0].swing_to: (leg1) the plan is unreachable: "
                       "at t = ",
                       0),
            0u)
      << refusal(gait(beyond));
}

// A plan of at most 100 s (its phases' sum within rounding of it) is accepted; a longer one is
// refused with its length, more than 100 s.
TEST(GaitFile, APlanOfOneHundredSecondsIsAcceptedALongerOneRefused) {
  const auto stand = [](double t) {
    char text[160];
    std::snprintf(text, sizeof text,
                  R"({"support": "both", "duration": %.17g, "toes": [0.15, 0.15], "com_x": [0, 0],
                      "hip_y": [1, 1]})",
                  t);
    return std::string(text);
  };
  // Six phases of 2.22 s and one of 86.68 s sum to 100.00000000000001 s in doubles.
  std::string phases = stand(2.22);
  double sum = 2.22;
  for (int k = 0; k < 5; ++k, sum += 2.22) phases += ", " + stand(2.22);
  ASSERT_GT(sum + 86.68, 100.0);
  EXPECT_EQ(refusal(gait(phases + ", " + stand(86.68))), "");
  EXPECT_EQ(refusal(gait(stand(50) + ", " + stand(50.5))),
            "g.json: the plan lasts 100.5 s, more than 100 s (set a shorter duration)");
}

// assets/scenarios/mixed.json: walks 2 steps, runs 4 strides (the run's scissor, at 0.5 m/s),
// walks 2 steps, jumps and stands, all in the phase format. Its plan follows the file; the run
// completes, every phase ending as planned, its impacts plastic, and every check passes.
TEST(GaitFile, MixedWalksRunsWalksAndJumps) {
  const Scenario s = find_scenario(std::string(BIPED9_ASSETS) + "/scenarios/mixed.json");
  const ScenarioRun run = run_scenario(s, table2());
  std::string supports;
  for (const control::GaitPhase& ph : run.plan->phases) supports += model::phase_name(ph.phase)[0];
  EXPECT_EQ(supports, "sdsddsfsfsfsfdsdsdddfd");
  EXPECT_EQ(run.plan->phases[5].end, control::PhaseEnd::liftoff);  // the first stance
  EXPECT_TRUE(run.plan->phases[5].from_state && run.plan->phases[5].cop_limited);
  EXPECT_TRUE(run.plan->phases[12].lands.foot1 && run.plan->phases[12].lands.foot2);
  EXPECT_EQ(run.sim.failure, "");
  EXPECT_EQ(run.sim.phases_ended, 22);
  int flights = 0;
  for (const Transition& t : run.sim.transitions) {
    flights += t.to == model::Phase::flight;
    if (!t.impact) continue;
    EXPECT_LT(t.residual, 1e-10) << t.t;
    EXPECT_LE(t.kinetic_after, t.kinetic_before) << t.t;
  }
  const std::vector<Check> checks = physics_checks(run, table2());
  for (const Check& c : checks) {
    std::printf("mixed: %s: %s (%s)\n", c.name.c_str(), value_text(c).c_str(),
                condition_text(c).c_str());
    EXPECT_TRUE(c.pass()) << c.name << ": " << failure_message(c);
  }
  std::printf("mixed: %d of %zu phases ended, %d flights, ended at %.4f s%s%s\n",
              run.sim.phases_ended, run.plan->phases.size(), flights, run.sim.end_time,
              run.sim.failure.empty() ? "" : ": ", run.sim.failure.c_str());
}

}  // namespace
}  // namespace biped9::sim
