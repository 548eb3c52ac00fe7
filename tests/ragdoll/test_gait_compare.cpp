// The closed-loop comparisons: the simulator's run replayed as the model side hands over its
// transitions the way the simulator wrote its samples; the gait controller on the model's own
// states gives the simulator's torques back; every Box2D step is h, a switch applied at the
// nearest step boundary; the step and walks of any length and timing meet their thresholds; and
// every touchdown weld of the walk delivers the model's impact impulse.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "comparison_support.hpp"
#include "model/phase.hpp"
#include "ragdoll/scenarios.hpp"
#include "ragdoll/sim_replay.hpp"

namespace biped9::ragdoll {
namespace {

using test::kRobot;
using test::metric;

Comparison run_gait(const GaitComparison& g, const RagdollSettings& settings = {}) {
  SimReplay model(g.run, g.setup.sample_dt(), simulator_summary(g.settings));
  return run_comparison(kRobot, g.setup, model, settings);
}

sim::Sample sample_at(double t, model::Phase phase) {
  sim::Sample s{};
  s.t = t;
  s.phase = phase;
  s.q = VectorQ::Constant(t);
  s.qd = VectorQ::Zero();
  s.F_c = model::VectorC::Zero();
  return s;
}

// A transition 1e-13 s before a sample time: the simulator still wrote that sample in the old
// phase, so the switch belongs to the next interval; a repeated sample time keeps the first.
TEST(SimReplay, HandsOverTransitionsAsTheSimulatorWroteTheSamples) {
  using model::Phase;
  sim::SimResult r;
  r.samples = {sample_at(0.0, Phase::single1),         sample_at(1e-3, Phase::single1),
               sample_at(2e-3, Phase::double_support), sample_at(3e-3, Phase::double_support),
               sample_at(3e-3, Phase::single2),        sample_at(4e-3, Phase::single2)};
  sim::Transition td{.t = 1.5e-3,
                     .from = Phase::single1,
                     .to = Phase::double_support,
                     .cause = "touchdown",
                     .plan_index = 1,
                     .impact = true};
  td.impulse(4) = 0.63;
  const sim::Transition rel{.t = 3e-3 - 1e-13,
                            .from = Phase::double_support,
                            .to = Phase::single2,
                            .cause = "release",
                            .plan_index = 2};
  r.transitions = {td, rel};
  SimReplay replay(r, 1e-3, "test");
  EXPECT_EQ(replay.start().contacts, (Contacts{true, false}));
  EXPECT_TRUE(replay.advance(1e-3).switches.empty());
  const Interval second = replay.advance(2e-3);
  ASSERT_EQ(second.switches.size(), 1u);
  EXPECT_EQ(second.switches[0].t, 1.5e-3);
  EXPECT_EQ(second.switches[0].contacts, (Contacts{true, true}));
  EXPECT_EQ(second.switches[0].plan_index, 1);
  EXPECT_TRUE(second.switches[0].impact);
  EXPECT_EQ(second.switches[0].impulse(4), 0.63);
  const Interval third = replay.advance(3e-3);
  EXPECT_TRUE(third.switches.empty());
  EXPECT_EQ(third.end.contacts, (Contacts{true, true}));
  const Interval fourth = replay.advance(4e-3);
  ASSERT_EQ(fourth.switches.size(), 1u);
  EXPECT_EQ(fourth.switches[0].t, 3e-3 - 1e-13);
  EXPECT_EQ(fourth.switches[0].contacts, (Contacts{false, true}));
  EXPECT_EQ(fourth.end.q(0), 4e-3);
  EXPECT_THROW(replay.advance(5e-3), std::out_of_range);
}

// The ragdoll's controller, fed the model's own states and the transitions by the same rule,
// computes the simulator's torques: only the model's drift correction γ (of its ~1e-12 m drift)
// separates the two. The stop, which restarts the hip's x from its state at entry, is entered
// here from the sample after the switch (up to 1 ms late) and is left out.
TEST(GaitControl, OnTheModelsStatesGivesTheSimulatorsTorques) {
  const GaitComparison g = gait_comparison(kRobot, sim::find_scenario("walk"));
  ASSERT_TRUE(g.run.failure.empty()) << g.run.failure;
  GaitControl control(kRobot, g.plan);
  control.start(g.run.samples[0].q, g.run.samples[0].qd);
  std::size_t next = 0, entered = 0, index = 0;
  double worst = 0.0;
  for (const sim::Sample& s : g.run.samples) {
    for (; next < g.run.transitions.size() && g.run.transitions[next].t + 1e-12 < s.t; ++next) {
      const sim::Transition& tr = g.run.transitions[next];
      control.on_switch({tr.t, model::contacts_of(tr.to), tr.plan_index, tr.impact, tr.impulse},
                        s.q, s.qd);
      entered += tr.plan_index >= 0 ? 1 : 0;
      if (tr.plan_index >= 0) index = std::size_t(tr.plan_index);
    }
    if (g.plan.phases[index].hip_x_restart > 0) continue;
    worst = std::max(worst, (control.torques(s.t, s.q, s.qd) - s.tau).cwiseAbs().maxCoeff());
  }
  EXPECT_EQ(entered, g.plan.phases.size() - 1);
  EXPECT_LT(worst, 1e-7);
}

// A model side whose contacts switch once, at `t_switch`, and a controller that logs its calls.
class OneSwitch : public ModelSide {
 public:
  explicit OneSwitch(double t_switch) : t_switch_(t_switch) {}
  SideSample start() override { return sample(); }
  Interval advance(double t) override {
    Interval out{sample(), {}};
    if (t_ <= t_switch_ && t_switch_ < t) out.switches.push_back({t_switch_, {true, false}, 1});
    t_ = t;
    return out;
  }
  std::string integrator() const override { return "none"; }

