// The Box2D ragdoll: its mass data are the robot's, the state survives Box2D's float32 to float
// precision, torques act with the sign of docs/CONVENTIONS.md
// ("Generalized forces") and give the model's accelerations, a welded foot
// carries the weight standing still, welds hold the toe and release it, Box2D's per-step
// translation limit is detected, a push on the torso changes the momentum by its impulse,
// Box2D's origin follows the robot, robots that float32 cannot
// carry are refused before any Box2D call, and no step shorter than kMinTimeStep is taken.
#include <gtest/gtest.h>

#include <box2d/box2d.h>

#include <cfloat>
#include <cmath>
#include <random>
#include <stdexcept>

#include "comparison_support.hpp"
#include "model/energy.hpp"
#include "model/kinematics.hpp"
#include "model/terms.hpp"
#include "ragdoll/ragdoll.hpp"
#include "ragdoll/scenarios.hpp"
#include "support/number_after.hpp"
#include "support/random_state.hpp"

namespace biped9::ragdoll {
namespace {

using test::kRobot;

double float_tolerance(const VectorQ& q, const VectorQ& qd) {
  return 8.0 * FLT_EPSILON * (1.0 + q.cwiseAbs().maxCoeff() + qd.cwiseAbs().maxCoeff());
}

Vector2 toe(const Ragdoll& ragdoll, int leg) {
  model::Data data;
  ragdoll.state(data.q, data.qd);
  model::forward_kinematics(kRobot, data);
  return data.leg[leg].toe.p;
}

TEST(Ragdoll, MassDataAreTheRobots) {
  const Ragdoll ragdoll(kRobot, {});
  const BodyLayout layout = body_layout(kRobot);
  for (int b = 0; b < kNbodies; ++b) {
    const BodyFrame& f = layout.bodies[b];
    const b2Body& body = ragdoll.body(b);
    EXPECT_EQ(body.GetMass(), float(f.mass)) << b;
    EXPECT_EQ(body.GetLocalCenter().x, float(f.local_center.x())) << b;
    EXPECT_EQ(body.GetLocalCenter().y, float(f.local_center.y())) << b;
    // GetInertia is about the body origin: I_cm + m |c|².
    const double I_origin = f.inertia_cm + f.mass * f.local_center.squaredNorm();
    EXPECT_NEAR(body.GetInertia(), I_origin, 4 * FLT_EPSILON * I_origin) << b;
  }
}

TEST(Ragdoll, StateSurvivesBox2dToFloatPrecision) {
  std::mt19937 rng(7);
  Ragdoll ragdoll(kRobot, {});
  for (int n = 0; n < 100; ++n) {
    const test::State s = test::random_state(rng);
    ragdoll.set_state(s.q, s.qd);
    VectorQ q, qd;
    ragdoll.state(q, qd);
    const double tol = float_tolerance(s.q, s.qd);
    for (int i = 0; i < model::kNq; ++i) {
      EXPECT_NEAR(q(i), s.q(i), tol) << i;
      EXPECT_NEAR(qd(i), s.qd(i), tol) << i;
    }
    model::Data data;
    data.q = s.q;
    data.qd = s.qd;
    model::forward_kinematics(kRobot, data);
    EXPECT_LT((ragdoll.com() - model::compute_energetics(kRobot, data).com).norm(), tol);
    EXPECT_LT(ragdoll.joint_drift(), tol);
  }
}

// The bodies' summed momentum Σ m_b v_b under a push f on the torso's CoM, gravity and joint
// torques (internal: equal and opposite) changes by N h (f + M g) over N steps: the push enters
// as the impulse ∫ f dt. Tolerance: Box2D rounds each body's float32 velocity at every one of a
// step's 1 + 20 velocity updates, ε Σ_b m_b |v_b| each, adding up as a random walk over the
// N · 21 updates (4 standard deviations), v_b Box2D's own, relative to its falling frame.
TEST(Ragdoll, PushOnTheTorsoChangesTheMomentumByItsImpulse) {
  const auto momentum = [](const Ragdoll& r) {
    Vector2 p = Vector2::Zero();
    double sum_abs = 0;  // Σ_b m_b |v_b|
    const BodyStates states = r.bodies();
    for (int b = 0; b < kNbodies; ++b) {
      const b2Body& body = r.body(b);
      const b2Vec2 v = body.GetLinearVelocity();
      p += body.GetMass() * states[b].com_velocity;
      sum_abs += body.GetMass() * std::hypot(v.x, v.y);
    }
    return std::pair{p, sum_abs};
  };
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  const double h = 5e-5;
  const int steps = 2000;
  const SolverIterations iterations;
  for (int n = 0; n < 3; ++n) {
    const test::State x = test::random_state(rng);
    const Vector2 f(4 * u(rng), 4 * u(rng));
    model::Vector6 tau;
    for (int i = 0; i < 6; ++i) tau(i) = u(rng);
    Ragdoll ragdoll(kRobot, iterations);
    ragdoll.set_state(x.q, x.qd);
    const auto [p0, sum0] = momentum(ragdoll);
    double sum_abs = sum0;
    for (int k = 0; k < steps; ++k) {
      ragdoll.apply_torques(tau);
      ragdoll.apply_torso_force(f);
      ragdoll.step(h);
      sum_abs = std::max(sum_abs, momentum(ragdoll).second);
    }
    const Vector2 expected = steps * h * (f + Vector2(0, -kRobot.weight()));
    const Vector2 change = momentum(ragdoll).first - p0;
    const double tol =
        4.0 * FLT_EPSILON * sum_abs * std::sqrt(double(steps) * (1 + iterations.velocity));
    EXPECT_NEAR(change.x(), expected.x(), tol) << n;
    EXPECT_NEAR(change.y(), expected.y(), tol) << n;
    EXPECT_GT(std::abs(steps * h * f.x()), 100 * tol) << n;  // the push is far above it
  }
}

// Without gravity and from rest, one step gives q̇ = h q̈ with q̈ = H⁻¹ τ (the velocity
// solver, converged, solves the constrained dynamics at the current configuration).
TEST(Ragdoll, TorquesGiveTheModelsAccelerations) {
  model::Robot robot = kRobot;
  robot.gravity = 0.0;
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  for (int n = 0; n < 5; ++n) {
    const VectorQ q = test::random_state(rng).q;
    model::Vector6 tau;
    for (int i = 0; i < 6; ++i) tau(i) = u(rng);
    model::Data data;
    model::compute_terms(robot, q, VectorQ::Zero(), data);
    const VectorQ qdd = model::forward_dynamics_flight(data, model::actuation(tau));

    Ragdoll ragdoll(robot, {4000, 10});
    ragdoll.set_state(q, VectorQ::Zero());
    ragdoll.apply_torques(tau);
    const double h = 1e-4;
    ragdoll.step(h);
    VectorQ q1, qd1;
    ragdoll.state(q1, qd1);
    const double scale = h * qdd.cwiseAbs().maxCoeff();
    for (int i = 0; i < model::kNq; ++i) EXPECT_NEAR(qd1(i), h * qdd(i), 1e-3 * scale) << i;
  }
}

TEST(Ragdoll, OneWeldedFootCarriesTheWeightStandingStill) {
  const VectorQ q0 = standing_default_q0();
  model::Data data;
  model::compute_terms(kRobot, q0, VectorQ::Zero(), data);
  const model::SingleSupportWrench hold = model::inverse_dynamics_single(data, 0, VectorQ::Zero());
  Ragdoll ragdoll(kRobot, {});
  ragdoll.set_state(q0, VectorQ::Zero());
  ragdoll.set_contacts({true, false});
  for (int i = 0; i < 20000; ++i) {
    ragdoll.apply_torques(hold.tau_m);
    ragdoll.step(5e-5);
  }
  const VectorC F = ragdoll.toe_wrenches();
  const double W = kRobot.weight();
  EXPECT_NEAR(F(1), W, 0.005 * W);
  EXPECT_NEAR(F(0), hold.F_c(0), 0.005 * W);
  EXPECT_NEAR(F(2), hold.F_c(2), 0.005 * std::abs(hold.F_c(2)));
  EXPECT_EQ(F.tail<3>(), model::Vector3::Zero());
  VectorQ q, qd;
  ragdoll.state(q, qd);
  EXPECT_LT((q - q0).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(Ragdoll, TwoWeldedFeetShareTheWeight) {
  const VectorQ q0 = standing_default_q0();
  const model::Vector6 tau = holding_torques(kRobot, q0, 0);
  Ragdoll ragdoll(kRobot, {});
  ragdoll.set_state(q0, VectorQ::Zero());
  ragdoll.set_contacts({true, true});
  for (int i = 0; i < 20000; ++i) {
    ragdoll.apply_torques(tau);
    ragdoll.step(5e-5);
  }
  const VectorC F = ragdoll.toe_wrenches();
  const double W = kRobot.weight();
  EXPECT_NEAR(F(1) + F(4), W, 0.005 * W);
  EXPECT_NEAR(F(0) + F(3), 0.0, 0.005 * W);
}

TEST(Ragdoll, WeldHoldsTheToeUntilLiftOff) {
  Ragdoll ragdoll(kRobot, {});
  ragdoll.set_state(flight_default_q0(), flight_default_qd0());
  ragdoll.set_contacts({false, true});  // touchdown in mid-air: held where it is
  const Vector2 toe0 = toe(ragdoll, 1);
  const double foot0 = ragdoll.bodies()[link_body(1, 2)].angle;
  for (int i = 0; i < 2000; ++i) ragdoll.step(5e-5);
  EXPECT_LT((toe(ragdoll, 1) - toe0).norm(), 1e-5);
  EXPECT_NEAR(ragdoll.bodies()[link_body(1, 2)].angle, foot0, 1e-5);
  EXPECT_GT(ragdoll.toe_wrenches().segment<2>(3).norm(), 100.0);

  ragdoll.set_contacts({});  // lift-off
  EXPECT_EQ(ragdoll.toe_wrenches(), VectorC::Zero());
  for (int i = 0; i < 2000; ++i) ragdoll.step(5e-5);
  EXPECT_GT((toe(ragdoll, 1) - toe0).norm(), 0.01);
}

// Box2D clamps its own velocities, relative to the falling frame: the whole robot at 1e5 m/s
// moves with the frame, unclamped; a hip turning at 1e5 rad/s is clamped.
TEST(Ragdoll, CountsStepsAtBox2dsTranslationLimit) {
  Ragdoll ragdoll(kRobot, {});
  VectorQ qd = VectorQ::Zero();
  qd(0) = 1e5;  // 10 m in a step of 0.1 ms, five times b2_maxTranslation
  const VectorQ q0 = standing_default_q0();
  ragdoll.set_state(q0, qd);
  EXPECT_EQ(ragdoll.frame_velocity().x(), 1e5);
  ragdoll.step(1e-4);
  VectorQ q, qd1;
  ragdoll.state(q, qd1);
  EXPECT_EQ(ragdoll.clamped_steps(), 0);
  EXPECT_NEAR(q(0) - q0(0), 1e5 * double(float(1e-4)), 1e-6);
  qd.setZero();
  qd(3) = 1e5;  // 10 rad in a step, six times b2_maxRotation
  ragdoll.set_state(q0, qd);
  ragdoll.step(1e-4);
  EXPECT_EQ(ragdoll.clamped_steps(), 1);
  ragdoll.set_state(q0, VectorQ::Zero());
  ragdoll.step(1e-4);
  EXPECT_EQ(ragdoll.clamped_steps(), 1);
}

model::Robot with_foot_inertia(double inertia) {
  model::Robot robot = kRobot;
  robot.legs[0][2].inertia = inertia;
  return robot;
}

// Table II's foot: m|c|² = 1.5 · 0.15² = 0.03375 kg m², so I_cm must be at least
// kMinInertiaShare · 0.03375 / (1 − kMinInertiaShare) = 8.05e-6 kg m².
TEST(Float32, RefusesAnInertiaLostInTheShiftToTheBodyOrigin) {
  EXPECT_FALSE(float32_unrepresentable(kRobot));
  const auto bad = float32_unrepresentable(with_foot_inertia(1e-9));
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->field, "leg1.foot.inertia");
  EXPECT_EQ(bad->reason.rfind("1e-09 kg m^2 is below what the float32 ragdoll can represent (", 0),
            0u)
      << bad->reason;
  // The limit, printed to 3 digits: 8.05e-6 kg m^2 of the closed form above.
  const double shift = 1.5 * 0.15 * 0.15;
  EXPECT_NEAR(test::number_after(bad->reason, "again: below "),
              kMinInertiaShare * shift / (1 - kMinInertiaShare), 5e-9)
      << bad->reason;
  EXPECT_TRUE(float32_unrepresentable(with_foot_inertia(8.0e-6)));
  EXPECT_FALSE(float32_unrepresentable(with_foot_inertia(8.1e-6)));
  EXPECT_THROW(Ragdoll(with_foot_inertia(1e-9), {}), std::invalid_argument);
  // Just inside: Box2D gets I_cm back to 1e-3 and the foot carries the weight.
  Ragdoll ragdoll(with_foot_inertia(8.1e-6), {});
  const BodyLayout layout = body_layout(with_foot_inertia(8.1e-6));
  const b2Body& foot = ragdoll.body(link_body(0, 2));
  const double I_cm =
      foot.GetInertia() - foot.GetMass() * double(foot.GetLocalCenter().LengthSquared());
  EXPECT_NEAR(I_cm, 8.1e-6, 1e-3 * 8.1e-6);
  EXPECT_EQ(layout.bodies[link_body(0, 2)].inertia_cm, 8.1e-6);
}

// Masses, inertias, lengths and gravity outside [1e-12, 1e12] are refused, naming the field; a
// robot inside, even with 1e6 kg legs under a 53 kg torso, runs without any Box2D assertion.
TEST(Float32, RefusesMagnitudesOutsideItsRangeAndRunsTheRest) {
  const auto field_of = [](const model::Robot& r) {
    const auto bad = float32_unrepresentable(r);
    return bad ? bad->field + ": " + bad->reason.substr(0, bad->reason.find(" what")) : "";
  };
  model::Robot r = kRobot;
  r.legs[1][0].mass = 1e-40;
  EXPECT_EQ(field_of(r), "leg2.thigh.mass: 1e-40 kg is below");
  r = kRobot;
  r.torso.mass = 1e39;
  EXPECT_EQ(field_of(r), "torso.mass: 1e+39 kg is above");
  r = kRobot;
  r.legs[0][1].inertia = 1e13;
  EXPECT_EQ(field_of(r), "leg1.shank.inertia: 1e+13 kg m^2 is above");
  r = kRobot;
  r.legs[1][2].length = 1e-13;
  EXPECT_EQ(field_of(r), "leg2.foot.length: 1e-13 m is below");
  r = kRobot;
  r.gravity = 1e20;
  EXPECT_EQ(field_of(r), "gravity: 1e+20 m/s^2 is above");
  r = kRobot;
  r.torso.r_cv = Vector2(0.0, 1e13);
  EXPECT_EQ(field_of(r), "torso.com[1]: 1e+13 m is above");

  r = kRobot;
  for (auto& leg : r.legs)
    for (model::Link& link : leg) {
      link.mass *= 1e6 / 9.5;
      link.inertia *= 1e6 / 9.5;
    }
  EXPECT_EQ(field_of(r), "");
  Ragdoll heavy(r, {});
  heavy.set_state(standing_default_q0(), VectorQ::Zero());  // Table II's lengths
  heavy.set_contacts({true, true});
  for (int i = 0; i < 200; ++i) heavy.step(5e-5);
  VectorQ q, qd;
  heavy.state(q, qd);
  EXPECT_TRUE(q.allFinite() && qd.allFinite());
}

// 10 km out at 100 m/s, where float32 resolves only 1 mm (a 50 µs step moves 5 mm): Box2D's
// origin follows the torso in whole metres, so the state maps to 1e-6 m and the CoM keeps its
// uniform motion to 1e-5 m over 0.1 s (zero torques, no weld, gravity off along x).
TEST(Ragdoll, WorldOriginFollowsTheRobot) {
  Ragdoll ragdoll(kRobot, {});
  VectorQ q0 = flight_default_q0(), qd0 = VectorQ::Zero();
  q0(0) = 10000.3;
  qd0(0) = 100.0;
  ragdoll.set_state(q0, qd0);
  EXPECT_EQ(ragdoll.origin().x(), 10000.0);
  VectorQ q, qd;
  ragdoll.state(q, qd);
  EXPECT_NEAR(q(0), q0(0), 1e-6);
  const Vector2 com0 = ragdoll.com();
  for (int i = 0; i < 2000; ++i) ragdoll.step(5e-5);
  ragdoll.state(q, qd);
  EXPECT_NEAR(ragdoll.com().x(), com0.x() + 100.0 * 0.1, 1e-5);
  EXPECT_LT(std::abs(q(0) - ragdoll.origin().x()), kRecenterDistance);
  EXPECT_GT(ragdoll.origin().x(), 10009.0);
}

TEST(Ragdoll, RefusesADegenerateStep) {
  Ragdoll ragdoll(kRobot, {});
  ragdoll.set_state(standing_default_q0(), VectorQ::Zero());
  ragdoll.set_contacts({true, false});
  EXPECT_THROW(ragdoll.step(5e-11), std::invalid_argument);
  EXPECT_THROW(ragdoll.step(std::nan("")), std::invalid_argument);
  EXPECT_THROW(ragdoll.step(0.0), std::invalid_argument);
  ragdoll.step(kMinTimeStep);
  EXPECT_TRUE(ragdoll.toe_wrenches().allFinite());
}

}  // namespace
}  // namespace biped9::ragdoll

namespace biped9::ragdoll {
namespace {

// The ragdoll's ground is the scenario's: one chain whose vertices are the profile's points (in
// float) between two horizontal extensions; the flat floor is a chain along y = 0.
TEST(Ragdoll, GroundBodyCarriesTheProfileAsAChain) {
  const std::vector<model::Vector2> points = {{0, 0}, {1, 0}, {1, 0.12}, {2, 0.12}, {3, 0.2}};
  const Ragdoll r(model::Robot::table2(), {}, model::Ground(points));
  const b2Fixture* f = r.ground_body().GetFixtureList();
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->GetNext(), nullptr);
  ASSERT_EQ(f->GetType(), b2Shape::e_chain);
  const auto* chain = static_cast<const b2ChainShape*>(f->GetShape());
  ASSERT_EQ(chain->m_count, int32(points.size() + 2));
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(chain->m_vertices[i + 1].x, float(points[i].x())) << i;
    EXPECT_EQ(chain->m_vertices[i + 1].y, float(points[i].y())) << i;
  }
  EXPECT_EQ(chain->m_vertices[0].y, 0.0f);
  EXPECT_EQ(chain->m_vertices[0].x, -1000.0f);
  EXPECT_EQ(chain->m_vertices[points.size() + 1].y, 0.2f);
  const Ragdoll flat(model::Robot::table2(), {});
  const auto* floor =
      static_cast<const b2ChainShape*>(flat.ground_body().GetFixtureList()->GetShape());
  ASSERT_EQ(floor->m_count, 2);
  EXPECT_EQ(floor->m_vertices[0].y, 0.0f);
  EXPECT_EQ(floor->m_vertices[1].y, 0.0f);
}

}  // namespace
}  // namespace biped9::ragdoll

