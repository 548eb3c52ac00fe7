// The closed-loop comparisons: the simulator's run replayed as the model side hands over its
// transitions the way the simulator wrote its samples; the gait controller on the model's own
// states gives the simulator's torques back; a switch cuts the Box2D step at its time; the step
// meets its thresholds; and every touchdown weld of the walk delivers the model's impact impulse.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ragdoll/scenarios.hpp"
#include "ragdoll/sim_replay.hpp"
#include "sim/phase.hpp"

namespace biped9::ragdoll {
namespace {

const model::Robot kRobot = model::Robot::table2();

const Metric& metric(const Comparison& c, const std::string& name) {
  for (const Metric& m : c.metrics)
    if (m.name == name) return m;
  throw std::runtime_error("no metric " + name);
}

Comparison run_gait(const GaitComparison& g, const RagdollSettings& settings = {}) {
  SimReplay model(g.run, g.setup.sample_dt(), simulator_summary(g.settings));
  return run_comparison(kRobot, g.setup, model, settings);
}

sim::Sample sample_at(double t, sim::Phase phase) {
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
  using sim::Phase;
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
// separates the two.
TEST(GaitControl, OnTheModelsStatesGivesTheSimulatorsTorques) {
  const GaitComparison g = gait_comparison(kRobot, sim::find_scenario("walk"));
  ASSERT_TRUE(g.run.failure.empty()) << g.run.failure;
  GaitControl control(kRobot, g.plan);
  control.start(g.run.samples[0].q, g.run.samples[0].qd);
  std::size_t next = 0, entered = 0;
  double worst = 0.0;
  for (const sim::Sample& s : g.run.samples) {
    for (; next < g.run.transitions.size() && g.run.transitions[next].t + 1e-12 < s.t; ++next) {
      const sim::Transition& tr = g.run.transitions[next];
      control.on_switch({tr.t, sim::contacts_of(tr.to), tr.plan_index, tr.impact, tr.impulse}, s.q,
                        s.qd);
      entered += tr.plan_index >= 0 ? 1 : 0;
    }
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
  Scenario s = flight_scenario(kRobot, flight_default_q0(), flight_default_qd0(), 2e-3);
  s.setup.controller = std::shared_ptr<Logger>(&log, [](Logger*) {});
  OneSwitch model(t_switch);
  return run_comparison(kRobot, s.setup, model, {});
}

TEST(Compare, ASwitchCutsTheBox2dStepAtItsTime) {
  Logger log;
  const double t_s = 1.0e-3 + 7.3e-6;  // inside the step [1.0 ms, 1.05 ms]
  const Comparison c = run_one_switch(t_s, log);
  EXPECT_EQ(c.ragdoll_steps, 41);
  EXPECT_EQ(c.split_steps, 1);
  EXPECT_EQ(log.switched_at, std::vector<double>{t_s});
  // The step from the grid point to the switch, then from the switch to the next grid point.
  const auto at = std::find(log.calls.begin(), log.calls.end(), t_s);
  ASSERT_NE(at, log.calls.end());
  EXPECT_EQ(*(at - 1), 1.0e-3);
  EXPECT_EQ(at - log.calls.begin(), 21);
  EXPECT_EQ(c.rows.back().ragdoll.contacts, (Contacts{true, false}));
  ASSERT_EQ(c.welds.size(), 1u);
  EXPECT_EQ(c.welds[0].t, t_s);
  EXPECT_FALSE(c.rows[1].wrench_before_switch);
}

// Closer to a grid point than kMinPiece · h, a switch moves there instead of cutting a sliver.
TEST(Compare, ASwitchAtAGridPointDoesNotCutAStep) {
  Logger log;
  const double h = 1e-3 / 20;
  const Comparison c = run_one_switch(1.0e-3 - 0.5 * kMinPiece * h, log);
  EXPECT_EQ(c.ragdoll_steps, 40);
  EXPECT_EQ(c.split_steps, 0);
  EXPECT_EQ(log.calls[20], 1.0e-3);
  // It fell in the first interval, after that interval's last step.
  EXPECT_TRUE(c.rows[1].wrench_before_switch);
  EXPECT_FALSE(c.rows[2].wrench_before_switch);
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
TEST(GaitCompare, WalkTouchdownsDeliverTheModelsImpulse) {
  const GaitComparison g = gait_comparison(kRobot, sim::find_scenario("walk"));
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
  const double h = c.time_step;
  for (const Row& r : c.rows) {
    const bool switched = std::any_of(c.switches.begin(), c.switches.end(), [&](const auto& s) {
      return s.t <= r.t && r.t - s.t <= kMinPiece * h;
    });
    EXPECT_EQ(r.wrench_before_switch, switched) << r.t;
  }
}

}  // namespace
}  // namespace biped9::ragdoll
