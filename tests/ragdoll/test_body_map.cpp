// The state mapping: (q, q̇) → bodies → (q, q̇) and bodies → (q, q̇) → bodies are identities
// in double precision, the body frames follow docs/CONVENTIONS.md (a link's distal point is the
// next joint, its CoM the model's), and CoM velocities carry the model's momenta.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "comparison_support.hpp"
#include "model/energy.hpp"
#include "model/kinematics.hpp"
#include "ragdoll/body_map.hpp"
#include "support/random_state.hpp"

namespace biped9::ragdoll {
namespace {

using test::kRobot;

Vector2 world_point(const BodyState& b, const Vector2& local) {
  const double c = std::cos(b.angle), s = std::sin(b.angle);
  return b.origin + Vector2(c * local.x() - s * local.y(), s * local.x() + c * local.y());
}

TEST(BodyMap, StateRoundTripIsExactToRoundOff) {
  std::mt19937 rng(4);
  for (int n = 0; n < 200; ++n) {
    const test::State s = test::random_state(rng);
    VectorQ q, qd;
    state_from_bodies(kRobot, bodies_from_state(kRobot, s.q, s.qd), q, qd);
    for (int i = 0; i < model::kNq; ++i) {
      EXPECT_NEAR(q(i), s.q(i), 1e-12) << i;
      EXPECT_NEAR(qd(i), s.qd(i), 1e-12) << i;
    }
  }
}

TEST(BodyMap, BodiesRoundTripIsExactToRoundOff) {
  std::mt19937 rng(5);
  for (int n = 0; n < 200; ++n) {
    const test::State s = test::random_state(rng);
    const BodyStates bodies = bodies_from_state(kRobot, s.q, s.qd);
    VectorQ q, qd;
    state_from_bodies(kRobot, bodies, q, qd);
    const BodyStates again = bodies_from_state(kRobot, q, qd);
    for (int b = 0; b < kNbodies; ++b) {
      EXPECT_LT((again[b].origin - bodies[b].origin).norm(), 1e-12) << b;
      EXPECT_NEAR(again[b].angle, bodies[b].angle, 1e-12) << b;
      EXPECT_LT((again[b].com_velocity - bodies[b].com_velocity).norm(), 1e-12) << b;
      EXPECT_NEAR(again[b].omega, bodies[b].omega, 1e-12) << b;
    }
  }
}

TEST(BodyMap, FramesPutJointsAndCentresWhereTheModelHasThem) {
  std::mt19937 rng(6);
  const BodyLayout layout = body_layout(kRobot);
  for (int n = 0; n < 50; ++n) {
    const test::State s = test::random_state(rng);
    const BodyStates bodies = bodies_from_state(kRobot, s.q, s.qd);
    model::Data data;
    data.q = s.q;
    data.qd = s.qd;
    model::forward_kinematics(kRobot, data);
    const auto poses = model::body_poses(data);
    for (int b = 0; b < kNbodies; ++b) {
      EXPECT_LT((world_point(bodies[b], layout.bodies[b].local_center) - poses[b].com).norm(),
                1e-14);
      EXPECT_NEAR(bodies[b].angle, poses[b].angle, 1e-15);
    }
    for (const JointFrame& joint : layout.joints)
      EXPECT_LT(
          (world_point(bodies[joint.proximal], joint.anchor_proximal) - bodies[joint.distal].origin)
              .norm(),
          1e-14);
    for (int j = 0; j < model::kNlegs; ++j)
      EXPECT_LT((world_point(bodies[link_body(j, 2)], layout.bodies[link_body(j, 2)].local_distal) -
                 data.leg[j].toe.p)
                    .norm(),
                1e-14);
    // Σ m v_cm and Σ m (c × v) + I ω: the model's linear and angular momentum.
    const model::Energetics e = model::compute_energetics(kRobot, data);
    Vector2 p = Vector2::Zero();
    double L = 0.0;
    for (int b = 0; b < kNbodies; ++b) {
      const Vector2 c = world_point(bodies[b], layout.bodies[b].local_center) - e.com;
      const Vector2 v = bodies[b].com_velocity;
      p += layout.bodies[b].mass * v;
      L += layout.bodies[b].mass * (c.x() * v.y() - c.y() * v.x()) +
           layout.bodies[b].inertia_cm * bodies[b].omega;
    }
    EXPECT_LT((p - e.linear_momentum).norm(), 1e-12);
    EXPECT_NEAR(L, e.angular_momentum, 1e-12);
  }
}

TEST(BodyMap, LayoutCarriesTheRobotsMasses) {
  const BodyLayout layout = body_layout(kRobot);
  double mass = 0.0;
  for (const BodyFrame& b : layout.bodies) mass += b.mass;
  EXPECT_DOUBLE_EQ(mass, kRobot.total_mass());
  EXPECT_EQ(layout.bodies[0].local_center, kRobot.torso.r_cv);
  EXPECT_EQ(layout.bodies[link_body(1, 1)].local_center, Vector2(0.0, -0.29));
  EXPECT_EQ(layout.joints[4].proximal, link_body(1, 0));
  EXPECT_EQ(layout.joints[4].anchor_proximal, Vector2(0.0, -0.58));
}

}  // namespace
}  // namespace biped9::ragdoll