namespace biped9::ragdoll {
namespace {

// A 100 s flight (zero torques, no weld) falls 49 km at up to 981 m/s, where float32 resolves
// only 6.1e-5 m/s and 3.9 mm: Box2D's frame falls with it (in double), so its CoM follows
// symplectic Euler's parabola c0 + v0 t - g (t^2 + t h) / 2 (Box2D's own scheme, h its float32
// step). What is left is float32 rounding of the internal motion: each velocity update rounds
// Σ_b m_b |v_b| by ε (random walk over the N · 21 updates, 4 standard deviations, as the push's
// momentum), which the CoM carries for up to T; and the joints stay within Box2D's slop.
TEST(Ragdoll, LongFlightFallsOnSymplecticEulersParabola) {
  Ragdoll ragdoll(kRobot, {});
  const VectorQ q0 = flight_default_q0(), qd0 = flight_default_qd0();
  ragdoll.set_state(q0, qd0);
  const Vector2 c0 = ragdoll.com();
  model::Data data;
  data.q = q0;
  data.qd = qd0;
  model::forward_kinematics(kRobot, data);
  const Vector2 v0 = model::compute_energetics(kRobot, data).com_velocity;
  const double h = float(1e-3);
  const long steps = 100000;
  double sum_abs = 0, drift = 0;
  for (long n = 1; n <= steps; ++n) {
    ragdoll.step(h);
    drift = std::max(drift, ragdoll.joint_drift());
    if (n % 1000 != 0) continue;
    double s = 0;
    for (int b = 0; b < kNbodies; ++b)
      s += ragdoll.body(b).GetMass() * double(ragdoll.body(b).GetLinearVelocity().Length());
    sum_abs = std::max(sum_abs, s);
  }
  const double t = double(steps) * h;
  const Vector2 expected = c0 + v0 * t - Vector2(0, 0.5 * kRobot.gravity * (t * t + t * h));
  const double tol = 4.0 * FLT_EPSILON * sum_abs / kRobot.total_mass() *
                     std::sqrt(double(steps) * (1 + SolverIterations{}.velocity)) * t;
  const Vector2 com = ragdoll.com();
  EXPECT_NEAR(com.x(), expected.x(), tol);
  EXPECT_NEAR(com.y(), expected.y(), tol);
  EXPECT_LT(drift, 1e-4);
}

}  // namespace
}  // namespace biped9::ragdoll
