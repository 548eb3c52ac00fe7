// The comparison engine: flight and standing meet their thresholds with the default solver
// settings, the CoM gap of flight is Box2D's symplectic-Euler offset ½ g T h, the local model
// side follows the CoM parabola, a closed-loop torque source runs on each side's own state, and
// the same run gives the same numbers.
#include <gtest/gtest.h>

#include "comparison_support.hpp"
#include "model/energy.hpp"
#include "model/kinematics.hpp"
#include "ragdoll/scenarios.hpp"

namespace biped9::ragdoll {
namespace {

using test::kRobot;
using test::metric;

Comparison run(const ScheduledComparison& s, const RagdollSettings& settings = {}) {
  ScheduledModel model(kRobot, s.setup.q0, s.setup.qd0, s.torques, s.contacts, s.setup.sample_dt());
  return run_comparison(kRobot, s.setup, model, settings);
}

TEST(Compare, FlightMeetsItsThresholds) {
  const Comparison c = run(flight_comparison(kRobot, flight_default_q0(), flight_default_qd0(), 1));
  ASSERT_EQ(c.rows.size(), 1001u);
  EXPECT_DOUBLE_EQ(c.rows.back().t, 1.0);
  EXPECT_LE(metric(c, "com_position_max").value, 1e-3);
  EXPECT_LE(metric(c, "angle_max").value, 0.01);
  EXPECT_LE(metric(c, "joint_drift_max").value, 1e-4);
  EXPECT_FALSE(metric(c, "wrench_force_rms").applicable());
  EXPECT_EQ(c.clamped_steps, 0);
  EXPECT_EQ(c.ragdoll_steps, 20000);
  EXPECT_TRUE(c.pass());
}

// With few, long steps the float32 noise is small and the gap is ½ g T h.
TEST(Compare, FlightCoMGapIsSymplecticEulersOffset) {
  RagdollSettings coarse;
  coarse.substeps = 2;
  const Comparison c =
      run(flight_comparison(kRobot, flight_default_q0(), flight_default_qd0(), 1), coarse);
  const Row& end = c.rows.back();
  EXPECT_DOUBLE_EQ(c.gravity_offset, 0.5 * 9.81 * 1.0 * 5e-4);
  EXPECT_NEAR(end.com_model.y() - end.com_ragdoll.y(), c.gravity_offset, 0.05 * c.gravity_offset);
  EXPECT_FALSE(metric(c, "com_position_max").pass());
}

TEST(Compare, ModelSideFollowsTheCoMParabola) {
  const Comparison c = run(flight_comparison(kRobot, flight_default_q0(), flight_default_qd0(), 1));
  model::Data data;
  data.q = flight_default_q0();
  data.qd = flight_default_qd0();
  model::forward_kinematics(kRobot, data);
  const model::Energetics e0 = model::compute_energetics(kRobot, data);
  for (const Row& r : c.rows) {
    const Vector2 c_exact =
        e0.com + e0.com_velocity * r.t + Vector2(0.0, -0.5 * kRobot.gravity * r.t * r.t);
    EXPECT_LT((r.com_model - c_exact).norm(), 1e-9) << r.t;
  }
}

TEST(Compare, StandingCarriesTheWeightOnTheWeldedFoot) {
  const Comparison c =
      run(standing_comparison(kRobot, standing_default_q0(), VectorQ::Zero(), 1.0));
  const Metric& force = metric(c, "wrench_force_rms");
  EXPECT_EQ(force.samples, 1000);
  EXPECT_LE(force.value, 0.05 * kRobot.weight());
  EXPECT_TRUE(c.pass());
  const Row& end = c.rows.back();
  EXPECT_NEAR(end.model.F_c(1), kRobot.weight(), 1e-9 * kRobot.weight());
  EXPECT_NEAR(end.ragdoll.F_c(1), kRobot.weight(), 0.005 * kRobot.weight());
  EXPECT_EQ(end.ragdoll.contacts, (Contacts{true, false}));
}

// A PD law on the joints, evaluated by each side on its own state.
TEST(Compare, ClosedLoopTorquesRunOnEachSidesState) {
  const TorqueSource pd = [](double, const VectorQ& q, const VectorQ& qd) -> model::Vector6 {
    return -400.0 * q.tail<6>() - 40.0 * qd.tail<6>();
  };
  ScheduledComparison s = flight_comparison(kRobot, flight_default_q0(), flight_default_qd0(), 0.5);
  long calls = 0;
  s.setup.controller =
      std::make_shared<TorqueLaw>([&calls, pd](double t, const VectorQ& q, const VectorQ& qd) {
        ++calls;
        return pd(t, q, qd);
      });
  ScheduledModel model(kRobot, s.setup.q0, s.setup.qd0, pd, s.contacts, s.setup.sample_dt());
  const Comparison c = run_comparison(kRobot, s.setup, model, {});
  EXPECT_EQ(calls, c.ragdoll_steps);
  // The PD law pulls the joints well away from their free-flight paths.
  const Comparison free =
      run(flight_comparison(kRobot, flight_default_q0(), flight_default_qd0(), 0.5));
  EXPECT_GT(std::abs(c.rows.back().model.q(4) - free.rows.back().model.q(4)), 0.1);
  EXPECT_LE(metric(c, "angle_max").value, 0.01);
  EXPECT_LE(metric(c, "com_position_max").value, 1e-3);
}

TEST(Compare, SameRunSameNumbers) {
  const ScheduledComparison s =
      flight_comparison(kRobot, flight_default_q0(), flight_default_qd0(), 0.2);
  const Comparison a = run(s), b = run(s);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_EQ(a.rows[i].ragdoll.q, b.rows[i].ragdoll.q);
    EXPECT_EQ(a.rows[i].com_ragdoll, b.rows[i].com_ragdoll);
  }
}

}  // namespace
}  // namespace biped9::ragdoll