 private:
  SideSample sample() const { return {VectorQ::Zero(), VectorQ::Zero(), VectorC::Zero(), {}}; }
  double t_switch_, t_ = 0.0;
};

class Logger : public RagdollController {
 public:
  void start(const VectorQ&, const VectorQ&) override {}
  model::Vector6 torques(double t, const VectorQ&, const VectorQ&) override {
    calls.push_back(t);
    return model::Vector6::Zero();
  }
  void on_switch(const ContactSwitch& s, const VectorQ&, const VectorQ&) override {
    switched_at.push_back(s.t);
  }
  std::vector<double> calls, switched_at;
};

Comparison run_one_switch(double t_switch, Logger& log) {
  ScheduledComparison s =
      flight_comparison(kRobot, flight_default_q0(), flight_default_qd0(), 3e-3);
  s.setup.controller = std::shared_ptr<Logger>(&log, [](Logger*) {});
  OneSwitch model(t_switch);
  return run_comparison(kRobot, s.setup, model, {});
}

TEST(Compare, SwitchBoundaryIsTheNearestStepBoundary) {
  const double t0 = 1e-3, h = 1e-3 / 20;
  EXPECT_EQ(switch_boundary(t0, h, 20, t0 + 7 * h), 7);
  EXPECT_EQ(switch_boundary(t0, h, 20, t0 + 7 * h + 1e-15), 7);
  EXPECT_EQ(switch_boundary(t0, h, 20, t0 + 7 * h + 1e-11), 7);
  EXPECT_EQ(switch_boundary(t0, h, 20, t0 + 7 * h + 1e-9 * h), 7);
  EXPECT_EQ(switch_boundary(t0, h, 20, t0 + 7 * h + 0.49 * h), 7);
  EXPECT_EQ(switch_boundary(t0, h, 20, t0 + 7 * h + 0.51 * h), 8);
  EXPECT_EQ(switch_boundary(t0, h, 20, t0 + 8 * h - 1e-12), 8);
  EXPECT_EQ(switch_boundary(t0, h, 20, 2e-3 - 1e-12), 20);
  EXPECT_EQ(switch_boundary(t0, h, 20, t0 - 1e-13), 0);
  EXPECT_EQ(switch_boundary(t0, h, 20, 5.0), 20);
  EXPECT_EQ(switch_boundary(t0, h, 20, std::nan("")), 0);
}

// Every Box2D step is h, whatever the switch's time: 0, 1e-15 s, 1e-11 s and 1e-9 h past a step
// boundary it is applied at that boundary, the run bit for bit the one with the switch on it;
// h / 2 and h − 1e-12 s past it, at the next boundary. The controller is told the model's time,
// and the weld's first step carries the same force (a sliver of a step gave 1e10 N).
TEST(Compare, EveryStepIsHWhereverTheSwitchFalls) {
  const double h = 1e-3 / 20, boundary = 1.0e-3 + 7 * h;
  Logger on_log;
  const Comparison on = run_one_switch(boundary, on_log);
  ASSERT_EQ(on.welds.size(), 1u);
  const double fy = on.welds[0].first_step_fy;
  EXPECT_GT(std::abs(fy), 1e3);
  for (const double offset : {0.0, 1e-15, 1e-11, 1e-9 * h, 0.5 * h, h - 1e-12}) {
    Logger log;
    const double t_s = boundary + offset;
    const Comparison c = run_one_switch(t_s, log);
    EXPECT_EQ(c.ragdoll_steps, 60) << offset;
    ASSERT_EQ(log.calls.size(), 60u) << offset;
    for (std::size_t k = 1; k < log.calls.size(); ++k)
      EXPECT_NEAR(log.calls[k] - log.calls[k - 1], h, 1e-15) << offset << " step " << k;
    EXPECT_EQ(log.switched_at, std::vector<double>{t_s}) << offset;
    ASSERT_EQ(c.applied_at.size(), 1u);
    const double expected = offset < 0.4 * h ? boundary : boundary + h;
    EXPECT_NEAR(c.applied_at[0], expected, 1e-18) << offset;
    EXPECT_LE(c.max_switch_shift, 0.5 * h * (1 + 1e-9)) << offset;
    EXPECT_EQ(c.max_switch_shift, std::abs(c.applied_at[0] - t_s)) << offset;
    ASSERT_EQ(c.welds.size(), 1u);
    EXPECT_EQ(c.welds[0].t, c.applied_at[0]);
    EXPECT_NEAR(c.welds[0].first_step_fy, fy, 0.05 * std::abs(fy)) << offset;
    for (std::size_t i = 0; i < c.rows.size() && offset < 0.4 * h; ++i) {
      EXPECT_EQ(c.rows[i].ragdoll.q, on.rows[i].ragdoll.q) << offset << " row " << i;
      EXPECT_EQ(c.rows[i].ragdoll.F_c, on.rows[i].ragdoll.F_c) << offset << " row " << i;
    }
    for (const Row& r : c.rows) EXPECT_FALSE(r.wrench_before_switch) << offset;
  }
}

// At a sample time: a switch 1e-12 s before it is applied after the interval's last step (its row
// flagged wrench_before_switch), one 1e-11 s after it before the next interval's first step.
TEST(Compare, ASwitchAtASampleTimeIsAppliedBetweenTheIntervals) {
  for (const double offset : {-1e-12, 1e-11}) {
    Logger log;
    const Comparison c = run_one_switch(2e-3 + offset, log);
    EXPECT_EQ(c.ragdoll_steps, 60);
    ASSERT_EQ(c.applied_at.size(), 1u);
    EXPECT_EQ(c.applied_at[0], 2e-3);
    EXPECT_EQ(c.rows[2].wrench_before_switch, offset < 0) << offset;
    EXPECT_FALSE(c.rows[3].wrench_before_switch);
    EXPECT_EQ(log.calls[40], 2e-3);
  }
}

TEST(GaitCompare, StepMeetsItsThresholds) {
  const GaitComparison g = gait_comparison(kRobot, sim::find_scenario("step"));
  ASSERT_TRUE(g.run.failure.empty()) << g.run.failure;
  const Comparison c = run_gait(g);
  EXPECT_EQ(c.rows.size(), g.run.samples.size());
  for (const Metric& m : c.metrics) {
    EXPECT_TRUE(m.applicable()) << m.name;
    EXPECT_LE(m.value, m.threshold) << m.name;
  }
  EXPECT_EQ(metric(c, "wrench_force_rms").samples, long(c.rows.size()) - 1);
  EXPECT_EQ(c.clamped_steps, 0);
  EXPECT_TRUE(c.pass());
}

// Each touchdown: the weld's impulse beyond the regular force is the model's plastic-impact
// impulse to 1 % (Box2D spreads it over a few steps, in float32), and it has settled within the
// watch window. The rows left out of the wrench metrics are those right after a switch.
// With a toe arriving at 0.5 m/s, so that the landing foot's impulse (m ω_td L3 / 2 =
// 0.375 N s) stands well above the resolution of the weld's bookkeeping; the default walk's
// 0.05 m/s gives 0.0375 N s, of the order of that resolution (~1e-3 N s).
TEST(GaitCompare, WalkTouchdownsDeliverTheModelsImpulse) {
  sim::Scenario walk = sim::find_scenario("walk");
  walk.walk.touchdown_speed = 0.5;
  const GaitComparison g = gait_comparison(kRobot, walk);
  ASSERT_TRUE(g.run.failure.empty()) << g.run.failure;
  const Comparison c = run_gait(g);
  EXPECT_TRUE(c.pass());
  const long touchdowns = std::count_if(g.run.transitions.begin(), g.run.transitions.end(),
                                        [](const sim::Transition& tr) { return tr.impact; });
  EXPECT_EQ(touchdowns, 6);
  long watched = 0;
  for (const WeldTransient& w : c.welds) {
    if (w.model_impulse == 0.0) continue;
    ++watched;
    EXPECT_NEAR(w.impulse, w.model_impulse, 0.01 * w.model_impulse) << w.t;
    EXPECT_LT(w.settle_time, 0.5 * kWeldWindow) << w.t;
  }
  EXPECT_EQ(watched, touchdowns);
  // The rows left out: those at which a switch of the interval ending there was applied.
  for (const Row& r : c.rows) {
    bool switched = false;
    for (std::size_t i = 0; i < c.switches.size(); ++i)
      switched = switched || (c.applied_at[i] == r.t && c.switches[i].t < r.t - 1e-12);
    EXPECT_EQ(r.wrench_before_switch, switched) << r.t;
  }
  EXPECT_LE(c.max_switch_shift, 0.5 * c.time_step);
}

// Longer walks and other timings, which put the transitions anywhere relative to the Box2D steps
// (each touchdown a little further from a sample time, or between two steps), meet the default
// walk's thresholds, every step of h.
struct OtherWalk {
  const char* name;  // the test's name
  const char* text;  // the scenario file
};

class OtherWalks : public ::testing::TestWithParam<OtherWalk> {};

TEST_P(OtherWalks, MeetTheDefaultWalksThresholds) {
  const GaitComparison g =
      gait_comparison(kRobot, sim::load_scenario_text(GetParam().text, "walk.json"));
  ASSERT_TRUE(g.run.failure.empty()) << g.run.failure;
  const Comparison c = run_gait(g);
  const Thresholds goal = default_thresholds(kRobot);
  EXPECT_LE(metric(c, "com_position_max").value, goal.com_position);
  EXPECT_LE(metric(c, "angle_max").value, goal.angle);
  EXPECT_LE(metric(c, "wrench_force_rms").value, goal.wrench_force_rms);
  EXPECT_LE(metric(c, "wrench_moment_rms").value, goal.wrench_moment_rms);
  EXPECT_LE(metric(c, "joint_drift_max").value, goal.joint_drift);
  EXPECT_GT(metric(c, "wrench_force_rms").samples, 1000);
  EXPECT_TRUE(c.pass());
  // However far the walk goes (Box2D's origin follows the robot; with float32 positions in Σ0
  // the 20-step walk's CoM gap was 2.3e-4 m): all of them measure 1e-5 to 3.1e-5 m.
  EXPECT_LT(metric(c, "com_position_max").value, 5e-5);
  EXPECT_EQ(c.ragdoll_steps, 20 * (long(c.rows.size()) - 1));
  EXPECT_LE(c.max_switch_shift, 0.5 * c.time_step);
  for (const WeldTransient& w : c.welds)
    EXPECT_LT(std::abs(w.first_step_fy), 1e5) << "weld at " << w.t;
}

// One test per walk, so that ctest runs them side by side.
INSTANTIATE_TEST_SUITE_P(
    GaitCompare, OtherWalks,
    ::testing::Values(
        OtherWalk{"steps7", R"({"kind": "walk", "steps": 7})"},
        OtherWalk{"steps8", R"({"kind": "walk", "steps": 8})"},
        OtherWalk{"steps20", R"({"kind": "walk", "steps": 20})"},
        OtherWalk{"short_steps", R"({"kind": "walk", "step_length": 0.2})"},
        OtherWalk{"longer_single_support", R"({"kind": "walk", "single_support": 0.4})"},
        OtherWalk{"off_grid_timing",
                  R"({"kind": "walk", "single_support": 0.40037, "double_support": 0.10013})"}),
    [](const ::testing::TestParamInfo<OtherWalk>& info) { return std::string(info.param.name); });

// A pushed walk (15 N forward for 0.1 s in the first double support, then 15 N backward, 10 N
// up in the third; pushed in a single support, the swing heel lands under the ground before
// its toe and the run stops there, sim::kFootBelowGround): the
// ragdoll is pushed as the model is, so the two agree within the walk's thresholds (CoM gap
// 7.0e-5 m measured); left unpushed, the same ragdoll misses the CoM by far more (over 4 times) —
// the push itself, which is what the comparison measured before the ragdoll was pushed. A push
// of the wrong sign or size would give a gap of the unpushed one's order or above.
TEST(GaitCompare, APushedWalkIsPushedOnBothSides) {
  const GaitComparison g =
      gait_comparison(kRobot, sim::load_scenario_text(R"({"kind": "walk", "pushes": [
        {"t": 0.65, "duration": 0.1, "force": [15, 0]},
        {"t": 2.25, "duration": 0.1, "force": [-15, 10]}]})",
                                                      "walk.json"));
  ASSERT_TRUE(g.run.failure.empty()) << g.run.failure;
  ASSERT_EQ(g.setup.pushes.size(), 2u);
  const Comparison c = run_gait(g);
  EXPECT_TRUE(c.pass());
  const double pushed = metric(c, "com_position_max").value;
  EXPECT_LE(pushed, default_thresholds(kRobot).com_position);
  GaitComparison unpushed = g;
  unpushed.setup.pushes.clear();
  EXPECT_GT(metric(run_gait(unpushed), "com_position_max").value, 4 * pushed);
}

}  // namespace
}  // namespace biped9::ragdoll
