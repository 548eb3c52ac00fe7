// The walk's balance on its capture point (gait_phases.hpp: Balance::capture_point). On a
// pendulum ẍ = ω² (x − p) the hip's error e = x − x_ref has the divergent component
// ξ = e + ė/ω, and the controller's law ë = −k ω e − (ω + k) ė makes ξ̇ = −k ξ exactly, k = 2ω:
// after a push, ξ e^{k τ} is constant. With no error to act on (no push) the walk is the one
// played back; pushed, the centre of pressure stays on the sole where playback takes it off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/checks.hpp"
#include "sim/field_cases.hpp"
#include "sim/gait_file.hpp"
#include "sim/run.hpp"
#include "sim/scenario.hpp"
#include "sim/scenario_runs.hpp"

namespace biped9::sim {
namespace {

// The capture point's gain over ω (controller.cpp's kCaptureGain).
constexpr double kGainOverOmega = 2.0;
// ξ e^{k τ} against its value at the first sample, relative: ten times the integrator's relative
// tolerance (1e-10); 4e-11 measured.
constexpr double kDecayTolerance = 1e-9;
// The unpushed walk under both balances, m and rad: the plan's hip is tracked to ~1e-10 m, the
// gains act on that alone (3.7e-10 m measured).
constexpr double kSameWalk = 1e-8;

Scenario pushed_walk(double t, double duration, double fx, control::Balance balance) {
  Scenario s = find_scenario("walk");
  s.settings.pushes = {{t, duration, model::Vector2(fx, 0.0)}};
  s.walk.balance = balance;
  return s;
}

TEST(CapturePoint, ThePushsDivergentComponentDecaysAtTheGain) {
  // 0.5 N s forward early in the second single support (0.8 – 1.4 s, plan phase 2).
  const ScenarioRun run =
      run_scenario(pushed_walk(0.9, 0.05, 10.0, control::Balance::capture_point), test::table2());
  ASSERT_TRUE(run.sim.failure.empty()) << run.sim.failure;
  const control::GaitPhase& ph = run.plan->phases.at(2);
  ASSERT_EQ(ph.balance, control::Balance::capture_point);
  const double w = ph.omega, k = kGainOverOmega * w, t_entry = 0.8;
  double t1 = 0.0, xi1 = 0.0, worst = 0.0;
  for (const Sample& s : run.sim.samples) {
    if (s.t < 0.96 || s.t > 1.35) continue;
    const control::Ref ref = ph.hip_x(s.t - t_entry);
    const double xi = (s.q(0) - ref.p) + (s.qd(0) - ref.v) / w;
    if (t1 == 0.0) {
      t1 = s.t;
      xi1 = xi;
      ASSERT_GT(std::abs(xi1), 1e-4);  // the push left an error to decay
      continue;
    }
    worst = std::max(worst, std::abs(xi * std::exp(k * (s.t - t1)) / xi1 - 1.0));
  }
  std::printf("ξ = %.3e m at %.3f s; ξ e^{kτ} constant to %.2e\n", xi1, t1, worst);
  EXPECT_LT(worst, kDecayTolerance);
}

TEST(CapturePoint, LeavesTheUnpushedWalkAsPlayedBack) {
  Scenario played = find_scenario("walk");
  played.walk.balance = control::Balance::playback;
  const SimResult a = run_scenario(played, test::table2()).sim;
  const SimResult& b = test::scenario_run("walk").sim;
  ASSERT_EQ(a.samples.size(), b.samples.size());
  double gap = 0.0;
  for (std::size_t i = 0; i < a.samples.size(); ++i)
    gap = std::max(gap, (a.samples[i].q - b.samples[i].q).cwiseAbs().maxCoeff());
  EXPECT_LT(gap, kSameWalk);
}

// A 6 N s push (60 N for 0.1 s) forward in mid-step: played back, the hip is pulled back onto
// its plan by a centre of pressure 20 N m off the front of the sole; balanced, it stays on it.
TEST(CapturePoint, HoldsAPushedCentreOfPressureOnTheSole) {
  const auto cop = [](control::Balance balance) {
    const ScenarioRun run = run_scenario(pushed_walk(1.0, 0.1, 60.0, balance), test::table2());
    return *find_check(physics_checks(run, test::table2()), "centre_of_pressure");
  };
  const Check played = cop(control::Balance::playback),
              balanced = cop(control::Balance::capture_point);
  std::printf("centre of pressure off the sole: played back %.3g N m, balanced %.3g N m\n",
              played.value, balanced.value);
  EXPECT_FALSE(played.pass());
  EXPECT_TRUE(balanced.pass());
}

// 6 N s forward or back at the start of a single support or of a double support: every check
// passes (the pushes in mid-step disturb the swing foot's tracking, whose early heel strike
// pulls the rear foot at touchdown: not among these).
TEST(CapturePoint, RecoversFromPushesAtTheStepsEdges) {
  for (const double t : {1.0 - 0.4, 1.6, 2.2, 2.4})
    for (const double fx : {60.0, -60.0}) {
      const ScenarioRun run =
          run_scenario(pushed_walk(t, 0.1, fx, control::Balance::capture_point), test::table2());
      for (const Check& c : physics_checks(run, test::table2()))
        EXPECT_TRUE(c.pass()) << fx << " N at " << t << " s: " << failure_message(c);
    }
}

// "balance": the walk's default capture_point, a gait file's playback; written by --print-phases
// and read back; an unknown value, or the key on another kind, refused by name.
TEST(CapturePoint, IsAWalksOrAGaitFilesBalanceByName) {
  EXPECT_EQ(load_scenario_text(R"({"kind": "walk"})", "w.json").walk.balance,
            control::Balance::capture_point);
  EXPECT_EQ(load_scenario_text(R"({"kind": "walk", "balance": "playback"})", "w.json").walk.balance,
            control::Balance::playback);
  const nlohmann::ordered_json printed = gait_file_json(find_scenario("walk"), test::table2());
  EXPECT_EQ(printed.at("balance"), "capture_point");
  EXPECT_EQ(load_scenario_text(printed.dump(), "g.json").gait.balance,
            control::Balance::capture_point);
  nlohmann::ordered_json unstated = printed;
  unstated.erase("balance");
  EXPECT_EQ(load_scenario_text(unstated.dump(), "g.json").gait.balance, control::Balance::playback);
  test::expect_texts_refused(
      {{R"({"kind": "walk", "balance": "pd"})",
        "w.json: balance: \"pd\": expected one of playback, capture_point"},
       {R"({"kind": "step", "balance": "playback"})", "w.json: balance: unknown key"}},
      [](const char* text) { load_scenario_text(text, "w.json"); });
}

}  // namespace
}  // namespace biped9::sim
